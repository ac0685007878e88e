# Shared by .ci/demo, .ci/test and .ci/run: install what is missing, configure once, build.
# Idempotent and quiet when there is nothing to do; a failing step prints its log.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${SIGHTLINE_BUILD_DIR:-$ROOT/build}
LOG_DIR=$BUILD_DIR/logs

# Debian 12 packages the build, tests, benchmarks and reports need (gnuplot-nox: the reports' plots).
PACKAGES=(cmake ninja-build g++ pkg-config ccache
  libcgal-dev libembree-dev libopenmesh-dev libglm-dev libopenimageio-dev libopenexr-dev libtbb-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libgmp-dev
  libosmesa6-dev clang libclang-rt-14-dev libfftw3-dev libtinygltf-dev gltfpack
  gnuplot-nox pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
  libopenmpi-dev openmpi-bin
  python3-dask python3-distributed  # examples/python/dask_survey.py and its test
  python3-opencv colmap)  # test oracles only: OpenCV's projection, COLMAP's model_converter

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
    echo "sightline: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; fi
}

install_missing_packages() {
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "sightline: installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get update -qq </dev/null >/dev/null
  as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" </dev/null >/dev/null
}

run_logged() {  # run_logged NAME CMD...: quiet unless it fails
  local log=$LOG_DIR/$1.log; shift
  mkdir -p "$LOG_DIR"
  if ! "$@" >"$log" 2>&1; then
    echo "sightline: '$*' failed; its output:" >&2
    tail -n 80 "$log" >&2
    exit 1
  fi
}

ccache_launcher() {  # prints the CMake flag that uses ccache, when it is installed
  if command -v ccache >/dev/null; then echo "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"; fi
}
# Paths under the checkout are hashed relative to it, so a fresh clone elsewhere reuses the cache.
export CCACHE_BASEDIR=$ROOT CCACHE_NOHASHDIR=1

configure_and_build() {
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    # Debian's Python, the one the python3-* packages above install into (python/ and tests/python).
    run_logged configure cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release $(ccache_launcher) \
      -DPython3_EXECUTABLE=/usr/bin/python3
  fi
  # Leave a core free for the rest of the machine only if there are many; builds use all of them.
  run_logged build cmake --build "$BUILD_DIR" --parallel "$(nproc)"
}
