# The install test: `cmake --install`, then a separate project finds and links the engine.
# Skipped in sanitizer builds, whose installed library would need the sanitizer runtimes.
if(NOT SG_SANITIZE)
    add_test(NAME install.find_package
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DCONFIG=$<CONFIG>
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
    set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 300)
endif()
add_test(NAME install.readme_example
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example_test.cmake)
set_tests_properties(install.readme_example PROPERTIES LABELS unit)
add_test(NAME install.doc_excerpts.scenes_in_code
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DDOC=docs/scenes-in-code.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_excerpts_test.cmake)
set_tests_properties(install.doc_excerpts.scenes_in_code PROPERTIES LABELS unit)
# Every docs C++ block that shows its #include lines compiles with just those (syntax only).
set(SG_SNIPPET_INCLUDES
    "${CMAKE_SOURCE_DIR}/engine/include;$<TARGET_PROPERTY:glm::glm,INTERFACE_INCLUDE_DIRECTORIES>")
add_test(NAME install.doc_snippets_compile
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
                 "-DINCLUDES=${SG_SNIPPET_INCLUDES}"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/doc_snippets
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_snippets_test.cmake)
set_tests_properties(install.doc_snippets_compile PROPERTIES LABELS unit)
