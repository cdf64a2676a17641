// Runs the fuzz harness over files and folders given on the command line (the seed corpus and
// tests/fuzz/regressions/, every input that ever crashed), so that any compiler checks them in the
// normal test run. Exit 0 when every input was handled; a crash fails the test by itself.
// A path that names no file or folder (or something else, such as a device), a file that cannot
// be opened and a folder without inputs (README.md does not count) fail it too (exit 1): a
// corpus that was moved or emptied would otherwise pass unseen.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

bool fail(const std::filesystem::path& path, const char* why) {
    std::fprintf(stderr, "'%s': %s\n", path.c_str(), why);
    return false;
}

// Appends the inputs `path` names (itself, or the files of a folder) to `files`.
bool collect(const std::filesystem::path& path, std::vector<std::filesystem::path>& files) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (std::filesystem::is_regular_file(status)) {
        files.push_back(path);
        return true;
    }
    if (!std::filesystem::is_directory(status))
        return fail(path, status.type() == std::filesystem::file_type::not_found
                              ? "no such file or folder"
                              : "not a regular file or folder");
    const std::size_t before = files.size();
    for (const auto& entry : std::filesystem::directory_iterator(path, error)) {
        if (entry.is_regular_file() && entry.path().filename() != "README.md")
            files.push_back(entry.path());
    }
    if (error)
        return fail(path, "cannot list the folder");
    if (files.size() == before)
        return fail(path, "a folder without inputs");
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::filesystem::path> files;
    bool ok = argc > 1;
    if (!ok)
        std::fprintf(stderr, "usage: %s FILE_OR_FOLDER...\n", argv[0]);
    for (int i = 1; i < argc; ++i)
        ok = collect(argv[i], files) && ok;
    std::size_t count = 0;
    for (const auto& file : files) {
        std::ifstream in(file, std::ios::binary);
        if (!in) {
            ok = fail(file, "cannot be opened");
            continue;
        }
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                              std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
        ++count;
    }
    std::printf("%zu inputs handled\n", count);
    return ok ? 0 : 1;
}
