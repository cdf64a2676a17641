// The scene and key script a subcommand works on, loaded the one way every subcommand does, so
// that `sg dump`, `sg render` and `sg export` accept the same files and report them alike.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sg/io/input_script.hpp"
#include "sg/scene/scene.hpp"

namespace sg::tool {

// A .json scene file, .gltf or .glb (by extension), with the built-in behaviours; `gltfScene`
// is the --scene value (empty: the file's default scene). Warnings go to stderr, one a line, as
// "sg <command>: warning: ...". Throws sg::Error as loadScene() does, and IoError "'f.json': not
// a regular file (a named pipe)" (sg/io/regular_file.hpp) before opening anything else. `files`,
// when set, gets every file the load read (sg::SceneLoadOptions::files), for input_files.hpp.
Scene loadCommandScene(std::string_view command, const std::string& path,
                       std::string_view gltfScene,
                       std::vector<std::filesystem::path>* files = nullptr);

// The --input script when one was given, else nothing. Throws sg::Error for a bad script, and
// IoError "--input 'keys' is a directory, not a key script file" for a folder, "--input: 'f':
// not a regular file (a named pipe)" for anything else that is no file.
std::optional<InputScript> loadInputScript(const std::optional<std::string>& path);

}  // namespace sg::tool
