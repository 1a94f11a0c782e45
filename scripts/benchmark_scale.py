#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Speed and memory at scale (issue 13): the bunny at about 85 thousand, one
million and (with --ten-million) ten million tets, uniform and adaptive.

    python3 scripts/benchmark_scale.py [--markdown] [--runs 3] [--threads 2]
        [--ten-million] [--cells-list C[/L],...] [--threads-table]
        [--meshcheck] [--keep DIR]
    QUARTET=/path/to/quartet_release python3 scripts/benchmark_scale.py ...

Uses only the standard library; pvpython is started as a subprocess for
--meshcheck and for Quartet, never for the timed CrystalMesh runs.

What it runs:
1. The start memory: `build/bin/crystalmesh --help` three times, each a child
   waited for with os.wait4, whose ru_maxrss (that child's peak resident
   memory) is the process's start: the executable and its shared libraries
   loaded, nothing read or allocated yet. The median is taken. No script
   measured the start before; the 82 MiB in benchmarks.md had no recipe.
   --help is used rather than a tiny meshing run, because even --cells 1 reads
   the surface and builds a level set of at least 64 voxels across (about 26
   MiB more on the bunny). ru_maxrss carries the parent's peak over exec, and
   this script stays far below the CLI's start.
2. The cells for each target, unless --cells-list gives them, from cheap runs
   that stop after the selection (`--stop-after select`, whose tet count is
   within 0.1% of the compressed mesh's):
   - uniform (`--levels 0`): one run at --cells 20, and tets = k cells^3 with
     k = tets / 20^3;
   - adaptive (`--levels 2`): runs at --cells 8 and 12, and tets = k cells^p
     with k and p fitted to both, since the refined layer at the surface makes
     the count grow as about cells^2.2, not cells^3;
   cells = round((target / k)^(1/p)). The targets are 85,000, 1,000,000 and,
   with --ten-million, 10,000,000 tets uniform, and 1,000,000 at levels 2.
   The model is extrapolated, so the meshes are near the targets, not on them:
   the tets column says what each made.
3. Each configuration --runs times (default 3; the ten-million one once):
   `build/bin/crystalmesh Data/bunny.ply -o OUT.vtu --cells C --levels L
   --stats S.json --quiet --threads 2` (scripts/benchmark_compress.py's
   run()), a fresh process each, timed by this script around the process, so
   surface file in, .vtu out. The run of median wall time is reported (the
   lower median for an even number of runs).
4. --threads-table: the largest uniform configuration of at most 2,000,000
   tets (the one-million one by default) again --runs times with --threads 1,
   beside its --threads 2 runs of step 3, stage by stage.
5. If QUARTET names a Quartet binary: for every uniform configuration of at
   most 2,000,000 tets (85 thousand and one million by default), Quartet on
   the same shape at a matched tet count, through scripts/benchmark_quartet.py
   in pvpython: the bunny written as .obj the way meshcheck reads it, then
   `quartet SHAPE.obj DX OUT.tet -o`, DX searched until Quartet's tets are
   within 15% of the median CrystalMesh run's (at most 8 runs, starting from
   the mesh's volume, the compress stage's Volume_mean x tets). The last,
   matched run is the one timed (once: Quartet is serial and the search has
   already run it several times).
6. --meshcheck: the independent checker (Testing/Python/lib/meshcheck.py,
   through Testing/Python/lib/cmtest.py's meshcheck() in one pvpython
   process) on the median run's .vtu of every configuration, and on each
   Quartet mesh turned into a .vtu by benchmark_quartet's tet_to_vtu, all
   against Data/bunny.ply.
Every output goes to a temporary folder that is deleted, or under --keep DIR:
one folder per run (NN_uniform_cC_lL_tT_rR or NN_levels_..., each with
out.vtu, stats.json and, with --meshcheck, out.vtu.meshcheck.json), per
calibration run (calibrate_cC_lL) and per Quartet search (NN_quartet_cC:
shape.obj, quartet.tet and, with --meshcheck or --keep, quartet.vtu).

