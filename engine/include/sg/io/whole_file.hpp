// sg/io/whole_file.hpp: writing an output file whole or not at all.
//
// Every file sg writes (PNG images, glTF exports, sgview's dumps) goes through writeWholeFile():
// the bytes go to "<path>.sg-tmp" first, which is renamed over `path` only once it is complete.
// So a write that fails half way (a full disk, a file size limit) leaves no truncated file under
// the output name for the next step of a pipeline to read, and an older file there stays as it
// was. Pitfall: two processes writing the same path at once share the temporary name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace sg {

// Whether writeWholeFile() makes the folders on the way to `path` that do not exist yet.
enum class MissingFolders : std::uint8_t { Fail, Create };

// Errors are IoError, prefixed "<where>: " and ending in the system's reason:
//   "cannot create the folder '<folder>': Not a directory"  (MissingFolders::Create only)
//   "cannot create '<path>': No such file or directory"     (the file could not be opened)
//   "cannot write '<path>': File too large"                 (writing, closing or renaming it)
void writeWholeFile(const std::filesystem::path& path, std::span<const std::byte> bytes,
                    std::string_view where, MissingFolders folders = MissingFolders::Fail);

}  // namespace sg
