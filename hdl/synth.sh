#!/usr/bin/env bash
# Synthesises the generated unit (hdl/gen/, with the behavioural core models hdl/cores/ and
# region 1's ROM contents, hdl/gen/synth_top.vhd) with GHDL's synthesis (`ghdl --synth`,
# written out as Verilog) and Yosys, and prints Yosys's inventory (`stat`) of the
# flattened netlist: flip-flop bits and multipliers. MAP=1 maps it to Cyclone IV cells
# first (`synth_intel -family cycloneiv`; slow). Not part of hdl/cosim.sh or CI.
# Needs: GHDL with synthesis (Debian's ghdl 2.0 has it), yosys (Debian: apt-get install
# yosys). Run from anywhere: bash hdl/synth.sh [OUT_DIR] (OUT_DIR keeps the Verilog, the
# Yosys log and stat.txt; a temporary directory otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=${1:-$work}
mkdir -p "$out"
opts=(--std=08 --workdir="$work")
mapfile -t files < <(bash hdl/sources.sh)
ghdl -a "${opts[@]}" "${files[@]}" vectors/rom_vectors.vhd hdl/gen/synth_top.vhd
ghdl --synth "${opts[@]}" --out=verilog synth_top >"$work/ghdl.v" 2>"$out/ghdl_synth.log"
# GHDL 2.0's Verilog writer drops the default of a case over an enumeration that the VHDL
# covers fully (the controller's states), so Yosys would infer a latch for values the
# state register never holds: each case without a default gets one, to x.
awk '/^ *case \(/ { lhs = ""; dflt = 0 }
    /^ *default:/ { dflt = 1 }
    /^ *[0-9]+.b[01x]+: / && lhs == "" { lhs = $2 }
    /^ *endcase/ && !dflt && lhs != "" { print "      default: " lhs " <= \047bx;" }
    { print }' "$work/ghdl.v" >"$out/synth_top.v"
if [ "${MAP:-0}" = 1 ]; then
    # synth_intel's steps, its coarse step without the SAT-based resource sharing (which
    # ran on the flattened unit for minutes without finishing). Mapping to Cyclone IV
    # cells (LUT4, flip-flops; Yosys 0.23 maps no multipliers to DSP blocks there) did not
    # finish in 16 minutes on 2 shared cores either.
    intel="synth_intel -family cycloneiv -top synth_top"
    yosys -q -l "$out/yosys.log" -p "read_verilog $out/synth_top.v; $intel -run :coarse;
        synth -run coarse -noshare; $intel -run map_bram:; tee -o $out/stat.txt stat"
else
    # The flattened netlist before optimisation and mapping: flip-flops and multipliers
    # by width (about 20 s).
    yosys -q -l "$out/yosys.log" -p "read_verilog $out/synth_top.v; hierarchy -top synth_top;
        proc; flatten; opt_clean; tee -o $out/stat.txt stat -width"
fi
cat "$out/stat.txt"
awk '$1 ~ /^\$[a-z]*dff[a-z]*_[0-9]+$/ { split($1, w, "_"); bits += w[2] * $2 }
    $1 ~ /^\$mul_/ { mul += $2 }
    END { if (bits) printf "synth.sh: %d flip-flop bits, %d multipliers\n", bits, mul }' "$out/stat.txt"
