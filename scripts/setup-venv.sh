#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Creates build/venv, a Python virtual environment with meshio (pinned in
# scripts/meshio-requirements.txt): the independent reader the writer tests
# read every output file back with. Idempotent: when the venv already has
# exactly these requirements it returns at once.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=build/venv
req=scripts/meshio-requirements.txt
stamp="$venv/.crystalmesh-requirements"
# /usr/bin/python3 on purpose: a python3 earlier on PATH (pyenv) is not Debian's.
python=/usr/bin/python3
if [ -x "$venv/bin/python" ] && [ -f "$stamp" ] && cmp -s "$req" "$stamp" &&
  "$venv/bin/python" -c "import meshio" 2>/dev/null; then
  echo "setup-venv: $venv has meshio $("$venv/bin/python" -c 'import meshio; print(meshio.__version__)')"
  exit 0
fi
if ! "$python" -m venv --help >/dev/null 2>&1 || ! "$python" -c "import ensurepip" 2>/dev/null; then
  echo "setup-venv: $python cannot make a virtual environment: run scripts/install-deps.sh (python3-venv)" >&2
  exit 1
fi
echo "setup-venv: creating $venv with $(grep -v '^#' "$req" | tr '\n' ' ')"
rm -rf "$venv"
mkdir -p build
"$python" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input -r "$req"
"$venv/bin/python" -c "import meshio; print('setup-venv: meshio', meshio.__version__, 'in $venv')"
cp "$req" "$stamp"
