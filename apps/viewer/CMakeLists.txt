# sgview: the interactive viewer (GLFW window, OpenGL 3.3 core, Dear ImGui panels).
#
# sg_viewer_core holds everything that needs no window or GPU (options, asset lookup, loading,
# key bindings, clock, session, orbit camera, picking, Euler editing, overlay geometry), so that
# tests/viewer can unit-test it; sgview adds the window, the UI and the main loop.
# It links libGL through GLFW and Dear ImGui's OpenGL back end, never libOSMesa (both export
# gl*): the renderer takes its functions from glfwGetProcAddress.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(sg_viewer_core STATIC
    asset_locator.cpp
    edit_checks.cpp
    euler_editor.cpp
    frame_stats.cpp
    hierarchy_rows.cpp
    interpolation_demo.cpp
    key_bindings.cpp
    key_relay.cpp
    load_viewer_scene.cpp
    orbit_camera.cpp
    overlay_geometry.cpp
    picking.cpp
    render_size.cpp
    time_control.cpp
    viewer_options.cpp
    viewer_session.cpp
    # The option syntax the sg tool's subcommands share, compiled in rather than linked: sg_tool
    # links libOSMesa, which must not meet libGL in one process.
    ${PROJECT_SOURCE_DIR}/apps/sg/arguments.cpp
    ${PROJECT_SOURCE_DIR}/apps/sg/input_files.cpp
    ${PROJECT_SOURCE_DIR}/apps/sg/tool_output.cpp)
target_include_directories(sg_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/apps/sg)
# GLFW's header only, for its key codes (key_bindings.cpp); the library is sgview's.
target_include_directories(sg_viewer_core PRIVATE ${GLFW3_INCLUDE_DIRS})
target_link_libraries(sg_viewer_core PUBLIC sg::render PRIVATE sg_build_flags)
# The build tree's assets, for a sgview run from the build tree (asset_locator.hpp).
target_compile_definitions(sg_viewer_core PRIVATE
    SG_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# The Dear ImGui helpers the panels share (ui_fields.hpp) and the panels' layout with the view's
# rectangle (panel_layout.hpp), apart so that tests/viewer can drive them through ImGui (or
# compute them) without a window.
add_library(sg_viewer_ui STATIC panel_layout.cpp ui_fields.cpp)
target_include_directories(sg_viewer_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sg_viewer_ui PUBLIC sg_viewer_core PkgConfig::IMGUI PRIVATE sg_build_flags)

add_executable(sgview
    behaviour_panel.cpp
    glfw_window.cpp
    help_overlay.cpp
    hierarchy_panel.cpp
    imgui_layer.cpp
    inspector_panel.cpp
    interpolation_panel.cpp
    lsan_suppressions.cpp
    main.cpp
    main_menu.cpp
    scene_overlays.cpp
    screenshot.cpp
    stats_panel.cpp
    status_bar.cpp
    time_panel.cpp
    view_mouse.cpp
    view_target.cpp
    viewer_app.cpp)
# libimgui.a holds every back end; only the GLFW and OpenGL 3 ones are pulled in. Its OpenGL 3
# loader dlopen()s libGL, its font code uses stb_truetype from libstb (the pkg-config file's
# Requires), and the GLFW back end needs libglfw, which therefore comes after it.
target_link_libraries(sgview PRIVATE sg_viewer_core sg_viewer_ui PkgConfig::IMGUI PkgConfig::GLFW3
                      ${CMAKE_DL_LIBS} sg_build_flags)
install(TARGETS sgview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
