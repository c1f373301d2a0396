#!/usr/bin/env python3
"""Prints docs/reliability.md's table of bad inputs from a GoogleTest JSON report.

    build/tests/e2e_test --gtest_filter='*BadInput*' --gtest_output=json:bad.json
    python3 scripts/bad-input-table.py bad.json

Every refusal test records the message mfp printed (property message_<command>); the
temporary folder of the case file is shortened to case.yaml.
"""
import json
import re
import sys


CLASSES = {
    "Inputs/CliBadInput": "case file, geometry, metric, budget",
    "Surfaces/CliBadInput": "surface model",
    "Problems/CliSolveBadInput": "problem, solver",
    "Adapt/CliAdaptBadInput": "adapt",
}


def main(path):
    report = json.load(open(path))
    print("| input class | case | commands | message (one line on stderr, exit code 2) | test |")
    print("| --- | --- | --- | --- | --- |")
    for suite in report["testsuites"]:
        for test in suite["testsuite"]:
            case = test["name"].split("/")[-1]
            messages = {}
            for key, value in sorted(test.items()):
                if key.startswith("message_"):
                    text = re.sub(r"/tmp/mfp-test-[^ :]*/", "", value).removeprefix("mfp: ")
                    messages.setdefault(text, []).append(key[len("message_"):])
            for text, commands in messages.items():
                text = text.replace("|", "\\|")
                print(f"| {CLASSES.get(suite['name'], suite['name'])} | {case} | {', '.join(commands)} | "
                      f"`{text}` | {suite['name']}.{test['name']} |")


if __name__ == "__main__":
    main(sys.argv[1])
