// A folder of a test's own for the files it writes: under testing::TempDir(), named after the
// process and the running test (the ci and asan suites, and the cases of one suite, run at the
// same time), emptied when it is made (whatever an earlier process of that id left there, a
// plain file included) and removed with all it holds when it goes out of scope.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include <gtest/gtest.h>

namespace sg::test {

class TempFolder {
  public:
    // Named after the running test ("Suite.Case"); `tag` names it where no test runs (a folder
    // made once per process).
    TempFolder() : TempFolder(runningTestName()) {}
    explicit TempFolder(std::string_view tag)
        : path_(std::filesystem::path(::testing::TempDir()) /
                ("sg_" + std::to_string(::getpid()) + "_" + fileName(tag))) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempFolder() {
        std::error_code ignored;  // a destructor must not throw; the folder is gone or not
        std::filesystem::remove_all(path_, ignored);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }
    operator const std::filesystem::path&() const { return path_; }  // NOLINT: as a path
    std::filesystem::path operator/(const std::filesystem::path& name) const {
        return path_ / name;
    }

  private:
    static std::string runningTestName() {
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        if (test == nullptr)
            return "no_test";
        return std::string(test->test_suite_name()) + "." + test->name();
    }
    // Typed and parameterized tests have '/' in their names.
    static std::string fileName(std::string_view tag) {
        std::string name(tag);
        for (char& c : name) {
            if (c == '/')
                c = '_';
        }
        return name;
    }

    std::filesystem::path path_;
};

}  // namespace sg::test
