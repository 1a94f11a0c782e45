# SPDX-License-Identifier: BSD-3-Clause
"""Testing/Python/lib/meshcheck.py is a copy of shared/tools/meshcheck.py (four
comment lines added). Where the shared original is present (a team checkout),
the two must not drift; a user's clone has no shared/ and skips the compare."""
import os

import cmtest
from cmtest import check

ours = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib", "meshcheck.py")
shared = os.path.join(cmtest.SOURCE, "..", "shared", "tools", "meshcheck.py")
with open(ours) as f:
    lines = f.read().splitlines()
check(lines[1].startswith("# A copy of"), "the copy says it is one")
if os.path.exists(shared):
    with open(shared) as f:
        original = f.read().splitlines()
    check(lines[:1] + lines[5:] == original, "lib/meshcheck.py matches shared/tools/meshcheck.py")
    print("compared with", os.path.normpath(shared))
else:
    print("no shared/ checkout beside the source: compare skipped")
cmtest.finish()
