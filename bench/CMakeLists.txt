# Benchmarks: their own targets and the ctest label 'benchmark', outside the default test run.
# Run them with: ctest --preset benchmark  (or build/release/bench/transform_bench directly)

# transform_bench: world-matrix updates of 1k / 100k / 1M-node trees (docs/performance.md).
add_executable(transform_bench transform_bench.cpp)
target_link_libraries(transform_bench PRIVATE sg::engine benchmark::benchmark sg_build_flags)
add_test(NAME transform_bench COMMAND transform_bench --benchmark_min_time=0.2)
set_tests_properties(transform_bench PROPERTIES LABELS benchmark)

# render_bench: `sg render` end to end, and the renderer against a single-draw floor on the same
# back end (docs/performance.md, "Rendering"). The floor reuses the renderer's private GL helpers
# (render/...) so that its target and buffers are the renderer's own.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE sg::render sg::platform_osmesa benchmark::benchmark
                      sg_build_flags)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(render_bench PRIVATE SG_TOOL="$<TARGET_FILE:sg>"
                           SG_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(render_bench sg)
add_test(NAME render_bench COMMAND render_bench --benchmark_min_time=1)
set_tests_properties(render_bench PROPERTIES LABELS benchmark)

# gltf_import_bench: our glTF import of a generated 1,000,000-triangle .glb against tinygltf's
# bare parse of it, same run (docs/performance.md, "glTF import"). tinygltf is Debian's shared
# library, as the engine uses it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SG_BENCH_TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)
add_executable(gltf_import_bench gltf_import_bench.cpp)
target_link_libraries(gltf_import_bench PRIVATE sg::engine sg::render sg::platform_osmesa
                      PkgConfig::SG_BENCH_TINYGLTF benchmark::benchmark sg_build_flags)
target_include_directories(gltf_import_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
add_test(NAME gltf_import_bench COMMAND gltf_import_bench --benchmark_min_time=1)
set_tests_properties(gltf_import_bench PROPERTIES LABELS benchmark)
