#!/usr/bin/env bash
# The GHDL bench whose scoreboard is the Rust model called through VHPIDIRECT
# (hdl/tb_vhpi.vhd): builds the C ABI's static library (crates/capi), emits the loadable
# unit (normal-rtl vhdl --rom-ports) into a temporary directory, analyses it with the core
# models, links the bench with the library and runs it; fails unless every neighbourhood
# matches. COUNT=N runs N neighbourhoods (default 60). Run from anywhere:
#   bash hdl/vhpi.sh
set -euo pipefail
cd "$(dirname "$0")/.."
. hdl/bench.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
count=${COUNT:-60}
target=${CARGO_TARGET_DIR:-target}

cargo build --release --quiet --bin normal-rtl -p normal-rtl
cargo build --release --quiet -p normal-rtl-capi
lib=$target/release/libnormal_rtl_capi.a
"$target/release/normal-rtl" vhdl --out "$work/loadable" --rom-ports >/dev/null
files=()
while read -r f; do
    case "$f" in
    '' | '#'*) ;;
    ../cores/*) mapfile -t -O "${#files[@]}" files < <(CORES=hdl/cores bash hdl/sources.sh | grep -v '^hdl/gen/') ;;
    *) files+=("$work/loadable/$f") ;;
    esac
done <"$work/loadable/compile_order.txt"
ghdl -a --std=08 --workdir="$work" "${files[@]}" hdl/tb_pkg.vhd hdl/tb_vhpi.vhd
# The Rust library and the system libraries it needs
# (`cargo rustc -p normal-rtl-capi --crate-type staticlib -- --print native-static-libs`).
ghdl -e --std=08 --workdir="$work" -o "$work/tb_vhpi" -Wl,"$lib" -Wl,-lpthread -Wl,-ldl -Wl,-lm \
    -Wl,-lrt -Wl,-lutil tb_vhpi
start=$(date +%s.%N)
run_bench "$work" "$work/log" tb_vhpi -gCOUNT="$count"
grep -q "tb_vhpi: $count of $count neighbourhoods matched" "$work/log" || {
    cat "$work/log"
    echo "vhpi.sh: expected $count neighbourhoods to match" >&2
    exit 1
}
grep 'tb_vhpi:' "$work/log" | sed 's/^.*(report note): /    /'
echo "vhpi.sh: ok ($(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s for the run)"
