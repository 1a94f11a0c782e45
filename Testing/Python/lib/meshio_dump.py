# SPDX-License-Identifier: BSD-3-Clause
"""Read a mesh file with meshio and dump what meshio found as JSON.

Runs in the meshio virtual environment (scripts/setup-venv.sh), not in
pvpython: it is the independent reader of test_writers.py and imports
nothing of CrystalMesh or VTK.

usage: python meshio_dump.py MESH_FILE OUT.json
"""
import json
import sys

import meshio
import numpy as np


def plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.floating,)):
        return float(value)
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value


def main(path, out):
    mesh = meshio.read(path)
    dump = {
        "meshio_version": meshio.__version__,
        "points": mesh.points.tolist(),
        "blocks": [{"type": b.type, "data": b.data.tolist()} for b in mesh.cells],
        "point_data": plain(mesh.point_data),
        "cell_data": plain(mesh.cell_data),
        "field_data": plain(mesh.field_data),
        "point_sets": plain(mesh.point_sets),
        "cell_sets": {k: [plain(v) if v is not None else None for v in blocks]
                      for k, blocks in mesh.cell_sets.items()},
    }
    with open(out, "w") as f:
        json.dump(dump, f)


if __name__ == "__main__":
    main(*sys.argv[1:3])
