#include "io/scene_file_model.hpp"

#include <filesystem>
#include <system_error>

#include "core/in_quotes.hpp"
#include "io/relative_path.hpp"
#include "sg/core/ascii_case.hpp"
#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"

namespace sg::scenefile {
namespace {

using json::JsonValue;

// Where the file system was asked for the model, absolute and quoted: the folder is the scene
// file's (the link's, for a scene opened through one), which a reader of the message, perhaps in
// another working directory, cannot tell from the path as written. Lexically normal ("./" and
// doubled separators dropped; ".." was refused before). In full unless the path as written is so
// long that its own quotation was cut.
std::string triedPath(const std::filesystem::path& folder, const std::string& path) {
    std::error_code error;
    std::filesystem::path base = std::filesystem::absolute(folder.empty() ? "." : folder, error);
    if (error)
        base = folder;
    const std::string tried = (base / path).lexically_normal().string();
    if (path.size() > kQuotedBytes)
        return inQuotes(tried);
    std::string out;
    out += '\'';
    out += printable(tried);
    out += '\'';
    return out;
}

// The same rules as for a glTF's file URIs: relative, no "..", resolving (symbolic links
// followed) inside the folder to a regular file.
std::filesystem::path resolveModelPath(const JsonValue& model, const SceneFileOptions& options) {
    const std::string path = model.string();
    const auto fail = [&](const std::string& what) { model.fail(inQuotes(path) + ": " + what); };
    if (path.empty())
        model.fail("empty path: give a .gltf or .glb file relative to the scene file's folder");
    if (path.find("://") != std::string::npos)
        fail("only relative file paths are allowed");
    if (io::isAbsolutePath(path))
        fail("absolute paths are not allowed: a model is relative to the scene file's folder");
    if (io::hasParentSegment(path))
        fail("'..' is not allowed: a model must stay inside the scene file's folder");
    const std::string extension = asciiLowerCase(std::filesystem::path(path).extension().string());
    if (extension != ".gltf" && extension != ".glb")
        fail("expected a .gltf or .glb file");
    if (!options.modelFolder)
        fail("a scene file read from memory cannot load models (load it from its file)");
    const std::filesystem::path folder = *options.modelFolder;
    std::filesystem::path file = folder / path;  // not const: returned by move
    if (const std::string problem = io::fileInsideProblem(folder, file, "the scene file's folder");
        !problem.empty())
        fail(problem + " (looked for " + triedPath(folder, path) + ")");
    return file;
}

GltfSceneChoice readSceneChoice(const JsonValue& value) {
    if (value.json().is_string()) {
        std::string name = value.string();
        if (name.empty())
            value.fail("empty scene name");
        return name;
    }
    if (!value.json().is_number()) {
        value.fail("expected a scene index (a whole number) or name (a string), got " +
                   std::string(json::describeKind(value.json())));
    }
    const int index = value.integer();
    if (index < 0)
        value.fail("scene index " + std::to_string(index) + " is negative");
    return std::size_t(index);
}

}  // namespace

std::vector<std::string> importModel(Scene& scene, const Transform& node, const JsonValue& model,
                                     const std::optional<JsonValue>& sceneChoice,
                                     const SceneFileOptions& options) {
    GltfImportOptions gltf;
    if (sceneChoice)
        gltf.scene = readSceneChoice(*sceneChoice);
    const std::filesystem::path file = resolveModelPath(model, options);
    gltf.warnings = options.warnings;
    gltf.files = options.files;
    const std::size_t before = node.childCount();
    try {
        importGltfInto(scene, node, file, gltf);
    } catch (const Error& e) {
        // The scene file's place first, then the glTF's own "<file>: <pointer>: <what>". A
        // model that does not load (or has no such scene) is a ParseError of the scene file;
        // an unreadable file or a required extension we lack keep their codes.
        const ErrorCode code = e.code() == ErrorCode::IoError || e.code() == ErrorCode::Unsupported
                                   ? e.code()
                                   : ErrorCode::ParseError;
        throw Error(
            code, model.source() + ": " + json::displayPointer(model.pointer()) + ": " + e.what());
    }
    std::vector<std::string> names;
    for (std::size_t i = before; i < node.childCount(); ++i)
        names.push_back(node.child(i).name());
    return names;
}

}  // namespace sg::scenefile
