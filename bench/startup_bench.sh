#!/usr/bin/env bash
# Start-up and one-shot commands, whole process: `--version`, `info`, a one-shot
# 1920x1080 `render --aov` (OpenEXR only, so OpenImageIO is never loaded), the same with a PNG
# (which opens the OpenImageIO module), and the same render with the ray caster (the Embree peer:
# load, BVH build, one frame, the EXR), and beside the command's Z and id file the plain Embree
# program bench/peers/plain_embree_oneshot.cpp writing the same. "OpenImageIO preloaded" rows run the same command with
# Debian's libOpenImageIO preloaded, which is what every process paid before image I/O moved into
# a module opened on first use. Wall time median and peak resident memory over RUNS runs
# (hyperfine), in a Markdown table on stdout.
#
#   bash bench/startup_bench.sh [MESH]     (default: ../shared/meshes/objects/nefertiti.ply)
#   SIGHTLINE_BIN=build/app/sightline RUNS=20 bash bench/startup_bench.sh
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${SIGHTLINE_BIN:-$ROOT/build/app/sightline}
MESH=${1:-$ROOT/../shared/meshes/objects/nefertiti.ply}
RUNS=${RUNS:-20}
OIIO=$(ldconfig -p | awk '/libOpenImageIO\.so\./ {print $NF; exit}')
command -v hyperfine >/dev/null || { echo "startup_bench: needs hyperfine (apt-get install hyperfine)" >&2; exit 1; }
[ -f "$MESH" ] || { echo "startup_bench: no mesh at $MESH" >&2; exit 1; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# Peak resident memory of one run, in MB.
peak_mb() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -n1 | awk '{printf "%.0f", $1 / 1024}'; }

row() {  # row NAME CMD...
  local name=$1; shift
  hyperfine -N --style none --warmup 2 --runs "$RUNS" --export-json "$OUT/h.json" -- "$(printf '%q ' "$@")" >/dev/null 2>&1
  local ms
  ms=$(/usr/bin/python3 -c 'import json,statistics,sys; r=json.load(open(sys.argv[1]))["results"][0]; print(round(statistics.median(r["times"])*1000, 1))' "$OUT/h.json")
  echo "| $name | $ms ms | $(peak_mb "$@") MB |"
}

echo "$(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load $(cut -d' ' -f1-3 /proc/loadavg); mesh $(basename "$MESH")"
echo
echo "| command | median wall | peak RSS |"
echo "|---|---:|---:|"
RENDER=(render "$MESH" --width 1920 --height 1080)
row "sightline --version" "$BIN" --version
row "sightline --version, OpenImageIO preloaded" env LD_PRELOAD="$OIIO" "$BIN" --version
row "sightline info" "$BIN" info "$MESH"
row "render --aov f.exr (z-buffer)" "$BIN" "${RENDER[@]}" --aov "$OUT/f.exr"
row "render --aov f.exr, OpenImageIO preloaded" env LD_PRELOAD="$OIIO" "$BIN" "${RENDER[@]}" --aov "$OUT/f.exr"
row "render --out f.png (opens the OpenImageIO module)" "$BIN" "${RENDER[@]}" --out "$OUT/f.png"
row "render --method raycast --aov f.exr (Embree peer)" "$BIN" "${RENDER[@]}" --method raycast --aov "$OUT/f.exr"
PYDIR=${SIGHTLINE_PYTHON_DIR:-$ROOT/build/python}
PEER=${SIGHTLINE_ONESHOT_PEER:-$(dirname "$BIN")/../bench/plain_embree_oneshot}
if [ -d "$PYDIR/sightline" ] && [ -x "$PEER" ]; then
  # The automatic camera as a camera file, so that the plain Embree program sees the same view.
  PYTHONPATH="$PYDIR" /usr/bin/python3 -c '
import json, sys, sightline as sl
c = sl.Camera.framing(sl.Scene.load(sys.argv[1]), 1920, 1080)
json.dump({"eye": list(c.eye), "target": list(c.target), "up": list(c.up), "fov_y_deg": c.fov_y_deg,
           "width": c.width, "height": c.height, "near": c.near, "far": c.far}, open(sys.argv[2], "w"))' "$MESH" "$OUT/camera.json"
  row "render --camera c.json --aov f.exr --aov-channels Z,id" "$BIN" render "$MESH" --camera "$OUT/camera.json" --aov "$OUT/f.exr" --aov-channels Z,id
  row "plain Embree program: OpenMesh load, BVH, one frame, Z and id EXR" "$PEER" "$MESH" "$OUT/camera.json" "$OUT/p.exr"
fi
if [ -d "$PYDIR/sightline" ]; then
  row "python3 -c pass (the interpreter alone)" /usr/bin/python3 -c pass
  row "python3 -c 'import sightline'" env PYTHONPATH="$PYDIR" /usr/bin/python3 -c 'import sightline'
fi
