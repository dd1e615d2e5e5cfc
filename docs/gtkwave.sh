#!/usr/bin/env bash
# Makes docs/gtkwave.png: thesis region 1 (5.2.1) in GTKWave twice, the model's VCD
# (`normal-rtl trace`) above GHDL's VCD of the generated VHDL (hdl/gen/,
# hdl/tb_normal_estimation.vhd), with the same signals and zoom (docs/gtkwave.tcl) and
# STATE named through hdl/gen/ne1_states.txt; each window under its own virtual X server.
# Needs: GHDL, gtkwave, Xvfb, ImageMagick (Debian: apt-get install ghdl gtkwave xvfb
# imagemagick). Run from anywhere: bash docs/gtkwave.sh
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
work=$(mktemp -d)
pids=()
cleanup() {
    for p in "${pids[@]}"; do
        kill "$p" 2>/dev/null || true
    done
    rm -rf "$work"
}
trap cleanup EXIT

cargo run --release --quiet -- trace --region 1 --vcd "$work/model_region1.vcd"
# Region 1 is the bench's first vector (vectors/index.txt).
mapfile -t files < <(bash hdl/sources.sh)
ghdl -a --std=08 --workdir="$work" "${files[@]}" vectors/rom_vectors.vhd \
    hdl/tb_pkg.vhd hdl/tb_normal_estimation.vhd
ghdl -e --std=08 --workdir="$work" -o "$work/tb" tb_normal_estimation
"$work/tb" -gFIRST=0 -gLAST=0 --vcd="$work/ghdl_region1.vcd" >"$work/ghdl.log"
# Both windows get the same signal pane width, so that their time axes line up.
printf '[signals_width] 215\n' >"$work/width.gtkw"

# Shows one dump in GTKWave and captures the window: its title bar (naming the file) and
# its signals, without the toolbar.
shot() {
    local vcd=$1 png=$2
    local display=:$((90 + RANDOM % 100))
    Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
    pids+=($!)
    sleep 2
    # From the work directory, so that the window title shows the file name only.
    (cd "$work" && DISPLAY=$display exec gtkwave --rcvar 'hide_sst on' \
        --rcvar 'initial_window_x 1280' --rcvar 'initial_window_y 800' \
        --rcvar 'hier_max_level 1' -S "$root/docs/gtkwave.tcl" "$vcd" width.gtkw \
        >"$vcd.log" 2>&1) &
    pids+=($!)
    # GTKWave draws after the script has run; give it time.
    sleep 8
    DISPLAY=$display import -window root "$work/screen.png"
    convert "$work/screen.png" \( -clone 0 -crop 1280x50+0+0 \) \
        \( -clone 0 -crop 1280x185+0+100 \) -delete 0 -append +repage "$png"
}
shot model_region1.vcd "$work/model.png"
shot ghdl_region1.vcd "$work/ghdl.png"
convert "$work/model.png" "$work/ghdl.png" -append -colors 64 docs/gtkwave.png
echo "wrote docs/gtkwave.png ($(wc -c <docs/gtkwave.png) bytes)"
