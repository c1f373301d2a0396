"""The Python module mfp (python/mfp_module.cpp): run by CTest (tests/CMakeLists.txt) as
`python3 -m pytest tests/python` with PYTHONPATH=build/python."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import mfp

SOURCE = os.environ.get("MFP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("MFP_BINARY", os.path.join(SOURCE, "build", "app", "mfp"))


def case_path(name):
    return os.path.join(SOURCE, "cases", name)


def cli(*args, cwd=None):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, cwd=cwd)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_version_matches_the_command_line():
    assert cli("--version").stdout.strip() == "mfp " + mfp.__version__


def test_a_case_reads_and_bad_input_raises_the_command_lines_message(tmp_path):
    case = mfp.read_case(case_path("solver/poisson-square.yaml"))
    assert case.name == "poisson-square" and case.has_problem and not case.is_surface
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(case_path("solver/poisson-square.yaml")).read().replace("h: 0.02", "h: -1"))
    with pytest.raises(mfp.InputError) as raised:
        mfp.generate(mfp.read_case(str(bad)))
    message = str(raised.value)
    assert "\n" not in message and "metric.h" in message
    refused = cli("generate", str(bad), "-o", str(tmp_path / "out"))
    assert refused.returncode == 2
    assert refused.stderr.strip() == "mfp: " + message
    with pytest.raises(mfp.InputError, match="no_such.yaml"):
        mfp.read_case(str(tmp_path / "no_such.yaml"))


def test_generate_gives_numpy_arrays_identical_to_cloud_csv(tmp_path):
    case = mfp.read_case(case_path("generator/plate-with-holes.yaml"))
    cloud = mfp.generate(case)
    n = len(cloud)
    assert cloud.points.shape == (n, 2) and cloud.points.dtype == np.float64
    assert cloud.metric.shape == (n, 3) and cloud.alpha.shape == (n,) and cloud.kind.shape == (n,)
    assert set(np.unique(cloud.kind)) <= {0, 1, 2}
    assert cli("generate", case_path("generator/plate-with-holes.yaml"), "-o", str(tmp_path)).returncode == 0
    rows = read_csv(tmp_path / "cloud.csv")
    assert len(rows) == n
    assert np.array_equal(cloud.points, np.array([[float(r["x"]), float(r["y"])] for r in rows]))
    assert np.array_equal(cloud.metric[:, 0], np.array([float(r["m11"]) for r in rows]))
    assert [mfp.KINDS[k] for k in cloud.kind] == [r["kind"] for r in rows]
    assert np.array_equal(cloud.alpha, np.array([float(r["alpha"]) for r in rows]))


def test_a_surface_models_points_are_three_dimensional():
    cloud = mfp.generate(mfp.read_case(case_path("paper/hemisphere.yaml")))
    assert cloud.points.shape == (len(cloud), 3)
    assert np.ptp(cloud.points[:, 2]) > 0


def test_solve_gives_the_solution_exact_values_and_errors_of_mfp_solve(tmp_path):
    solution = mfp.solve(mfp.read_case(case_path("solver/poisson-square.yaml")))
    assert solution.uh.shape == (len(solution.cloud),)
    assert np.array_equal(solution.err, solution.uh - solution.uexact)
    assert solution.errors["max_abs"] == np.max(np.abs(solution.err))
    assert cli("solve", case_path("solver/poisson-square.yaml"), "-o", str(tmp_path)).returncode == 0
    summary = json.load(open(tmp_path / "summary.json"))
    assert summary["solve"]["errors"]["max_abs"] == solution.errors["max_abs"]
    assert np.array_equal(solution.uh, np.array([float(r["uh"]) for r in read_csv(tmp_path / "cloud.csv")]))


def test_a_python_callable_is_a_metric():
    case = mfp.read_case(case_path("solver/poisson-square.yaml"))  # metric: {h: 0.02}
    given = mfp.generate(case)
    # The same spacing from a callable gives the same cloud, bit for bit.
    assert np.array_equal(mfp.generate(case, metric=lambda x, y: 0.02).points, given.points)
    # A tensor: spacing 0.01 in x, 0.04 in y, about 1 / (0.01 * 0.04) = 2500 points.
    stretched = mfp.generate(case, metric=lambda x, y: (1e4, 0.0, 625.0))
    assert 2000 < len(stretched) < 3200
    assert np.allclose(stretched.metric[stretched.kind == 2], [1e4, 0.0, 625.0])
    graded = mfp.solve(case, metric=lambda x, y: 0.01 + 0.03 * x)
    assert graded.errors["max_abs"] < 1e-3
    with pytest.raises(mfp.InputError, match="metric function raised"):
        mfp.generate(case, metric=lambda x, y: 1 / 0)
    with pytest.raises(mfp.InputError, match="h must be > 0"):
        mfp.generate(case, metric=lambda x, y: -1.0)


def test_adapt_returns_the_convergence_table_and_writes_the_run(tmp_path):
    text = open(case_path("benchmarks/lshape.yaml")).read().replace("levels: 8", "levels: 3")
    case = mfp.parse_case(text, str(tmp_path / "lshape.yaml"))
    table = mfp.adapt(case, str(tmp_path / "run"))
    assert [row["level"] for row in table] == [0, 1, 2]
    assert table[2]["points"] > table[0]["points"] and table[2]["err_max"] < table[0]["err_max"]
    written = read_csv(tmp_path / "run" / "convergence.csv")
    assert [float(r["err_max"]) for r in written] == [row["err_max"] for row in table]


def test_vtk_reads_cloud_vtu_with_the_clouds_values_and_the_metric_tensor(tmp_path):
    vtk = pytest.importorskip("vtk")  # Debian python3-vtk9 (scripts/install-deps.sh)
    from vtk.util.numpy_support import vtk_to_numpy

    assert cli("solve", case_path("solver/poisson-holes.yaml"), "-o", str(tmp_path)).returncode == 0
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(tmp_path / "solution.vtu"))
    reader.Update()
    assert reader.GetErrorCode() == 0
    grid = reader.GetOutput()
    rows = read_csv(tmp_path / "cloud.csv")
    assert grid.GetNumberOfPoints() == len(rows)
    points = vtk_to_numpy(grid.GetPoints().GetData())
    assert np.array_equal(points[:, :2], np.array([[float(r["x"]), float(r["y"])] for r in rows]))
    data = grid.GetPointData()
    assert np.array_equal(vtk_to_numpy(data.GetArray("uh")), np.array([float(r["uh"]) for r in rows]))
    tensors = data.GetTensors()
    assert tensors.GetName() == "metric_tensor" and tensors.GetNumberOfComponents() == 9
    assert np.array_equal(vtk_to_numpy(tensors)[:, 4], np.array([float(r["m22"]) for r in rows]))
    # A vertex per node, the boundary as lines (the holes' too: closed loops, one segment per
    # boundary node), then the triangles, which cover the plate but not its holes.
    types = [grid.GetCellType(i) for i in range(grid.GetNumberOfCells())]
    boundary = sum(1 for r in rows if r["kind"] != "interior")
    assert types[: len(rows)] == [vtk.VTK_VERTEX] * len(rows)
    assert types[len(rows) : len(rows) + boundary] == [vtk.VTK_LINE] * boundary
    assert set(types[len(rows) + boundary :]) == {vtk.VTK_TRIANGLE}
    area = 0.0
    for i in range(len(rows) + boundary, grid.GetNumberOfCells()):
        a, b, c = (points[grid.GetCell(i).GetPointId(k), :2] for k in range(3))
        area += 0.5 * ((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0])
    checked = cli("check", case_path("solver/poisson-holes.yaml")).stdout
    expected = float(checked.split("area ")[1].split(";")[0])
    assert abs(area - expected) < 1e-3 * expected


def test_levels_pvd_names_every_levels_cloud(tmp_path):
    import xml.etree.ElementTree as ET

    text = open(case_path("benchmarks/lshape.yaml")).read().replace("levels: 8", "levels: 2")
    mfp.adapt(mfp.parse_case(text, str(tmp_path / "lshape.yaml")), str(tmp_path / "run"))
    sets = ET.parse(tmp_path / "run" / "levels.pvd").getroot().find("Collection").findall("DataSet")
    assert [(d.get("timestep"), d.get("file")) for d in sets] == [("0", "level-00/cloud.vtu"), ("1", "level-01/cloud.vtu")]
    assert all((tmp_path / "run" / d.get("file")).exists() for d in sets)
