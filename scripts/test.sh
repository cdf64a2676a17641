#!/usr/bin/env bash
# Builds and runs every test, as CI does: first an optimized GCC build with warnings as errors,
# then a clang build of the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, whose
# test run also fuzzes the glTF loader for a minute, and PNG reading, scene files and
# `sg rotation` requests for half a minute each (libFuzzer).
# Benchmarks carry their own ctest label and stay out of this run; the long fuzzing run is
# documented in docs/gltf.md.
set -euo pipefail
cd "$(dirname "$0")/.."
# install-deps.sh installs Xvfb: a viewer test that finds none fails instead of skipping
# (tests/viewer/run_viewer_test.sh), so that CI cannot pass with the windowed tests unrun.
export SG_REQUIRE_XVFB=1

./scripts/install-deps.sh

echo "== build and test: GCC, warnings are errors (build/ci)"
cmake --preset ci
cmake --build --preset ci
ctest --preset ci

echo "== build and test: clang, AddressSanitizer + UndefinedBehaviorSanitizer, fuzzers (build/asan)"
cmake --preset asan
cmake --build --preset asan
ctest --preset asan
