"""Shared fixtures of the asekit Python tests (run by ctest as python_pytest).

Environment (set by python/CMakeLists.txt): PYTHONPATH=build/python, ASE_SOURCE_DIR (the source
tree, for models/), ASE_BIN_DIR (the built tools), ASE_PYTHON_OUT (files the examples write).
A missing tool skips the comparison locally and fails it under CI=true.
"""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("ASE_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
BIN_DIR = pathlib.Path(os.environ.get("ASE_BIN_DIR", SOURCE_DIR / "build" / "bin"))
TWO_DOF = SOURCE_DIR / "models" / "two_dof_oscillator" / "two_dof_oscillator.yaml"


def tool_path(name):
    path = BIN_DIR / name
    if not path.exists():
        if os.environ.get("CI") == "true":
            pytest.fail("%s not built (%s)" % (name, path))
        pytest.skip("%s not built (%s)" % (name, path))
    return path


def run_tool(name, *args):
    """Runs a built tool; returns stdout. Fails the test on a non-zero exit."""
    proc = subprocess.run([str(tool_path(name))] + [str(a) for a in args], capture_output=True,
                          text=True, env=dict(os.environ, ASE_QUIET="1"))
    assert proc.returncode == 0, "%s %s: %s" % (name, " ".join(map(str, args)), proc.stderr)
    return proc.stdout


def run_tool_json(name, *args):
    return json.loads(run_tool(name, *args, "--format", "json"))


@pytest.fixture
def two_dof():
    import asekit
    return asekit.load_state_space(TWO_DOF)


def assert_same_tables(result, tool_json, rtol=0.0):
    """Every table and column of an asekit.Tables equals the tool's JSON document: numbers
    identical (rtol=0; NaN for the tool's null), texts equal."""
    import numpy as np
    assert set(result.tables) == set(tool_json["tables"]), (set(result.tables),
                                                            set(tool_json["tables"]))
    for name, table in result.tables.items():
        rows = tool_json["tables"][name]["rows"]
        for col, values in table.items():
            want = [row[col] for row in rows]
            assert len(values) == len(want), "%s.%s" % (name, col)
            if isinstance(values, np.ndarray):
                want = np.array([np.nan if w is None else w for w in want], dtype=float)
                if rtol == 0.0:
                    np.testing.assert_array_equal(values, want, err_msg="%s.%s" % (name, col))
                else:
                    np.testing.assert_allclose(values, want, rtol=rtol,
                                               err_msg="%s.%s" % (name, col))
            else:
                assert list(values) == want, "%s.%s" % (name, col)
