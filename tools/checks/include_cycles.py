#!/usr/bin/env python3
"""Build check: no include cycle among firmware units, none among firmware
folders (issue 10; DESIGN.md's one-way flow of data).

A *unit* is a file stem within its folder: behaviours/line.c and
behaviours/line.h are the unit behaviours/line. A *folder* is a top-level
folder of firmware/ (behaviours, robot, perception, motion, util, hh,
controller, nn, ...). Only quoted includes that name a file inside firmware/
count (paths are relative to firmware/, e.g. "behaviours/line.h", or to the
including file's folder as hh/ writes them); "swarmhh/..." HAL and proto
headers and generated headers lie outside and are ignored.

Exit status: 0 no cycle; 1 a cycle (each printed as a chain, with the
#include lines that make it); 2 bad arguments.

  tools/checks/include_cycles.py [--root FIRMWARE_DIR]   (default: firmware/)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.dont_write_bytecode = True
sys.path.insert(0, str(Path(__file__).resolve().parent))
import fwsource  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parents[2]


def unit_of(root: Path, path: Path) -> str:
    rel = path.resolve().relative_to(root.resolve())
    return rel.with_suffix("").as_posix()


def folder_of(root: Path, path: Path) -> str:
    rel = path.resolve().relative_to(root.resolve())
    return rel.parts[0] if len(rel.parts) > 1 else "."


def build_graphs(root: Path):
    """{node: {neighbour: [evidence]}} for units and for folders, where
    evidence is 'file:line includes "header"'."""
    units, folders = {}, {}
    for src in fwsource.sources(root):
        u, f = unit_of(root, src), folder_of(root, src)
        units.setdefault(u, {})
        folders.setdefault(f, {})
        for lineno, kind, header in fwsource.includes(src):
            if kind != '"':
                continue
            target = fwsource.resolve(root, src, header)
            if target is None:
                continue
            why = f'{src.resolve().relative_to(root.resolve()).as_posix()}:{lineno} includes "{header}"'
            tu, tf = unit_of(root, target), folder_of(root, target)
            if tu != u:
                units[u].setdefault(tu, []).append(why)
            if tf != f:
                folders[f].setdefault(tf, []).append(why)
    return units, folders


def strongly_connected(graph):
    """Tarjan's algorithm (iterative); components of more than one node, each
    sorted, in sorted order."""
    index, low, on_stack, stack, comps = {}, {}, set(), [], []
    counter = [0]
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph.get(start, {}))))]
        index[start] = low[start] = counter[0]
        counter[0] += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, it = work[-1]
            advanced = False
            for nxt in it:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter[0]
                    counter[0] += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph.get(nxt, {})))))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == node:
                        break
                if len(comp) > 1:
                    comps.append(sorted(comp))
    return sorted(comps)


def a_cycle(graph, comp, start):
    """One cycle through start within the component, as a list that starts
    and ends with it (breadth-first, so the shortest such cycle)."""
    members = set(comp)
    prev = {}
    frontier = [start]
    while frontier:
        nxt_frontier = []
        for node in frontier:
            for nxt in sorted(graph.get(node, {})):
                if nxt not in members:
                    continue
                if nxt == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(prev[path[-1]])
                    return list(reversed(path)) + [start]
                if nxt not in prev:
                    prev[nxt] = node
                    nxt_frontier.append(nxt)
        frontier = nxt_frontier
    return [start]


def report(kind, graph, out):
    """Print, for each group of mutually dependent nodes, shortest cycles
    until every member is on one; returns the number of groups."""
    comps = strongly_connected(graph)
    for comp in comps:
        if len(comp) > 2:
            print(f"{len(comp)} {kind} depend on each other: {', '.join(comp)}", file=out)
        covered = set()
        for start in comp:
            if start in covered:
                continue
            cyc = a_cycle(graph, comp, start)
            covered.update(cyc)
            print(f"include cycle among {kind}: " + " -> ".join(cyc), file=out)
            for a, b in zip(cyc, cyc[1:]):
                print(f"    {a} -> {b}: {graph[a][b][0]}"
                      + (f" (and {len(graph[a][b]) - 1} more)" if len(graph[a][b]) > 1 else ""), file=out)
    return len(comps)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=REPO_ROOT / "firmware", help="the firmware folder")
    args = ap.parse_args(argv)
    if not args.root.is_dir():
        print(f"include_cycles: not a folder: {args.root}", file=sys.stderr)
        return 2
    units, folders = build_graphs(args.root)
    n = report("units", units, sys.stdout) + report("folders", folders, sys.stdout)
    if n:
        print(f"include_cycles: {n} include cycle group(s) in {args.root}")
        return 1
    print(f"include_cycles: no cycle among {len(units)} units and {len(folders)} folders of {args.root}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
