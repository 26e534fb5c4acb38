"""The swarmhh-campaign command: validate, run, status, report.

Exit status: 0 ok; 1 a run failed after its retry (run), the campaign is
not complete (status), or the report could not be made; 2 invalid campaign
file or bad arguments (nothing ran); 130 interrupted (run again to resume).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import spec, store

EPILOG = """examples:
  swarmhh-campaign validate campaigns/smoke.toml
  swarmhh-campaign run campaigns/baseline_single_heuristic.toml --out runs/baseline --jobs 2
  swarmhh-campaign run campaigns/smoke.toml --out runs/smoke --engine dask
  swarmhh-campaign run campaigns/smoke.toml --out runs/smoke --engine dask --scheduler tcp://127.0.0.1:8786
  swarmhh-campaign status runs/baseline
  swarmhh-campaign report runs/baseline --into docs/baseline
  swarmhh-campaign report runs/baseline --html --snapshots    (the full report, in runs/baseline/report/)

exit status: 0 ok, 1 a run failed after its retry / campaign incomplete,
2 invalid campaign file or arguments (nothing ran), 130 interrupted."""


def _parser():
    p = argparse.ArgumentParser(prog="swarmhh-campaign", description=__doc__.splitlines()[0],
                                epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND")

    def sim_arg(sp):
        sp.add_argument("--simulator", metavar="PATH",
                        help="swarmhh-sim to use (default: the campaign's 'simulator', else $SWARMHH_SIM, "
                             "else build/release/sim_host/swarmhh-sim)")

    def report_args(sp, prefix):
        sp.add_argument("--html", action="store_true",
                        help=prefix + "also write index.html (the same content as report.md)")
        sp.add_argument("--snapshots", action="store_true",
                        help=prefix + "copy in and show the cleaning-progress pictures of one seed per condition")

    v = sub.add_parser("validate", help="check a campaign file (and ask the simulator about each condition)")
    v.add_argument("campaign", type=Path)
    v.add_argument("--jobs", type=int, default=None, metavar="N")
    sim_arg(v)

    r = sub.add_parser("run", help="run a campaign, resuming where a previous run stopped")
    r.add_argument("campaign", type=Path)
    r.add_argument("--out", type=Path, required=True, metavar="DIR", help="campaign folder")
    r.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="runs at a time (default: all cores; with dask: LocalCluster workers)")
    r.add_argument("--engine", choices=("local", "dask"), default="local",
                   help="local processes (default) or a Dask distributed cluster")
    r.add_argument("--scheduler", metavar="ADDRESS",
                   help="an existing Dask cluster's scheduler, e.g. tcp://10.0.0.5:8786 (default: a "
                        "LocalCluster on 127.0.0.1); its workers need no shared folder, only a "
                        "swarmhh-sim of this --version ($SWARMHH_SIM_PATH on the worker)")
    r.add_argument("--retries", type=int, default=1, metavar="N", help="retries of a failed run (default 1)")
    r.add_argument("--timeout", type=float, default=None, metavar="S",
                   help="wall-clock limit of one run [s] (default: none)")
    r.add_argument("--report", action="store_true", help="write DIR/report/ when the campaign is done")
    report_args(r, "with --report, ")
    r.add_argument("--no-progress", action="store_true", help="no progress bar even on a terminal")
    sim_arg(r)

    s = sub.add_parser("status", help="what is done, failed, broken or left in a campaign folder")
    s.add_argument("dir", type=Path)
    s.add_argument("--verbose", "-v", action="store_true",
                   help="list every run with its state (done: attempt, wall time, host; not done; broken)")

    rp = sub.add_parser("report", help="report.md, tables and figures from a campaign folder")
    rp.add_argument("dir", type=Path)
    rp.add_argument("--into", type=Path, metavar="PATH", help="report folder (default DIR/report)")
    report_args(rp, "")
    return p


def _load(args):
    from .runner import default_jobs
    jobs = args.jobs or default_jobs()
    return spec.load(args.campaign, simulator=args.simulator, dry_check=True, jobs=jobs)


def _errors(e: spec.CampaignError):
    print(f"swarmhh-campaign: invalid campaign ({len(e.errors)} problem(s)); nothing was run:", file=sys.stderr)
    for line in e.errors:
        print(f"  {line}", file=sys.stderr)
    return 2


def cmd_validate(args):
    try:
        camp = _load(args)
    except spec.CampaignError as e:
        return _errors(e)
    print(f"{camp.path}: ok: {len(camp.conditions)} conditions x {len(camp.seeds)} seeds = "
          f"{len(camp.runs)} runs of {camp.seconds:g} s; simulator {camp.sim_info.path} "
          f"({camp.sim_info.version}); every condition accepted by the simulator")
    for c in camp.conditions:
        print(f"  {c.id}")
    return 0


def cmd_run(args):
    from . import runner
    if args.jobs is not None and args.jobs < 1:
        print("swarmhh-campaign: --jobs must be at least 1", file=sys.stderr)
        return 2
    if args.scheduler and args.engine != "dask":
        print("swarmhh-campaign: --scheduler needs --engine dask", file=sys.stderr)
        return 2
    try:
        camp = _load(args)
    except spec.CampaignError as e:
        return _errors(e)
    try:
        rc = runner.run_campaign(camp, args.out, jobs=args.jobs, engine=args.engine,
                                 scheduler=args.scheduler, retries=args.retries, timeout_s=args.timeout,
                                 progress=(not args.no_progress) and sys.stderr.isatty())
    except runner.RunnerError as e:
        print(f"swarmhh-campaign: {e}", file=sys.stderr)
        return 2
    if args.report and rc in (0, 1):
        from . import report
        idx = report.build(args.out, html=args.html, snapshots=args.snapshots)
        print(f"report: {idx}", file=sys.stderr)
    return rc


def cmd_status(args):
    from . import results
    try:
        data = results.load(args.dir)
    except (FileNotFoundError, ValueError) as e:
        print(f"swarmhh-campaign: {e}", file=sys.stderr)
        return 2
    sc = data.scan
    planned = data.plan["runs"]
    pid = store.holder_pid(Path(args.dir))
    print(f"campaign {data.campaign['name']} in {Path(args.dir).resolve()}"
          + (f" (a runner is working on it: pid {pid})" if pid else ""))
    final = [rid for rid in sc.missing if any(e.get("final") for e in sc.failures.get(rid, []))]
    retried = [rid for rid in sc.done if rid in sc.failures]
    print(f"  {len(sc.done)} of {len(planned)} runs done; {len(sc.missing)} not done"
          f" ({len(final)} failed after retry); {len(sc.invalid)} broken; "
          f"{len(sc.leftovers)} half-written; {len(retried)} needed a retry")
    per = {}
    for r in planned:
        per.setdefault(r["condition"], [0, 0])
        per[r["condition"]][1] += 1
        if r["id"] in sc.done:
            per[r["condition"]][0] += 1
    w = max((len(c) for c in per), default=10)
    for cid, (dn, tot) in per.items():
        print(f"  {cid:<{w}}  {dn:>3}/{tot}")
    for rid in final:
        ev = sc.failures[rid][-1]
        print(f"  FAILED {rid}: {ev.get('reason')}")
        for line in (ev.get("stderr") or "").strip().splitlines()[-3:]:
            print(f"      {line}")
    for rid, why in sc.invalid:
        print(f"  broken {rid}: {why}")
    for d in sc.leftovers:
        print(f"  half-written {d.relative_to(Path(args.dir).resolve())}")
    for w_ in sc.warnings:
        print(f"  warning: {w_}")
    if sc.legacy:
        print(f"  note: {len(sc.legacy)} done run(s) were recorded before the simulator wrote "
              f"{store.COMPLETE_MARKER}; they stand on their checksums")
    if args.verbose:
        broken = dict(sc.invalid)
        print("  runs:")
        for r in planned:
            rid = r["id"]
            if rid in sc.done:
                ev = sc.done[rid]
                wall = ev.get("wall_s")
                print(f"    done     {rid}  attempt {ev.get('attempt', 1)}"
                      + (f", {wall:.1f} s" if isinstance(wall, (int, float)) else "")
                      + (f", on {ev['host']}" if ev.get("host") else "")
                      + (", no completion marker (older run)" if rid in sc.legacy else ""))
            elif rid in broken:
                print(f"    broken   {rid}: {broken[rid]}")
            else:
                tries = sc.failures.get(rid, [])
                print(f"    not done {rid}" + (f" ({len(tries)} failed attempt(s))" if tries else ""))
    return 0 if len(sc.done) == len(planned) else 1


def cmd_report(args):
    from . import report
    try:
        idx = report.build(args.dir, into=args.into, html=args.html, snapshots=args.snapshots)
    except FileNotFoundError as e:
        print(f"swarmhh-campaign: {e}", file=sys.stderr)
        return 2
    print(idx)
    return 0


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    try:
        return {"validate": cmd_validate, "run": cmd_run, "status": cmd_status,
                "report": cmd_report}[args.cmd](args)
    except KeyboardInterrupt:
        print("swarmhh-campaign: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
