#!/usr/bin/env bash
# The package installed by `cmake --install` works from its prefix alone: install this build into a
# fresh prefix, import sightline from the prefix's site directory (the build tree off the path),
# check that its extension finds the installed libsightline (RPATH), and render a frame.
# Usage: installed_package_test.sh BUILD_DIR PYTHON SITE_DIR_IN_PREFIX SCENE
set -euo pipefail
build=$1 python=$2 site=$3 scene=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/sightline_python_package.XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/$site/sightline/py.typed"
test -f "$work/prefix/$site/sightline/__init__.pyi"
cd "$work"  # nothing importable from the current directory
env -u PYTHONPATH PYTHONPATH="$work/prefix/$site" PYTHONDONTWRITEBYTECODE=1 "$python" - "$work/prefix" "$scene" <<'PY'
import pathlib, sys
import sightline
prefix, scene = pathlib.Path(sys.argv[1]).resolve(), sys.argv[2]
module = pathlib.Path(sightline._sightline.__file__).resolve()
assert prefix in module.parents, f"imported {module}, not the installed package"
# The extension loaded the installed shared library, not the build tree's.
libraries = [line.split()[-1] for line in open("/proc/self/maps") if "libsightline.so" in line]
assert libraries and all(pathlib.Path(l).resolve().is_relative_to(prefix) for l in libraries), libraries
s = sightline.Scene.load(scene)
frame = sightline.Renderer(s).render(s.cameras["main"])
assert (frame.id != sightline.NO_HIT).sum() > 0
print("sightline", sightline.__version__, "from", module.parent)
PY
