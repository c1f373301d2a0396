"""report.html in a real browser (Debian's chromium, headless; installed by
scripts/install-deps.sh): an adaptive run's report loads without script errors, and its
convergence plot is drawn: the screenshot's plot area holds the curves' colours, where the
page of a report whose plot has no levels holds none. The screenshot is
docs/images/report.png (`MFP_REPORT_PICTURE=docs/images/report.png` rewrites it)."""
import os
import shutil
import subprocess

from PIL import Image

from test_mfp import BINARY, SOURCE, case_path, cli

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def screenshot(html, png):
    assert CHROMIUM, "chromium is not installed (scripts/install-deps.sh installs it)"
    run = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--hide-scrollbars",
                          "--enable-logging=stderr", "--v=0", "--window-size=1200,900",
                          "--screenshot=" + str(png), "file://" + str(html)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert png.exists(), run.stderr
    return run.stderr


def curve_pixels(png):
    """Pixels of the plot's curve colours (saturated, neither grey nor white) in the upper
    part of the page, where the convergence plot is."""
    image = Image.open(png).convert("RGB")
    width, height = image.size
    count = 0
    for y in range(60, min(height, 700), 2):
        for x in range(0, width, 2):
            r, g, b = image.getpixel((x, y))
            if max(r, g, b) - min(r, g, b) > 60:
                count += 1
    return count


def test_the_report_loads_and_its_convergence_plot_is_drawn(tmp_path):
    case = tmp_path / "lshape.yaml"
    text = open(case_path("benchmarks/lshape.yaml")).read()
    case.write_text(text.replace("levels: 8", "levels: 4"))
    run = cli("adapt", str(case), "-o", str(tmp_path / "run"), "--baseline", "--no-timings")
    assert run.returncode == 0, run.stderr
    log = screenshot(tmp_path / "run" / "report.html", tmp_path / "report.png")
    assert "Uncaught" not in log, log
    drawn = curve_pixels(tmp_path / "report.png")
    # The same page with its table rows and curves gone: the plot area is then blank.
    html = open(tmp_path / "run" / "report.html").read()
    start = html.index("<svg")
    blank = tmp_path / "blank.html"
    blank.write_text(html[:start] + html[html.index("</svg>", start) + 6:].split("<h2>", 1)[0] + "</body></html>")
    screenshot(blank, tmp_path / "blank.png")
    assert curve_pixels(tmp_path / "blank.png") < 20
    assert drawn > 300, drawn
    picture = os.environ.get("MFP_REPORT_PICTURE")
    if picture:
        shutil.copyfile(tmp_path / "report.png", os.path.join(SOURCE, picture))
