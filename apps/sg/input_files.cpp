#include "input_files.hpp"

#include <sys/stat.h>

#include "arguments.hpp"

namespace sg::tool {

void InputFiles::add(const std::filesystem::path& path, std::string_view role) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        return;  // no file: nothing there to destroy
    for (const File& file : files_) {
        if (file.device == info.st_dev && file.inode == info.st_ino)
            return;  // listed already (a model placed twice, a texture of two materials)
    }
    // Normal form for the message: the loader looks a model's files up as "./tex.png".
    files_.push_back(
        {info.st_dev, info.st_ino, path.lexically_normal().string(), std::string(role)});
}

void InputFiles::add(const std::vector<std::filesystem::path>& paths, std::string_view role) {
    for (const std::filesystem::path& path : paths)
        add(path, role);
}

void InputFiles::check(std::string_view option, const std::string& output) const {
    struct stat info {};
    if (files_.empty() || ::stat(output.c_str(), &info) != 0)
        return;  // no such file yet: then it is no input
    for (const File& file : files_) {
        if (file.device == info.st_dev && file.inode == info.st_ino)
            refuseOutputOverInput(option, output, file.path, file.role);
    }
}

}  // namespace sg::tool
