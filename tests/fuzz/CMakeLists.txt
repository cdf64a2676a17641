# The fuzzers, one harness each (<name>_fuzz.cpp). sg_fuzzer(name CORPUS dir... SECONDS s
# [REGRESSIONS dir] [LIBS library...] [FUZZ_ARGS ...]) makes <name>_fuzz_regressions (every compiler, label unit,
# in the normal run), which feeds the seed corpus and every input that ever crashed through the
# harness; with SG_BUILD_FUZZERS (clang only) it also makes <name>_fuzz, the libFuzzer binary,
# and the ctest test `fuzz.<name>` (label fuzz, not in the default run: ctest -L fuzz) runs it for
# s seconds from the corpus, with FUZZ_ARGS added. docs/gltf.md has the long-run command.
if(SG_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SG_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++)")
endif()

function(sg_fuzzer name)
    cmake_parse_arguments(ARG "" "SECONDS;REGRESSIONS" "CORPUS;LIBS;FUZZ_ARGS" ${ARGN})
    list(TRANSFORM ARG_CORPUS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE corpus)
    set(harness ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
    add_executable(${name}_fuzz_regressions ${harness} regression_main.cpp)
    target_link_libraries(${name}_fuzz_regressions PRIVATE sg::engine ${ARG_LIBS} sg_build_flags)
    target_include_directories(${name}_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
    set(inputs ${corpus})
    if(ARG_REGRESSIONS)
        list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_REGRESSIONS})
    endif()
    add_test(NAME fuzz.${name}_regressions COMMAND ${name}_fuzz_regressions ${inputs})
    set_tests_properties(fuzz.${name}_regressions PROPERTIES LABELS unit)
    if(NOT SG_BUILD_FUZZERS)
        return()
    endif()
    add_executable(${name}_fuzz ${harness})
    target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name}_fuzz PRIVATE sg::engine ${ARG_LIBS} sg_build_flags)
    target_include_directories(${name}_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz.${name}
             COMMAND ${name}_fuzz ${work} ${corpus}
                     -max_total_time=${ARG_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${ARG_FUZZ_ARGS})
    math(EXPR limit "${ARG_SECONDS} + 60")
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${limit})
endfunction()

# glTF import and validation, a minute.
sg_fuzzer(gltf CORPUS corpus REGRESSIONS regressions SECONDS 60
          FUZZ_ARGS -dict=${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict -max_len=65536)
# PNG reading (sg diff's input): a small format, so half a minute.
sg_fuzzer(png CORPUS png_corpus SECONDS 30 FUZZ_ARGS -max_len=4096)
# Scene files and input scripts (sg dump --input's pair), from the project's scenes and a few
# scenes with scripts.
sg_fuzzer(scene CORPUS ../../assets/scenes scene_corpus SECONDS 30
          FUZZ_ARGS -dict=${CMAKE_CURRENT_SOURCE_DIR}/scene.dict -max_len=16384)
# sg rotation's request lines (the tool's own tests' request files as seeds).
sg_fuzzer(rotation CORPUS ../sg/data SECONDS 30 LIBS sg_tool
          FUZZ_ARGS -dict=${CMAKE_CURRENT_SOURCE_DIR}/rotation.dict -max_len=4096)
