#!/usr/bin/env bash
# Side-by-side timing of normal-rtl, PCL and Open3D on the real 640 x 480 frame, and of
# normal-rtl on a 4x larger synthetic frame (the real one tiled 2 x 2), with peak memory
# from /usr/bin/time -v. A measurement for people, not a test: CI does not run it.
#
#   scripts/compare.sh [FRAME.pcd]
#
# Needs: a release build (cargo build --release), /usr/bin/time (Debian `time`),
# optionally pcl_normal_estimation (Debian `pcl-tools`) and python3 with open3d and numpy.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
frame=${1:-$root/data/capture0001.pcd}
bin=$root/target/release/normal-rtl
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

[ -x "$bin" ] || { echo "build first: cargo build --release" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (apt-get install time)" >&2; exit 1; }

# Runs a command under /usr/bin/time -v; prints wall seconds and peak RSS in MiB.
measure() {
    local name=$1
    shift
    if /usr/bin/time -v -o "$out/time.txt" "$@" >"$out/stdout.txt" 2>"$out/stderr.txt"; then
        local wall rss
        wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$out/time.txt")
        rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.0f", $2 / 1024}' "$out/time.txt")
        printf '%-52s %12s %8s MiB\n' "$name" "$wall" "$rss"
    else
        printf '%-52s failed: %s\n' "$name" "$(tail -1 "$out/stderr.txt")"
    fi
}

points=$(awk '/^POINTS/ {print $2; exit}' "$frame")
echo "frame: $frame ($points points); $(nproc) cores"
printf '%-52s %12s %8s\n' "what" "wall (m:ss)" "peak"

for t in 1 2; do
    measure "normal-rtl untimed, $t thread(s)" \
        "$bin" cloud "$frame" --out "$out/rtl.pcd" --model untimed --threads "$t"
    echo "    $(grep '^wall time' "$out/stdout.txt") (normals and f64 reference)"
    measure "normal-rtl untimed --no-reference, $t thread(s)" \
        "$bin" cloud "$frame" --out "$out/rtl.pcd" --model untimed --threads "$t" --no-reference
    echo "    $(grep '^wall time' "$out/stdout.txt") (normals alone)"
done
measure "normal-rtl cycle-accurate, 2 threads" \
    "$bin" cloud "$frame" --out "$out/rtl_cycle.pcd" --model cycle --threads 2

if command -v pcl_normal_estimation >/dev/null; then
    # An organized input makes the tool use IntegralImageNormalEstimation, not k-NN PCA.
    measure "PCL pcl_normal_estimation -k 9" \
        pcl_normal_estimation "$frame" "$out/pcl.pcd" -k 9
    echo "    $(grep -o 'Computed normals in .*' "$out/stdout.txt" "$out/stderr.txt" | head -1)"
else
    echo "pcl_normal_estimation not installed (apt-get install pcl-tools)"
fi

if python3 -c 'import open3d, numpy' 2>/dev/null; then
    cat >"$out/o3d.py" <<'PY'
import sys, time
import open3d as o3d
t0 = time.perf_counter()
pc = o3d.io.read_point_cloud(sys.argv[1], remove_nan_points=True)
t1 = time.perf_counter()
pc.estimate_normals(search_param=o3d.geometry.KDTreeSearchParamKNN(knn=9))
t2 = time.perf_counter()
print(f"{len(pc.points)} points: read {t1 - t0:.3f} s, normals {t2 - t1:.3f} s")
PY
    for t in 1 2; do
        measure "Open3D estimate_normals knn=9, OMP_NUM_THREADS=$t" \
            env OMP_NUM_THREADS=$t python3 "$out/o3d.py" "$frame"
        echo "    $(cat "$out/stdout.txt")"
    done
else
    echo "open3d not importable (pip install open3d)"
fi

# The frame tiled 2 x 2 (x shifted by 10 m per tile column, y per tile row): 4x the points
# of the same kind, organized 1280 x 960.
if python3 -c 'import numpy' 2>/dev/null; then
    "$bin" cloud "$frame" --out "$out/frame.csv" --model untimed >/dev/null
    python3 - "$out/frame.csv" "$out/big.pcd" <<'PY'
import sys, numpy as np
rows = np.genfromtxt(sys.argv[1], delimiter=",", names=True, usecols=(0, 1, 2))
xyz = np.stack([rows[n] for n in rows.dtype.names[:3]], axis=1).astype(np.float32)
w, h = 640, 480
img = xyz.reshape(h, w, 3)
big = np.zeros((2 * h, 2 * w, 3), np.float32)
for r in range(2):
    for c in range(2):
        big[r * h:(r + 1) * h, c * w:(c + 1) * w] = img + np.float32([10 * c, 10 * r, 0])
with open(sys.argv[2], "wb") as f:
    f.write((f"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
             f"WIDTH {2 * w}\nHEIGHT {2 * h}\nVIEWPOINT 0 0 0 1 0 0 0\n"
             f"POINTS {4 * w * h}\nDATA binary\n").encode())
    f.write(big.astype("<f4").tobytes())
PY
    for t in 1 2; do
        measure "normal-rtl untimed, 4x frame, $t thread(s)" \
            "$bin" cloud "$out/big.pcd" --out "$out/big_out.pcd" --model untimed --threads "$t"
    done
fi
