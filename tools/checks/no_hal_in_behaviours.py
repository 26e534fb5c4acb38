#!/usr/bin/env python3
"""Build check: behaviours reach no hardware, and hh/ stays domain-free
(issue 10; DESIGN.md invariants 1 and 2).

firmware/behaviours/ must not
  - call a hal_*() function that takes a HAL handle: the call wrappers of
    hal/include/swarmhh/hal/hal.h (hal_robot_id, hal_motor_set, hal_ir_read,
    hal_gap_read, hal_dirt_read, hal_gripper_connect, hal_gripper_disconnect,
    hal_gripper_state, hal_gripper_camera, hal_led_set, hal_radio_send,
    hal_radio_receive, hal_gps_read, hal_compass_read, hal_clock_ms,
    hal_random_u32, hal_telemetry), or any other hal_*() name that is not a
    handle-free helper;
  - name the handle types hal_t / hal_ops_t (struct hal, struct hal_ops), or
    reach a handle through a context (`->hal`, `.hal`).
Allowed: HAL_* constants (HAL_IR_COUNT, HAL_IR_RANGE_M, HAL_LED_*, ...); the
value types hal_status_t, hal_dirt_camera_t, hal_gap_sensor_t, hal_led_t,
hal_gripper_state_t, hal_radio_channel_t, hal_position_t; and the pure
inline helpers, which take no handle: today hal_ir_bearing_rad. The helper
list is read from the HAL headers each run (a `static inline` hal_* function
whose parameters name no hal_t), so a handle-free helper added on the HAL
side is allowed and a new handle-taking wrapper is not, with no edit here.

firmware/hh/ must include nothing but its own headers ("hh_bandit.h",
"hh/hh_bandit.h": files inside firmware/hh/) and the C standard library
(<stdint.h>, <math.h>, ...); firmware/nn/ nothing but nn/ and hh/ headers
and the C standard library, and the compiler's <arm_acle.h> (the DSP path).

Comments and string literals are ignored. Exit status: 0 clean; 1 an
offence (each printed as file:line: what); 2 bad arguments.

  tools/checks/no_hal_in_behaviours.py [--root FIRMWARE_DIR] [--hal-include DIR]
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

sys.dont_write_bytecode = True
sys.path.insert(0, str(Path(__file__).resolve().parent))
import fwsource  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parents[2]

# C11 (ISO/IEC 9899:2011, 7.1.2) standard headers.
C_STANDARD_HEADERS = frozenset("""
assert.h complex.h ctype.h errno.h fenv.h float.h inttypes.h iso646.h limits.h locale.h math.h
setjmp.h signal.h stdalign.h stdarg.h stdatomic.h stdbool.h stddef.h stdint.h stdio.h stdlib.h
stdnoreturn.h string.h tgmath.h threads.h time.h uchar.h wchar.h wctype.h""".split())

_INLINE_FN = re.compile(r"static\s+inline\s+[^;{()]*?\b(hal_\w+)\s*\(([^)]*)\)", re.S)
_CALL = re.compile(r"\b(hal_\w+)\s*\(")
_HANDLE_TYPE = re.compile(r"\b(hal_t|hal_ops_t)\b|\bstruct\s+(hal|hal_ops)\b")
_HANDLE_MEMBER = re.compile(r"(->|\.)\s*hal\b")


def handle_free_helpers(hal_include: Path):
    """Names of the static inline hal_* functions that take no hal_t."""
    names = set()
    for h in sorted(hal_include.rglob("*.h")):
        code = fwsource.strip_comments_and_literals(h.read_text(encoding="utf-8", errors="replace"))
        for m in _INLINE_FN.finditer(code):
            if not re.search(r"\bhal_t\b|\bstruct\s+hal\b", m.group(2)):
                names.add(m.group(1))
    return names


def check_behaviours(root: Path, allowed_calls):
    problems = []
    folder = root / "behaviours"
    for src in fwsource.sources(folder) if folder.is_dir() else []:
        rel = src.relative_to(root.parent).as_posix()
        code = fwsource.strip_comments_and_literals(src.read_text(encoding="utf-8", errors="replace"))
        for lineno, line in enumerate(code.splitlines(), 1):
            for m in _CALL.finditer(line):
                if m.group(1) not in allowed_calls:
                    problems.append(f"{rel}:{lineno}: calls {m.group(1)}() (behaviours command actuators "
                                    f"through their output and get no HAL)")
            for m in _HANDLE_TYPE.finditer(line):
                problems.append(f"{rel}:{lineno}: names the HAL handle type {m.group(0)}")
            for m in _HANDLE_MEMBER.finditer(line):
                problems.append(f"{rel}:{lineno}: reaches a HAL handle ({m.group(0).replace(' ', '')})")
    return problems


def check_domain_free(root: Path, folder: str, allowed_folders, extra_system=frozenset()):
    """Sources of root/folder include only headers of allowed_folders (each
    of which is on the folder's include path) and the C library."""
    problems = []
    here = root / folder
    allowed = [(root / f).resolve() for f in allowed_folders]
    names = " or ".join(f"{f}/" for f in allowed_folders)
    for src in fwsource.sources(here) if here.is_dir() else []:
        rel = src.relative_to(root.parent).as_posix()
        for lineno, kind, header in fwsource.includes(src):
            if kind == "<":
                if header not in C_STANDARD_HEADERS and header not in extra_system:
                    problems.append(f"{rel}:{lineno}: includes <{header}>, not a C standard header "
                                    f"({folder}/ is domain-free)")
                continue
            target = fwsource.resolve(root, src, header)
            for f in allowed_folders:
                cand = (root / f / header).resolve()
                if target is None and cand.is_file():
                    target = cand
            if target is None or not any(a in target.parents for a in allowed):
                problems.append(f'{rel}:{lineno}: includes "{header}", not an {names} header '
                                f"({folder}/ is domain-free)")
    return problems


def check_hh(root: Path):
    return check_domain_free(root, "hh", ["hh"])


def check_nn(root: Path):
    # nn/ may use hh/ (the blobs' shared CRC); both are domain-free. The
    # DSP path includes the compiler's ACLE header for SMLAD and SXTB16.
    return check_domain_free(root, "nn", ["nn", "hh"], frozenset({"arm_acle.h"}))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=REPO_ROOT / "firmware", help="the firmware folder")
    ap.add_argument("--hal-include", type=Path, default=REPO_ROOT / "hal" / "include",
                    help="where the HAL headers are (their handle-free helpers are allowed)")
    args = ap.parse_args(argv)
    for d in (args.root, args.hal_include):
        if not d.is_dir():
            print(f"no_hal_in_behaviours: not a folder: {d}", file=sys.stderr)
            return 2
    allowed = handle_free_helpers(args.hal_include)
    problems = check_behaviours(args.root, allowed) + check_hh(args.root) + check_nn(args.root)
    for p in problems:
        print(p)
    if problems:
        print(f"no_hal_in_behaviours: {len(problems)} offence(s) in {args.root}")
        return 1
    print(f"no_hal_in_behaviours: behaviours/ holds no HAL handle and calls only {', '.join(sorted(allowed)) or 'no'} "
          f"of the HAL; hh/ includes only hh/ and C standard headers, nn/ only nn/, hh/ and C "
          f"standard headers ({args.root})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
