// Scene files with bytes that are no JSON text (NUL bytes, ill-formed UTF-8) or that a message
// must not show raw (control characters a string escapes as \u0000): each is reported with its
// place, and what the file says is quoted with those bytes as \xHH, so that a message is never
// cut at a NUL, garbled, or able to drive a terminal. And files that are no regular files.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/core/error.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/io/scene_loader.hpp"
#include "support/expect_error.hpp"
#include "support/scene_file_errors.hpp"
#include "support/temp_folder.hpp"

namespace sg {
namespace {

std::string bytesErrorOf(const std::string& text) {
    return test::parseErrorOf(
        [&] { parseSceneFile(text, "test.json", BehaviourRegistry::withBuiltins()); });
}

std::string bytesWithNodes(const std::string& nodes) {
    return test::sceneFileWithNodes(nodes);
}

const std::string kEmpty = R"({"format": "sg-scene", "version": 1, "nodes": []})";
const std::string kNul(1, '\0');
const std::string kNulMessage =
    ": NUL byte, which JSON does not allow (in a string, write \\u0000)";
const std::string kNodeKeys =
    " (expected: behaviours, camera, children, comment, light, matrix, mesh, model, name, "
    "position, rotation, scale, scene)";

// clang-format off
const std::vector<test::SceneFileErrorCase> kByteCases = {
    // JSON's parser took a NUL outside a string for the end of the text: what followed was
    // never read (this loaded), or the document was "unexpected end of input" there.
    {"NulAfterTheDocument", kEmpty + kNul + R"({"garbage)",
     "(root): invalid JSON at line 1, column 50" + kNulMessage},
    {"NulAfterTheDocumentAlone", kEmpty + kNul, "(root): invalid JSON at line 1, column 50" + kNulMessage},
    {"NulInAnArray", R"({"format": "sg-scene", "version": 1, "nodes": [)" + kNul + "]}",
     "/nodes: invalid JSON at line 1, column 48" + kNulMessage},
    {"NulAfterANumber", R"({"format": "sg-scene", "version": 1)" + kNul + R"(, "nodes": []})",
     "(root): invalid JSON at line 1, column 36" + kNulMessage},
    {"NulInALiteral", bytesWithNodes(R"([{"name": "A", "mesh": {"shape": "cube", "doubleSided": tr)" + kNul + "ue}}])"),
     "/nodes/0/mesh: invalid JSON at line 1, column 105" + kNulMessage},
    {"NulOnALaterLine", "{\n  \"format\": \"sg-scene\",\n  " + kNul + "\n}",
     "(root): invalid JSON at line 3, column 3" + kNulMessage},
    // Inside a string the parser itself refuses it, naming it.
    {"NulInAString", bytesWithNodes(R"([{"name": "A)" + kNul + R"("}])"),
     "/nodes/0: invalid JSON at line 1, column 59: syntax error while parsing value - invalid string: control character U+0000 (NUL) must be escaped to \\u0000; last read: '\"A<U+0000>'"},
    // Ill-formed UTF-8 is refused; the message shows the bytes it read as \xHH.
    {"IllFormedUtf8Key", bytesWithNodes("[{\"name\": \"A\", \"\xff\xfe\": 1}]"),
     "/nodes/0: invalid JSON at line 1, column 63: syntax error while parsing object key - invalid string: ill-formed UTF-8 byte; last read: '\"\\xff'; expected string literal"},
    {"OverlongUtf8Name", bytesWithNodes("[{\"name\": \"\xc0\xaf\"}]"),
     "/nodes/0: invalid JSON at line 1, column 58: syntax error while parsing value - invalid string: ill-formed UTF-8 byte; last read: '\"\\xc0'"},
    // Valid JSON that spells control characters with \u escapes: quoted as \xHH, in keys,
    // pointers and values alike (a raw NUL ended the message at "'robot.gltf").
    {"NulInAModelPath", bytesWithNodes(R"([{"name": "R", "model": "robot.gltf\u0000.x"}])"),
     "/nodes/0/model: 'robot.gltf\\x00.x': expected a .gltf or .glb file"},
    {"EscapeInAKey", bytesWithNodes(R"([{"name": "A", "\u001b[2J": 1}])"),
     "/nodes/0/\\x1b[2J: unknown key '\\x1b[2J'" + kNodeKeys},
    {"NulInADuplicateName", bytesWithNodes(R"([{"name": "a\u0000b"}, {"name": "a\u0000b"}])"),
     "/nodes/1/name: another node at the top level (/nodes/0) is named 'a\\x00b' too; sibling names must differ so that paths are unique"},
    {"C1ControlInAShape", bytesWithNodes(R"([{"name": "A", "mesh": {"shape": "cube\u009b"}}])"),
     "/nodes/0/mesh/shape: unknown shape 'cube\\xc2\\x9b' (expected one of cube, plane, quad, sphere, capsule, cylinder)"},
    {"NulInAReference", bytesWithNodes(R"([{"name": "A", "behaviours": [{"type": "Orbit", "objectToOrbit": "A\u0000"}]}])"),
     "/nodes/0/behaviours/0/objectToOrbit: no node at path 'A\\x00'"},
    {"TabInADuplicateKey", bytesWithNodes(R"([{"name": "A", "a\tb": 1, "a\tb": 2}])"),
     "/nodes/0/a\\x09b: duplicate key 'a\\x09b'"},
};
// clang-format on

class SceneFileBytes : public ::testing::TestWithParam<test::SceneFileErrorCase> {};

TEST_P(SceneFileBytes, AreReportedWithTheirPlaceAndShownEscaped) {
    EXPECT_EQ(bytesErrorOf(GetParam().json), "test.json: " + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(SceneFile, SceneFileBytes, ::testing::ValuesIn(kByteCases),
                         [](const auto& info) { return std::string(info.param.name); });

// Valid UTF-8 is shown as it is; only what could garble a message is escaped.
TEST(SceneFileBytes, ValidUtf8IsShownAsItIs) {
    EXPECT_EQ(bytesErrorOf(bytesWithNodes(R"([{"name": "Étoile/Soleil"}])")),
              "test.json: /nodes/0/name: name 'Étoile/Soleil' contains '/', which separates the "
              "names in a path");
}

// Refused before anything opens them: open() on a named pipe waits for a writer, which may never
// come. (alarm: should the check go, the test fails instead of hanging.)
TEST(SceneFileBytes, OnlyRegularFilesLoad) {
    const test::TempFolder dir;
    const std::filesystem::path json = dir / "pipe.json";
    const std::filesystem::path gltf = dir / "pipe.gltf";
    for (const std::filesystem::path& pipe : {json, gltf}) {
        ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0) << pipe;
    }
    const BehaviourRegistry registry = BehaviourRegistry::withBuiltins();
    ::alarm(30);
    EXPECT_TRUE(test::throwsError(
        [&] { loadSceneFile(json, registry); }, ErrorCode::IoError,
        "loadSceneFile(): '" + json.string() + "': not a regular file (a named pipe)"));
    EXPECT_TRUE(test::throwsError(
        [&] { loadScene(json, registry); }, ErrorCode::IoError,
        "loadSceneFile(): '" + json.string() + "': not a regular file (a named pipe)"));
    EXPECT_TRUE(test::throwsError(
        [&] { loadScene(gltf, registry); }, ErrorCode::IoError,
        "importGltf(): '" + gltf.string() + "': not a regular file (a named pipe)"));
    const std::filesystem::path folder = dir / "folder.json";
    std::filesystem::create_directory(folder);
    EXPECT_TRUE(test::throwsError(
        [&] { loadSceneFile(folder, registry); }, ErrorCode::IoError,
        "loadSceneFile(): '" + folder.string() + "': not a regular file (a directory)"));
    ::alarm(0);
}

}  // namespace
}  // namespace sg
