#include "text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "sg/core/error.hpp"

namespace sg::viewer {

namespace fs = std::filesystem;

void writeTextFile(const fs::path& path, std::string_view text) {
    const auto fail = [](const std::string& what, const std::string& reason) {
        throw Error(ErrorCode::IoError, "writeTextFile(): " + what + ": " + reason);
    };
    if (path.has_parent_path()) {
        std::error_code ec;
        fs::create_directories(path.parent_path(), ec);
        if (ec)
            fail("cannot create the folder '" + path.parent_path().string() + "'", ec.message());
    }
    fs::path temporary = path;
    temporary += ".sg-tmp";
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr)
        fail("cannot create '" + path.string() + "'", std::strerror(errno));
    const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    std::string reason = written ? "" : std::strerror(errno);
    if (std::fclose(file) != 0 && written)
        reason = std::strerror(errno);
    if (!reason.empty()) {
        std::remove(temporary.c_str());
        fail("cannot write '" + temporary.string() + "'", reason);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        reason = std::strerror(errno);
        std::remove(temporary.c_str());
        fail("cannot write '" + path.string() + "'", reason);
    }
}

}  // namespace sg::viewer
