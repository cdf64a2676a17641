// writeWholeFile(): whole or not at all, and errors that say why. sgview's dump, the PNG writer
// and the glTF exporter each had their own writer; two left a truncated file behind when a write
// failed, and one said "cannot write 'x'" without the reason.
#include "sg/io/whole_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>

#include "sg/core/error.hpp"
#include "support/file_size_limit.hpp"
#include "support/temp_folder.hpp"

namespace sg {
namespace {

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const std::filesystem::path& path, const std::string& text,
           MissingFolders folders = MissingFolders::Fail) {
    writeWholeFile(path, std::as_bytes(std::span(text)), "test()", folders);
}

std::string errorOf(const std::filesystem::path& path, const std::string& text,
                    MissingFolders folders = MissingFolders::Fail) {
    try {
        write(path, text, folders);
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::IoError);
        return e.what();
    }
    return "(no error)";
}

TEST(WholeFile, WritesAndCreatesFoldersWhenAsked) {
    const test::TempFolder dir("whole_file");
    write(dir / "a" / "b" / "dump.json", "{}\n", MissingFolders::Create);
    EXPECT_EQ(read(dir / "a" / "b" / "dump.json"), "{}\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "a" / "b" / "dump.json.sg-tmp"));
    write(dir / "a" / "b" / "dump.json", "replaced");
    EXPECT_EQ(read(dir / "a" / "b" / "dump.json"), "replaced");
    write(dir / "empty", "");
    EXPECT_EQ(read(dir / "empty"), "");
}

TEST(WholeFile, ErrorsSayWhy) {
    const test::TempFolder dir("whole_file");
    EXPECT_EQ(errorOf(dir / "no" / "such" / "x.png", "x"),
              "test(): cannot create '" + (dir / "no" / "such" / "x.png").string() +
                  "': No such file or directory");
    std::filesystem::create_directory(dir / "folder.json");
    EXPECT_EQ(errorOf(dir / "folder.json", "{}"),
              "test(): cannot write '" + (dir / "folder.json").string() + "': Is a directory");
    EXPECT_FALSE(std::filesystem::exists(dir / "folder.json.sg-tmp"));
    std::ofstream(dir / "file") << "x";
    EXPECT_EQ(
        errorOf(dir / "file" / "dump.json", "{}", MissingFolders::Create),
        "test(): cannot create the folder '" + (dir / "file").string() + "': Not a directory");
}

// A write that fails half way (a file size limit here; a full disk alike) keeps the older file
// and leaves no temporary one.
TEST(WholeFile, FailedWriteLeavesNoTruncatedFile) {
    const test::TempFolder dir("whole_file");
    const auto path = dir / "dump.json";
    write(path, "old");
    std::string message;
    test::withFileSizeLimit(1024, [&] { message = errorOf(path, std::string(100000, 'x')); });
    EXPECT_EQ(message, "test(): cannot write '" + path.string() + "': File too large");
    EXPECT_EQ(read(path), "old");
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".sg-tmp"));
}

}  // namespace
}  // namespace sg
