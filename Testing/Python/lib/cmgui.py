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
