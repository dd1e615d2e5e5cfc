#!/usr/bin/env bash
# Co-simulates the generated unit (hdl/gen/, VHDL-2008) with the model in GHDL and fails
# on any difference:
#   1. NORM_COMPUTATION alone (tb_norm_computation) on every case of
#      vectors/norm_vectors.vhd: NORM bit for bit and the edge of DONE;
#   2. the unit (tb_normal_estimation) on every vector of vectors/: NX, NY, NZ bit for
#      bit, K, N_ITER and the edge of DONE;
#   3. waveforms of region 1, an outlier and an N_MAX vector: GHDL's VCD against the
#      model's (`normal-rtl trace`), every register, counter, controller state, control
#      and status signal and core output at every instant (`normal-rtl vcd-diff --all`).
# The IP core models are hdl/cores/*.vhd (CORES=DIR takes them from DIR instead, e.g.
# other simulation models with the same entities). Run from anywhere:
#   bash hdl/cosim.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cores=${CORES:-hdl/cores}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
opts=(--std=08 --workdir="$work")

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# The unit in the order of hdl/gen/compile_order.txt, the core models where it says so.
mapfile -t files < <(CORES=$cores bash hdl/sources.sh)
[ "${#files[@]}" -gt 0 ] || { echo "cosim.sh: no VHDL files" >&2; exit 1; }
files+=(vectors/rom_vectors.vhd vectors/norm_vectors.vhd
    hdl/tb_norm_computation.vhd hdl/tb_normal_estimation.vhd)

start=$(now)
ghdl -a "${opts[@]}" "${files[@]}"
for tb in tb_norm_computation tb_normal_estimation; do
    ghdl -e "${opts[@]}" -o "$work/$tb" "$tb"
done
echo "cosim.sh: analysed and elaborated in $(elapsed "$start") s"

# Runs a bench (an executable with the GCC and LLVM back ends, `ghdl -r` with mcode),
# its output in $work/log; fails on a failed run or any reported error.
run() {
    local tb=$1
    shift
    set +e
    if [ -x "$work/$tb" ]; then
        "$work/$tb" "$@" >"$work/log" 2>&1
    else
        ghdl -r "${opts[@]}" "$tb" "$@" >"$work/log" 2>&1
    fi
    local rc=$?
    set -e
    if [ "$rc" -ne 0 ] || grep -qE '\((report|assertion) (error|failure)\)|error:' "$work/log"; then
        cat "$work/log"
        echo "cosim.sh: $tb $* failed" >&2
        exit 1
    fi
}

cases=$(grep -c '^    [0-9]* => (' vectors/norm_vectors.vhd)
start=$(now)
run tb_norm_computation
grep -q "tb_norm_computation: $cases of $cases cases matched the model, 0 failed" "$work/log" || {
    cat "$work/log"
    echo "cosim.sh: expected $cases NORM_COMPUTATION cases to match" >&2
    exit 1
}
echo "cosim.sh: NORM_COMPUTATION: $cases of $cases cases bit-exact, DONE on the model's edge ($(elapsed "$start") s)"

vectors=$(grep -c . vectors/index.txt)
# The unit's clock cycles over all vectors (the cycles column of expected.csv).
unit_cycles=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "cycles") c = i; next } { s += $c } END { print s }' vectors/expected.csv)
start=$(now)
run tb_normal_estimation
t=$(elapsed "$start")
grep -q "tb_normal_estimation: $vectors of $vectors vectors matched the model, 0 failed" "$work/log" || {
    cat "$work/log"
    echo "cosim.sh: expected $vectors vectors to match" >&2
    exit 1
}
grep -o '[a-z0-9_]*: ok, DONE after edge [0-9]*' "$work/log" | sed 's/^/    /'
echo "cosim.sh: unit: $vectors of $vectors vectors bit-exact with the model, DONE on the model's edge;" \
    "$unit_cycles unit clock cycles in $t s ($(awk -v c="$unit_cycles" -v t="$t" 'BEGIN { printf "%.0f", c / t }') cycles/s)"

cargo build --release --quiet
nrtl=target/release/normal-rtl
for name in region_1 outlier_one nmax_slow; do
    i=$(($(grep -nx "$name" vectors/index.txt | cut -d: -f1) - 1))
    start=$(now)
    run tb_normal_estimation -gFIRST="$i" -gLAST="$i" --vcd="$work/sim.vcd"
    "$nrtl" trace --input vectors/neighbourhoods.txt --index "$i" --vcd "$work/model.vcd" >/dev/null
    "$nrtl" vcd-diff --all "$work/model.vcd" "$work/sim.vcd" | sed "s/^/    $name: /"
    echo "cosim.sh: waveform of $name equal to the model's ($(elapsed "$start") s)"
    rm -f "$work/sim.vcd" "$work/model.vcd"
done
echo "cosim.sh: ok"
