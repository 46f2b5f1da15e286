#!/usr/bin/env bash
# Installs the default build into a temporary prefix, builds every project under examples/
# against that prefix alone (find_package(twinlight CONFIG)), and runs each one.
set -euo pipefail
cd "$(dirname "$0")/../.."
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build/default --prefix "$prefix" >/dev/null
for dir in examples/*/; do
  name=$(basename "$dir")
  build="$prefix/build/$name"
  cmake -S "$dir" -B "$build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j 2 >/dev/null
  case "$name" in
    render_png)
      for backend in modern legacy; do
        out="$prefix/$name-$backend.png"
        "$build/render_png" "$out" "$backend"
        test -s "$out" || { echo "examples: $name wrote no $out"; exit 1; }
      done ;;
    *) "$build/$name" ;;
  esac
  echo "examples: $name built against the installed package and ran"
done
