# Tests of sgview (apps/viewer): unit tests of the logic that needs no window, and end-to-end
# runs of the viewer itself in scripted mode, which under Xvfb (a private X server; Mesa's
# llvmpipe draws) play input scripts, then compare screenshots with golden images and dumps with
# what `sg dump` says. Those are skipped (ctest SKIP) only where Xvfb is not installed.
add_executable(viewer_tests
    asset_locator_test.cpp
    edit_checks_test.cpp
    euler_editor_test.cpp
    frame_stats_test.cpp
    hierarchy_rows_test.cpp
    interpolation_demo_test.cpp
    key_bindings_test.cpp
    key_relay_test.cpp
    orbit_camera_test.cpp
    overlay_geometry_test.cpp
    panel_layout_test.cpp
    picking_test.cpp
    render_size_test.cpp
    time_control_test.cpp
    ui_fields_test.cpp
    viewer_options_test.cpp
    viewer_session_test.cpp
    viewer_session_draw_test.cpp)
target_link_libraries(viewer_tests PRIVATE sg_viewer_core sg_viewer_ui GTest::gtest
                      GTest::gtest_main sg_build_flags)
target_include_directories(viewer_tests PRIVATE ${GLFW3_INCLUDE_DIRS})  # key codes only
target_include_directories(viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # "support/..."
target_compile_definitions(viewer_tests PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sg_gtest(viewer_tests LABEL unit PREFIX viewer.)
# sgview's outputs over the files its scene reads, end to end: refused before any window opens,
# so these need no display.
add_executable(viewer_cli_tests viewer_cli_test.cpp)
target_link_libraries(viewer_cli_tests PRIVATE GTest::gtest GTest::gtest_main sg_build_flags)
target_include_directories(viewer_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # "support/..."
target_compile_definitions(viewer_cli_tests PRIVATE SG_VIEWER="$<TARGET_FILE:sgview>"
                           SG_DIFF_DIR="${PROJECT_SOURCE_DIR}/tests/data/diff")
add_dependencies(viewer_cli_tests sgview)
sg_gtest(viewer_cli_tests LABEL viewer PREFIX viewer.)

set(SG_VIEWER_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SG_VIEWER_OUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_output)
set(SG_SCENES ${PROJECT_SOURCE_DIR}/assets/scenes)

# Clang's LeakSanitizer names a leak's stack frames at exit, after Mesa's GLX has unloaded its
# driver, so they show as <unknown module> and the suppressions by library name in
# apps/viewer/lsan_suppressions.cpp cannot match them. sgview pins the driver itself once its
# context is made (glfw_window.cpp, under either compiler), so that is enough when it is run by
# hand; a preloaded library is never unloaded either, and windowed runs here still preload the
# driver, a second guard should the pin ever miss it (another driver's file name). (GCC's libasan
# must come first among the preloaded libraries and names the frames without it.)
if(SG_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    find_library(SG_MESA_DRIVER NAMES swrast_dri.so PATH_SUFFIXES dri
                 DOC "Mesa's software GL driver, preloaded into sgview under clang's LeakSanitizer")
    if(NOT SG_MESA_DRIVER)
        message(FATAL_ERROR "Mesa's swrast_dri.so not found (apt-get install libgl1-mesa-dri), "
                            "or set SG_MESA_DRIVER to its path")
    endif()
endif()

# sg_viewer_test(NAME [DISPLAY] CHECKS ... ARGS ...): runs sgview with ARGS through
# run_viewer_test.sh with its CHECKS (see the script). DISPLAY: the run opens a window.
function(sg_viewer_test name)
    cmake_parse_arguments(ARG "DISPLAY" "" "CHECKS;ARGS" ${ARGN})
    set(checks --out ${SG_VIEWER_OUT}/${name} --sg $<TARGET_FILE:sg> ${ARG_CHECKS})
    if(ARG_DISPLAY)
        list(PREPEND checks --display)
        if(SG_MESA_DRIVER)
            list(PREPEND checks --preload ${SG_MESA_DRIVER})
        endif()
    endif()
    add_test(NAME viewer.run.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh ${checks}
                     -- $<TARGET_FILE:sgview> ${ARG_ARGS})
    set_tests_properties(viewer.run.${name} PROPERTIES LABELS viewer SKIP_RETURN_CODE 77
                         TIMEOUT 180)
endfunction()

# Without Xvfb a windowed test is skipped (exit 77), unless SG_REQUIRE_XVFB=1 (scripts/test.sh)
# makes that a failure: the script run with a PATH that holds no Xvfb (only the mkdir it calls
# first), either way.
set(SG_NO_XVFB_PATH ${CMAKE_CURRENT_BINARY_DIR}/path_without_xvfb)
file(MAKE_DIRECTORY ${SG_NO_XVFB_PATH})
file(CREATE_LINK /bin/mkdir ${SG_NO_XVFB_PATH}/mkdir SYMBOLIC)
function(sg_viewer_xvfb_test name status pattern)
    string(JOIN "|" args -i PATH=${SG_NO_XVFB_PATH} ${ARGN} /bin/bash
                ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh --display
                --out ${SG_VIEWER_OUT}/${name} -- /bin/true)
    add_test(NAME viewer.xvfb.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=/usr/bin/env "-DARGS=${args}"
                     -DEXPECT_EXIT=${status} "-DEXPECT_OUTPUT=${pattern}"
                     -P ${PROJECT_SOURCE_DIR}/tests/sg/expect_exit.cmake)
    set_tests_properties(viewer.xvfb.${name} PROPERTIES LABELS viewer)
endfunction()
sg_viewer_xvfb_test(missing_skips 77 "^SKIP: Xvfb is not installed \\(apt-get install xvfb\\)\n$")
sg_viewer_xvfb_test(missing_fails_when_required 1
                    "^FAIL: Xvfb is not installed \\(apt-get install xvfb\\), and SG_REQUIRE_XVFB=1 wants it\n$"
                    SG_REQUIRE_XVFB=1)

# --- Without a window: the command line.
sg_viewer_test(help CHECKS --expect-output "usage: sgview \\[SCENE\\]" ARGS --help)
add_test(NAME viewer.help_width
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sgview>
                 -P ${PROJECT_SOURCE_DIR}/tests/sg/help_width.cmake)
set_tests_properties(viewer.help_width PROPERTIES LABELS viewer)
sg_viewer_test(usage_error CHECKS --expect-exit 2
               --expect-output "sgview: --frames wants a whole number 1..1000000, not '0' \\(see sgview --help\\)"
               ARGS --frames 0)
sg_viewer_test(scripted_only CHECKS --expect-exit 2
               --expect-output "--screenshot only applies to scripted runs: add --frames N"
               ARGS --screenshot x.png)
# A scene that does not load fails a scripted run before any window opens.
sg_viewer_test(missing_scene CHECKS --expect-exit 1
               --expect-output "^sgview: loadSceneFile\\(\\): cannot open 'nope.json': No such file or directory$"
               ARGS nope.json --frames 1)
sg_viewer_test(bad_script CHECKS --expect-exit 1 --expect-output "bad_key.txt:[0-9]+: unknown key"
               ARGS ${SG_SCENES}/simple_solar.json --frames 1
                    --script ${PROJECT_SOURCE_DIR}/tests/data/scenes/bad_key.txt)

# An error met on the way is printed with its frame and time, and fails the run (the scene file
# drives a Mover until its position overflows; the status bar is no use to a script).
sg_viewer_test(scene_fails_midway DISPLAY CHECKS --expect-exit 1
               --expect-output "sgview: frame [0-9]+ \\(t = [0-9.]+ s\\): Paused: the simulation failed: Mover::update\\(\\) on 'a'"
               ARGS ${PROJECT_SOURCE_DIR}/tests/data/scenes/mover_overflow.json --frames 300
                    --script ${PROJECT_SOURCE_DIR}/tests/data/scenes/hold_w.txt)
sg_viewer_test(unknown_camera DISPLAY CHECKS --expect-exit 1
               --expect-output "sgview: frame 0 .*Camera 'Nope': flattenScene\\(\\): no camera 'Nope'"
               ARGS ${SG_SCENES}/simple_solar.json --camera Nope --frames 1)
sg_viewer_test(unknown_select DISPLAY
               CHECKS --expect-exit 1 --screenshot unknown_select.png
                      --expect-output "sgview: frame 0 .*No node at path 'Nope'"
               ARGS ${SG_SCENES}/simple_solar.json --select Nope --frames 1)
# A scene that can no longer be drawn (a Spinner turns a world matrix out of float's range) pauses
# with the node named, and the run goes on to its last frame and screenshot; it used to end at
# once, blaming a camera ('Camera '': ...'), with nothing written.
sg_viewer_test(scene_undrawable_midway DISPLAY
               CHECKS --expect-exit 1 --screenshot undrawable.png
                      --expect-output "sgview: frame [0-9]+ \\(t = [0-9.]+ s\\): Paused: the scene cannot be drawn: flattenScene\\(\\): the world matrix of 'Frame/Blade' is NaN or infinite"
               ARGS ${SG_VIEWER_DATA}/world_overflow_midway.json --frames 64)
# Interactive runs, closed by SIGTERM as by File > Quit: a scene that does not open is said on
# stderr too (the window shows it in its status bar) and makes the exit status 1; a good one
# exits 0.
sg_viewer_test(interactive_missing_scene DISPLAY
               CHECKS --terminate-when "cannot open" --expect-exit 1
                      --expect-output "^sgview: loadSceneFile\\(\\): cannot open 'nope.json': No such file or directory$"
               ARGS nope.json)
sg_viewer_test(interactive_closes_on_signal DISPLAY
               CHECKS --terminate-after 3 --expect-output "sgview: ([0-9]+ frames at|no frames measured)"
               ARGS ${SG_SCENES}/simple_solar.json --stats)
# Steps beyond float's range, either way, reach the UI's clock and the time slider (ImGui
# asserts on a zero step and on a slider range past FLT_MAX / 2).
sg_viewer_test(tiny_step DISPLAY
               ARGS ${SG_SCENES}/simple_solar.json --frames 3 --dt 1e-46)
sg_viewer_test(huge_step DISPLAY
               ARGS ${SG_SCENES}/simple_solar.json --frames 3 --dt 1e38)
# The 'wrote' lines and the errors met on the way show names escaped, as sg's lines do: an ESC
# in a name reached the terminal raw. (A bare ESC: a '[' would keep CMake from splitting the
# arguments.)
string(ASCII 27 SG_ESC)
sg_viewer_test(wrote_screenshot_escapes_its_name DISPLAY
               CHECKS --screenshot "e${SG_ESC}.png"
                      --expect-output "^sgview: wrote .*/e\\\\x1b\\.png \\(8x8\\)$"
               ARGS ${SG_SCENES}/simple_solar.json --frames 1 --size 8x8)
sg_viewer_test(wrote_dump_escapes_its_name DISPLAY
               CHECKS --dump "d${SG_ESC}.json"
                      --expect-output "^sgview: wrote .*/d\\\\x1b\\.json \\(t = 0.015625 s\\)$"
               ARGS ${SG_SCENES}/simple_solar.json --frames 1 --size 8x8 --dt 0.015625)
# Times in the shortest text that reads back, as sg prints them: %g wrote 1.0000002 s as 1 s.
sg_viewer_test(wrote_dump_time_digits DISPLAY
               CHECKS --dump "digits.json"
                      --expect-output "^sgview: wrote .*/digits\\.json \\(t = 1\\.0000002000000001 s\\)$"
               ARGS ${SG_SCENES}/simple_solar.json --frames 3 --size 8x8 --dt 0.3333334)
sg_viewer_test(frame_error_escapes_the_name DISPLAY
               CHECKS --expect-exit 1
                      --expect-output "^sgview: frame 0 \\(t = 0 s\\): No node at path 'N\\\\x1bope'$"
               ARGS ${SG_SCENES}/simple_solar.json --frames 1 --size 8x8 --select "N${SG_ESC}ope")

# --- Keys change the scene. Steps of 1/64 s are exact in binary, so times and distances are
# exact and sgview's dump can be compared with sg dump's byte for byte.
set(SG_STEP --dt 0.015625)
# W held for 0.5 s at 10 units/s: the Mover's Cube drives from z = 0 to exactly 5.
sg_viewer_test(mover_moves DISPLAY
               CHECKS --dump dump.json
                      --dump-has "\"path\": \"Cube\", \"local\": \\{\"position\": \\[0, 0, 5\\]"
               ARGS ${SG_SCENES}/simple_transform.json --frames 64 ${SG_STEP}
                    --script ${SG_VIEWER_DATA}/mover_w.txt)
# All the scene keys: what sgview's window did to the scene is what sg dump computes.
sg_viewer_test(keys_match_sg_dump DISPLAY
               CHECKS --dump dump.json
                      --dump-equals "${SG_SCENES}/simple_transform.json --time 1.5 --dt 0.015625 --input ${SG_VIEWER_DATA}/mover_tour.txt"
               ARGS ${SG_SCENES}/simple_transform.json --frames 96 ${SG_STEP}
                    --script ${SG_VIEWER_DATA}/mover_tour.txt)
# Space in frame 0: the Spinners never turn (their nodes keep the identity rotation) while the
# Orbits go on.
sg_viewer_test(space_stops_spinners DISPLAY
               CHECKS --dump dump.json
                      --dump-has "\"path\": \"SimpleSolar/Earth/EarthObject\", \"local\": \\{\"position\": \\[0, 0, 0\\], \"rotation\": \\[0, 0, 0, 1\\]"
                      --dump-has "\"path\": \"SimpleSolar/Sun/SunObject\", \"local\": \\{\"position\": \\[0, 0, 0\\], \"rotation\": \\[0, 0, 0, 1\\]"
                      --dump-lacks "\"path\": \"SimpleSolar/Earth\", \"local\": \\{\"position\": \\[6, 0, 0\\]"
               ARGS ${SG_SCENES}/simple_solar.json --frames 64 ${SG_STEP}
                    --script ${SG_VIEWER_DATA}/space_at_start.txt)
# Key 2 switches to simple_car.json; its clock starts again at 0.
sg_viewer_test(scene_switch DISPLAY
               CHECKS --dump dump.json --dump-has "\"path\": \"SimpleCar/Body\"" --dump-lacks "SimpleSolar"
                      --dump-has "^\\{\"time\": 0.25,"
               ARGS ${SG_SCENES}/simple_solar.json --frames 32 ${SG_STEP}
                    --script ${SG_VIEWER_DATA}/switch_to_car.txt)
# P pauses at 0.5 s, Period steps once: the scene ends at 0.5 + 1/64 s, however many frames ran.
sg_viewer_test(pause_and_step DISPLAY
               CHECKS --dump dump.json --dump-has "^\\{\"time\": 0.515625,"
               ARGS ${SG_SCENES}/simple_solar.json --frames 64 ${SG_STEP}
                    --script ${SG_VIEWER_DATA}/pause_then_step.txt)

# glTF goes through the same loader (load_viewer_scene.hpp) as scene files.
sg_viewer_test(gltf_opens DISPLAY
               CHECKS --dump dump.json --dump-has "\"path\": \"textured_quad/Root/Quad\""
               ARGS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/textured_quad.glb --frames 2)

# --- Pictures. The view alone (--no-ui) is what sg render draws: the same scene, flattening and
# renderer, blitted into the window, through GLX instead of OSMesa. The thresholds are the
# golden tests' (tests/golden/golden_test.cpp says why): both are llvmpipe, but GLX and OSMesa
# may pick different SIMD paths, which moves smooth shading by a level or two and flips a few
# MSAA samples on edges. On this machine they draw it bit for bit alike (0 pixels differ).
sg_viewer_test(view_matches_sg_render DISPLAY
               CHECKS --screenshot view.png --tolerance 3 --max-fraction 0.0005
                      --max-difference 64 --max-mean-excess 0.0045
                      --same-as-render "${SG_SCENES}/simple_solar.json --time 1.5 --size 320x240"
               ARGS ${SG_SCENES}/simple_solar.json --frames 90 --size 320x240 --no-ui)
# A scene without a camera is framed by the orbit camera as by sg render's framing camera, at any
# size: the orbit camera's distance stopped at 1e-3 and 1e6 (one cube was a speck, the other was
# seen from inside).
foreach(size huge tiny)
    sg_viewer_test(${size}_scene_matches_sg_render DISPLAY
                   CHECKS --screenshot view.png --tolerance 3 --max-fraction 0.0005
                          --max-difference 64 --max-mean-excess 0.0045
                          --same-as-render "${SG_VIEWER_DATA}/${size}_cube.json --size 160x120"
                   ARGS ${SG_VIEWER_DATA}/${size}_cube.json --frames 2 --size 160x120 --no-ui)
endforeach()

# Screenshots with the panels, compared with the goldens here (SG_UPDATE_GOLDENS=1 ctest -R
# viewer.run.golden rewrites them; look at every PNG that changed before committing). The UI's
# text comes from Dear ImGui's font atlas, rasterized the same way everywhere; what varies
# between Mesa versions and CPUs is the 3D view's shading and edges (as for the goldens above)
# and, in the UI, a blended anti-aliased pixel now and then. A tolerance of 3 levels covers the
# shading; 0.1% of the pixels (922 at 1280x720) covers flipped edge samples and fringe pixels,
# while a moved panel changes thousands. A changed letter does not: "Rotation (locak)" in the
# inspector changes 22 pixels, by up to 239 levels. So no channel may be off by more than 64 (the
# lecture goldens' cap, and their pitfall: an edge sample moved on another host can exceed it).
set(SG_GOLDEN_CHECKS --tolerance 3 --max-fraction 0.001 --max-difference 64)
sg_viewer_test(golden_solar_panels DISPLAY
               CHECKS --screenshot solar_panels.png ${SG_GOLDEN_CHECKS}
                      --golden ${CMAKE_CURRENT_SOURCE_DIR}/viewer_solar_panels.png
               ARGS ${SG_SCENES}/simple_solar.json --frames 60 --size 1280x720
                    --select SimpleSolar/Earth)
# The Yellow cube is at Unity (90, 90, 90): gimbal lock, shown by its rings and the inspector.
sg_viewer_test(golden_transform_gimbal DISPLAY
               CHECKS --screenshot transform_gimbal.png ${SG_GOLDEN_CHECKS}
                      --golden ${CMAKE_CURRENT_SOURCE_DIR}/viewer_transform_gimbal.png
               ARGS ${SG_SCENES}/simple_transform.json --frames 30 --size 1280x720
                    --select CubeTransform/Yellow --script ${SG_VIEWER_DATA}/grid.txt)
sg_viewer_test(golden_car_wireframe_help DISPLAY
               CHECKS --screenshot car_wireframe_help.png ${SG_GOLDEN_CHECKS}
                      --golden ${CMAKE_CURRENT_SOURCE_DIR}/viewer_car_wireframe_help.png
               ARGS ${SG_SCENES}/simple_car.json --frames 30 --size 1280x720
                    --script ${SG_VIEWER_DATA}/wireframe_help.txt)
# The help is centred on the view but kept between the bars: in simple_transform, whose view ends
# above the demo's panel, it was moved inside ImGui::Begin(), which drew its title bar over the
# menus and cut its last row off.
sg_viewer_test(golden_transform_help DISPLAY
               CHECKS --screenshot transform_help.png ${SG_GOLDEN_CHECKS}
                      --golden ${CMAKE_CURRENT_SOURCE_DIR}/viewer_transform_help.png
               ARGS ${SG_SCENES}/simple_transform.json --frames 30 --size 1280x720
                    --script ${SG_VIEWER_DATA}/help.txt)
