#!/usr/bin/env pvpython
# SPDX-License-Identifier: BSD-3-Clause
"""The bigger fuzz run: the random soups of Python.fuzz_soups (Testing/
Python/test_fuzz_soups.py, the same generator and checks) for many seeds,
each in a child pvpython so a crash or hang is caught and counted, not fatal.
Prints one line per seed and a summary: valid meshes, clear errors,
failures (topology, quality outside 20-135 degrees or above max aspect 4,
volume off the winding number's by more than 3%), crashes or hangs, and the
worst quality seen. Failing seeds go to fuzz_soups_failures.json; rerun one with
`pvpython Testing/Python/test_fuzz_soups.py --seeds S`.

With --no-limits only validity and topology are checked (the quality and
volume limits are issue 15's at --cells 32, where the ctest fuzz holds them
on seeds 0-199), and the quality is still printed and summarized.

Batches run side by side, one child per core (--jobs; each child on one
thread), so the run uses the whole machine.

usage: pvpython scripts/fuzz_soups.py [--first 0] [--count 5000] [--batch 50] [--cells 32] [--no-limits] [--jobs N]
"""
import argparse
import concurrent.futures
import json
import os
import queue
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TEST = os.path.join(ROOT, "Testing", "Python", "test_fuzz_soups.py")
LINE = re.compile(r"^(PASS|FAIL) seed (\d+): (.*)$")
QUALITY = re.compile(r"(\d+) tets, dihedral ([\d.]+)-([\d.]+), aspect ([\d.]+)(?:, volume ([-+\d.]+)%)?")


def environment():
    env = dict(os.environ)
    env.setdefault("VTK_SMP_MAX_THREADS", "1")
    env["PYTHONPATH"] = os.pathsep.join([os.path.join(ROOT, "build", "lib", "python3", "dist-packages"),
                                         os.path.join(ROOT, "Testing", "Python", "lib"),
                                         env.get("PYTHONPATH", "")])
    env.setdefault("CRYSTALMESH_DATA", os.path.join(ROOT, "Data"))
    env.setdefault("CRYSTALMESH_BIN", os.path.join(ROOT, "build", "bin", "crystalmesh"))
    return env


def run_batch(seeds, cells, limits, env, workdir):
    """The seeds' outcome: {seed: (PASS|FAIL|CRASH, text)}."""
    proc = subprocess.run(["pvpython", TEST, "--cells", str(cells), *(["--limits"] if limits else []),
                           "--seeds", *map(str, seeds)],
                          cwd=workdir, env=env,
                          capture_output=True, text=True, timeout=150 * len(seeds))
    seen = {}
    for line in proc.stdout.splitlines():
        m = LINE.match(line)
        if m:
            seen[int(m.group(2))] = (m.group(1), m.group(3))
    missing = [s for s in seeds if s not in seen]
    if missing:  # the child died (crash or watchdog) at the first missing seed
        seen[missing[0]] = ("CRASH", (proc.stderr.strip().splitlines() or ["no output"])[-1][:200])
        if len(missing) > 1:
            seen.update(run_batch(missing[1:], cells, limits, env, workdir))
    return seen


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--count", type=int, default=5000)
    ap.add_argument("--batch", type=int, default=50)
    ap.add_argument("--cells", type=int, default=32, help="lattice cells (issue 15's limits are at 32)")
    ap.add_argument("--no-limits", dest="limits", action="store_false",
                    help="check validity and topology only, not issue 15's quality and volume limits")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="batches run at once, each child on one thread (default: the number of cores)")
    args = ap.parse_args()
    env = environment()
    outcome, start = {}, time.time()
    seeds = list(range(args.first, args.first + args.count))
    batches = [seeds[b:b + args.batch] for b in range(0, len(seeds), args.batch)]

    # Each running child has a directory of its own (it writes its meshes and
    # fuzz_failures.json there): a batch takes a free one and gives it back.
    free = queue.Queue()
    for j in range(max(1, args.jobs)):
        workdir = os.path.abspath(os.path.join("fuzz_soups_work", str(j)))
        os.makedirs(workdir, exist_ok=True)
        free.put(workdir)

    def run(k):
        workdir = free.get()
        try:
            return run_batch(batches[k], args.cells, args.limits, env, workdir)
        finally:
            free.put(workdir)

    with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
        for batch in pool.map(run, range(len(batches))):
            for seed in sorted(batch):
                print(f"{batch[seed][0]} seed {seed}: {batch[seed][1]}", flush=True)
            outcome.update(batch)
            print(f"fuzz: {len(outcome)}/{len(seeds)} seeds, {time.time() - start:.0f} s", file=sys.stderr, flush=True)
    meshes = [QUALITY.search(t) for k, t in outcome.values() if k != "CRASH" and QUALITY.search(t)]
    errors = sum(1 for k, t in outcome.values() if k == "PASS" and t.startswith("error"))
    valid = sum(1 for k, t in outcome.values() if k == "PASS" and not t.startswith("error"))
    failed = sorted(s for s, (k, _) in outcome.items() if k == "FAIL")
    kinds = {"quality": sum(1 for s in failed if "quality outside" in outcome[s][1]),
             "volume": sum(1 for s in failed if "volume outside" in outcome[s][1])}
    kinds["topology"] = len(failed) - kinds["quality"] - kinds["volume"]
    crashed = sorted(s for s, (k, _) in outcome.items() if k == "CRASH")
    print(f"{len(seeds)} soups (seeds {seeds[0]}-{seeds[-1]}, --cells {args.cells}{'' if args.limits else ', --no-limits'}) in {time.time() - start:.0f} s: "
          f"{valid} valid meshes, {errors} clear errors, {len(failed)} failures ({kinds['topology']} topology, "
          f"{kinds['quality']} quality, {kinds['volume']} volume), {len(crashed)} crashes or hangs")
    if meshes:
        low = min(float(m.group(2)) for m in meshes)
        high = max(float(m.group(3)) for m in meshes)
        worst = max(float(m.group(4)) for m in meshes)
        volumes = [abs(float(m.group(5))) for m in meshes if m.group(5)]
        off = f", volume off by {max(volumes):.2f}%" if volumes else ""
        print(f"worst: {low:.1f}-{high:.1f} degrees, aspect {worst:.2f}{off}")
    with open("fuzz_soups_failures.json", "w") as f:
        json.dump({"failed": failed, "crashed": crashed,
                   "messages": {s: outcome[s][1] for s in failed + crashed}}, f, indent=1)
    sys.exit(1 if failed or crashed else 0)


main()
