"""Small helpers shared by the pvpython tests: paths from ctest's environment,
running the CLI, checking with the independent meshcheck, and failing loudly."""
import json
import os
import subprocess
import sys

DATA = os.environ.get("CRYSTALMESH_DATA", "")
BIN = os.environ.get("CRYSTALMESH_BIN", "crystalmesh")
PLUGIN = os.environ.get("CRYSTALMESH_PLUGIN", "")
BASELINE = os.environ.get("CRYSTALMESH_BASELINE", "")
SOURCE = os.environ.get("CRYSTALMESH_SOURCE", "")

_failures = []


def data(name):
    return os.path.join(DATA, name)


def check(cond, what):
    """Record a failed property and go on, so one run lists every failure."""
    if not cond:
        print("FAILED: " + what, flush=True)
        _failures.append(what)
    return cond


def finish():
    if _failures:
        print(f"{len(_failures)} checks failed")
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)


def run_cli(*args, timeout=600):
    """Run crystalmesh; returns the CompletedProcess (text mode)."""
    return subprocess.run([BIN, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def meshcheck(vtu, surface=None):
    """The independent checker's report for a .vtu, as a dict."""
    import meshcheck as mc
    out = vtu + ".meshcheck.json"
    argv = [vtu, "--json", out] + (["--surface", surface] if surface else [])
    with open(os.devnull, "w") as devnull:
        old = sys.stdout
        sys.stdout = devnull
        try:
            mc.main(argv)
        finally:
            sys.stdout = old
    with open(out) as f:
        return json.load(f)
