#!/usr/bin/env bash
# Views per second of `sightline survey` on one machine: one process with 1 and 2 worker threads,
# and mpirun with 1 and 2 processes, on a ~100k-triangle shared mesh at 640x480. Each setting runs
# REPEAT times, interleaved (the machine is shared: the best run is the least disturbed one); every
# run's wall time, CPU time, views/s, MPI bytes and the load average go to survey_bench.md, and
# the faces files of every run are compared byte for byte.
#
#   bash bench/survey_bench.sh [MESH] [VIEWS]      (defaults: ../shared/meshes/objects/nefertiti.ply 10000)
#   SIGHTLINE_BIN=build/app/sightline OUT=out/bench/survey REPEAT=2 bash bench/survey_bench.sh
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${SIGHTLINE_BIN:-$ROOT/build/app/sightline}
MESH=${1:-$ROOT/../shared/meshes/objects/nefertiti.ply}
VIEWS=${2:-10000}
OUT=${OUT:-$ROOT/out/bench/survey}
REPEAT=${REPEAT:-2}
MPIRUN=(mpirun --oversubscribe --mca btl self,tcp --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
SURVEY=(survey "$MESH" --out)
ARGS=(--views "$VIEWS" --width 640 --height 480)

mkdir -p "$OUT"
table=$OUT/survey_bench.md
{
  echo "# sightline survey: $VIEWS views of $(basename "$MESH") at 640x480"
  echo
  echo "$(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); $(date -u +%Y-%m-%dT%H:%MZ)"
  echo
  echo "| setting | run | wall s (command) | views s | views/s | CPU s | CPU ms / view | bytes / view (MPI) | load before / after |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---|"
} >"$table"

run() {  # run NAME REP CMD...
  local name=$1 rep=$2; shift 2
  local dir=$OUT/$name
  rm -rf "$dir"
  local before after
  before=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f "%e %U %S" -o "$OUT/time.txt" "$@" >"$OUT/$name.log" 2>&1 </dev/null
  after=$(cut -d' ' -f1 /proc/loadavg)
  read -r wall user sys <"$OUT/time.txt"
  local views_s rate bytes
  views_s=$(grep -o 'wall time of the views: [0-9.]* s' "$dir/report.md" | grep -o '[0-9.]*' | head -1)
  rate=$(grep -o '[0-9.]* views/s' "$dir/report.md" | head -1 | cut -d' ' -f1)
  bytes=$(grep -o '([0-9]* per view run' "$dir/report.md" | grep -o '[0-9]*' || echo "-")
  local cpu
  cpu=$(echo "$user + $sys" | bc)
  echo "| $name | $rep | $wall | $views_s | $rate | $cpu | $(echo "scale=2; 1000 * $cpu / $VIEWS" | bc) | ${bytes:--} | $before / $after |" >>"$table"
  cmp "$dir/faces" "$OUT/reference_faces" 2>/dev/null || { [ -f "$OUT/reference_faces" ] && echo "faces of $name differ" >>"$table"; cp "$dir/faces" "$OUT/reference_faces"; }
  echo "$name run $rep: $rate views/s" >&2
}

rm -f "$OUT/reference_faces"
for rep in $(seq "$REPEAT"); do
  run "1-process-1-thread" "$rep" "$BIN" "${SURVEY[@]}" "$OUT/1-process-1-thread" "${ARGS[@]}" --threads 1
  run "1-process-2-threads" "$rep" "$BIN" "${SURVEY[@]}" "$OUT/1-process-2-threads" "${ARGS[@]}" --threads 2
  run "mpirun-np-1" "$rep" "${MPIRUN[@]}" --bind-to none -np 1 "$BIN" "${SURVEY[@]}" "$OUT/mpirun-np-1" "${ARGS[@]}" --threads 1
  run "mpirun-np-2" "$rep" "${MPIRUN[@]}" -np 2 "$BIN" "${SURVEY[@]}" "$OUT/mpirun-np-2" "${ARGS[@]}"
done
echo >>"$table"
echo "Every run's faces file is byte-identical to the first's unless a line above says otherwise." >>"$table"
cat "$table"
