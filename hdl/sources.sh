#!/usr/bin/env bash
# Prints the unit's VHDL files, one a line, relative to the repository root, in the order
# of hdl/gen/compile_order.txt, with the IP core models (packages and the pipeline first, their own test
# benches left out) where it says so; CORES=DIR takes the core models from DIR. Used by
# hdl/cosim.sh and docs/gtkwave.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cores=${CORES:-hdl/cores}
while read -r f; do
    case "$f" in
    '' | '#'*) ;;
    ../cores/*)
        # Packages, then the shared pipeline the cores instantiate, then the cores.
        for c in "$cores"/*pkg*.vhd "$cores"/*pipe*.vhd; do
            [ -e "$c" ] && echo "$c"
        done
        for c in "$cores"/*.vhd; do
            case "$(basename "$c")" in
            *pkg* | *pipe* | tb_*) ;;
            *) echo "$c" ;;
            esac
        done
        ;;
    *) echo "hdl/gen/$f" ;;
    esac
done <hdl/gen/compile_order.txt
