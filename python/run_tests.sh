#!/usr/bin/env bash
# Builds and installs the somkit Python package into a fresh virtual environment, the way a
# user would (`pip install ./python`), and runs its pytest suite, which compares somkit
# against MiniSom 2.3.6 and against the Rust library.
#
#   python/run_tests.sh [pytest arguments]
#
# Needs Rust (cargo) and Python >= 3.9 with venv. The build goes to target-py/ at the
# workspace root (override with CARGO_TARGET_DIR), so a second run reuses it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
cd "$root"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target-py}"
python="${PYTHON:-python3}"
venv="$(mktemp -d "${TMPDIR:-/tmp}/somkit-py-tests.XXXXXX")"
trap 'rm -rf "$venv"' EXIT
"$python" -m venv "$venv"
"$venv/bin/python" -m pip install -q --upgrade pip
"$venv/bin/python" -m pip install -q ./python pytest numpy minisom==2.3.6
cd "$here"
# Import the installed package, not the source tree.
"$venv/bin/python" -m pytest -q -p no:cacheprovider tests "$@"
