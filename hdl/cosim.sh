#!/usr/bin/env bash
# Co-simulates the generated unit (hdl/gen/, VHDL-2008) with the model in GHDL and fails
# on any difference:
#   1. NORM_COMPUTATION alone (tb_norm_computation) on every case of
#      vectors/norm_vectors.vhd: NORM bit for bit and the edge of DONE;
#   2. the unit (tb_normal_estimation) on every vector of vectors/: NX, NY, NZ bit for
#      bit, K, N_ITER and the edge of DONE;
#   3. waveforms of region 1, an outlier and an N_MAX vector: GHDL's VCD against the
#      model's (`normal-rtl trace`), every register, counter, controller state, control
#      and status signal and core output at every instant (`normal-rtl vcd-diff --all`);
#   4. the options beyond the thesis: the unit emitted by `normal-rtl vhdl
#      --rom-coordinates relative --start-vector data` into the temporary directory, on
#      every vector of vectors/options/ (the same checks as 2, after tb_rom_vectors has
#      checked the set's hex files against its package), and the waveforms of two vectors
#      whose data start vector is not the inverse's first column (as 3);
#   5. the loadable unit (`normal-rtl vhdl --rom-ports`, tb_loadable): every vector of
#      vectors/ written through the ROM ports and started by START, one after another
#      without RESET: NX, NY, NZ, K, N_ITER and DONE's edges, counted from START; and
#      the waveforms of two vectors from RESET, writes and START included (as 3, the
#      registers, counters and controller states).
# The IP core models are hdl/cores/*.vhd (CORES=DIR takes them from DIR instead, e.g.
# other simulation models with the same entities). Run from anywhere:
#   bash hdl/cosim.sh
set -euo pipefail
cd "$(dirname "$0")/.."
. hdl/bench.sh
cores=${CORES:-hdl/cores}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
opts=(--std=08 --workdir="$work")

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# The release binary emits the options' VHDL and writes the model's waveforms.
cargo build --release --quiet
nrtl=target/release/normal-rtl

# The unit in the order of hdl/gen/compile_order.txt, the core models where it says so.
mapfile -t unit < <(CORES=$cores bash hdl/sources.sh)
[ "${#unit[@]}" -gt 0 ] || { echo "cosim.sh: no VHDL files" >&2; exit 1; }
mapfile -t core_models < <(printf '%s\n' "${unit[@]}" | grep -v '^hdl/gen/')
files=("${unit[@]}" vectors/rom_vectors.vhd vectors/norm_vectors.vhd hdl/tb_pkg.vhd
    hdl/tb_norm_computation.vhd hdl/tb_normal_estimation.vhd)

start=$(now)
ghdl -a "${opts[@]}" "${files[@]}"
for tb in tb_norm_computation tb_normal_estimation; do
    ghdl -e "${opts[@]}" -o "$work/$tb" "$tb"
done
echo "cosim.sh: analysed and elaborated in $(elapsed "$start") s"

# Runs a bench elaborated in the GHDL workdir $lib, its output in $work/log
# (hdl/bench.sh); fails on a failed run or any reported error.
lib=$work
run() { run_bench "$lib" "$work/log" "$@"; }

cases=$(grep -c '^    [0-9]* => (' vectors/norm_vectors.vhd)
start=$(now)
run tb_norm_computation
grep -q "tb_norm_computation: $cases of $cases cases matched the model, 0 failed" "$work/log" || {
    cat "$work/log"
    echo "cosim.sh: expected $cases NORM_COMPUTATION cases to match" >&2
    exit 1
}
echo "cosim.sh: NORM_COMPUTATION: $cases of $cases cases bit-exact, DONE on the model's edge ($(elapsed "$start") s)"

# Runs tb_normal_estimation on every vector of the set in directory $1 (the package
# analysed with it); $2 names the unit in messages.
check_vectors() {
    local dir=$1 what=$2
    local vectors unit_cycles t
    vectors=$(grep -c . "$dir/index.txt")
    # The unit's clock cycles over all vectors (the cycles column of expected.csv).
    unit_cycles=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "cycles") c = i; next } { s += $c } END { print s }' "$dir/expected.csv")
    start=$(now)
    run tb_normal_estimation
    t=$(elapsed "$start")
    grep -q "tb_normal_estimation: $vectors of $vectors vectors matched the model, 0 failed" "$work/log" || {
        cat "$work/log"
        echo "cosim.sh: expected $vectors vectors of $dir to match" >&2
        exit 1
    }
    grep -o '[a-z0-9_]*: ok, DONE after edge [0-9]*' "$work/log" | sed 's/^/    /'
    echo "cosim.sh: $what: $vectors of $vectors vectors ($dir/) bit-exact with the model, DONE on the model's edge;" \
        "$unit_cycles unit clock cycles in $t s ($(awk -v c="$unit_cycles" -v t="$t" 'BEGIN { printf "%.0f", c / t }') cycles/s)"
}

# Compares GHDL's waveform of vector $2 of the set in directory $1 with the model's;
# the remaining arguments are the model's options.
check_waveform() {
    local dir=$1 name=$2
    shift 2
    local i
    i=$(($(grep -nx "$name" "$dir/index.txt" | cut -d: -f1) - 1))
    start=$(now)
    run tb_normal_estimation -gFIRST="$i" -gLAST="$i" --vcd="$work/sim.vcd"
    "$nrtl" trace --input "$dir/neighbourhoods.txt" --index "$i" "$@" --vcd "$work/model.vcd" >/dev/null
    "$nrtl" vcd-diff --all "$work/model.vcd" "$work/sim.vcd" | sed "s/^/    $name: /"
    echo "cosim.sh: waveform of $name ($dir/) equal to the model's ($(elapsed "$start") s)"
    rm -f "$work/sim.vcd" "$work/model.vcd"
}