Tables and columns:
  Speed and memory, one row per configuration (its median-wall-time run):
    config       the target (uniform ~1M, ...) or, with --cells-list, the setting
    cells, levels  --cells and --levels given
    tets         tets out (the compress stage's count)
    wall s       this script's clock around the whole process
    tets/s       tets / wall s
    level set s, lattice s, refine s, select s, compress s
                 each stage's seconds from --stats (refine: levels > 0 only)
    other s      wall s minus the stages: process start, reading the
                 surface, writing the .vtu
    peak MiB     the process's peak resident memory (--stats peak_memory_mib,
                 VmHWM)
    B/tet        (peak MiB - start MiB) x 2^20 / tets: bytes per tet above the
                 process's start (step 1)
    runs, threads  runs made, and threads as --stats reports them
  Thread scaling (--threads-table), one row per stage, then other and wall:
    1 thread s, N threads s  the stage's seconds in the median run of each
    speed-up     1 thread s / N threads s
    share        the stage's part of the N-thread run's wall time
    >10% of wall  yes when that share is above 10%
  CrystalMesh / Quartet (QUARTET set), one row per uniform run of <= 2M tets:
    config       its name and cells/levels
    CM tets, CM wall s, CM tets/s  CrystalMesh's median run (N threads)
    Q tets, Q wall s, Q tets/s     Quartet's matched run (serial)
    dx (runs)    Quartet's grid spacing and how many runs the search took
    matched      whether Quartet's tets came within 15% of CrystalMesh's
    CM/Q         CM tets/s divided by Q tets/s
    CM/Q 1 thread  the same with CrystalMesh's --threads 1 median run, where
                 --threads-table measured it
  Quality (--meshcheck), one row per mesh: config (name and cells/levels),
    mesher, then meshcheck's tets, min and max dihedral (degrees), max aspect
    (longest edge / shortest altitude), inverted, conforming (1: no face
    shared by more than two tets, no hanging node, no crack) and manifold (1:
    every boundary edge in two boundary faces, every boundary vertex's link
    one cycle).

Measures, asserts nothing: exits 0 unless a run fails (its row then reads
FAILED, the others still run), then 1.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(ROOT, "scripts")
LIB = os.path.join(ROOT, "Testing", "Python", "lib")
sys.path.insert(0, SCRIPTS)
from benchmark import show  # noqa: E402  (scripts/benchmark.py: one table printer)
from benchmark_compress import BIN, path, run  # noqa: E402  (one timed CLI run: out, stats, wall)

SHAPE = "bunny.ply"
STAGES = ["level_set", "lattice", "refine", "select", "compress"]
TARGETS = [("uniform ~85k", 0, 85_000), ("uniform ~1M", 0, 1_000_000)]
TEN_MILLION = ("uniform ~10M", 0, 10_000_000)
ADAPTIVE = ("levels 2 ~1M", 2, 1_000_000)
CALIBRATION = {0: [20], 2: [8, 12]}  # cheap --stop-after select runs per --levels
AT_MOST = 2_000_000  # largest uniform run timed against one thread and against Quartet

# benchmark_quartet.py needs numpy and VTK, so its functions run in pvpython.
PV_QUARTET = """
import json, os, sys
sys.path[:0] = [{lib!r}, {scripts!r}]
import benchmark_quartet as bq
a = json.loads(sys.argv[1])
binary = bq.quartet_binary()
if a.get("check"):
    sys.exit(0)
obj = os.path.join(a["dir"], "shape.obj")
bq.write_obj(a["shape"], obj)
tet, tets, wall, dx, runs, matched = bq.match_quartet(binary, obj, a["target"], a["volume"], a["dir"])
if a["vtu"]:
    bq.tet_to_vtu(tet, a["vtu"])
print(json.dumps(dict(tets=tets, wall=wall, dx=dx, runs=runs, matched=matched,
                      tolerance=bq.TOLERANCE)))
""".format(lib=LIB, scripts=SCRIPTS)
PV_MESHCHECK = """
import json, sys
sys.path[:0] = [{lib!r}]
from cmtest import meshcheck
print(json.dumps([meshcheck(vtu, surface) for vtu, surface in json.loads(sys.argv[1])]))
""".format(lib=LIB)


