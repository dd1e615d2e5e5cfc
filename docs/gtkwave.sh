#!/usr/bin/env bash
# Makes docs/gtkwave.png: GTKWave, under a virtual X server, showing the waveform of thesis
# region 1 (5.2.1) with the signals and zoom of docs/gtkwave.tcl.
# Needs: gtkwave, Xvfb, ImageMagick (Debian: apt-get install gtkwave xvfb imagemagick).
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
cargo run --release --quiet -- trace --region 1 --vcd "$work/region1.vcd"
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
gtk=
cleanup() {
    [ -n "$gtk" ] && kill "$gtk" 2>/dev/null || true
    kill "$xvfb" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
sleep 2
# From the work directory, so that the window title shows the file name only.
(cd "$work" && DISPLAY=$display exec gtkwave --rcvar 'hide_sst on' \
    --rcvar 'initial_window_x 1280' --rcvar 'initial_window_y 800' \
    -S "$OLDPWD/docs/gtkwave.tcl" region1.vcd >gtkwave.log 2>&1) &
gtk=$!
# GTKWave draws after the script has run; give it time.
sleep 8
DISPLAY=$display import -window root "$work/screen.png"
# The wave window covers the screen from the top; drop the empty bottom rows.
convert "$work/screen.png" -crop 1280x420+0+0 +repage docs/gtkwave.png
echo "wrote docs/gtkwave.png"