check_vectors vectors unit
for name in region_1 outlier_one nmax_slow; do
    check_waveform vectors "$name"
done

# The options beyond the thesis, in a GHDL workdir of their own: the unit emitted with
# them, in the order of its compile_order.txt, the same core models and benches.
options=(--rom-coordinates relative --start-vector data)
start=$(now)
"$nrtl" vhdl --out "$work/options" "${options[@]}" >/dev/null
lib=$work/options-lib
mkdir "$lib"
opt_files=()
while read -r f; do
    case "$f" in
    '' | '#'*) ;;
    ../cores/*) opt_files+=("${core_models[@]}") ;;
    *) opt_files+=("$work/options/$f") ;;
    esac
done <"$work/options/compile_order.txt"
ghdl -a --std=08 --workdir="$lib" "${opt_files[@]}" vectors/options/rom_vectors.vhd \
    hdl/tb_pkg.vhd hdl/tb_rom_vectors.vhd hdl/tb_normal_estimation.vhd
for tb in tb_rom_vectors tb_normal_estimation; do
    ghdl -e --std=08 --workdir="$lib" -o "$lib/$tb" "$tb"
done
echo "cosim.sh: options ${options[*]}: emitted, analysed and elaborated in $(elapsed "$start") s"
# The set's hex files hold its package's ROM words.
words=$((27 * $(grep -c . vectors/options/index.txt)))
run tb_rom_vectors -gDIR=vectors/options
grep -q "tb_rom_vectors: $words of $words ROM words matched" "$work/log" || {
    cat "$work/log"
    echo "cosim.sh: expected $words ROM words of vectors/options/hex to match" >&2
    exit 1
}
echo "cosim.sh: vectors/options/hex: $words of $words ROM words equal to the package's"
check_vectors vectors/options "unit with ${options[*]}"
# The start column 2 (MUX_SV_x's input SEL_SV = 10) and 3 (SEL_SV = 11) of the data start
# vector, the latter with the most iterations of the set; expected.csv says which.
for name in shift_at_eigenvalue outlier_tilted; do
    column=$(awk -F, -v n="$name" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "start_column") c = i; next } $1 == n { print $c }' vectors/options/expected.csv)
    case "$column" in
    2 | 3) ;;
    *)
        echo "cosim.sh: $name starts from column '$column' of the inverse, not 2 or 3; choose another vector" >&2
        exit 1
        ;;
    esac
    check_waveform vectors/options "$name" "${options[@]}"
done

# The loadable unit (--rom-ports): emitted into the temporary directory, one instance on
# every vector of vectors/, loaded through its ROM ports and started by START, one run
# after another without RESET (tb_loadable.vhd).
start=$(now)
"$nrtl" vhdl --out "$work/loadable" --rom-ports >/dev/null
lib=$work/loadable-lib
mkdir "$lib"
load_files=()
while read -r f; do
    case "$f" in
    '' | '#'*) ;;
    ../cores/*) load_files+=("${core_models[@]}") ;;
    *) load_files+=("$work/loadable/$f") ;;
    esac
done <"$work/loadable/compile_order.txt"
ghdl -a --std=08 --workdir="$lib" "${load_files[@]}" vectors/rom_vectors.vhd \
    hdl/tb_pkg.vhd hdl/tb_loadable.vhd
ghdl -e --std=08 --workdir="$lib" -o "$lib/tb_loadable" tb_loadable
echo "cosim.sh: --rom-ports: emitted, analysed and elaborated in $(elapsed "$start") s"
vectors=$(grep -c . vectors/index.txt)
start=$(now)
run tb_loadable
grep -q "tb_loadable: $vectors of $vectors vectors matched the model, 0 failed" "$work/log" || {
    cat "$work/log"
    echo "cosim.sh: expected $vectors vectors to match on the loadable unit" >&2
    exit 1
}
grep -o '[a-z0-9_]*: ok, DONE [0-9]* edges after START' "$work/log" | sed 's/^/    /'
echo "cosim.sh: --rom-ports: $vectors of $vectors vectors (vectors/) loaded through the ROM ports one after another," \
    "bit-exact with the model, DONE the model's cycles after START ($(elapsed "$start") s)"
# Waveforms of the loadable unit from RESET, the nine writes and START included, against
# the model's (`trace --rom-ports` drives the ports as tb_loadable does): every register,
# counter and controller state at every instant. (Not --all: the bench changes START
# 1 ns after an edge, the model's samples show it from the edge on.)
for name in region_1 outlier_one; do
    i=$(($(grep -nx "$name" vectors/index.txt | cut -d: -f1) - 1))
    start=$(now)
    run tb_loadable -gFIRST="$i" -gLAST="$i" --vcd="$work/sim.vcd"
    "$nrtl" trace --input vectors/neighbourhoods.txt --index "$i" --rom-ports --vcd "$work/model.vcd" >/dev/null
    "$nrtl" vcd-diff "$work/model.vcd" "$work/sim.vcd" | sed "s/^/    $name: /"
    echo "cosim.sh: --rom-ports: waveform of $name equal to the model's ($(elapsed "$start") s)"
    rm -f "$work/sim.vcd" "$work/model.vcd"
done
echo "cosim.sh: ok"
