#!/usr/bin/env bash
# Builds the somkit wheel once and tests the installed wheel in a fresh virtual
# environment: somkit's own pytest suite (python/tests, which compares somkit with MiniSom
# 2.3.6, scipy and the Rust library), then MiniSom 2.3.6's own test suite (44 tests) and
# scipy's linear_sum_assignment test file (22 tests in scipy 1.17.1, the version pinned
# here), taken whole from the installed packages at run time (python/upstream/run.py).
#
#   python/run_tests.sh [pytest arguments for python/tests]
#
# Needs Rust (cargo) to build the wheel and Python >= 3.9 with venv; the wheel itself is
# installed with a PATH that holds no cargo, as on a machine without Rust. The build goes
# to target-py/ at the workspace root (override with CARGO_TARGET_DIR), so a second run
# reuses it. Prints the time each step took.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
cd "$root"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target-py}"
python="${PYTHON:-python3}"
scratch="$(mktemp -d "${TMPDIR:-/tmp}/somkit-py-tests.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
start=$SECONDS
step() { echo "python/run_tests.sh: $1 ($((SECONDS - start)) s so far)"; }

# 1. The wheel: maturin in its own environment, one abi3 wheel for CPython >= 3.9.
"$python" -m venv "$scratch/build"
"$scratch/build/bin/python" -m pip install -q --upgrade pip 'maturin>=1.16,<2'
"$scratch/build/bin/maturin" build --release --quiet -m python/Cargo.toml -o "$scratch/wheels"
wheel="$(ls "$scratch"/wheels/somkit-*-abi3-*.whl)"
step "built $(basename "$wheel")"

# 2. A fresh environment with the wheel, installed where no cargo can be found.
"$python" -m venv "$scratch/test"
py="$scratch/test/bin/python"
"$py" -m pip install -q --upgrade pip
env PATH="$scratch/test/bin:/usr/bin:/bin" "$py" -m pip install -q \
  "$wheel" pytest scipy==1.17.1 minisom==2.3.6
step "installed the wheel, pytest, scipy 1.17.1 and minisom 2.3.6"

# 3. somkit's own tests, against the installed package (not the source tree).
(cd "$here" && "$py" -m pytest -q -p no:cacheprovider tests "$@")
step "somkit's tests passed"

# 4. MiniSom's and scipy's own tests, with the import changed to somkit.
"$py" "$here/upstream/run.py"
step "MiniSom's and scipy's tests passed"
