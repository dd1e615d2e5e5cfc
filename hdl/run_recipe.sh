#!/usr/bin/env bash
# Runs the bench recipe of vectors/README.md as it is written there: its ghdl -a and -e
# commands, from a scratch directory that sees the repository's hdl/ and vectors/, then
# the bench on vector 0 (region_1, ok) and 9 (plane_steep, too_few_points). Fails unless
# the README still shows hdl/tb_recipe.vhd's commands, each run reports its vector ok,
# and GHDL warns of nothing (no metavalue at 0 ms).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
. hdl/bench.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$root/hdl" "$root/vectors" "$work/"
mapfile -t cmds < <(sed -n 's/^    \(ghdl -[ae] .*tb_recipe.*\)$/\1/p' vectors/README.md)
if [ "${#cmds[@]}" -ne 2 ]; then
    echo "run_recipe.sh: vectors/README.md should show two ghdl commands (-a, -e) for tb_recipe, not ${#cmds[@]}" >&2
    exit 1
fi
(cd "$work" && for c in "${cmds[@]}"; do eval "$c"; done) >"$work/build.log" 2>&1 || {
    cat "$work/build.log" >&2
    echo "run_recipe.sh: the recipe's commands failed" >&2
    exit 1
}
for v in 0 9; do
    name=$(sed -n "$((v + 1))p" vectors/index.txt)
    run_bench "$work" "$work/log" tb_recipe -gV="$v"
    cat "$work/log"
    if ! grep -q "tb_recipe: $name (.*) ok, DONE after edge" "$work/log"; then
        echo "run_recipe.sh: vector $v ($name) did not report ok" >&2
        exit 1
    fi
    if grep -qi "warning" "$work/build.log" "$work/log"; then
        echo "run_recipe.sh: GHDL warned (above)" >&2
        exit 1
    fi
done
echo "run_recipe.sh: ok (vectors 0 and 9, no warning)"
