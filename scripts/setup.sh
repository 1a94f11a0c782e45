#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Everything a fresh Debian 12 machine needs: packages, then the build.
set -euo pipefail
here="$(dirname "$0")"
bash "$here/install-deps.sh"
bash "$here/build.sh"
