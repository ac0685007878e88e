#!/usr/bin/env bash
# libsightline.so exports the public API and nothing else: every defined dynamic symbol must be a
# sightline:: name outside the internal namespaces (public classes are UpperCamel, public
# functions sightline::snake_case(...)), the type info or vtable of a public class, or one of the
# linker's own symbols. Usage: exported_symbols_test.sh LIBRARY
set -euo pipefail
library=$1
symbols=$(nm -DC --defined-only "$library" | cut -d' ' -f3-)
count=$(wc -l <<<"$symbols")
public='^(sightline::[A-Z][A-Za-z0-9_]*(::| |\(|$)|sightline::[a-z_][a-z0-9_]*\(|(typeinfo|typeinfo name|vtable) for sightline::[A-Z])'
linker='^(_init|_fini|_edata|_end|__bss_start)$'
outside=$(grep -Ev "$public" <<<"$symbols" | grep -Ev "$linker" || true)
echo "$library: $count exported symbols"
if [ -n "$outside" ]; then
  echo "exported but not public API ($(wc -l <<<"$outside")):"
  head -n 50 <<<"$outside"
  exit 1
fi
# The API is there: a program can link against it.
for name in 'sightline::version()' 'sightline::load_scene(' 'sightline::Renderer::render(' \
            'sightline::Error::Error(sightline::ErrorKind' 'typeinfo for sightline::Error'; do
  grep -qF "$name" <<<"$symbols" || { echo "missing export: $name"; exit 1; }
done
