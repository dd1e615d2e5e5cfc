#!/usr/bin/env bash
# Writes the floating-point core vectors from the crate's arithmetic (examples/core_vectors.rs),
# analyses the core models (hdl/cores/) and their bench (hdl/tb/) with GHDL (VHDL-2008),
# runs the bench, and fails unless every core matched on every cycle of its cycle check
# and on every one of COUNT operand pairs.
#
#     bash hdl/run_cores.sh [COUNT]      (default 100000 pairs per core)
set -euo pipefail
cd "$(dirname "$0")/.."
. hdl/bench.sh
count=${1:-100000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cargo run --quiet --release --example core_vectors -- "$work/vectors" "$count"

# The cores: every model of hdl/cores/ but the package and the pipeline they share.
models=() cores=()
for f in hdl/cores/fp_*.vhd; do
    case "$f" in
    hdl/cores/fp_pkg.vhd | hdl/cores/fp_pipe.vhd) ;;
    *) models+=("$f") cores+=("$(basename "$f" .vhd)") ;;
    esac
done
opts=(--std=08 --workdir="$work")
# fp_pkg and fp_pipe first: every core uses both.
ghdl -a "${opts[@]}" hdl/cores/fp_pkg.vhd hdl/cores/fp_pipe.vhd \
    "${models[@]}" hdl/tb/fp_core_check.vhd hdl/tb/tb_fp_cores.vhd
ghdl -e "${opts[@]}" -o "$work/tb_fp_cores" tb_fp_cores
run_bench "$work" "$work/log" tb_fp_cores -gDIR="$work/vectors"
cat "$work/log"
for core in "${cores[@]}"; do
    if [ ! -f "$work/vectors/$core.cycles.txt" ]; then
        echo "run_cores.sh: $core: core_vectors wrote no vectors for it" >&2
        exit 1
    fi
    cycles=$(grep -c . "$work/vectors/$core.cycles.txt")
    if ! grep -q "tb_fp_cores: $core cycle check $cycles of $cycles cycles matched, 0 mismatches" \
        "$work/log"; then
        echo "run_cores.sh: $core: expected $cycles of $cycles cycles to match" >&2
        exit 1
    fi
    if ! grep -q "tb_fp_cores: $core $count of $count matched, 0 mismatches" "$work/log"; then
        echo "run_cores.sh: $core: expected $count of $count pairs to match" >&2
        exit 1
    fi
done
echo "run_cores.sh: ok (${#cores[@]} cores, $count pairs each)"