def pvpython(code, payload):
    """Run `code` in pvpython with `payload` as JSON in sys.argv[1]; returns
    the JSON its last line of output holds (stderr passes through)."""
    p = subprocess.run(["pvpython", "-c", code, json.dumps(payload)], stdout=subprocess.PIPE,
                       text=True)
    if p.returncode != 0:
        raise RuntimeError(f"pvpython job failed (exit {p.returncode})")
    return json.loads(p.stdout.strip().splitlines()[-1])


def start_memory_mib():
    """The CLI's resident memory at its start: the median ru_maxrss of three
    `crystalmesh --help` children, each waited for alone with os.wait4."""
    peaks = []
    for _ in range(3):
        p = subprocess.Popen([BIN, "--help"], stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode != 0:
            sys.exit(f"benchmark_scale: {BIN} --help failed (exit {p.returncode})")
        peaks.append(usage.ru_maxrss / 1024.0)
    return statistics.median(peaks)


def stages(stats):
    return {x["name"]: x for x in stats["stages"]}


def tets(stats):
    return int(stats["stages"][-1]["tets"])


def cells_for(target, points):
    """--cells for `target` tets from (cells, tets) calibration runs: tets =
    k cells^3 from one run, tets = k cells^p fitted to two."""
    (c1, t1), (c2, t2) = points[0], points[-1]
    p = math.log(t2 / t1) / math.log(c2 / c1) if c2 != c1 else 3.0
    return max(1, round(c2 * (target / t2) ** (1.0 / p))), p


def calibrate(levels, threads, work):
    points = []
    for cells in CALIBRATION[levels]:
        d = os.path.join(work, f"calibrate_c{cells}_l{levels}")
        os.makedirs(d, exist_ok=True)
        _, s, wall = run(SHAPE, cells, levels, d, ("--stop-after", "select", "--threads", str(threads)))
        points.append((cells, tets(s)))
        print(f"calibrate --levels {levels} --cells {cells}: {tets(s)} tets after select "
              f"({wall:.1f} s)", file=sys.stderr, flush=True)
    return points


def configurations(args, work):
    """[(name, cells, levels, runs)], and notes on how the cells were found."""
    if args.cells_list:
        configs = []
        for item in args.cells_list.split(","):
            cells, _, levels = item.strip().partition("/")
            levels = int(levels or 0)
            configs.append(("uniform" if levels == 0 else f"levels {levels}", int(cells), levels,
                            args.runs))
        return configs, ["cells from --cells-list"]
    targets = TARGETS + ([TEN_MILLION] if args.ten_million else []) + [ADAPTIVE]
    configs, notes, fits = [], [], {}
    for name, levels, target in targets:
        if levels not in fits:
            fits[levels] = calibrate(levels, args.threads, work)
        cells, p = cells_for(target, fits[levels])
        c, t = fits[levels][-1]
        notes.append(f"{name}: --cells {cells} (tets = {t / c ** p:.4g} cells^{p:.2f}, "
                     f"from --stop-after select at --cells "
                     f"{', '.join(str(x) for x, _ in fits[levels])})")
        configs.append((name, cells, levels, 1 if target >= 10_000_000 else args.runs))
    return configs, notes


def label(config):
    """A configuration's name with its --cells/--levels."""
    name, cells, levels, _ = config
    return f"{name} {cells}/{levels}"


def median_runs(index, name, cells, levels, runs, threads, work):
    """`runs` timed runs; returns the median-wall one as (out, stats, wall)."""
    results = []
    for r in range(1, runs + 1):
        d = os.path.join(work, f"{index:02d}_{name.split()[0]}_c{cells}_l{levels}_t{threads}_r{r}")
        os.makedirs(d, exist_ok=True)
        out, s, wall = run(SHAPE, cells, levels, d, ("--threads", str(threads)))
        print(f"{name} --cells {cells} --levels {levels} --threads {threads} run {r}: "
              f"{tets(s)} tets, {wall:.2f} s, {s['peak_memory_mib']:.0f} MiB",
              file=sys.stderr, flush=True)
        results.append((out, s, wall))
    results.sort(key=lambda x: x[2])
    return results[(len(results) - 1) // 2]


def speed_row(name, cells, levels, runs, result, start):
    _, s, wall = result
    st, n = stages(s), tets(s)
    secs = [f"{st[k]['seconds']:.2f}" if k in st else "" for k in STAGES]
    other = wall - sum(x["seconds"] for x in s["stages"])
    peak = s["peak_memory_mib"]
    return [name, cells, levels, n, f"{wall:.2f}", f"{n / wall:.3g}", *secs, f"{other:.2f}",
            f"{peak:.0f}", f"{(peak - start) * 2 ** 20 / n:.0f}", runs, s["threads"]]


def threads_rows(one, many):
    (_, s1, w1), (_, sn, wn) = one, many
    st1, stn = stages(s1), stages(sn)
    rows = []
    figures = [(k, st1[k]["seconds"], stn[k]["seconds"]) for k in STAGES if k in stn]
    figures.append(("other", w1 - sum(x["seconds"] for x in s1["stages"]),
                    wn - sum(x["seconds"] for x in sn["stages"])))
    figures.append(("wall", w1, wn))
    for k, a, b in figures:
        share = b / wn
        rows.append([k, f"{a:.2f}", f"{b:.2f}", f"{a / b:.2f}" if b > 0 else "-",
                     f"{share:.0%}", "yes" if share > 0.10 else "no"])
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--markdown", action="store_true", help="print Markdown tables")
    ap.add_argument("--runs", type=int, default=3, help="runs per configuration (default 3; "
                    "the ten-million one runs once)")
    ap.add_argument("--threads", type=int, default=2, help="threads of every run (default 2)")
    ap.add_argument("--ten-million", action="store_true", help="add the ~10,000,000-tet uniform run")
    ap.add_argument("--cells-list", metavar="C[/L],...",
                    help="run these --cells (C/L: at --levels L; default 0) instead of the targets")
    ap.add_argument("--threads-table", action="store_true",
                    help="also time the largest uniform run of at most 2M tets at --threads 1")
    ap.add_argument("--meshcheck", action="store_true", help="check every reported mesh with meshcheck")
    ap.add_argument("--keep", metavar="DIR", help="keep every output under DIR")
    args = ap.parse_args()
    if args.runs < 1:
        ap.error("--runs must be at least 1")
    if args.threads_table and args.threads < 2:
        ap.error("--threads-table compares --threads 1 with --threads N: give N > 1")
    quartet = os.environ.get("QUARTET")
    if quartet and subprocess.run(["pvpython", "-c", PV_QUARTET,  # fail now, not after the runs
                                   json.dumps({"check": True})]).returncode != 0:
        sys.exit(1)  # benchmark_quartet.quartet_binary() said why

    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        work_dir = None
        work = os.path.abspath(args.keep)
    else:
        work_dir = tempfile.TemporaryDirectory()
        work = work_dir.name
    failed = []
    try:
        start = start_memory_mib()
        print(f"start memory (crystalmesh --help): {start:.1f} MiB", file=sys.stderr, flush=True)
        try:
            configs, notes = configurations(args, work)
        except (subprocess.SubprocessError, OSError, KeyError, ValueError) as e:
            sys.exit(f"benchmark_scale: calibration failed: {e}")
        results, rows = {}, []
        speed_header = ["config", "cells", "levels", "tets", "wall s", "tets/s", "level set s",
                        "lattice s", "refine s", "select s", "compress s", "other s", "peak MiB",
                        "B/tet", "runs", "threads"]
        for i, (name, cells, levels, runs) in enumerate(configs):
            try:
                results[i] = median_runs(i, name, cells, levels, runs, args.threads, work)
                rows.append(speed_row(name, cells, levels, runs, results[i], start))
            except (subprocess.SubprocessError, OSError, KeyError, ValueError) as e:
                print(f"  FAILED: {e}", file=sys.stderr, flush=True)
                failed.append(f"{name} --cells {cells}")
                rows.append([name, cells, levels, "FAILED"] + [""] * (len(speed_header) - 4))

        # the largest uniform configurations of at most AT_MOST tets
        uniform = [i for i, (_, _, levels, _) in enumerate(configs)
                   if levels == 0 and i in results and tets(results[i][1]) <= AT_MOST]
        one_thread = {}
        if args.threads_table and uniform:
            i = max(uniform, key=lambda j: tets(results[j][1]))
            name, cells, levels, runs = configs[i]
            try:
                one_thread[i] = median_runs(i, name, cells, levels, runs, 1, work)
            except (subprocess.SubprocessError, OSError, KeyError, ValueError) as e:
                print(f"  FAILED: {e}", file=sys.stderr, flush=True)
                failed.append(f"{name} --cells {cells} --threads 1")

        q_rows, q_checks = [], []
        if quartet:
            for i in uniform:
                name, cells = label(configs[i]), configs[i][1]
                _, s, wall = results[i]
                n, cm = tets(s), stages(s)["compress"]
                d = os.path.join(work, f"{i:02d}_quartet_c{cells}")
                os.makedirs(d, exist_ok=True)
                vtu = os.path.join(d, "quartet.vtu") if args.meshcheck or args.keep else ""
                print(f"quartet at {n} tets:", file=sys.stderr, flush=True)
                try:
                    q = pvpython(PV_QUARTET, {"shape": path(SHAPE), "target": n, "dir": d,
                                              "volume": cm["Volume_mean"] * n, "vtu": vtu})
                except (RuntimeError, OSError, KeyError, ValueError) as e:
                    print(f"  FAILED: {e}", file=sys.stderr, flush=True)
                    failed.append(f"quartet at {name}")
                    q_rows.append([name, n, f"{wall:.2f}", f"{n / wall:.3g}", "FAILED"] + [""] * 6)
                    continue
                q_rate = q["tets"] / q["wall"]
                ratio1 = ""
                if i in one_thread:
                    _, s1, w1 = one_thread[i]
                    ratio1 = f"{tets(s1) / w1 / q_rate:.2f}"
                q_rows.append([name, n, f"{wall:.2f}", f"{n / wall:.3g}", q["tets"],
                               f"{q['wall']:.2f}", f"{q_rate:.3g}", f"{q['dx']:.4g} ({q['runs']})",
                               "yes" if q["matched"] else f"no (>{q['tolerance']:.0%})",
                               f"{n / wall / q_rate:.2f}", ratio1])
                if vtu:
                    q_checks.append((name, "Quartet", vtu))

        checks = []
        if args.meshcheck:
            checks = [(label(configs[i]), "CrystalMesh", results[i][0]) for i in sorted(results)]
            checks += q_checks
            try:
                reports = pvpython(PV_MESHCHECK, [(vtu, path(SHAPE)) for _, _, vtu in checks])
            except (RuntimeError, OSError, ValueError) as e:
                print(f"  meshcheck FAILED: {e}", file=sys.stderr, flush=True)
                failed.append("meshcheck")
                checks = []

        print(f"Speed and memory: {SHAPE}, median-wall run, {args.threads} threads, start memory "
              f"{start:.0f} MiB (crystalmesh --help); " + "; ".join(notes))
        print()
        show(speed_header, rows, args.markdown)
        if args.threads_table:
            for i, r in one_thread.items():
                print(f"\nThread scaling: {configs[i][0]}, --cells {configs[i][1]} --levels 0, "
                      f"{tets(results[i][1])} tets, median-wall run of {configs[i][3]} each\n")
                show(["stage", "1 thread s", f"{args.threads} threads s", "speed-up", "share",
                      ">10% of wall"], threads_rows(r, results[i]), args.markdown)
        if q_rows:
            print(f"\nCrystalMesh ({args.threads} threads) / Quartet (serial, -o), matched tets\n")
            show(["config", "CM tets", "CM wall s", "CM tets/s", "Q tets", "Q wall s", "Q tets/s",
                  "dx (runs)", "matched", "CM/Q", "CM/Q 1 thread"], q_rows, args.markdown)
        if checks:
            print("\nQuality (meshcheck against Data/" + SHAPE + ")\n")
            show(["config", "mesher", "tets", "min dihedral", "max dihedral", "max aspect",
                  "inverted", "conforming", "manifold"],
                 [[c, m, r["tets"], f"{r['min_dihedral']:.1f}", f"{r['max_dihedral']:.1f}",
                   f"{r['max_aspect']:.2f}", r["inverted"], r["conforming"], r["manifold"]]
                  for (c, m, _), r in zip(checks, reports)], args.markdown)
    finally:
        if work_dir:
            work_dir.cleanup()
    if failed:
        print(f"failed to run: {', '.join(failed)}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
