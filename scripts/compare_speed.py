#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Is one crystalmesh build slower than another? Run both on the same job,
alternating old and new (old-new, then new-old, ...) so a machine that slows
down or speeds up during the runs weighs on both alike, and print the median
of each figure. With --together both run at once, one thread each: on a
machine whose speed drifts within a run, that compares them more closely.

    python3 scripts/compare_speed.py OLD_BIN NEW_BIN [--runs 3] [--different-meshes] [--together] [-- crystalmesh args]

The default job is the bunny at --cells 32 --levels 0 (every stage). Each run
is a fresh process with --stats: wall time (this script's clock), each
stage's seconds, tets and the process's peak memory. The two builds must make
the same number of tets, or the comparison is of different work, unless
--different-meshes says that is the point (a change of the meshing, timed
against the build before it). Not a test:
it measures. Uses only the standard library.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_JOB = [os.path.join(ROOT, "Data", "bunny.ply"), "--cells", "32", "--levels", "0"]


def start(binary, job, tmp):
    stats = os.path.join(tmp, "stats.json")
    return stats, time.perf_counter(), subprocess.Popen(
        [binary, *job, "-o", os.path.join(tmp, "out.vtu"), "--stats", stats, "--quiet"])


def finish(started):
    stats, t0, process = started
    if process.wait() != 0:
        sys.exit(f"compare_speed: {' '.join(process.args)} failed ({process.returncode})")
    wall = time.perf_counter() - t0
    with open(stats) as f:
        s = json.load(f)
    figures = {"wall s": wall, "peak MiB": s["peak_memory_mib"]}
    for stage in s["stages"]:
        figures[f"{stage['name']} s"] = stage["seconds"]
    figures["tets"] = s["stages"][-1].get("tets", 0)
    return figures


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old", help="the crystalmesh binary to compare against")
    ap.add_argument("new", help="the crystalmesh binary under test")
    ap.add_argument("--runs", type=int, default=3, help="runs of each (default 3)")
    ap.add_argument("--different-meshes", action="store_true",
                    help="compare even when the builds make different meshes (a change of the meshing)")
    ap.add_argument("--together", action="store_true",
                    help="run old and new at the same time, one thread each (--threads 1), so that a "
                         "machine whose speed drifts weighs on both alike")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    args = ap.parse_args(argv[:split])
    job = argv[split + 1:] or DEFAULT_JOB  # crystalmesh input and options after --
    if args.together:
        job = [*job, "--threads", "1"]
    results = {"old": [], "new": []}
    with tempfile.TemporaryDirectory() as tmp:
        for which in results:
            os.mkdir(os.path.join(tmp, which))
        for i in range(args.runs):
            order = ("old", "new") if i % 2 == 0 else ("new", "old")
            if args.together:
                started = {w: start(getattr(args, w), job, os.path.join(tmp, w)) for w in order}
                runs = [(w, finish(started[w])) for w in order]
            else:
                runs = [(w, finish(start(getattr(args, w), job, os.path.join(tmp, w)))) for w in order]
            for which, r in runs:
                results[which].append(r)
                print(f"run {i + 1} {which}: wall {r['wall s']:.2f} s, {r['tets']:.0f} tets", flush=True)
    tets = {which: {r["tets"] for r in rs} for which, rs in results.items()}
    if tets["old"] != tets["new"] and not args.different_meshes:
        sys.exit(f"compare_speed: the builds made different meshes ({tets}); not the same work")
    keys = list(results["old"][0])
    how = "runs of both at once" if args.together else "alternated runs"
    print(f"\njob: crystalmesh {' '.join(job)}; median of {args.runs} {how} each\n")
    print("| figure | old | new | new/old |")
    print("|---|---|---|---|")
    for key in keys:
        old = statistics.median(r[key] for r in results["old"])
        new = statistics.median(r[key] for r in results["new"])
        ratio = f"{new / old:.3f}" if old else "-"
        print(f"| {key} | {old:.4g} | {new:.4g} | {ratio} |")


if __name__ == "__main__":
    main()
