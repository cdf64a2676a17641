// sg end to end on what users' files are and hold: a file that is no regular file (a named
// pipe, a folder) is refused at once by every command that reads one, where a pipe used to block
// until a writer came; bytes of a file that could cut or garble a message (NUL, ESC, ill-formed
// UTF-8) are shown as \xHH; an export is never written over its own input; an empty file name
// is a usage error; and an error of a behaviour names the behaviour, node and time.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_command.hpp"
#include "support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;

// The folder the commands run in, with the files they read; made once per process and removed
// as it ends.
const fs::path& folder() {
    static const sg::test::TempFolder made("sg_files_cli");
    static const bool filled = [] {
        const fs::path& dir = made.path();
        fs::create_directories(dir / "folder.json");
        for (const char* pipe : {"pipe.json", "pipe.gltf", "pipe.png", "pipe.txt"})
            EXPECT_EQ(::mkfifo((dir / pipe).c_str(), 0600), 0) << pipe;
        const auto write = [&](const char* name, const std::string& bytes) {
            std::ofstream(dir / name, std::ios::binary) << bytes;
        };
        const std::string nul(1, '\0');
        const std::string empty = R"({"format":"sg-scene","version":1,"nodes":[]})";
        write("nul_after.json", empty + nul + R"({"garbage)");
        write("nul_inside.json", R"({"format":"sg-scene","version":1,"nodes":[)" + nul + "]}");
        write(
            "nul_model.json",
            R"({"format":"sg-scene","version":1,"nodes":[{"name":"R","model":"robot.gltf\u0000.x"}]})");
        write(
            "bad_utf8_key.json",
            "{\"format\":\"sg-scene\",\"version\":1,\"nodes\":[{\"name\":\"A\",\"\xff\xfe\":1}]}");
        write("escape_key.json",
              R"({"format":"sg-scene","version":1,"nodes":[{"name":"A","\u001b[2J":1}]})");
        write("nul_keys.txt", "0" + nul + " down W\n");
        write("model.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"name":"A"}]})");
        fs::create_symlink("model.gltf", dir / "link.gltf");
        write(
            "orbit_singular.json",
            R"({"format":"sg-scene","version":1,"nodes":[{"name":"A","scale":0},)"
            R"({"name":"B","position":[1,0,0],"behaviours":[{"type":"Orbit","objectToOrbit":"A"}]},)"
            R"({"name":"C","scale":0,"children":[{"name":"D","behaviours":[{"type":"Orbit","objectToOrbit":"B"}]}]}]})");
        return true;
    }();
    static_cast<void>(filled);
    return made.path();
}

struct FileCase {
    const char* name;
    std::string args;  // after "sg"
    int status;
    std::string out;  // stdout and stderr together, exactly
};

void PrintTo(const FileCase& c, std::ostream* os) {
    *os << "sg " << c.args;
}

const std::string kScene = std::string("'") + SG_SCENES_DIR + "/simple_transform.json'";
const std::string kImage = std::string("'") + SG_DIFF_DIR + "/base.png'";

// clang-format off
const std::vector<FileCase> kFileCases = {
    // Named pipes and folders: refused at once (timeout: a command that blocks gives 124).
    {"ValidatePipeJson", "validate pipe.json", 1, "error: 'pipe.json': not a regular file (a named pipe)\n"},
    {"ValidatePipeGltf", "validate pipe.gltf", 1, "error: 'pipe.gltf': not a regular file (a named pipe)\n"},
    {"ValidateFolderJson", "validate folder.json", 1, "error: 'folder.json': not a regular file (a directory)\n"},
    {"DumpPipeJson", "dump pipe.json", 1, "sg dump: 'pipe.json': not a regular file (a named pipe)\n"},
    {"DumpPipeGltf", "dump pipe.gltf", 1, "sg dump: 'pipe.gltf': not a regular file (a named pipe)\n"},
    {"DumpPipeInput", "dump " + kScene + " --input pipe.txt", 1,
     "sg dump: --input: 'pipe.txt': not a regular file (a named pipe)\n"},
    {"RenderPipeJson", "render pipe.json -o x.png", 1, "sg render: 'pipe.json': not a regular file (a named pipe)\n"},
    {"RenderPipeInput", "render " + kScene + " --input pipe.txt -o x.png", 1,
     "sg render: --input: 'pipe.txt': not a regular file (a named pipe)\n"},
    {"ExportPipeGltf", "export pipe.gltf -o x.glb", 1, "sg export: 'pipe.gltf': not a regular file (a named pipe)\n"},
    {"DiffPipeExpected", "diff pipe.png " + kImage, 2, "sg diff: 'pipe.png': not a regular file (a named pipe)\n"},
    {"DiffPipeActual", "diff " + kImage + " pipe.png", 2, "sg diff: 'pipe.png': not a regular file (a named pipe)\n"},
    // An export over its own input: refused before the input is loaded (it used to be replaced).
    {"ExportOverItsInput", "export model.gltf -o model.gltf", 2,
     "sg export: -o 'model.gltf' is the scene file ('model.gltf'): writing it would destroy the input (see sg export --help)\n"},
    {"ExportOverItsInputByALink", "export model.gltf -o link.gltf", 2,
     "sg export: -o 'link.gltf' is the scene file ('model.gltf'): writing it would destroy the input (see sg export --help)\n"},
    {"ExportOverItsInputByAnotherName", "export model.gltf -o ./model.gltf", 2,
     "sg export: -o './model.gltf' is the scene file ('model.gltf'): writing it would destroy the input (see sg export --help)\n"},
    // An empty file argument (a variable left unset): a usage error that says so, where it
    // used to be a load failure of "extension ''".
    {"DumpEmptyScene", "dump ''", 2,
     "sg dump: an empty argument where the scene file should be (see sg dump --help)\n"},
    {"RenderEmptyScene", "render '' -o x.png", 2,
     "sg render: an empty argument where the scene file should be (see sg render --help)\n"},
    {"ExportEmptyScene", "export '' -o x.glb", 2,
     "sg export: an empty argument where the scene file should be (see sg export --help)\n"},
    {"ValidateEmptyFile", "validate ''", 2,
     "sg validate: an empty argument where the file should be (see sg validate --help)\n"},
    // NUL bytes: reported where they are, never taken for the end of the file.
    {"NulAfterTheDocument", "validate nul_after.json", 1,
     "error: nul_after.json: (root): invalid JSON at line 1, column 45: NUL byte, which JSON does not allow (in a string, write \\u0000)\n"},
    {"NulInTheNodes", "validate nul_inside.json", 1,
     "error: nul_inside.json: /nodes: invalid JSON at line 1, column 43: NUL byte, which JSON does not allow (in a string, write \\u0000)\n"},
    // Bytes of the file, escaped: the message goes on past a NUL, and nothing raw reaches the
    // terminal.
    {"NulInAScriptWord", "dump " + kScene + " --input nul_keys.txt", 1,
     "sg dump: nul_keys.txt:1: bad time '0\\x00' (expected seconds, e.g. 1.5)\n"},
    {"NulInAModelPath", "validate nul_model.json", 1,
     "error: nul_model.json: /nodes/0/model: 'robot.gltf\\x00.x': expected a .gltf or .glb file\n"},
    {"IllFormedUtf8Key", "validate bad_utf8_key.json", 1,
     "error: bad_utf8_key.json: /nodes/0: invalid JSON at line 1, column 56: syntax error while parsing object key - invalid string: ill-formed UTF-8 byte; last read: '\"\\xff'; expected string literal\n"},
    {"EscapeInAKey", "dump escape_key.json", 1,
     "sg dump: escape_key.json: /nodes/0/\\x1b[2J: unknown key '\\x1b[2J' (expected: behaviours, camera, children, comment, light, matrix, mesh, model, name, position, rotation, scale, scene)\n"},
    // Any error of a behaviour's update, not only NonFinite, names the behaviour, node and time.
    {"OrbitUnderAZeroScale", "dump orbit_singular.json --time 1", 1,
     "sg dump: Orbit::update() on 'C/D' at time 0.016666666666666666: Transform::setPosition(): the world matrix of 'C' is singular (a zero scale at or above it)\n"},
};
// clang-format on

class SgFiles : public ::testing::TestWithParam<FileCase> {};

TEST_P(SgFiles, RefuseOrReportAtOnce) {
    const FileCase& c = GetParam();
    const std::string command =
        "cd '" + folder().string() + "' && timeout 20 '" + SG_TOOL + "' " + c.args + " 2>&1";
    const sg::test::CommandOutcome run = sg::test::runCommand(command);
    EXPECT_EQ(run.status, c.status) << run.out;
    EXPECT_EQ(run.out, c.out);
}

INSTANTIATE_TEST_SUITE_P(Sg, SgFiles, ::testing::ValuesIn(kFileCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
