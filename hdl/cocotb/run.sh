#!/usr/bin/env bash
# The cocotb bench of the loadable unit (hdl/cocotb/test_loadable.py), the Python package
# its scoreboard: makes a virtual environment with cocotb and `pip install ./python` (or
# uses the one VENV names, if it has both), emits the unit with `normal-rtl vhdl
# --rom-ports` and runs cocotb's runner with GHDL (run.py). COUNT=N draws N
# neighbourhoods (default 240). Run from anywhere: bash hdl/cocotb/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
venv=${VENV:-$work/venv}
if ! "$venv/bin/python" -c 'import cocotb, normal_rtl' 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet cocotb
    "$venv/bin/pip" install --quiet ./python
fi
target=${CARGO_TARGET_DIR:-target}
cargo build --release --quiet --bin normal-rtl -p normal-rtl
"$target/release/normal-rtl" vhdl --out "$work/loadable" --rom-ports >/dev/null
"$venv/bin/python" hdl/cocotb/run.py "$work/loadable"
