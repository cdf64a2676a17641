# Golden-image tests: the lecture's scenes rendered headless and compared with the PNGs here.
# README.md says how to look at failures and how to regenerate the goldens.
# gltf_golden_test.cpp adds glTF content: scenes built in code and a file from the import tests'
# GltfBuilder (tests/gltf), with the PBR test scenes of tests/render.
add_executable(golden_tests golden_test.cpp gltf_golden_test.cpp
               ${PROJECT_SOURCE_DIR}/tests/render/lsan_suppressions.cpp)
target_link_libraries(golden_tests PRIVATE sg::render sg::platform_osmesa sg_gltf_test_support
                      GTest::gtest GTest::gtest_main sg_build_flags)
target_include_directories(golden_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # "render/..."
target_compile_definitions(golden_tests PRIVATE
    SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SG_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SG_GOLDEN_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_output")
# Each case is its own ctest test (and process) by default, so `ctest -j2` spreads them over both
# cores.
sg_gtest(golden_tests LABEL golden PREFIX golden.)
