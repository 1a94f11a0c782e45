# SPDX-License-Identifier: BSD-3-Clause
"""One definition per setting: the defaults agree everywhere they show.

Every default lives in Core/Settings.h; the filters hold those structs, so a
filter's Get method returns Core's default. This test pins the other two
places a user sees a default to the filters':
  - the ParaView XML: every number and string property of every proxy of
    Plugin/*.xml whose class has the matching Get method has default_values
    equal to what a new instance of the class returns;
  - the command lines: every "(default X)" that `crystalmesh --help` and
    `crystalmesh-deform --help` print is what the filter the option sets
    returns;
and the mesher's defaults to the stages' it runs (the mesher passes its
settings on whole, so they must start out the same)."""
import os
import re
import subprocess

import cmtest
from cmtest import check

import crystalmesh

DEFORM = os.environ.get("CRYSTALMESH_DEFORM_BIN", "crystalmesh-deform")


def same(want, got):
    if isinstance(want, str) or isinstance(got, str) or got is None:
        return (want or "") == (got or "")
    want = want if isinstance(want, (list, tuple)) else [want]
    got = got if isinstance(got, (list, tuple)) else [got]
    return len(want) == len(got) and all(abs(float(a) - float(b)) <= 1e-12 * max(1, abs(float(b)))
                                         for a, b in zip(want, got))


# ---- The XML against the classes.
xml = cmtest.plugin_xml()
checked = 0
for group in xml.getroot():
    for proxy in group:
        cls = getattr(crystalmesh, proxy.get("class") or "", None)
        if cls is None:
            continue
        instance = cls()
        for prop in proxy:
            command, default = prop.get("command"), prop.get("default_values")
            if not command or default is None or not command.startswith("Set"):
                continue
            getter = getattr(instance, "Get" + command[3:], None)
            if getter is None:
                continue
            if prop.tag == "StringVectorProperty":
                want = default
            else:
                want = [float(v) for v in default.split()]
                want = want[0] if len(want) == 1 else want
            got = getter()
            checked += 1
            check(same(want, got), f"{proxy.get('name')}.{prop.get('name')}: the XML's default "
                                   f"{default!r} is not the class's {got!r}")
print(f"{checked} XML defaults checked against the classes")
check(checked >= 60, f"only {checked} XML defaults found to check")


# ---- The command lines against the filters their options set.
def help_defaults(program):
    """flag -> the text after 'default' in the option's help, from --help."""
    text = subprocess.run([program, "--help"], capture_output=True, text=True).stdout
    options, current = {}, None
    for line in text.splitlines():
        m = re.match(r"\s+(?:-\w, )?(--[\w-]+)", line)
        if m:
            current = m.group(1)
            options[current] = line
        elif current and line.startswith(" " * 10):
            options[current] += " " + line.strip()
    return {flag: re.search(r"\(default (.+?)\)\s*$", body).group(1)
            for flag, body in options.items() if re.search(r"\(default (.+?)\)\s*$", body)}


def check_cli(program, expected):
    defaults = help_defaults(program)
    for flag, want in expected.items():
        got = defaults.get(flag)
        ok = got is not None and (got == want if isinstance(want, str) else same(float(got), want))
        check(ok, f"{os.path.basename(program)} --help: {flag} default {got!r}, the filter's {want!r}")
    print(f"{os.path.basename(program)}: {len(expected)} defaults checked")


M = crystalmesh.vtkCrystallineMesher()
L = crystalmesh.vtkLabelsToSignedDistance()
method_names = {crystalmesh.vtkBoundaryCompressor.OPTIMIZATION: "optimization",
                crystalmesh.vtkBoundaryCompressor.MASS_SPRING: "mass-spring",
                crystalmesh.vtkBoundaryCompressor.FINITE_ELEMENT: "fem",
                crystalmesh.vtkBoundaryCompressor.NONE: "none"}
check_cli(cmtest.BIN, {
    "--cells": M.GetNumberOfCells(), "--levels": M.GetLevels(),
    "--curvature-factor": M.GetCurvatureFactor(), "--youngs-modulus": M.GetYoungsModulus(),
    "--poisson-ratio": M.GetPoissonRatio(), "--damping": M.GetDamping(),
    "--max-steps": M.GetMaxSteps(), "--mend-quality": M.GetMendQuality(),
    "--polish-quality": M.GetPolishQuality(),
    "--relax-distance": M.GetRelaxDistance(),
    "--envelope-fraction": M.GetEnvelopeFraction(), "--smoothing": L.GetSmoothingSigma(),
    "--refine": ["interface", "curvature"][M.GetRefinementCriterion()],
    "--stop-after": ["lattice", "refine", "select", "compress"][M.GetLastStage()],
    "--compression": method_names[M.GetCompressionMethod()]})
D = crystalmesh.vtkDeformationSimulation()
check_cli(DEFORM, {
    "--frames": D.GetNumberOfFrames(), "--steps-per-frame": D.GetStepsPerFrame(),
    "--duration": D.GetDuration(), "--strain": D.GetCompressionStrain(),
    "--angle": D.GetTwistAngle(), "--end-fraction": D.GetEndFraction(),
    "--max-active-stress": D.GetMaxActiveStress(), "--c1": D.GetMatrixC1(),
    "--c2": D.GetMatrixC2(), "--bulk-modulus": D.GetBulkModulus(), "--damping": D.GetDamping(),
    "--scenario": ["contraction", "compression", "twist"][D.GetScenario()]})

# ---- The mesher starts out with the stages' own defaults.
stages = {"lattice": crystalmesh.vtkBCCLatticeSource(), "select": crystalmesh.vtkEnvelopedNodeSelector(),
          "compress": crystalmesh.vtkBoundaryCompressor(), "refine": crystalmesh.vtkRedGreenRefiner()}
for name, stage in (("NumberOfCells", "lattice"), ("CellSize", "lattice"),
                    ("EnvelopeFraction", "select"), ("PartialSweeps", "compress"),
                    ("FullSweeps", "compress"), ("MendQuality", "compress"), ("PolishQuality", "compress"), ("RelaxDistance", "compress"),
                    ("YoungsModulus", "compress"), ("PoissonRatio", "compress"),
                    ("Damping", "compress"), ("MaxSteps", "compress"), ("FinalPolish", "compress"),
                    ("CurvatureFactor", "refine")):
    got, want = getattr(M, "Get" + name)(), getattr(stages[stage], "Get" + name)()
    check(same(want, got), f"the mesher's {name} {got} is not the {stage} stage's {want}")
check(M.GetCompressionMethod() == stages["compress"].GetMethod(), "the mesher's CompressionMethod")
cmtest.finish()
