# The glTF fuzzer. gltf_fuzz_regressions (every compiler, in the normal run) feeds the seed corpus
# and every input that ever crashed (regressions/) through the harness. With SG_BUILD_FUZZERS
# (clang only) gltf_fuzz is the libFuzzer binary, and the ctest test `fuzz.gltf` (label fuzz, not
# in the default run: ctest -L fuzz) runs it for a minute. docs/gltf.md has the long-run command.
add_executable(gltf_fuzz_regressions gltf_fuzz.cpp regression_main.cpp)
target_link_libraries(gltf_fuzz_regressions PRIVATE sg::engine sg_build_flags)
add_test(NAME fuzz.gltf_regressions
         COMMAND gltf_fuzz_regressions ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                 ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz.gltf_regressions PROPERTIES LABELS unit)

if(SG_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SG_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++)")
    endif()
    add_executable(gltf_fuzz gltf_fuzz.cpp)
    target_compile_options(gltf_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(gltf_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(gltf_fuzz PRIVATE sg::engine sg_build_flags)
    set(SG_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/corpus)
    file(MAKE_DIRECTORY ${SG_FUZZ_WORK})
    add_test(NAME fuzz.gltf
             COMMAND gltf_fuzz ${SG_FUZZ_WORK} ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                     -dict=${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict -max_total_time=60
                     -max_len=65536 -timeout=10 -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/)
    set_tests_properties(fuzz.gltf PROPERTIES LABELS fuzz TIMEOUT 120)
endif()
