# SPDX-License-Identifier: BSD-3-Clause
"""Reading the solver files back, for the writer tests: meshio (in the
virtual environment of scripts/setup-venv.sh, CRYSTALMESH_MESHIO_PYTHON)
for what it reads, and small parsers here for what it skips (TetGen's
.face, Abaqus's *SURFACE)."""
import json
import os
import subprocess

from cmtest import require

MESHIO_PYTHON = os.environ.get("CRYSTALMESH_MESHIO_PYTHON", "")
DUMP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "meshio_dump.py")
# Abaqus C3D4 faces S1..S4 as 0-based corners: 1-2-3, 1-4-2, 2-4-3, 3-4-1.
ABAQUS_FACES = {1: (0, 1, 2), 2: (0, 3, 1), 3: (1, 3, 2), 4: (2, 3, 0)}


def meshio_read(path):
    """What meshio finds in `path` (run in the venv), as a dict."""
    require(MESHIO_PYTHON and os.access(MESHIO_PYTHON, os.X_OK),
            f"no meshio python at CRYSTALMESH_MESHIO_PYTHON={MESHIO_PYTHON!r}: run "
            "scripts/setup-venv.sh (scripts/build.sh and scripts/test.sh call it)")
    out = path + ".meshio.json"
    p = subprocess.run([MESHIO_PYTHON, DUMP, path, out], capture_output=True, text=True,
                       timeout=300)
    require(p.returncode == 0, f"meshio could not read {path}: {p.stderr.strip()[-1500:]}")
    with open(out) as f:
        return json.load(f)


def blocks_of(dump, cell_type):
    return [i for i, b in enumerate(dump["blocks"]) if b["type"] == cell_type]


def cells_of(dump, cell_type):
    return [tuple(c) for i in blocks_of(dump, cell_type) for c in dump["blocks"][i]["data"]]


def tetgen_faces(node_path):
    """The .face beside a .node, parsed here (meshio reads no .face): 0-based
    triangles and their markers, with the index base of the .node file."""
    stem = node_path[:-len(".node")]
    def data_lines(path):
        with open(path) as f:
            return [l.split() for l in f if l.strip() and not l.lstrip().startswith("#")]
    base = int(data_lines(stem + ".node")[1][0])
    lines = data_lines(stem + ".face")
    count, has_marker = int(lines[0][0]), int(lines[0][1])
    require(len(lines) - 1 == count, f"{stem}.face announces {count} faces, holds {len(lines) - 1}")
    faces = [tuple(int(v) - base for v in l[1:4]) for l in lines[1:]]
    markers = [int(l[4]) for l in lines[1:]] if has_marker else []
    return faces, markers


def abaqus_surfaces(path):
    """{surface name: [(element set name, face number)]} from the *SURFACE
    keyword lines of an .inp (meshio skips *SURFACE)."""
    surfaces, current = {}, None
    with open(path) as f:
        for line in f:
            s = line.strip()
            if s.startswith("**") or not s:
                continue
            if s.startswith("*"):
                current = None
                params = {p.split("=")[0].strip().upper(): p.split("=")[1].strip()
                          for p in s.split(",")[1:] if "=" in p}
                if s.upper().startswith("*SURFACE") and params.get("TYPE", "ELEMENT") == "ELEMENT":
                    current = surfaces.setdefault(params["NAME"], [])
                continue
            if current is not None:
                name, face = [v.strip() for v in s.split(",")[:2]]
                current.append((name, int(face.upper().lstrip("S"))))
    return surfaces
