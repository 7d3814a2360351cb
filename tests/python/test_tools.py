"""The bench script runs and its library and reference agree on full sim2 windows."""

import os
import subprocess
import sys


def test_speed_vs_reference_script(repo, lib):
    env = dict(os.environ, CRPFB_LIB=str(lib.path), PYTHONPATH=str(repo / "tools" / "python"))
    r = subprocess.run([sys.executable, str(repo / "tools" / "bench" / "speed_vs_reference.py"),
                        "--windows", "3"], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    kv = dict(line.split("=", 1) for line in r.stdout.split())
    assert kv["sim2.metric_agreement"] == "3/3"
    assert float(kv["sim2.speedup_vs_reference"]) > 0
