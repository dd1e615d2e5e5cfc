#!/usr/bin/env bash
# Checks the DPI-C import lines of normal_rtl_dpi.svh with Verilator: builds the C ABI's
# static library, the bench tb_dpi.sv with `verilator --binary`, links them and runs it;
# fails unless every check passes. Run from anywhere: bash crates/capi/sv/dpi.sh
set -euo pipefail
cd "$(dirname "$0")/../../.."
target=$(realpath -m "${CARGO_TARGET_DIR:-target}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cargo build --release --quiet -p normal-rtl-capi
verilator --binary -Wall -Wno-DECLFILENAME -Wno-UNUSEDSIGNAL -Wno-SHORTREAL --Mdir "$work/obj" \
    -Icrates/capi/sv crates/capi/sv/tb_dpi.sv --top-module tb_dpi \
    -LDFLAGS "$target/release/libnormal_rtl_capi.a -lpthread -ldl -lm -lrt -lutil" >"$work/build.log" 2>&1 || {
    cat "$work/build.log"
    echo "dpi.sh: verilator failed" >&2
    exit 1
}
"$work/obj/Vtb_dpi" | tee "$work/log"
grep -q '^tb_dpi: every check passed' "$work/log" || { echo "dpi.sh: the bench failed" >&2; exit 1; }
echo "dpi.sh: ok"
