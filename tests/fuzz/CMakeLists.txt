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

# The regression runner itself: a missing corpus, a device, or a folder without inputs is an
# error (exit 1), not "0 inputs handled" or an empty input (tests/sg's checker).
set(SG_FUZZ_EMPTY ${CMAKE_CURRENT_BINARY_DIR}/empty_corpus)
set(SG_FUZZ_README_ONLY ${CMAKE_CURRENT_BINARY_DIR}/readme_only_corpus)
file(MAKE_DIRECTORY ${SG_FUZZ_EMPTY} ${SG_FUZZ_README_ONLY})
file(WRITE ${SG_FUZZ_README_ONLY}/README.md "Not an input.\n")
function(sg_fuzz_runner_test name status pattern)
    string(JOIN "|" args ${ARGN})
    add_test(NAME fuzz.runner.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:png_fuzz_regressions>
                     "-DARGS=${args}" -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${PROJECT_SOURCE_DIR}/tests/sg/expect_exit.cmake)
    set_tests_properties(fuzz.runner.${name} PROPERTIES LABELS unit)
endfunction()
# (The checker matches stdout, then stderr: the count comes first.)
set(png_corpus ${CMAKE_CURRENT_SOURCE_DIR}/png_corpus)
sg_fuzz_runner_test(corpus 0 "^[1-9][0-9]* inputs handled\n$" ${png_corpus})
sg_fuzz_runner_test(no_arguments 1
                    "^0 inputs handled\nusage: [^\n]*png_fuzz_regressions FILE_OR_FOLDER...\n$")
sg_fuzz_runner_test(missing_path 1 "^0 inputs handled\n'${png_corpus}/nope': no such file or folder\n$"
                    ${png_corpus}/nope)
sg_fuzz_runner_test(missing_after_good 1
                    "^[1-9][0-9]* inputs handled\n'${png_corpus}/nope': no such file or folder\n$"
                    ${png_corpus} ${png_corpus}/nope)
sg_fuzz_runner_test(device 1 "^0 inputs handled\n'/dev/null': not a regular file or folder\n$"
                    /dev/null)
sg_fuzz_runner_test(empty_folder 1 "^0 inputs handled\n'${SG_FUZZ_EMPTY}': a folder without inputs\n$"
                    ${SG_FUZZ_EMPTY})
sg_fuzz_runner_test(readme_only 1
                    "^0 inputs handled\n'${SG_FUZZ_README_ONLY}': a folder without inputs\n$"
                    ${SG_FUZZ_README_ONLY})
