# glTF export (sg/io/gltf_export.hpp and `sg export`): the writer's output read back by hand,
# bakes, the round trip through the engine's importer, and the command line.
set(SG_EXPORT_SCENES ${PROJECT_SOURCE_DIR}/assets/scenes)
set(SG_EXPORT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_executable(gltf_export_tests gltf_writer_test.cpp gltf_writer_material_test.cpp
               gltf_writer_limits_test.cpp gltf_bake_test.cpp gltf_roundtrip_test.cpp)
target_link_libraries(gltf_export_tests PRIVATE sg::engine nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main sg_build_flags)
target_include_directories(gltf_export_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# gltf_writer_limits_test.cpp reaches the size limit through a private seam
# (io/gltf_export_document.hpp).
target_include_directories(gltf_export_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(gltf_export_tests PRIVATE SG_SCENES_DIR="${SG_EXPORT_SCENES}"
                           SG_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/scenes"
                           SG_EXPORT_TEST_DATA="${SG_EXPORT_DATA}")
sg_gtest(gltf_export_tests LABEL unit)

# `sg export` end to end: export, then `sg dump` of the export against `sg dump` of the original.
add_executable(sg_export_cli_tests export_cli_test.cpp)
target_link_libraries(sg_export_cli_tests PRIVATE glm::glm nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main sg_build_flags)
target_include_directories(sg_export_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(sg_export_cli_tests PRIVATE SG_TOOL="$<TARGET_FILE:sg>"
                           SG_SCENES_DIR="${SG_EXPORT_SCENES}" SG_EXPORT_TEST_DATA="${SG_EXPORT_DATA}"
                           SG_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/scenes"
                           SG_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli")
add_dependencies(sg_export_cli_tests sg)
sg_gtest(sg_export_cli_tests LABEL cli)

# Exit statuses (0 written, 1 failed, 2 usage) and messages, with tests/sg's checker.
set(SG_EXPORT_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${SG_EXPORT_OUT})
function(sg_export_test name status pattern)
    string(JOIN "|" args export ${ARGN})
    add_test(NAME cli.export.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg> "-DARGS=${args}"
                     -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${PROJECT_SOURCE_DIR}/tests/sg/expect_exit.cmake
             WORKING_DIRECTORY ${SG_EXPORT_OUT})
    set_tests_properties(cli.export.${name} PROPERTIES LABELS cli)
endfunction()

sg_export_test(help 0 "usage: sg export SCENE -o OUT.glb\\|OUT.gltf \\[--bake T0:T1" --help)
add_test(NAME cli.export.listed COMMAND sg help)
set_tests_properties(cli.export.listed PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
                     "export +write a scene as glTF 2.0")
sg_export_test(glb 0 "^sg export: wrote solar.glb \\(9 nodes, [0-9]+ bytes\\)"
               ${SG_EXPORT_SCENES}/simple_solar.json -o solar.glb)
sg_export_test(gltf_baked 0
               "^sg export: wrote baked/solar.gltf \\(9 nodes, 31 keys from 0 s to 1 s, 5 animated channels, [0-9]+ bytes\\)"
               ${SG_EXPORT_SCENES}/simple_solar.json --bake 0:1 --fps=30 -o baked/solar.gltf)
# One of each: the summary line's nouns in the singular ("1 nodes", "1 keys" before).
sg_export_test(one_node_one_key 0
               "^sg export: wrote one.gltf \\(1 node, 1 key from 0 s to 0 s, 0 animated channels, [0-9]+ bytes\\)"
               ${SG_EXPORT_DATA}/one_spinner.json --bake 0:0 -o one.gltf)
sg_export_test(one_channel 0
               "^sg export: wrote one_channel.gltf \\(1 node, 3 keys from 0 s to 1 s, 1 animated channel, [0-9]+ bytes\\)"
               ${SG_EXPORT_DATA}/one_spinner.json --bake 0:1 --fps 2 -o one_channel.gltf)
# Key times that %g printed alike ("from 1 s to 1 s"), in the shortest text that reads back.
sg_export_test(bake_time_digits 0
               "^sg export: wrote digits.gltf \\(1 node, 2 keys from 1 s to 1.0000001 s, [0-9]+ animated channels?, [0-9]+ bytes\\)"
               ${SG_EXPORT_DATA}/one_spinner.json --bake 1:1.0000001 -o digits.gltf)
# A morph-weights channel cannot be baked: the export says which one it leaves out.
sg_export_test(weights_not_baked 0
               "warning: bakeAnimation\\(\\): GltfAnimation on 'skinned_animated', clip 'animation0', channel 2: the morph weights of 'skinned_animated/Skinned' are not baked"
               ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/skinned_animated.gltf --bake 0:1 -o skinned.glb)
# Without --bake the motion is left out, and the export says so: a glTF file's clips, a scene
# file's behaviours.
sg_export_test(clips_left_out 0
               "^sg export: wrote noanim.gltf \\([0-9]+ nodes, [0-9]+ bytes\\)\nsg export: warning: 1 animation clip left out \\(glTF holds no behaviours: the scene is written as it loaded\\); use --bake T0:T1 to write the motion as an animation\n$"
               ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/skinned_animated.gltf -o noanim.gltf)
sg_export_test(behaviours_left_out 0
               "\nsg export: warning: 5 behaviours left out \\(glTF holds no behaviours"
               ${SG_EXPORT_SCENES}/simple_solar.json -o still_solar.glb)
sg_export_test(no_scene 2 "sg export: give a scene file \\(see sg export --help\\)" -o x.glb)
sg_export_test(two_scenes 2 "too many arguments \\('b.json'\\): give one scene file"
               a.json b.json -o x.glb)
sg_export_test(no_output 2 "give the output file with -o" a.json)
sg_export_test(bad_output 2 "-o 'x.obj' must end in .glb or .gltf" a.json -o x.obj)
# A hidden file's name: refused with the other usage errors, not after the scene is loaded.
sg_export_test(no_extension 2
               "^sg export: -o 'out/.glb' has a name but no extension; write NAME.glb or NAME.gltf \\(see sg export --help\\)\n$"
               a.json -o out/.glb)
sg_export_test(bad_bake 2 "--bake wants T0:T1 in seconds \\(e.g. 0:2\\), not '2'" a.json --bake 2
               -o x.glb)
sg_export_test(bad_bake_time 2 "--bake wants a number of seconds >= 0, not 'soon'" a.json
               --bake 0:soon -o x.glb)
sg_export_test(reversed_bake 2 "--bake 2:1: T1 is before T0" a.json --bake 2:1 -o x.glb)
sg_export_test(bad_fps 2 "--fps wants a number of frames per second > 0, not '0'" a.json
               --bake 0:1 --fps 0 -o x.glb)
sg_export_test(fps_needs_bake 2 "--fps only applies to --bake" a.json --fps 30 -o x.glb)
sg_export_test(input_needs_bake 2 "--input only applies to --bake" a.json --input k.txt -o x.glb)
sg_export_test(missing_value 2 "-o needs a value" a.json -o)
sg_export_test(unknown_option 2 "unknown option '--fast'" a.json --fast -o x.glb)
sg_export_test(missing_file 1 "sg export: loadSceneFile\\(\\): cannot open 'nope.json'" nope.json
               -o x.glb)
sg_export_test(scene_for_json 2 "a scene choice applies to glTF files only"
               ${SG_EXPORT_SCENES}/simple_solar.json --scene 1 -o x.glb)
sg_export_test(too_many_keys 2 "--bake at that --fps gives more than the cap of 1000000 keys"
               ${SG_EXPORT_SCENES}/simple_solar.json --bake 0:100000 --fps 1000 -o x.glb)
sg_export_test(too_many_samples 1
               "bakeAnimation\\(\\): 999901 keys x 14 nodes is more than 10000000 samples"
               ${SG_EXPORT_SCENES}/simple_transform.json --bake 0:9999 --fps 100 -o x.glb)
# Keys a millisecond apart at 100000 s are one 32-bit float: the time as given, where it read
# "100000.001000 s".
sg_export_test(keys_equal_as_floats 1
               "^sg export: exportGltf\\(\\): 'x.glb': animation keys 0 and 1 \\(100000.001 s\\) are equal as 32-bit floats; use a lower fps\n$"
               ${SG_EXPORT_SCENES}/simple_solar.json --bake 100000:100000.01 --fps 1000 --dt 1
               -o x.glb)
sg_export_test(unwritable 1 "sg export: exportGltf\\(\\): '/proc/no/such/x.glb': cannot create"
               ${SG_EXPORT_SCENES}/simple_solar.json -o /proc/no/such/x.glb)
