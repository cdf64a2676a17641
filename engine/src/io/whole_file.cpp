#include "sg/io/whole_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <system_error>

#include "sg/core/error.hpp"

namespace sg {
namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void writeWholeFile(const std::filesystem::path& path, std::span<const std::byte> bytes,
                    std::string_view where, MissingFolders folders) {
    const auto fail = [&](const std::string& what, const std::string& reason) {
        throw Error(ErrorCode::IoError, std::string(where) + ": " + what + ": " + reason);
    };
    if (folders == MissingFolders::Create && path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec)
            fail("cannot create the folder '" + path.parent_path().string() + "'", ec.message());
    }
    std::filesystem::path temporary = path;
    temporary += ".sg-tmp";
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(temporary.c_str(), "wb"));
    if (!file)
        fail("cannot create '" + path.string() + "'", std::strerror(errno));
    // errno is read before remove(), which may set it too.
    const auto failWriting = [&] {
        const std::string reason = std::strerror(errno);
        file.reset();
        std::remove(temporary.c_str());
        fail("cannot write '" + path.string() + "'", reason);
    };
    if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
        failWriting();
    if (std::fclose(file.release()) != 0)
        failWriting();
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
        failWriting();
}

}  // namespace sg
