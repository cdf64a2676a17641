# Installs the build tree into a scratch prefix, checks what landed there, then configures,
# builds and runs tests/install/consumer against it with find_package(SceneGraph).
# Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCONFIG=...
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${CONFIG})

foreach(expected
        bin/sg
        bin/sgview
        include/sg/core/error.hpp
        include/sg/math/euler.hpp
        include/sg/scene/transform.hpp
        share/scenegraph/assets/demo/rotations.jsonl)
    if(NOT EXISTS ${prefix}/${expected})
        message(FATAL_ERROR "cmake --install did not install ${expected}")
    endif()
endforeach()
file(GLOB config_files ${prefix}/lib*/cmake/SceneGraph/SceneGraphConfig.cmake)
if(NOT config_files)
    message(FATAL_ERROR "cmake --install did not install SceneGraphConfig.cmake")
endif()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/consumer)
# Ry(90) takes the wheel's (-1, -0.5, -1) to (-1, -0.5, 1); the car adds (0, 0, 5).
if(NOT last_output MATCHES "Wheel1 at \\(-1, -0.5, 6\\)")
    message(FATAL_ERROR "consumer printed the wrong world position:\n${last_output}")
endif()
