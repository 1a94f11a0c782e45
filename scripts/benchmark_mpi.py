#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""crystalmesh-mpi at 1, 2 and 4 processes: wall time and peak memory per process.

    python3 scripts/benchmark_mpi.py [--markdown] [--runs 1] [--ranks 1,2,4]
        [--configs 32/0,74/0] [--threads N] [--input Data/bunny.ply] [--keep DIR]

For each configuration C/L (--cells C --levels L; 32/0 is about 85,000 tets
of the bunny, 74/0 about a million) and each process count N:
`mpirun --allow-run-as-root --oversubscribe --bind-to none -np N
build/bin/crystalmesh-mpi INPUT -o OUT.pvtu --cells C --levels L --stats
S.json --quiet`, timed around
mpirun (surface file in, .pvtu out), --runs times, the median reported. The
stats file gives the tets and the peak resident memory of the largest
process (each measures its own, rank 0 reports the maximum), and the
compress stage's seconds (the stage whose sweeps the processes divide).
--threads: threads per process (default all cores: with 2 cores, 2
processes of 1 thread each use the machine as 1 process of 2 threads does). On this 2-core
machine 4 processes are oversubscribed. Standard library only.

--bind-to none: by default Open MPI binds each of up to 2 processes to one
core, and the process's 2 threads then share it (a million tets took 39 s
under mpirun -np 1 against 24 s without mpirun).
OMPI_MCA_btl_vader_single_copy_mechanism=none: Open MPI's shared-memory
single copy hangs in containers (see Testing/Python/test_mpi.py).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(binary, shape, cells, levels, ranks, folder, threads):
    out = os.path.join(folder, f"c{cells}_l{levels}_n{ranks}.pvtu")
    stats = out + ".json"
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_"))}
    env["OMPI_MCA_btl_vader_single_copy_mechanism"] = "none"
    start = time.perf_counter()
    subprocess.run(["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", str(ranks),
                    binary, shape,
                    "-o", out, "--cells", str(cells), "--levels", str(levels), "--stats", stats, "--quiet",
                    "--threads", str(threads)],
                   check=True, env=env)
    wall = time.perf_counter() - start
    with open(stats) as f:
        s = json.load(f)
    tets = [st for st in s["stages"] if st["name"] == "compress"][0]["tets"]
    return {"wall": wall, "tets": tets, "peak_mib": s["peak_memory_mib"],
            "stages": {st["name"]: st["seconds"] for st in s["stages"]}}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--ranks", default="1,2,4")
    ap.add_argument("--configs", default="32/0,74/0")
    ap.add_argument("--threads", type=int, default=0, help="threads per process (0: all cores)")
    ap.add_argument("--input", default=os.path.join(ROOT, "Data", "bunny.ply"))
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "crystalmesh-mpi"))
    ap.add_argument("--keep", help="keep the meshes in this folder")
    args = ap.parse_args()
    folder = args.keep or tempfile.mkdtemp(prefix="cm_mpi_")
    os.makedirs(folder, exist_ok=True)
    rows = []
    try:
        for config in args.configs.split(","):
            cells, levels = (int(x) for x in config.split("/"))
            single = None
            for ranks in (int(r) for r in args.ranks.split(",")):
                results = sorted((run(args.bin, args.input, cells, levels, ranks, folder, args.threads)
                                  for _ in range(args.runs)), key=lambda r: r["wall"])
                r = results[(len(results) - 1) // 2]
                single = single or r
                rows.append((cells, levels, ranks, r, r["peak_mib"] / single["peak_mib"]))
                print(f"cells {cells} levels {levels} ranks {ranks}: {r['tets']:.0f} tets, "
                      f"{r['wall']:.1f} s, peak {r['peak_mib']:.0f} MiB per process", flush=True)
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    if args.markdown:
        threads = args.threads or "all"
        print(f"\n| --cells/--levels | tets | processes x threads | wall s | compress s | peak MiB per process "
              "| of 1 process's |")
        print("|---|---|---|---|---|---|---|")
        for cells, levels, ranks, r, share in rows:
            print(f"| {cells}/{levels} | {r['tets']:,.0f} | {ranks} x {threads} | {r['wall']:.1f} | "
                  f"{r['stages']['compress']:.1f} | {r['peak_mib']:.0f} | {100 * share:.0f}% |")


if __name__ == "__main__":
    main()
