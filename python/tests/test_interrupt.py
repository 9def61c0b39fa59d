"""Ctrl-C during a long library call: KeyboardInterrupt promptly (the library's progress hooks
throw ase::Cancelled, python/src/interrupt.hpp), nothing written, the module usable after."""

import os
import signal
import threading
import time

import pytest

import asekit
from conftest import SOURCE_DIR

TS_MODEL = SOURCE_DIR / "models" / "typical_section" / "aeroelastic.yaml"

# A p-k sweep over 300000 speeds below flutter (about a minute of work uninterrupted); the
# interrupt comes after DELAY s.
LONG_SWEEP = "velocity=40:0.0002:100"
DELAY = 0.3
GOLAND = SOURCE_DIR / "models" / "goland_wing" / "aeroelastic.yaml"


def interrupted_after(delay, call):
    """Runs call() with a SIGINT after `delay` s; returns the seconds until KeyboardInterrupt
    (fails when the call returns first)."""
    timer = threading.Timer(delay, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    returned = None
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        call()
        returned = time.monotonic() - start
        time.sleep(30)  # reached only if the call ended first: the interrupt lands here
    elapsed = time.monotonic() - start
    timer.join()
    assert returned is None, "the call finished in %.2f s, before the interrupt" % returned
    return elapsed


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_tuning_and_writes_no_file(tmp_path):
    # 100 copies of the oscillator and 60 COBYLA starts: some 15 s of optimization.
    model = str(SOURCE_DIR / "models" / "two_dof_oscillator" / "two_dof_oscillator.yaml")
    spec = {"plants": [{"name": "p%d" % i, "file": model} for i in range(100)],
            "measured": ["disp1", "vel2"], "inputs": ["force2"], "performance": {"disp1": 1.0},
            "effort": {"force2": 0.1},
            "gain": {"start": [[0.0, 0.0]], "lower": -20.0, "upper": 20.0},
            "solver": {"method": "multistart", "starts": 60, "max_iterations": 3000,
                       "tolerance": 1e-14},
            "history": "history.csv"}
    elapsed = interrupted_after(0.5, lambda: asekit.tune(spec, base_dir=tmp_path))
    assert elapsed < 0.5 + 5.0
    assert not (tmp_path / "history.csv").exists()  # the files come after the optimization


def test_progress_goes_to_stderr_when_asked(capsys):
    try:
        asekit.set_progress(True)
        asekit.root_locus_file(GOLAND, "V=100:1:180", at="altitude=0", threads=1)
        err = capsys.readouterr().err
        assert "\rasekit: root-locus points " in err and "/81" in err, err[-200:]
        assert err.endswith("\n")
        asekit.set_progress(False)
        asekit.root_locus_file(GOLAND, "V=100:1:180", at="altitude=0", threads=1)
        assert capsys.readouterr().err == ""
    finally:
        asekit.set_progress(None)


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_long_flutter_sweep_promptly():
    # The sweep stops at its next branch solve; the KeyboardInterrupt is raised once the worker
    # has stopped, well before the sweep could have finished.
    assert interrupted_after(DELAY, lambda: asekit.flutter(TS_MODEL, LONG_SWEEP)) < DELAY + 5.0
    r = asekit.flutter(TS_MODEL, "velocity=40:4:160")  # the module works on
    assert len(r.tables["points"]["velocity"]) > 0
