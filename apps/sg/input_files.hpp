// apps/sg/input_files.hpp: the files a command reads, so that none of its outputs replaces one.
//
// checkOutputIsNotInput() (arguments.hpp) compares an output with the files named on the command
// line, before anything is loaded. A scene reads more than its own file: a scene file's models,
// and every glTF file's external buffers and images (sg::SceneLoadOptions::files lists them as
// it loads), which are known only once the scene has loaded. Loading finishes before anything is
// written, so nothing else would stop `sg render -o tex.png` from replacing a texture it has
// just drawn with. The commands gather those files here, with what each is to them, and check
// every output name against them before they render or write anything.
//
// Files are compared by what they are (device and inode, symbolic links followed), not by name,
// so "./a.png", an absolute path, a link or a hard link to an input are all caught; a name that
// names no existing file is no input. Each file is looked at once, when it is added, and each
// output name costs one stat(): `sg render --frames` checks up to a million frame names.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sg::tool {

class InputFiles {
  public:
    // `role` says what the file is to the command ("the scene file", "--input", "a file the
    // scene reads"); the first role given for a file is the one its error names. A path that
    // names no file (any more) is left out.
    void add(const std::filesystem::path& path, std::string_view role);
    // Each of `paths` with the role `role`.
    void add(const std::vector<std::filesystem::path>& paths, std::string_view role);

    // Throws UsageError "-o 'tex.png' is a file the scene reads ('models/tex.png'): writing it
    // would destroy the input" when `output` names one of the files (`option` is the option
    // that named the output).
    void check(std::string_view option, const std::string& output) const;

  private:
    struct File {
        dev_t device;
        ino_t inode;
        std::string path;  // as it was added, for the message
        std::string role;
    };
    std::vector<File> files_;
};

}  // namespace sg::tool
