#!/usr/bin/env bash
# Builds and runs every test, as CI does: first an optimized build with warnings as errors, then
# the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, then the glTF loader under
# libFuzzer for one minute and PNG reading for half a minute. Benchmarks carry their own ctest
# label and stay out of this run; the long fuzzing run is documented in docs/gltf.md.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh

echo "== build and test: warnings are errors (build/ci)"
cmake --preset ci
cmake --build --preset ci
ctest --preset ci

echo "== build and test: AddressSanitizer + UndefinedBehaviorSanitizer (build/asan)"
cmake --preset asan
cmake --build --preset asan
ctest --preset asan

echo "== fuzz: the glTF loader (one minute) and PNG reading (30 s) under libFuzzer (build/fuzz, clang)"
cmake --preset fuzz
cmake --build --preset fuzz
ctest --preset fuzz
