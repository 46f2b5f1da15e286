#!/usr/bin/env bash
# The whole test suite, from nothing: packages, the default build and its tests (core, both
# backends on llvmpipe through EGL and OSMesa, shaders, CLI), the installed package and the
# examples built against it, core's tests under ASan+UBSan, then the fuzzers briefly.
set -euo pipefail
cd "$(dirname "$0")"
bash setup.sh
cmake --preset default >/dev/null
cmake --build --preset default
ctest --preset default
# The installed package: every project under examples/ builds against it alone, and runs.
bash tests/install/run_examples.sh
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan
# The fuzzers, briefly (clang 14 + libFuzzer, ASan + UBSan): a crash or hang fails the run.
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
bash tests/fuzz/run.sh gltf -max_total_time=20
bash tests/fuzz/run.sh scene_file -max_total_time=20
