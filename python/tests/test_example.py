"""examples/python/q_over_heuristics.py runs (short) and prints both curves."""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_example_prints_both_learning_curves():
    out = subprocess.run([sys.executable, str(ROOT / "examples/python/q_over_heuristics.py"), "--scenario", "empty",
                          "--robots", "3", "--seconds", "300", "--window", "100"],
                         check=True, capture_output=True, text=True).stdout
    rows = re.findall(r"^\s+(\d+)\s+(\d+\.\d+)\s+(\d+\.\d+)$", out, re.M)
    assert [int(r[0]) for r in rows] == [100, 200, 300]
    assert all(float(p) > 0 and float(f) > 0 for _, p, f in rows)
