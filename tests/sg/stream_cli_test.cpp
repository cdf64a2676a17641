// sg end to end on its standard streams: what `sg rotation` does with hostile input (deep
// nesting, huge lines, a folder), that every command notices when stdout cannot be written, and
// that `sg rotation` answers each request before it waits for the next (a request-response
// loop through pipes must not deadlock).
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.hpp"
#include "support/temp_folder.hpp"

namespace {

using Outcome = sg::test::CommandOutcome;

// Runs `sh -c command` (SG stands for the tool) and collects what it writes to stdout.
Outcome shell(const std::string& command) {
    std::string line = command;
    for (std::size_t at; (at = line.find("SG")) != std::string::npos;)
        line.replace(at, 2, std::string("\"") + SG_TOOL + "\"");
    return sg::test::runCommand(line);
}

std::string writeFile(const sg::test::TempFolder& dir, const std::string& name,
                      const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

const std::string kGoodLine = R"({"id": 2, "from": "quat", "value": [0, 0, 0, 1], "to": ["quat"]})"
                              "\n";
const std::string kGoodAnswer = R"({"id":2,"quat":[0.0,0.0,0.0,1.0]})"
                                "\n";

TEST(RotationCli, DeepNestingIsAnErrorLineAndTheToolGoesOn) {
    const std::size_t depth = 100'000;  // crashed the tool (exit 139)
    const sg::test::TempFolder dir;
    const std::string path =
        writeFile(dir, "deep.jsonl",
                  R"({"id": )" + std::string(depth, '[') + std::string(depth, ']') +
                      R"(, "from": "quat", "value": [0, 0, 0, 1], "to": ["quat"]})"
                      "\n" +
                      kGoodLine);
    const Outcome run = shell("SG rotation < '" + path + "'");
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(run.out, R"({"id":null,"error":"field 'id': nested more than 64 levels deep"})"
                       "\n" +
                           kGoodAnswer);
}

TEST(RotationCli, OverlongLineIsAnErrorLineAndTheToolGoesOn) {
    const sg::test::TempFolder dir;
    const std::string path = writeFile(
        dir, "long.jsonl", R"({"id": ")" + std::string(3 << 20, 'x') + "\"}\n" + kGoodLine);
    // (No address-space limit here: the sanitizer build reserves terabytes of it. The reader
    // keeps at most the cap of a line: line_reader_test.)
    const Outcome run = shell("SG rotation < '" + path + "'");
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(
        run.out,
        R"x({"id":null,"error":"line is longer than 1048576 bytes (the cap; see sg rotation --help)"})x"
        "\n" +
            kGoodAnswer);
}

TEST(RotationCli, FolderAsStdinIsAnError) {
    const Outcome run = shell("SG rotation < / 2>&1");
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(run.out, "sg rotation: standard input is a directory, not JSON Lines\n");
}

TEST(RotationCli, NulByteIsAnErrorLine) {
    const Outcome run = shell(
        R"(printf '{"id":1,"from":"quat","value":[0,0,0,1],"to":["quat"]}\0{"id":2}\n' | SG rotation)");
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(run.out, R"({"id":1,"error":"line holds a NUL byte at column 55"})"
                       "\n");
}

// Every command that prints to stdout fails when stdout cannot be written, with a message on
// stderr and its failure status (sg diff's is 2: its 1 means "the images differ").
TEST(StandardOutput, WriteFailuresAreErrors) {
    const std::string scene = std::string("'") + SG_SCENES_DIR + "/simple_solar.json'";
    const sg::test::TempFolder dir;
    const std::string requests = writeFile(dir, "requests.jsonl", kGoodLine);
    struct Case {
        std::string arguments, command;
        int status;
    };
    const Case cases[] = {
        {"rotation < '" + requests + "'", "rotation", 0},
        {"dump " + scene, "dump", 0},
        {"validate " + scene, "validate", 0},
        {"rotation --help", "rotation", 0},
        {"help", "help", 0},
        {"diff '" + std::string(SG_DIFF_DIR) + "/base.png' '" + SG_DIFF_DIR + "/base.png'", "diff",
         1},
    };
    for (const Case& c : cases) {
        const Outcome fine = shell("SG " + c.arguments + " > /dev/null");
        EXPECT_EQ(fine.status, 0) << c.arguments;
        const Outcome full = shell("SG " + c.arguments + " 2>&1 > /dev/full");
        EXPECT_EQ(full.status, c.command == "diff" ? 2 : 1) << c.arguments;
        EXPECT_EQ(full.out,
                  "sg " + c.command + ": cannot write standard output (No space left on device)\n")
            << c.arguments;
    }
}

// Sends one request at a time and waits for its answer, as a program driving the tool does.
TEST(RotationCli, AnswersEachRequestBeforeWaiting) {
    int toTool[2], fromTool[2];
    ASSERT_EQ(pipe(toTool), 0);
    ASSERT_EQ(pipe(fromTool), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        dup2(toTool[0], STDIN_FILENO);
        dup2(fromTool[1], STDOUT_FILENO);
        for (int fd : {toTool[0], toTool[1], fromTool[0], fromTool[1]})
            close(fd);
        execl(SG_TOOL, SG_TOOL, "rotation", static_cast<char*>(nullptr));
        _exit(127);
    }
    close(toTool[0]);
    close(fromTool[1]);
    for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(write(toTool[1], kGoodLine.data(), kGoodLine.size()), ssize_t(kGoodLine.size()));
        std::string answer;
        while (answer.find('\n') == std::string::npos) {
            pollfd ready{fromTool[0], POLLIN, 0};
            ASSERT_EQ(poll(&ready, 1, 10'000), 1) << "no answer to request " << i << " in 10 s";
            char buffer[256];
            const ssize_t n = read(fromTool[0], buffer, sizeof buffer);
            ASSERT_GT(n, 0);
            answer.append(buffer, std::size_t(n));
        }
        EXPECT_EQ(answer, kGoodAnswer);
    }
    close(toTool[1]);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    close(fromTool[0]);
}

}  // namespace
