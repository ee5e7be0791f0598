#!/usr/bin/env bash
# tests/python/pip_install.sh PYTHON BUILD: the README's install of the Python module works on
# this machine, offline: a venv over the system's packages, `pip install --no-build-isolation .`
# (setup.py reusing the CMake build BUILD), and the installed module answers from elsewhere.
set -euo pipefail
python="$1"
build="$(cd "$2" && pwd)"
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
"$python" -m venv --system-site-packages "$scratch/v"
(cd "$source_dir" && STN_BUILD_DIR="$build" "$scratch/v/bin/pip" install --no-build-isolation \
  --no-index --quiet .)
cd "$scratch"
answer="$("$scratch/v/bin/python" -c '
import sys, stn
print(stn.__file__.startswith(sys.prefix), stn.check(stn.read(sys.argv[1]))["consistent"])
' "$source_dir/data/lecture-abcd-late.json")"
[ "$answer" = "True False" ] || { echo "FAIL: the installed module answered: $answer" >&2; exit 1; }
