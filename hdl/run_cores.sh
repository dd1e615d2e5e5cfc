#!/usr/bin/env bash
# Writes the floating-point core vectors from the crate's arithmetic (examples/core_vectors.rs),
# analyses the core models (hdl/cores/) and their bench (hdl/tb/tb_fp_cores.vhd) with GHDL
# (VHDL-2008), runs the bench, and fails unless every core matched on every cycle of its
# cycle check and on every one of COUNT operand pairs.
#
#     bash hdl/run_cores.sh [COUNT]      (default 100000 pairs per core)
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-100000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cargo run --quiet --release --example core_vectors -- "$work/vectors" "$count"

opts=(--std=08 --workdir="$work")
# fp_pkg and fp_pipe first: every core uses both.
ghdl -a "${opts[@]}" hdl/cores/fp_pkg.vhd hdl/cores/fp_pipe.vhd \
    hdl/cores/fp_{add,sub,mul,div,sqrt,abs,lt,le}.vhd hdl/tb/tb_fp_cores.vhd
ghdl -e "${opts[@]}" -o "$work/tb_fp_cores" tb_fp_cores
set +e
if [ -x "$work/tb_fp_cores" ]; then
    # GCC and LLVM back ends: an executable.
    "$work/tb_fp_cores" -gDIR="$work/vectors" >"$work/log" 2>&1
else
    # mcode back end: GHDL runs the design itself.
    ghdl -r "${opts[@]}" tb_fp_cores -gDIR="$work/vectors" >"$work/log" 2>&1
fi
rc=$?
set -e
cat "$work/log"
if [ "$rc" -ne 0 ]; then
    echo "run_cores.sh: the test bench failed (exit status $rc)" >&2
    exit 1
fi
if grep -qE '\((report|assertion) (error|failure)\)|error:' "$work/log"; then
    echo "run_cores.sh: GHDL reported errors" >&2
    exit 1
fi
for core in fp_add fp_sub fp_mul fp_div fp_sqrt fp_abs fp_lt fp_le; do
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
echo "run_cores.sh: ok (8 cores, $count pairs each)"
