# The engine. Public headers live in include/sg/<area>/, sources in src/<area>/.
#   sg::engine          core, math, scene (and behaviours, io as they arrive): no OpenGL.
#   sg::render          the OpenGL 3.3 core renderer; it links no GL library and takes its
#                       functions from the current context through a loader, so one renderer
#                       serves every back end.
#   sg::platform_osmesa headless back end (libOSMesa).
# libGL and libOSMesa both export the gl* symbols, which is why they stay in separate targets.

function(sg_engine_sources out)
    set(files "")
    foreach(area ${ARGN})
        file(GLOB_RECURSE area_files CONFIGURE_DEPENDS
            ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.hpp
            ${CMAKE_CURRENT_SOURCE_DIR}/include/sg/${area}/*.hpp)
        list(APPEND files ${area_files})
    endforeach()
    set(${out} ${files} PARENT_SCOPE)
endfunction()

function(sg_engine_library target export_name)
    add_library(${target} ${ARGN})
    add_library(sg::${export_name} ALIAS ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} OUTPUT_NAME sg${export_name})
    target_include_directories(${target}
        PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:sg_build_flags>)
    install(TARGETS ${target} EXPORT SceneGraphTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

sg_engine_sources(SG_ENGINE_FILES core math geometry scene behaviours io)
sg_engine_library(sg_engine engine ${SG_ENGINE_FILES})
target_link_libraries(sg_engine PUBLIC glm::glm Threads::Threads)
# Scene files are JSON; no public header includes it, so installed users need no nlohmann-json.
target_link_libraries(sg_engine PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# sg/io/image.hpp reads and writes PNG with stb_image; Debian's libstb has the implementations.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Installed, the static library needs -lstb at the consumer's link; naming the library there
# (instead of the pkg-config target) spares SceneGraphConfig.cmake a pkg-config dependency.
target_link_libraries(sg_engine PRIVATE $<BUILD_INTERFACE:PkgConfig::STB> $<INSTALL_INTERFACE:stb>)
# glTF import parses with Debian's tinygltf (a shared library built with its own nlohmann-json and
# stb_image; never define TINYGLTF_IMPLEMENTATION here). Named like stb for installed users.
pkg_check_modules(TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)
target_link_libraries(sg_engine PRIVATE $<BUILD_INTERFACE:PkgConfig::TINYGLTF> $<INSTALL_INTERFACE:tinygltf>)

sg_engine_sources(SG_RENDER_FILES render)
if(SG_RENDER_FILES)
    sg_engine_library(sg_render render ${SG_RENDER_FILES})
    target_link_libraries(sg_render PUBLIC sg_engine)
    # The GLSL in shaders/ is compiled into the library (render/shader_sources.hpp).
    include(${CMAKE_CURRENT_SOURCE_DIR}/src/render/embed_shaders.cmake)
    sg_embed_shaders(sg_render ${PROJECT_SOURCE_DIR}/shaders)
endif()

sg_engine_sources(SG_OSMESA_FILES platform/osmesa)
if(SG_OSMESA_FILES)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
    sg_engine_library(sg_platform_osmesa platform_osmesa ${SG_OSMESA_FILES})
    target_link_libraries(sg_platform_osmesa PUBLIC sg_render
        PRIVATE $<BUILD_INTERFACE:PkgConfig::OSMESA> $<INSTALL_INTERFACE:OSMesa>)  # as for stb
endif()
