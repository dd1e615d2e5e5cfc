#!/usr/bin/env bash
# Analyzes the test-vector package and its test bench with GHDL (VHDL-2008), runs the
# bench from the repository root, and fails unless every ROM word of every vector in
# vectors/index.txt matched.
set -euo pipefail
cd "$(dirname "$0")/.."
. hdl/bench.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
opts=(--std=08 --workdir="$work")
ghdl -a "${opts[@]}" hdl/gen/normal_rtl_types.vhd vectors/rom_vectors.vhd hdl/tb_pkg.vhd \
    hdl/tb_rom_vectors.vhd
ghdl -e "${opts[@]}" -o "$work/tb_rom_vectors" tb_rom_vectors
run_bench "$work" "$work/log" tb_rom_vectors
cat "$work/log"
vectors=$(grep -c . vectors/index.txt)
words=$((27 * vectors))
if ! grep -q "tb_rom_vectors: $words of $words ROM words matched in $vectors vectors, 0 failures" "$work/log"; then
    echo "run_ghdl.sh: expected $words of $words words of $vectors vectors to match" >&2
    exit 1
fi
echo "run_ghdl.sh: ok ($words words, $vectors vectors)"
