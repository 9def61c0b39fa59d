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


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_long_flutter_sweep_promptly():
    timer = threading.Timer(DELAY, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    returned = None
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        asekit.flutter(TS_MODEL, LONG_SWEEP)
        returned = time.monotonic() - start
        time.sleep(30)  # reached only if the sweep ended first: the interrupt lands here
    elapsed = time.monotonic() - start
    timer.join()
    assert returned is None, "the sweep finished in %.2f s, before the interrupt" % returned
    # The sweep stops at its next branch solve; the KeyboardInterrupt is raised once the worker
    # has stopped, well before the sweep could have finished.
    assert elapsed < DELAY + 5.0
    r = asekit.flutter(TS_MODEL, "velocity=40:4:160")
    assert len(r.tables["points"]["velocity"]) > 0


GOLAND = SOURCE_DIR / "models" / "goland_wing" / "aeroelastic.yaml"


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
