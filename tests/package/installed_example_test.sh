#!/usr/bin/env bash
# The installed package works for a program outside the tree: install this build into a fresh
# prefix, build examples/ against it with find_package(sightline) alone, run the example, and
# check what it prints. Usage: installed_example_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/sightline_package.XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
# Only the installed package may be found: no path into the source or build tree.
cmake -S "$source/examples" -B "$work/example" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/example" >"$work/build.log"
out=$("$work/example/two_methods")
echo "$out"
grep -q '^zbuffer .* 0 error pixels$' <<<"$out"
grep -q '^bsp .* 0 error pixels$' <<<"$out"
# Errors by kind (a stale BSP file, a budget refusal, a bad camera), handled as a program would.
kinds=$("$work/example/error_kinds")
echo "$kinds"
grep -q ' 0 wrong kinds$' <<<"$kinds"
# The installed command runs from its prefix too.
"$work/prefix/bin/sightline" --version | grep -q '^sightline [0-9]'
