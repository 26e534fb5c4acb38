#!/usr/bin/env python3
"""Runs the Python reader printed in docs/policy_format.md (its first
```python block, exactly as a reader would copy it) on a policy file and
checks what it returns against the writer's facts.txt; then checks that it
refuses the cut copy and a copy with one flipped bit.

  check_python_reader.py DOC POLICY FACTS CUT
"""

import re
import struct
import sys
import tempfile
from pathlib import Path

sys.dont_write_bytecode = True


def reader_from(doc: Path):
    m = re.search(r"```python\n(.*?)\n```", doc.read_text(encoding="utf-8"), re.S)
    if not m:
        sys.exit(f"{doc}: no ```python block")
    code = m.group(1)
    lines = code.count("\n") + 1
    if lines > 20:
        sys.exit(f"{doc}: the reader is {lines} lines; the document promises a short one")
    scope: dict = {}
    exec(compile(code, f"{doc} (python block)", "exec"), scope)
    return scope["read_policy"]


def facts_from(path: Path) -> dict:
    facts = {"q": []}
    for line in path.read_text(encoding="utf-8").splitlines():
        key, _, value = line.partition(" ")
        if key == "q":
            s, h, hexbits = value.split()
            facts["q"].append((int(s), int(h), int(hexbits, 16)))
        else:
            facts[key] = value
    return facts


def f32_bits(x: float) -> int:
    return struct.unpack("<I", struct.pack("<f", x))[0]


def check(cond: bool, what: str) -> None:
    if not cond:
        sys.exit(f"python reader: {what}")


def expect_refused(read_policy, path: Path, what: str) -> None:
    try:
        read_policy(path)
    except ValueError:
        return
    sys.exit(f"python reader: accepted {what}")


def main() -> None:
    doc, policy, facts_path, cut = map(Path, sys.argv[1:5])
    read_policy = reader_from(doc)
    facts = facts_from(facts_path)
    p = read_policy(policy)
    k = int(facts["k"])
    check(p["encoding"] == facts["encoding"], f"encoding {p['encoding']!r}")
    check(p["state_bits"] == int(facts["state_bits"]), "state bits")
    check(p["heuristics"] == facts["set"].split(","), f"heuristics {p['heuristics']}")
    check(f32_bits(p["alpha"]) == int(facts["alpha"], 16), "alpha")
    check(f32_bits(p["gamma"]) == int(facts["gamma"], 16), "gamma")
    check(f32_bits(p["epsilon"]) == int(facts["epsilon"], 16), "epsilon")
    check(p["iterations"] == int(facts["iterations"]), "iterations")
    check(len(p["q"]) == 1 << p["state_bits"] and all(len(row) == k for row in p["q"]), "Q's shape")
    for s, h, bits in facts["q"]:
        check(f32_bits(p["q"][s][h]) == bits, f"Q({s}, {h})")
    check(sum(1 for v in p["visits"] if v > 0) == int(facts["states_visited"]), "states visited")
    check(sum(p["visits"]) == int(facts["visit_sum"]), "visit counts")

    expect_refused(read_policy, cut, "a cut file")
    data = bytearray(policy.read_bytes())
    with tempfile.TemporaryDirectory() as tmp:
        for at in (0, 20, len(data) // 2, len(data) - 1):
            flipped = Path(tmp) / f"flipped_{at}.qpol"
            data[at] ^= 0x08
            flipped.write_bytes(data)
            data[at] ^= 0x08
            expect_refused(read_policy, flipped, f"a flipped bit at byte {at}")
    print(f"python reader: {policy.name}: {k} heuristics, {p['iterations']} iterations, "
          f"{facts['states_visited']} states visited: matches")


if __name__ == "__main__":
    main()
