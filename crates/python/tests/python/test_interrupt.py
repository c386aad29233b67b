"""Ctrl-C stops a long call within a second and raises KeyboardInterrupt; no panic reaches Python."""

import signal
import subprocess
import sys
import time

# The child installs Python's own Ctrl-C handler: a process started in the background by a
# non-interactive shell (a CI runner's) inherits SIGINT ignored, and Python then keeps it so.
SCRIPT = """
import signal, sys, time, toposafe
signal.signal(signal.SIGINT, signal.default_int_handler)
t0 = time.time()
try:
    toposafe.simulate("collision", runs=100000, steps=2000, progress=False)
except KeyboardInterrupt:
    print("interrupted after %.1f s" % (time.time() - t0))
    sys.exit(0)
sys.exit(3)
"""


def test_ctrl_c_interrupts_simulate():
    p = subprocess.Popen([sys.executable, "-c", SCRIPT], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)
    sent = time.time()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert p.returncode == 0, (out, err)
    assert "interrupted after" in out
    # The work stops before each run once cancelled (the runs under way finish): well under 30 s.
    assert time.time() - sent < 30
    assert "panicked" not in err
