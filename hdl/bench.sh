# Sourced by the scripts that run GHDL test benches (run_ghdl.sh, run_cores.sh, cosim.sh).
#
# run_bench LIB LOG TB [ARGS...]: runs the bench TB elaborated in the GHDL workdir LIB
# (an executable with the GCC and LLVM back ends; `ghdl -r` runs it with mcode) with
# ARGS, its output in LOG. Fails, with the log and a message on standard error, when the
# run fails or GHDL reports an error or a failed assertion.
run_bench() {
    local lib=$1 log=$2 tb=$3
    shift 3
    local rc
    set +e
    if [ -x "$lib/$tb" ]; then
        "$lib/$tb" "$@" >"$log" 2>&1
    else
        ghdl -r --std=08 --workdir="$lib" "$tb" "$@" >"$log" 2>&1
    fi
    rc=$?
    set -e
    if [ "$rc" -ne 0 ]; then
        cat "$log" >&2
        echo "$(basename "$0"): $tb $*: the bench failed (exit status $rc)" >&2
        return 1
    fi
    if grep -qE '\((report|assertion) (error|failure)\)|error:' "$log"; then
        cat "$log" >&2
        echo "$(basename "$0"): $tb $*: GHDL reported errors" >&2
        return 1
    fi
}
