# SPDX-License-Identifier: BSD-3-Clause
"""Run a script inside the real paraview GUI client, for the GUI tests.

The script runs with `paraview --dr --script=SCRIPT` (--dr: no user settings),
the plugin auto-loaded from PV_PLUGIN_PATH, under the display ctest runs in
(scripts/test.sh starts Xvfb) or its own xvfb-run when there is none. The GUI
has no way to report back but files: the script writes RESULT (JSON) in the
working directory and leaves with os._exit(0): report_and_exit does that
for it."""
import json
import os
import subprocess

import cmtest


def run_paraview_script(paraview, script, result, env=None, timeout=240):
    """Run `script` in paraview; returns (completed process, the script's
    RESULT as a dict, or None if it wrote none)."""
    full_env = dict(os.environ)
    full_env["PV_PLUGIN_PATH"] = os.path.dirname(cmtest.PLUGIN)
    full_env.update(env or {})
    if os.path.exists(result):
        os.remove(result)
    cmd = [paraview, "--dr", f"--script={script}"]
    if not full_env.get("DISPLAY"):
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24 -noreset"] + cmd
    p = subprocess.run(cmd, env=full_env, capture_output=True, text=True, timeout=timeout)
    print("paraview exited", p.returncode)
    if not os.path.exists(result):
        return p, None
    with open(result) as f:
        return p, json.load(f)


def report_and_exit(result_file, run, result=None):
    """Inside the GUI: `run(result)` fills the result dict; an exception it
    raises goes to result["errors"] for the runner to judge. The result is
    written to `result_file` and the GUI left, as it has no quit call for a
    --script."""
    result = {"errors": [], **(result or {})}
    try:
        run(result)
    except Exception:
        import traceback
        result["errors"].append(traceback.format_exc())
    finally:
        with open(result_file, "w") as f:
            json.dump(result, f, indent=1, default=str)
        os._exit(0)


def check_screenshot(result, png, size, threshold):
    """The GUI script's screenshot `png` was taken at `size` and matches its
    baseline (cmrender.compare_with_baseline) within `threshold`."""
    from vtkmodules.vtkIOImage import vtkPNGReader

    import cmrender
    cmtest.check(result.get("view_size") is not None, "the view was rendered")
    if cmtest.check(os.path.exists(png), "screenshot saved"):
        image = vtkPNGReader()
        image.SetFileName(png)
        image.Update()
        dims = image.GetOutput().GetDimensions()
        cmtest.check(list(dims[:2]) == list(size), f"the screenshot is {size[0]} x {size[1]} ({dims[:2]})")
        ok, message = cmrender.compare_with_baseline(image, png, cmtest.BASELINE, threshold=threshold)
        print(message)
        cmtest.check(ok, message)


def fixed_picture(pv, view, display, size, focal, position, up):
    """Inside the GUI: a picture that cannot drift, for a screenshot test:
    fixed view size, white background, no text (orientation axes and colour
    legend off, so fonts cannot move pixels), and a fixed camera."""
    pv.GetLayout(view).PreviewMode = size
    view.OrientationAxesVisibility = 0
    display.SetScalarBarVisibility(view, False)
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    pv.Render(view)  # paraview.simple resets the camera on a view's first render
    view.CameraFocalPoint = list(focal)
    view.CameraPosition = list(position)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    pv.Render(view)
