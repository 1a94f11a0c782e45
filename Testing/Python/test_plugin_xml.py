# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's XML (Plugin/*.xml) guides a GUI user: every proxy of every group has
short and long help and a description; every property has documentation;
every number has a domain (range, boolean, enumeration or array range);
every filter's properties sit in property groups (each in one group); every
filter that outputs tets asks for Surface With Edges; the settings a first
user should not need are marked advanced; properties that apply to one
kind of input or one scenario show only then (SHOWN_WHEN); and every slider (a range domain
with a minimum and a maximum: ParaView draws those as sliders) has its
default inside the range and away from its ends, so the slider can move
both ways. Settings whose useful values span decades (moduli, densities) or
that default to an end (0 = off) get an entry box: a range with a minimum
only. ArrayRangeDomain sliders take their range from the data: the GUI test
(Python.gui_messages) checks those on real inputs."""
import cmtest
from cmtest import check

NUMBER_DOMAINS = {"IntRangeDomain", "DoubleRangeDomain", "BooleanDomain", "EnumerationDomain",
                  "ArrayRangeDomain"}
# Numbers with no meaningful range: the threshold is in the indicator array's
# own units (the array is named by a free string, so no array range applies);
# the background is any label value (its usual 0 is the end of the image's range).
UNBOUNDED = {("RedGreenRefiner", "IndicatorThreshold"), ("LabelsToSignedDistance", "Background")}
MESH_FILTERS = {"BCCLattice", "RedGreenRefiner", "EnvelopedNodeSelector", "BoundaryCompressor",
                "CrystallineMesher"}
# Expert settings: advanced in the XML (README's table lists them after "advanced:").
ADVANCED = {
    "SurfaceToSignedDistance": {"VoxelSize", "Padding", "OutputArrayName"},
    "LabelsToSignedDistance": {"VoxelSize", "Padding"},
    "BCCLattice": {"CellSize", "Discard"},
    "RedGreenRefiner": {"IndicatorArrayName", "IndicatorThreshold"},
    "EnvelopedNodeSelector": {"AddProblemNodes", "BisectionPasses", "MaxIterations"},
    "BoundaryCompressor": {"PartialFraction", "SkipFraction", "CapWeight", "SoftMinSharpness",
                           "PolishSweeps", "PolishQuality", "MendQuality", "RelaxDistance",
                           "MaxMovesPerNode",
                           "FitTolerance",
                           "Density", "TimeStepFraction", "ForceStiffness", "ForceSteps",
                           "VelocityRate"},
    "CrystallineMesher": {"SelectInputScalars", "CellSize", "EnvelopeFraction", "PartialSweeps",
                          "FullSweeps", "Voxels", "LastStage", "PolishQuality", "MendQuality",
                          "RelaxDistance",
                          "MemoryLimit"},
}

# Properties that apply to one kind of input or one choice show only then:
# (proxy, property) -> the decorator's type and what it waits for.
SHOWN_WHEN = {
    ("CrystallineMesher", "SelectInputScalars"): ("InputDataTypeDecorator", "vtkImageData"),
    ("CrystallineMesher", "Voxels"): ("InputDataTypeDecorator", "vtkPolyData"),
    ("LabelsToSignedDistance", "Background"): ("GenericDecorator", "2"),
    ("LabelsToSignedDistance", "MaterialLabels"): ("GenericDecorator", "2"),
    ("DeformationSimulation", "MaxActiveStress"): ("GenericDecorator", "0"),
    ("DeformationSimulation", "CompressionStrain"): ("GenericDecorator", "1"),
    ("DeformationSimulation", "TwistAngle"): ("GenericDecorator", "2"),
}


def shown_when(prop):
    """(decorator type, its data type or value) of a visibility decorator, or None."""
    for d in prop.iter("PropertyWidgetDecorator"):
        if d.get("mode") == "visibility":
            return d.get("type"), d.get("name") or d.get("value")
    return None


# How far from either end of its slider a default must sit, as a fraction of
# the range: at 5% the handle is clearly off the end and can be moved back.
SLIDER_MARGIN = 0.05


def check_slider(where, prop):
    """A slider's default lies within its range, SLIDER_MARGIN away from the ends."""
    for domain in prop:
        if domain.tag not in ("IntRangeDomain", "DoubleRangeDomain"):
            continue
        if domain.get("min") is None or domain.get("max") is None:
            continue  # an entry box, not a slider
        low, high = float(domain.get("min")), float(domain.get("max"))
        for default in (prop.get("default_values") or "").split():
            margin = SLIDER_MARGIN * (high - low)
            check(low + margin <= float(default) <= high - margin,
                  f"{where}: default {default} sits inside its slider [{domain.get('min')}, "
                  f"{domain.get('max')}], not within {SLIDER_MARGIN:.0%} of an end")


root = cmtest.plugin_xml().getroot()
count = 0
for group in root:
    for proxy in group:
        count += 1
        name = proxy.get("name")
        doc = proxy.find("Documentation")
        check(doc is not None and (doc.get("short_help") or "").strip()
              and (doc.get("long_help") or "").strip() and (doc.text or "").strip(),
              f"{name}: short_help, long_help and a description")
        check(bool(proxy.get("label")), f"{name}: a label")
        props = [p for p in proxy if p.tag.endswith("Property")]
        grouped = [e.get("name") for g in proxy.iter("PropertyGroup") for e in g.iter("Property")]
        for prop in props:
            pname = prop.get("name")
            pdoc = prop.find("Documentation")
            check(pdoc is not None and (pdoc.text or "").strip(), f"{name}.{pname}: documentation")
            if prop.tag in ("IntVectorProperty", "DoubleVectorProperty") and \
                    prop.get("information_only") != "1" and (name, pname) not in UNBOUNDED:
                check(any(child.tag in NUMBER_DOMAINS for child in prop),
                      f"{name}.{pname}: a domain (range, boolean or enumeration)")
            check_slider(f"{name}.{pname}", prop)
            if (name, pname) in SHOWN_WHEN:
                check(shown_when(prop) == SHOWN_WHEN[(name, pname)],
                      f"{name}.{pname}: shown only when {SHOWN_WHEN[(name, pname)]} ({shown_when(prop)})")
            if group.get("name") == "filters" and prop.tag != "InputProperty":
                check(grouped.count(pname) == 1,
                      f"{name}.{pname}: in exactly one property group ({grouped.count(pname)})")
            advanced = prop.get("panel_visibility") == "advanced"
            if name in ADVANCED and prop.tag != "InputProperty":
                check(advanced == (pname in ADVANCED[name]),
                      f"{name}.{pname}: {'advanced' if advanced else 'default'} in the XML, expected "
                      f"{'advanced' if pname in ADVANCED[name] else 'default'}")
        for g in proxy.iter("PropertyGroup"):
            for e in g.iter("Property"):
                check(e.get("name") in {p.get("name") for p in props},
                      f"{name}: group '{g.get('label')}' names a property {e.get('name')}")
        hints = proxy.find("Hints")
        if name in MESH_FILTERS:
            rep = hints.find("RepresentationType") if hints is not None else None
            check(rep is not None and rep.get("type") == "Surface With Edges",
                  f"{name}: shows as Surface With Edges")
print(f"{count} proxies checked")
check(count >= 9, "the XML has the proxies")
cmtest.finish()
