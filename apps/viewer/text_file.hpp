// apps/viewer/text_file.hpp: a scripted run's --dump file, written whole or not at all.
#pragma once

#include <filesystem>
#include <string_view>

namespace sg::viewer {

// Writes `text` to `path`, creating the folders on the way: to "<path>.sg-tmp" first, renamed
// to `path` once complete, so a failed write (a full disk, a file size limit) leaves no
// truncated file and whatever was at `path` stays. Throws IoError naming the file and the
// system's reason: "writeTextFile(): cannot write 'out.json': Is a directory".
void writeTextFile(const std::filesystem::path& path, std::string_view text);

}  // namespace sg::viewer
