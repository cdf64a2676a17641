// sg/io/regular_file.hpp: the check a loader makes before it opens a file a user named, shared
// by the engine's loaders and the tools, so that they refuse the same files with one message.
//
// It is made with stat(), before anything opens the file: open() on a named pipe waits for a
// writer, which may never come (`sg validate f.json` hung on a FIFO), a folder opens but reads as
// nothing or fails with an odd error ("Operation not supported"), and a device may never end.
#pragma once

#include <filesystem>
#include <string_view>

namespace sg {

// Throws IoError "<function>: '<path>': not a regular file (a named pipe)" (the kind in brackets:
// a directory, a named pipe, a socket, a character or block device) when `path` names something
// that is not a regular file, symbolic links followed. Does nothing for a regular file or a path
// that names nothing: opening it then says why. An empty `function` leaves out "<function>: ".
void requireRegularFile(const std::filesystem::path& path, std::string_view function);

}  // namespace sg
