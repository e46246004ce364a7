#!/usr/bin/env bash
# The Python package's CI step (issue 12): a fresh venv, `pip install ./python` (maturin
# builds the abi3 wheel from python/Cargo.toml), then pytest. The Rust build reuses the
# root's target directory (release profile), so on a warm target only the pyo3 layer and
# the link are built.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target}"
python="${PYTHON:-python3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
# the tests compare with the release CLI (built by the earlier steps of .ci/run)
[ -x "$CARGO_TARGET_DIR/release/polardual" ] ||
    (cd "$root" && cargo build --release --bin polardual)
"$python" -m venv "$work/venv"
pip="$work/venv/bin/pip"
"$pip" install --quiet --disable-pip-version-check "$root/python" pytest numpy hypothesis
# scipy is optional for the package (cdv_matrix falls back to a dict); test both ways
"$pip" install --quiet --disable-pip-version-check scipy ||
    echo "python/ci.sh: scipy not installed; the scipy tests are skipped"
echo "python/ci.sh: venv and wheel in $(($(date +%s) - start)) s"
# from tests/, so that the source tree's polardual/ (without the native module) does not
# shadow the installed package
cd "$root/python/tests"
"$work/venv/bin/python" -m pytest -q -p no:cacheprovider
echo "python/ci.sh: done in $(($(date +%s) - start)) s"
