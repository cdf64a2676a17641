cmake_minimum_required(VERSION 3.25)
project(SceneGraph VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Scene-graph engine for learning, teaching and testing 3D transforms")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SG_WERROR "Treat compiler warnings as errors" OFF)
option(SG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SG_BUILD_TESTS "Build the unit tests" ON)
option(SG_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only; ctest -L fuzz)" OFF)
option(SG_TEST_EACH_CASE "Register each GoogleTest case as its own ctest test (OFF: each executable)" ON)
option(SG_UNITY_TESTS "Compile test sources eight to a unit (faster from scratch, slower to edit)" OFF)
option(SG_BUILD_BENCHMARKS "Build the benchmarks (label 'benchmark', not in the default run)" ON)
set(SG_TEST_CXX_FLAGS "" CACHE STRING
    "Compiler flags for the tests in place of the build type's (empty: the build type's)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings and sanitizers apply to our own targets only, through this interface target.
add_library(sg_build_flags INTERFACE)
target_compile_options(sg_build_flags INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict misfires on "text" + std::string&& once -O3 inlines it ("accessing
# 9223372036854775810 or more bytes ... may overlap": GCC bug 105329, fixed in 13): 27 such false
# warnings in a Release build of ours. Off for GCC 12 only, so newer compilers still check.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(sg_build_flags INTERFACE -Wno-restrict)
endif()
if(SG_WERROR)
    target_compile_options(sg_build_flags INTERFACE -Werror)
endif()
if(SG_SANITIZE)
    target_compile_options(sg_build_flags INTERFACE
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(sg_build_flags INTERFACE -fsanitize=address,undefined)
endif()
# Fuzzing: coverage instrumentation for everything of ours, so libFuzzer sees into the engine.
if(SG_BUILD_FUZZERS)
    target_compile_options(sg_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
    target_link_options(sg_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
endif()

include(GNUInstallDirs)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

if(SG_BUILD_TESTS)
    enable_testing()  # before apps/, whose examples register tests too
    find_package(GTest REQUIRED)
endif()

add_subdirectory(engine)
add_subdirectory(apps)

if(SG_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(SG_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()

# Install: library, headers, CMake package, tools, shaders and assets.
include(CMakePackageConfigHelpers)
install(DIRECTORY engine/include/sg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/scenegraph/shaders)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/scenegraph/assets)
install(EXPORT SceneGraphTargets NAMESPACE sg:: FILE SceneGraphTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SceneGraph)
configure_package_config_file(cmake/SceneGraphConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/SceneGraphConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SceneGraph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SceneGraphConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SceneGraphConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/SceneGraphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SceneGraph)
