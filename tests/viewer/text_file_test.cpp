// sgview's --dump writer: whole or not at all, and errors that say why. It used to leave a
// truncated dump behind when a write failed, and to say "cannot write 'x'" without the reason.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "sg/core/error.hpp"
#include "support/temp_folder.hpp"
#include "text_file.hpp"

namespace sg::viewer {
namespace {

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string errorOf(const std::filesystem::path& path, const std::string& text) {
    try {
        writeTextFile(path, text);
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::IoError);
        return e.what();
    }
    return "(no error)";
}

TEST(TextFile, WritesAndCreatesFolders) {
    const sg::test::TempFolder dir("text_file");
    writeTextFile(dir / "a" / "b" / "dump.json", "{}\n");
    EXPECT_EQ(read(dir / "a" / "b" / "dump.json"), "{}\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "a" / "b" / "dump.json.sg-tmp"));
}

TEST(TextFile, ErrorsSayWhy) {
    const sg::test::TempFolder dir("text_file");
    std::filesystem::create_directory(dir / "folder.json");
    EXPECT_EQ(
        errorOf(dir / "folder.json", "{}"),
        "writeTextFile(): cannot write '" + (dir / "folder.json").string() + "': Is a directory");
    std::ofstream(dir / "file") << "x";
    EXPECT_EQ(errorOf(dir / "file" / "dump.json", "{}"),
              "writeTextFile(): cannot create the folder '" + (dir / "file").string() +
                  "': Not a directory");
}

TEST(TextFile, FailedWriteLeavesNoTruncatedFile) {
    const sg::test::TempFolder dir("text_file");
    const auto path = dir / "dump.json";
    writeTextFile(path, "old");
    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string message = errorOf(path, std::string(100000, 'x'));
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
    EXPECT_EQ(message,
              "writeTextFile(): cannot write '" + path.string() + ".sg-tmp': File too large");
    EXPECT_EQ(read(path), "old");
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".sg-tmp"));
}

}  // namespace
}  // namespace sg::viewer
