# SPDX-License-Identifier: BSD-3-Clause
"""Physics-based compression (issue 6) end to end, small enough for ctest:
the bunny and the eight at --cells 8 --levels 1 (quick), compressed by
mass-springs and by finite elements through the CLI, checked by the
independent meshcheck against the true surface: a valid fitted mesh (no
inverted tet, manifold, topology rules, boundary within a tenth of the finest
edge), stopped because it fitted, not at the step limit. With the final
polish (the default) the figures are issue 12's for the physics methods (max
aspect <= 6.0, dihedral angles within 18-150 degrees); with --pure-physics
they are the paper's physics-based figures (max aspect <= 8.1, 13-156
degrees), and the polish is at least as good on all three. Also: the filter
reports its run, stops at MaxSteps and says so, aborts cleanly, and the CLI
refuses bad material values. The --cells 8 --levels 3 figures on every
shape are scripts/benchmark_physics.py's."""
from vtkmodules.vtkCommonCore import vtkCommand
from crystalmesh import vtkBoundaryCompressor

import cmtest
from cmtest import require, run_case

SHAPES = ["bunny.ply", "eight.off"]


def physics(shape, method, *extra):
    """Mesh `shape` by `method` and check it; returns meshcheck's report and
    a summary."""
    r, compress = cmtest.mesh_shape(shape, 8, 1, "--compression", method, *extra)
    fit = cmtest.require_valid_fitted_mesh(r, compress)
    steps = compress["CompressionSweeps"]
    require(0 < steps < 3000, f"{steps} steps: it should fit before the step limit")
    require(compress["TimeStep"] > 0 and compress["MeanCGIterations"] > 0,
            "the run's time step and CG iterations are reported")
    return r, (f"{r['tets']} tets, {steps:.0f} steps ({compress['ForceSteps']:.0f} with forces), "
               f"dihedral {r['min_dihedral']:.1f}-{r['max_dihedral']:.1f}, aspect "
               f"{r['max_aspect']:.2f}, fit {fit:.3f} finest edges")


def require_figures(r, aspect, low, high):
    require(r["max_aspect"] <= aspect, f"max aspect {r['max_aspect']:.2f} > {aspect}")
    require(r["min_dihedral"] >= low, f"min dihedral {r['min_dihedral']:.2f} < {low}")
    require(r["max_dihedral"] <= high, f"max dihedral {r['max_dihedral']:.2f} > {high}")


def polished(shape, method):
    def case():
        r, summary = physics(shape, method)
        require_figures(r, 6.0, 18, 150)
        return summary
    return case


def pure(shape, method):
    # The physics alone meets the paper's figures; the polish only improves on it.
    def case():
        r, summary = physics(shape, method, "--pure-physics")
        require_figures(r, 8.1, 13, 156)
        p, _ = physics(shape, method)
        require(p["min_dihedral"] >= r["min_dihedral"] and p["max_dihedral"] <= r["max_dihedral"]
                and p["max_aspect"] <= r["max_aspect"],
                f"the polish made it worse: {p['min_dihedral']:.1f}-{p['max_dihedral']:.1f}, "
                f"{p['max_aspect']:.2f} against {r['min_dihedral']:.1f}-{r['max_dihedral']:.1f}, "
                f"{r['max_aspect']:.2f}")
        return f"{summary}; polished {p['min_dihedral']:.1f}-{p['max_dihedral']:.1f}, {p['max_aspect']:.2f}"
    return case


def bunny_mesher(method, **settings):
    return cmtest.shape_mesher("bunny.ply", 6, 1, CompressionMethod=method, **settings)


def case_step_limit():
    # Ten steps cannot fit the boundary: the filter says it stopped at the limit.
    mesher = bunny_mesher(vtkBoundaryCompressor.FINITE_ELEMENT, MaxSteps=10)
    mesher.Update()
    fd = mesher.GetOutput().GetFieldData()
    stop = fd.GetAbstractArray("CompressionStop").GetValue(0)
    require(stop == "step limit", f"CompressionStop is {stop!r} after 10 steps")
    require(fd.GetArray("CompressionSweeps").GetValue(0) == 10, "ran 10 steps")
    require(fd.GetArray("BoundaryFits").GetValue(0) == 0, "BoundaryFits 0 after 10 steps")
    method = fd.GetAbstractArray("CompressionMethod").GetValue(0)
    require(method == "FiniteElement", f"CompressionMethod {method}")
    return f"stop {stop!r}, method {method}"


def case_fits():
    mesher = bunny_mesher(vtkBoundaryCompressor.MASS_SPRING)
    mesher.Update()
    fd = mesher.GetOutput().GetFieldData()
    stop = fd.GetAbstractArray("CompressionStop").GetValue(0)
    require(stop == "fit", f"CompressionStop is {stop!r}")
    require(fd.GetArray("BoundaryFits").GetValue(0) == 1, "BoundaryFits")
    return f"stop {stop!r} after {fd.GetArray('CompressionSweeps').GetValue(0):.0f} steps"


def case_abort():
    # Abort from the progress callback while the compressor steps: no crash,
    # no hang, and no half-compressed mesh passed on as finished.
    mesher = bunny_mesher(vtkBoundaryCompressor.FINITE_ELEMENT)
    seen = []

    def on_progress(obj, event):
        text = obj.GetProgressText() or ""
        seen.append(text)
        if text == "compress" and obj.GetProgress() > 0.85:
            obj.SetAbortExecute(1)
    mesher.AddObserver(vtkCommand.ProgressEvent, on_progress)
    mesher.Update()
    tets = mesher.GetOutput().GetNumberOfCells()
    require("compress" in seen, f"progress texts {sorted(set(seen))}")
    require(tets == 0, f"an aborted run gave {tets} tets")
    return f"aborted in compress after {len(seen)} progress events"


def case_bad_cli():
    out = []
    for args, words in ((("--compression", "springs"), "mass-spring"),
                        (("--compression", "fem", "--poisson-ratio", "0.6"), "poisson"),
                        (("--compression", "fem", "--damping", "-1"), "damping"),
                        (("--compression", "fem", "--max-steps", "0"), "max-steps")):
        p = cmtest.run_cli(cmtest.data("bunny.ply"), "-o", "bad.vtu", *args)
        require(p.returncode != 0, f"{args} accepted")
        require(words in p.stderr.lower(), f"{args}: message {p.stderr.strip()!r}")
        out.append(p.stderr.strip().splitlines()[-1])
    return "; ".join(out)


for method in ("mass-spring", "fem"):
    run_case(f"bunny.ply --cells 8 --levels 1 --compression {method} --pure-physics",
             pure("bunny.ply", method))
    run_case(f"eight.off --cells 8 --levels 1 --compression {method}", polished("eight.off", method))
run_case("MaxSteps reached is reported", case_step_limit)
run_case("a fitted run is reported", case_fits)
run_case("abort during compression", case_abort)
run_case("CLI refuses bad material values", case_bad_cli)
cmtest.finish()
