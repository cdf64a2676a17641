# Tests of the sg command-line tool: in-process (the subcommands' library) and end to end (the
# executable, as a user runs it).
add_executable(sg_tool_tests rotation_request_test.cpp rotation_names_test.cpp
               rotation_digits_test.cpp line_reader_test.cpp tool_output_test.cpp)
target_link_libraries(sg_tool_tests PRIVATE sg_tool GTest::gtest GTest::gtest_main sg_build_flags)
# (A TIMEOUT for RotationRequest.ManyKeysTakeLinearTime, which would hang if it failed.)
sg_gtest(sg_tool_tests LABEL unit TIMEOUT ${SG_CASE_TIMEOUT})

set(SG_CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
# sg_cli_test(NAME STATUS PATTERN [STDIN FILE] ARGS...): `sg ARGS...` (with FILE on its standard
# input) must exit with STATUS exactly and print (stdout and stderr together) what the regular
# expression PATTERN matches (expect_exit.cmake: ctest alone tells only zero from nonzero, and
# ignores the status once an output pattern is set).
function(sg_cli_test name status pattern)
    cmake_parse_arguments(ARG "" "STDIN" "" ${ARGN})
    string(JOIN "|" args ${ARG_UNPARSED_ARGUMENTS})
    set(stdin "")
    if(ARG_STDIN)
        set(stdin "-DINPUT=${ARG_STDIN}")
    endif()
    add_test(NAME cli.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg> "-DARGS=${args}" ${stdin}
                     -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
    set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

sg_cli_test(usage 0 "^usage: sg <command>" help)
add_test(NAME cli.help_width
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg>
                 "-DCOMMANDS=help|rotation|diff|dump|render|export|validate"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/help_width.cmake)
set_tests_properties(cli.help_width PROPERTIES LABELS cli)
sg_cli_test(no_command 2 "^usage: sg <command>")
sg_cli_test(unknown_command 2 "^sg: unknown command 'frobnicate'\n\nusage: sg <command>"
            frobnicate)
sg_cli_test(rotation.help 0 "euler:ORDER:FRAME:UNIT" rotation --help)
# Its arguments read as every subcommand's: -h anywhere is help, an option is refused in the
# others' words (it read "unknown argument '--frobnicate'", and --help=x one too).
sg_cli_test(rotation.bad_argument 2
            "^sg rotation: unknown option '--frobnicate' \\(see sg rotation --help\\)\n$"
            rotation --frobnicate)
sg_cli_test(rotation.extra_argument 2
            "^sg rotation: unknown argument 'extra' \\(see sg rotation --help\\)\n$"
            rotation extra)
sg_cli_test(rotation.help_after_argument 0 "^usage: sg rotation \\[--digits N\\] < requests.jsonl"
            rotation extra -h)
sg_cli_test(rotation.help_with_value 2
            "^sg rotation: --help takes no value \\('x'\\) \\(see sg rotation --help\\)\n$"
            rotation --help=x)
sg_cli_test(rotation.all_good 0
            "\"id\":2,\"quat\":\\[0\\.0,0\\.70710678118654[0-9]*,0\\.0,0\\.70710678118654[0-9]*\\]"
            rotation STDIN ${SG_CLI_DATA}/rotations_good.jsonl)
# --digits rounds the answers (Unity's (30, 0, 0) gives [30.000000000000004, 0.0, 0.0]); the
# quarter turns of (180, 0, 180) are exact either way.
sg_cli_test(rotation.digits 0 "^{\"id\":\"flip\",\"unity\":\\[0\\.0,180\\.0,0\\.0\\]}\n{\"id\":\"thirty\",\"unity\":\\[30\\.0,0\\.0,0\\.0\\]}\n$"
            rotation --digits=6 STDIN ${SG_CLI_DATA}/rotation_unity_flip.jsonl)
sg_cli_test(rotation.bad_digits 2
            "^sg rotation: --digits wants a whole number of decimal places in 0..17, not '18' \\(see sg rotation --help\\)\n$"
            rotation --digits 18)
sg_cli_test(rotation.digits_without_value 2 "^sg rotation: --digits needs a value" rotation --digits)
# A bad line in the middle: its error is printed (with the id, read before the syntax error),
# the lines after it still answered, exit 1.
sg_cli_test(rotation.bad_line 1
            "\"id\":\"bad\",\"error\":\"line is not valid JSON: [^\n]*\"}\n{\"id\":\"after\""
            rotation STDIN ${SG_CLI_DATA}/rotations_one_bad.jsonl)

# sg diff: exact exit statuses (0 match, 1 differ, 2 usage or file error) and what it prints.
# The images in tests/data/diff are 8x8 (narrow.png 4x8); four_differ.png changes 4 pixels.
set(SG_DIFF_DATA ${PROJECT_SOURCE_DIR}/tests/data/diff)
function(sg_diff_test name status pattern)
    string(JOIN "|" args diff ${ARGN})
    add_test(NAME cli.diff.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg> "-DARGS=${args}"
                     -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake
             WORKING_DIRECTORY ${SG_DIFF_DATA})
    set_tests_properties(cli.diff.${name} PROPERTIES LABELS cli)
endfunction()

sg_diff_test(help 0 "usage: sg diff EXPECTED.png ACTUAL.png" --help)
sg_cli_test(diff.listed 0 "\n  diff +compare two PNG images" help)
sg_diff_test(same 0 "images match: 0 of 64 pixels differ \\(0.000%\\)" base.png base.png)
sg_diff_test(off_by_two 1
             "images differ: 64 of 64 pixels differ \\(100.000%\\) by more than 0; max channel difference 2, mean absolute difference 0.500"
             base.png off_by_two.png)
sg_diff_test(within_tolerance 0 "images match: 0 of 64 pixels differ" base.png off_by_two.png
             --tolerance 2)
sg_diff_test(beyond_tolerance 1 "64 of 64 pixels differ" base.png off_by_two.png --tolerance 1)
sg_diff_test(few_differ 1 "4 of 64 pixels differ \\(6.250%\\).*max channel difference 255"
             base.png four_differ.png)
sg_diff_test(within_fraction 0 "images match: 4 of 64" base.png four_differ.png
             --max-fraction=0.0625)
sg_diff_test(beyond_fraction 1 "images differ: 4 of 64" base.png four_differ.png
             --max-fraction 0.06)
sg_diff_test(size_mismatch 1 "size mismatch: expected 8x8, got 4x8" base.png narrow.png
             --tolerance 255 --max-fraction 1)
# The caps on how far off the differing pixels may be: off_by_two.png is 2 off in one channel of
# every pixel, so 1 beyond a tolerance of 1 there: a mean excess of 0.25 over the four channels.
sg_diff_test(max_difference_caps 1 "images differ: .*max channel difference 2 \\(limit 1\\)"
             base.png off_by_two.png --tolerance 1 --max-fraction 1 --max-difference 1)
sg_diff_test(max_difference_within 0 "images match: .*max channel difference 2 \\(limit 2\\)"
             base.png off_by_two.png --tolerance 1 --max-fraction 1 --max-difference 2)
sg_diff_test(mean_excess_caps 1 "images differ: .*mean excess 0.2500 \\(limit 0.2000\\)"
             base.png off_by_two.png --tolerance 1 --max-fraction 1 --max-mean-excess 0.2)
sg_diff_test(mean_excess_within 0 "images match: .*mean excess 0.2500 \\(limit 0.5000\\)"
             base.png off_by_two.png --tolerance 1 --max-fraction 1 --max-mean-excess 0.5)
sg_diff_test(max_difference_below_tolerance 2
             "--max-difference 2 is below --tolerance 3 \\(it takes tolerance..255\\)"
             base.png four_differ.png --tolerance 3 --max-difference 2)
sg_diff_test(missing_file 2 "readPng\\(\\): cannot open 'nope.png': No such file" base.png nope.png)
sg_diff_test(corrupt_file 2 "readPng\\(\\): 'truncated.png': corrupt PNG" base.png truncated.png)
sg_diff_test(one_image 2 "give two images" base.png)
sg_diff_test(three_images 2 "too many images" base.png base.png base.png)
sg_diff_test(bad_tolerance 2 "--tolerance wants a whole number in 0..255, not '256'" base.png
             base.png --tolerance 256)
sg_diff_test(fractional_tolerance 2 "--tolerance wants a whole number in 0..255, not '2.5'"
             base.png base.png --tolerance 2.5)
sg_diff_test(fractional_max_difference 2
             "--max-difference wants a whole number in 0..255, not '9.5'" base.png base.png
             --max-difference 9.5)
sg_diff_test(bad_fraction 2 "--max-fraction wants a number in 0..1, not 'half'" base.png base.png
             --max-fraction half)
sg_diff_test(missing_value 2 "-o needs a value" base.png base.png -o)
sg_diff_test(unknown_option 2 "unknown option '--fast'" base.png base.png --fast)
sg_diff_test(unwritable_output 2 "writePng\\(\\): cannot create" base.png four_differ.png
             -o ${CMAKE_CURRENT_BINARY_DIR}/no/such/dir/diff.png)
# -o writes the diff image; a second test checks it against the committed expectation.
sg_diff_test(write_output 1 "wrote .*four_differ_diff.png" base.png four_differ.png
             -o ${CMAKE_CURRENT_BINARY_DIR}/four_differ_diff.png)
sg_diff_test(output_is_right 0 "images match" four_differ_expected_diff.png
             ${CMAKE_CURRENT_BINARY_DIR}/four_differ_diff.png)
set_tests_properties(cli.diff.write_output PROPERTIES FIXTURES_SETUP sg_diff_output)
set_tests_properties(cli.diff.output_is_right PROPERTIES FIXTURES_REQUIRED sg_diff_output)
# -o over an input is refused before anything is written: by its own name and through a link.
# The inputs are copies in the build tree, so that a regression cannot overwrite tests/data.
add_test(NAME cli.diff.copy_inputs
         COMMAND ${CMAKE_COMMAND} -E copy ${SG_DIFF_DATA}/base.png
                 ${CMAKE_CURRENT_BINARY_DIR}/diff_input.png)
add_test(NAME cli.diff.link_input
         COMMAND ${CMAKE_COMMAND} -E create_symlink ${CMAKE_CURRENT_BINARY_DIR}/diff_input.png
                 ${CMAKE_CURRENT_BINARY_DIR}/diff_input_link.png)
sg_diff_test(output_over_expected 2
             "^sg diff: -o '[^']*diff_input.png' is EXPECTED \\('[^']*diff_input.png'\\): writing it would destroy the input \\(see sg diff --help\\)\n$"
             ${CMAKE_CURRENT_BINARY_DIR}/diff_input.png four_differ.png
             -o ${CMAKE_CURRENT_BINARY_DIR}/diff_input.png)
sg_diff_test(output_over_actual_by_link 2 "is ACTUAL \\('[^']*diff_input.png'\\): writing it would destroy the input"
             four_differ.png ${CMAKE_CURRENT_BINARY_DIR}/diff_input.png
             -o ${CMAKE_CURRENT_BINARY_DIR}/diff_input_link.png)
sg_diff_test(inputs_untouched 0 "images match: 0 of 64" base.png
             ${CMAKE_CURRENT_BINARY_DIR}/diff_input.png)
set_tests_properties(cli.diff.copy_inputs cli.diff.link_input PROPERTIES LABELS cli)
set_tests_properties(cli.diff.copy_inputs PROPERTIES FIXTURES_SETUP sg_diff_input)
set_tests_properties(cli.diff.link_input PROPERTIES FIXTURES_SETUP sg_diff_input_link
                     FIXTURES_REQUIRED sg_diff_input)
set_tests_properties(cli.diff.output_over_expected cli.diff.output_over_actual_by_link
                     PROPERTIES FIXTURES_REQUIRED "sg_diff_input;sg_diff_input_link"
                     FIXTURES_SETUP sg_diff_refused)
set_tests_properties(cli.diff.inputs_untouched PROPERTIES
                     FIXTURES_REQUIRED "sg_diff_input;sg_diff_refused")

# sg dump: exit statuses and messages here; what it prints, checked against closed-form answers
# (orbits, spins, bounces, driving, folding), in dump_cli_test.cpp, which runs the executable.
set(SG_SCENES ${PROJECT_SOURCE_DIR}/assets/scenes)
set(SG_SCENE_DATA ${PROJECT_SOURCE_DIR}/tests/data/scenes)
add_executable(sg_dump_cli_tests dump_cli_test.cpp)
target_link_libraries(sg_dump_cli_tests PRIVATE glm::glm nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main sg_build_flags)
target_compile_definitions(sg_dump_cli_tests PRIVATE SG_TOOL="$<TARGET_FILE:sg>"
                           SG_SCENES_DIR="${SG_SCENES}" SG_TEST_DATA="${SG_SCENE_DATA}")
target_include_directories(sg_dump_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(sg_dump_cli_tests sg)
sg_gtest(sg_dump_cli_tests LABEL cli)

# `sg <command> ARGS...` run in tests/data/scenes, so that files there are named as a user in
# that folder names them (no folder: "bad_reference.json").
function(sg_scene_data_test command name status pattern)
    string(JOIN "|" args ${command} ${ARGN})
    add_test(NAME cli.${command}.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg> "-DARGS=${args}"
                     -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake
             WORKING_DIRECTORY ${SG_SCENE_DATA})
    set_tests_properties(cli.${command}.${name} PROPERTIES LABELS cli)
endfunction()
# sg on its standard streams (stdin limits, stdout write failures, flushing), end to end.
add_executable(sg_stream_cli_tests stream_cli_test.cpp)
target_link_libraries(sg_stream_cli_tests PRIVATE GTest::gtest GTest::gtest_main sg_build_flags)
target_compile_definitions(sg_stream_cli_tests PRIVATE SG_TOOL="$<TARGET_FILE:sg>"
                           SG_SCENES_DIR="${SG_SCENES}" SG_DIFF_DIR="${SG_DIFF_DATA}")
target_include_directories(sg_stream_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(sg_stream_cli_tests sg)
sg_gtest(sg_stream_cli_tests LABEL cli)
# sg on files that are no regular files (named pipes, folders) and on bytes that could cut or
# garble its messages (NUL, ESC, ill-formed UTF-8), end to end.
add_executable(sg_files_cli_tests files_cli_test.cpp)
target_link_libraries(sg_files_cli_tests PRIVATE GTest::gtest GTest::gtest_main sg_build_flags)
target_compile_definitions(sg_files_cli_tests PRIVATE SG_TOOL="$<TARGET_FILE:sg>"
                           SG_SCENES_DIR="${SG_SCENES}" SG_DIFF_DIR="${SG_DIFF_DATA}")
target_include_directories(sg_files_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(sg_files_cli_tests sg)
sg_gtest(sg_files_cli_tests LABEL cli)

# sg render when its buffers cannot be allocated (under ulimit -v), end to end.
add_executable(sg_render_memory_cli_tests render_memory_cli_test.cpp)
target_link_libraries(sg_render_memory_cli_tests PRIVATE GTest::gtest GTest::gtest_main
                      sg_build_flags)
target_compile_definitions(sg_render_memory_cli_tests PRIVATE SG_TOOL="$<TARGET_FILE:sg>"
                           SG_SCENES_DIR="${SG_SCENES}")
target_include_directories(sg_render_memory_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(sg_render_memory_cli_tests sg)
sg_gtest(sg_render_memory_cli_tests LABEL cli)

function(sg_dump_test name status pattern)
    sg_scene_data_test(dump ${name} ${status} "${pattern}" ${ARGN})
endfunction()

sg_dump_test(help 0 "usage: sg dump SCENE.json \\[--time T\\] \\[--dt S\\] \\[--input SCRIPT.txt\\]"
             --help)
sg_cli_test(dump.listed 0 "\n  dump +print a scene's nodes at a simulated time" help)
sg_dump_test(static 0 "\"path\": \"SimpleSolar/Earth/Moon\", \"local\": {\"position\": \\[2, 0, 0\\]"
             ${SG_SCENES}/simple_solar.json)
sg_dump_test(time_option 0 "^{\"time\": 0.25, \"nodes\": \\[\n  {\"path\": \"Main Camera\""
             ${SG_SCENES}/simple_car.json --time=0.25 --dt=0.05)
sg_dump_test(no_scene 2 "sg dump: give a scene file \\(see sg dump --help\\)" --time 1)
sg_dump_test(two_scenes 2 "too many arguments \\('b.json'\\): give one scene file" a.json b.json)
sg_dump_test(bad_time 2 "--time wants a number of seconds >= 0, not 'soon'" a.json --time soon)
sg_dump_test(negative_time 2 "--time wants a number of seconds >= 0, not '-1'" a.json --time -1)
sg_dump_test(zero_dt 2 "--dt wants a number of seconds > 0, not '0'" a.json --dt 0)
sg_dump_test(tiny_time 2 "--time wants a number of seconds, and '1e-400' is too small for a double"
             a.json --time 1e-400)
sg_dump_test(huge_dt 2 "--dt wants a number of seconds, and '1e999' is too large for a double"
             a.json --dt 1e999)
sg_dump_test(too_many_steps 2
             "the simulated time 1e\\+09 s / --dt 0.016666666666666666 s is more than 10000000 steps \\(the cap\\)"
             a.json --time 1e9)
sg_dump_test(scene_choice_for_json 2
             "sg dump: --scene: a scene choice applies to glTF files only \\(.gltf, .glb\\), not 'a.json'"
             a.json --scene 1)
sg_dump_test(input_is_a_folder 1
             "sg dump: --input '${SG_SCENES}' is a directory, not a key script file"
             ${SG_SCENES}/simple_solar.json --input ${SG_SCENES})
# Bytes from the file are shown escaped (here an ESC), never sent to the terminal raw.
sg_dump_test(input_error_escaped 1 "escape_keys.txt:2: unknown key '\\\\x1b\\[31mW'"
             ${SG_SCENES}/simple_solar.json --input ${SG_CLI_DATA}/escape_keys.txt)
sg_dump_test(missing_value 2 "--input needs a value" a.json --input)
sg_dump_test(unknown_option 2 "unknown option '--fast'" a.json --fast)
# --help=x is no request for help: a usage error, as for a switch (it was "unknown option").
sg_dump_test(help_with_value 2 "^sg dump: --help takes no value \\('x'\\) \\(see sg dump --help\\)\n$"
             a.json --help=x)
sg_dump_test(missing_file 1 "sg dump: loadSceneFile\\(\\): cannot open 'nope.json': No such file"
             nope.json)
sg_dump_test(bad_reference 1 "sg dump: bad_reference.json: /nodes/0/children/1/behaviours/0/objectToOrbit: no node at path 'SimpleSolar/Sunn'"
             bad_reference.json)
sg_dump_test(missing_input 1 "nope.txt" ${SG_SCENES}/simple_car.json --input nope.txt)
# Values that are finite in the file but overflow as the scene runs or composes: an error that
# names the behaviour or node, exit 1, never a null in the output.
sg_dump_test(mover_overflow 1
             "sg dump: Mover::update\\(\\) on 'a' at time 4: Transform::setLocalPosition\\(\\): non-finite value \\(0, 0, inf\\) for 'a'"
             mover_overflow.json --time 10 --dt 1 --input hold_w.txt)
sg_dump_test(world_overflow 1
             "sg dump: world_overflow.json: /nodes/0/children/0: the world matrix of 'a/b' is not finite"
             world_overflow.json)
# sg validate makes the checks that dump and render make when they load and run a scene.
sg_scene_data_test(validate world_overflow 1
                   "error: world_overflow.json: /nodes/0/children/0: the world matrix of 'a/b' is not finite"
                   world_overflow.json)
sg_scene_data_test(validate spinner_zero_axis 1
                   "error: spinner_zero_axis.json: /nodes/0/behaviours/0/axis: zero vector: it has no direction"
                   spinner_zero_axis.json)
sg_scene_data_test(validate orbit_without_target 1
                   "error: orbit_without_target.json: /nodes/0/behaviours/0/objectToOrbit: missing \\(required\\): Orbit needs its node to orbit around"
                   orbit_without_target.json)
# An Orbit listed before the Bouncer it follows runs after it in each frame: no lag, no warning
# (dump_cli_test.cpp checks that its positions are those of the scene in the other order).
sg_scene_data_test(validate orbit_lag 0 "^ok\n$" orbit_lag.json)
# References that form cycles: warned for each reference the order leaves a step late (one per
# cycle, named with the nodes), and for no other (E follows a cycle without being on one).
sg_scene_data_test(validate orbit_cycle 0
                   "^warning: orbit_cycle.json: /nodes/1/behaviours/0/objectToOrbit: 'B' is moved by a behaviour of 'B', which follows 'A' in turn \\(the references form a cycle, which no order of the frame satisfies\\), so this one sees it where it was a step before\nwarning: orbit_cycle.json: /nodes/3/behaviours/0/objectToOrbit: 'D/Kid' is moved by a behaviour of 'D', which follows 'C' in turn [^\n]*\nok\n$"
                   orbit_cycle.json)
# A scene file named without a folder looks for its models in the current folder.
string(REGEX REPLACE "([][+.*?()^$|\\])" "\\\\\\1" SG_SCENE_DATA_REGEX "${SG_SCENE_DATA}")
sg_scene_data_test(validate missing_model_here 1
                   "^error: missing_model.json: /nodes/0/model: 'nope.gltf': no such file \\(looked for '${SG_SCENE_DATA_REGEX}/nope.gltf'\\)\n$"
                   missing_model.json)
# Named from another folder, it still looks next to itself, and each command that reads scene
# files says where it looked.
foreach(command dump validate render export)
    set(shown "sg ${command}: ")
    set(args ${command}|scenes/missing_model.json)
    if(command STREQUAL "validate")
        set(shown "error: ")
    elseif(command STREQUAL "render")
        set(args ${args}|-o|${SG_RENDER_OUT}/missing_model.png)
    elseif(command STREQUAL "export")
        set(args ${args}|-o|${SG_RENDER_OUT}/missing_model.glb)
    endif()
    add_test(NAME cli.${command}.missing_model_elsewhere
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg> "-DARGS=${args}" -DEXPECT_EXIT=1
                     "-DEXPECT_OUTPUT=^${shown}scenes/missing_model.json: /nodes/0/model: 'nope.gltf': no such file \\(looked for '${SG_SCENE_DATA_REGEX}/nope.gltf'\\)\n$"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data)
    set_tests_properties(cli.${command}.missing_model_elsewhere PROPERTIES LABELS cli)
endforeach()

# sg render: exit statuses (0 written, 1 failed, 2 usage) and messages; what it draws is checked
# by tests/golden, and two tests here check that the tool draws the same (sg diff against a
# golden, and a frame of a sequence against a single render at that frame's time).
# sg_exit_test is the general form of sg_diff_test and sg_dump_test above (COMMAND first), which
# they could share. Outputs go to the build tree.
set(SG_RENDER_OUT ${CMAKE_CURRENT_BINARY_DIR}/render)
file(MAKE_DIRECTORY ${SG_RENDER_OUT})
function(sg_exit_test command name status pattern)
    string(JOIN "|" args ${command} ${ARGN})
    add_test(NAME cli.${command}.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sg> "-DARGS=${args}"
                     -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake
             WORKING_DIRECTORY ${SG_RENDER_OUT})
    set_tests_properties(cli.${command}.${name} PROPERTIES LABELS cli)
endfunction()

set(SG_GOLDEN ${PROJECT_SOURCE_DIR}/tests/golden)
sg_exit_test(render help 0 "usage: sg render SCENE \\[--time T\\]" --help)
sg_cli_test(render.listed 0 "\n  render +render a scene at a simulated time" help)
sg_exit_test(render writes 0
             "wrote solar.png \\(64x48, camera 'Main Camera', t = 1.5 s\\)"
             ${SG_SCENES}/simple_solar.json --time 1.5 --size 64x48 -o solar.png)
sg_exit_test(render sequence 0
             "wrote 3 frames, seq/frame_0010.png to seq/frame_0012.png \\(32x24, camera 'Main Camera', 24 fps\\)"
             ${SG_SCENES}/simple_solar.json --frames 10:12 --fps=24 --size 32x24
             -o seq/frame_%04d.png)
sg_exit_test(render single_frame_sequence 0
             "wrote 1 frame, one/frame_7.png \\(8x8, camera 'Main Camera', 30 fps\\)"
             ${SG_SCENES}/simple_solar.json --frames 7:7 --size 8x8 -o one/frame_%d.png)
# Times and rates in the shortest text that reads back (%g printed t = 1 s and 23.976 fps).
sg_exit_test(render time_digits 0 "wrote digits.png \\(8x8, camera 'Main Camera', t = 1.0000001 s\\)"
             ${SG_SCENES}/simple_solar.json --time 1.0000001 --size 8x8 -o digits.png)
sg_exit_test(render fps_digits 0 "wrote 2 frames, fps/f_0.png to fps/f_1.png \\(8x8, camera 'Main Camera', 23.976023976 fps\\)"
             ${SG_SCENES}/simple_solar.json --frames 0:1 --fps 23.976023976 --size 8x8
             -o fps/f_%d.png)
sg_exit_test(render camera_by_name 0 "camera 'Main Camera'"
             ${SG_SCENES}/simple_car.json --camera "Main Camera" --size 16x16 -o car.png)
sg_exit_test(render framing_camera 0 "the framing camera"
             ${SG_GOLDEN}/framing_no_camera.json --size 16x16 -o framing.png)
sg_exit_test(render no_scene 2 "sg render: give a scene file \\(see sg render --help\\)" -o x.png)
sg_exit_test(render two_scenes 2 "too many arguments \\('b.json'\\): give one scene file"
             a.json b.json -o x.png)
sg_exit_test(render no_output 2 "give the output file with -o" a.json)
sg_exit_test(render bad_size 2
             "--size wants WIDTHxHEIGHT, each 1..16384 \\(e.g. 1280x720\\), not '0x10'"
             a.json --size 0x10 -o x.png)
sg_exit_test(render size_not_a_size 2 "not '1280'" a.json --size 1280 -o x.png)
sg_exit_test(render size_over_cap 2
             "--size 16384x16384 is 268435456 pixels, more than the cap of 67108864 \\(8192x8192\\)"
             a.json --size 16384x16384 -o x.png)
sg_exit_test(render frames_over_cap 2
             "--frames 0:2147483647 is 2147483648 frames, more than the cap of 1000000"
             a.json --frames 0:2147483647 -o x%d.png)
sg_exit_test(render not_png 2 "-o 'out.jpg' must end in .png \\(sg writes PNG only\\)"
             a.json -o out.jpg)
sg_exit_test(render png_any_case 2 "give a scene file" -o OUT.PNG)  # passes the name check
sg_exit_test(render bad_time 2 "--time wants a number of seconds >= 0, not 'soon'"
             a.json --time soon -o x.png)
sg_exit_test(render negative_time 2 "--time wants a number of seconds >= 0, not '-1'"
             a.json --time -1 -o x.png)
sg_exit_test(render too_many_steps 2 "more than 10000000 steps" a.json --time 1e9 -o x.png)
sg_exit_test(render bad_fps 2 "--fps wants a number of frames per second > 0, not '0'"
             a.json --frames 0:1 --fps 0 -o x%d.png)
sg_exit_test(render bad_frames 2 "--frames wants FIRST:LAST, whole numbers with 0 <= FIRST <= LAST <= 1000000000000000"
             a.json --frames 5:1 -o x%d.png)
sg_exit_test(render huge_frames 2 "<= 1000000000000000 \\(e.g. 0:120\\), not '9223372036854775807:1'"
             a.json --frames 9223372036854775807:1 -o x%d.png)
sg_exit_test(render frames_need_pattern 2 "frame pattern 'x.png' has no frame number"
             a.json --frames 0:1 -o x.png)
sg_exit_test(render bad_pattern 2 "frame pattern 'x%s.png' has '%s', which is not a frame number"
             a.json --frames 0:1 -o x%s.png)
sg_exit_test(render pattern_needs_frames 2 "-o 'x_%04d.png' holds a frame number: add --frames"
             a.json -o x_%04d.png)
sg_exit_test(render time_and_frames 2 "--time and --frames exclude each other"
             a.json --time 1 --frames 0:1 -o x%d.png)
sg_exit_test(render fps_needs_frames 2 "--fps only applies to --frames" a.json --fps 24 -o x.png)
sg_exit_test(render missing_value 2 "--camera needs a value" a.json -o x.png --camera)
sg_exit_test(render unknown_option 2 "unknown option '--fast'" a.json --fast -o x.png)
sg_exit_test(render option_twice 2 "--time given twice \\('1', then '2'\\)"
             a.json --time 1 -o x.png --time=2)
sg_exit_test(render output_twice 2 "--output given twice \\('x.png', then 'y.png'\\)"
             a.json -o x.png --output y.png)
sg_exit_test(render missing_file 1 "sg render: loadSceneFile\\(\\): cannot open 'nope.json'"
             nope.json -o x.png)
sg_exit_test(render unknown_camera 1
             "sg render: flattenScene\\(\\): no camera 'Nope' \\(cameras: 'Main Camera'\\)"
             ${SG_SCENES}/simple_solar.json --camera Nope --size 16x16 -o x.png)
sg_exit_test(render missing_input 1 "nope.txt" ${SG_SCENES}/simple_car.json --input nope.txt
             -o x.png)
sg_exit_test(render unwritable_output 1
             "sg render: writePng\\(\\): cannot create the folder '/proc/no/such': "
             ${SG_SCENES}/simple_solar.json --size 16x16 -o /proc/no/such/x.png)

# The tool draws what the golden tests draw: same scene, time and size against the golden.
sg_exit_test(render golden_size 0 "wrote" ${SG_SCENES}/simple_solar.json --time 1.5
             --size 320x240 -o solar_1.5s.png)
sg_exit_test(diff render_matches_golden 0 "images match" ${SG_GOLDEN}/simple_solar_1.5s.png
             solar_1.5s.png --tolerance 3 --max-fraction 0.0005)
set_tests_properties(cli.render.golden_size PROPERTIES FIXTURES_SETUP sg_render_golden)
set_tests_properties(cli.diff.render_matches_golden PROPERTIES FIXTURES_REQUIRED sg_render_golden)
# glTF: the committed file at 0.5 s (its animation half done) against its golden; a scene
# chosen by index; a scene choice refused for a scene file and past the file's scenes.
set(SG_GLTF_DATA ${PROJECT_SOURCE_DIR}/tests/data/gltf)
sg_exit_test(render gltf_golden_size 0 "wrote gltf_0.5s.png \\(320x240, camera 'pbr_scene/Camera', t = 0.5 s\\)"
             ${SG_GLTF_DATA}/pbr_scene.gltf --time 0.5 --scene 0 --size 320x240 -o gltf_0.5s.png)
sg_exit_test(diff gltf_render_matches_golden 0 "images match" ${SG_GOLDEN}/gltf_file_0.5s.png
             gltf_0.5s.png --tolerance 3 --max-fraction 0.0005)
set_tests_properties(cli.render.gltf_golden_size PROPERTIES FIXTURES_SETUP sg_render_gltf)
set_tests_properties(cli.diff.gltf_render_matches_golden PROPERTIES FIXTURES_REQUIRED sg_render_gltf)
sg_exit_test(render gltf_no_such_scene 1 "/scenes: no scene 3 \\(there are 1\\)"
             ${SG_GLTF_DATA}/pbr_scene.gltf --scene 3 --size 16x16 -o x.png)
sg_exit_test(render scene_choice_for_json 2 "a scene choice applies to glTF files only"
             ${SG_SCENES}/simple_solar.json --scene 1 --size 16x16 -o x.png)
sg_exit_test(validate scene_choice_for_json 2 "a scene choice applies to glTF files only"
             ${SG_SCENES}/simple_solar.json --scene 1)
sg_exit_test(export too_many_steps 2 "more than 10000000 steps \\(the cap\\)"
             ${SG_SCENES}/simple_solar.json --bake 0:1e9 --fps 0.000001 -o x.glb)
sg_exit_test(diff not_png 2 "-o 'd.jpg' must end in .png" a.png b.png -o d.jpg)
sg_exit_test(render empty_scene_choice 2 "--scene needs a scene index or name, not ''"
             ${SG_SCENES}/simple_solar.json --scene= -o x.png)
# One simulation runs through a sequence; frame 36 at 24 fps shows the scene at 1.5 s, as a
# single render at --time 1.5 does (within rounding: the steps end on different times).
sg_exit_test(render sequence_frames 0 "wrote 3 frames" ${SG_SCENES}/simple_solar.json
             --frames 35:37 --fps 24 --size 320x240 -o solar_seq_%d.png)
sg_exit_test(diff sequence_matches_single 0 "images match" solar_1.5s.png solar_seq_36.png
             --tolerance 3 --max-fraction 0.0005)
set_tests_properties(cli.render.sequence_frames PROPERTIES FIXTURES_SETUP sg_render_sequence)
set_tests_properties(cli.diff.sequence_matches_single PROPERTIES
                     FIXTURES_REQUIRED "sg_render_golden;sg_render_sequence")
# A press in the step that a frame splits, after the frame, acts from the step's start in a
# sequence too, as in a single render: frame 3 shows what --time 0.125 shows (the W press at
# 0.05 s moved the cube 0.42 units less when the sequence took it from frame 1, 1/24 s).
set(SG_SPLIT_PRESS ${SG_SCENES}/simple_transform.json --dt 0.1 --size 160x120 --input
    ${CMAKE_CURRENT_SOURCE_DIR}/data/press_in_split_step.txt)
sg_exit_test(render press_in_split_step_sequence 0 "wrote 4 frames" ${SG_SPLIT_PRESS}
             --frames 0:3 --fps 24 -o press_seq_%d.png)
sg_exit_test(render press_in_split_step_single 0 "wrote press_0.125s.png" ${SG_SPLIT_PRESS}
             --time 0.125 -o press_0.125s.png)
sg_exit_test(diff press_in_split_step_matches 0 "images match" press_0.125s.png press_seq_3.png
             --tolerance 3 --max-fraction 0.0005)
set_tests_properties(cli.render.press_in_split_step_sequence cli.render.press_in_split_step_single
                     PROPERTIES FIXTURES_SETUP sg_render_split_press)
set_tests_properties(cli.diff.press_in_split_step_matches PROPERTIES
                     FIXTURES_REQUIRED sg_render_split_press)

# The frame-name patterns of sg render --frames, in-process.
target_sources(sg_tool_tests PRIVATE frame_pattern_test.cpp)
target_include_directories(sg_tool_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # "support/..."
