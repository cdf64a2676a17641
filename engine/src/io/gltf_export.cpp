// The glTF writer's public functions (sg/io/gltf_export.hpp): the .gltf and .glb containers and
// writing the file.
#include "sg/io/gltf_export.hpp"
#include "sg/core/ascii_case.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "io/gltf_export_document.hpp"
#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/io/whole_file.hpp"

namespace sg {
namespace {

using gltfexport::Json;

// glTF's binary data is little-endian, and the buffer is written straight from memory.
static_assert(std::endian::native == std::endian::little, "the glTF writer assumes little-endian");

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char kDigits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v =
            std::uint32_t(bytes[i]) << 16 | std::uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
        out += kDigits[v >> 18];
        out += kDigits[(v >> 12) & 63];
        out += kDigits[(v >> 6) & 63];
        out += kDigits[v & 63];
    }
    if (i < bytes.size()) {
        const bool two = i + 1 < bytes.size();
        const std::uint32_t v =
            std::uint32_t(bytes[i]) << 16 | (two ? std::uint32_t(bytes[i + 1]) << 8 : 0);
        out += kDigits[v >> 18];
        out += kDigits[(v >> 12) & 63];
        out += two ? kDigits[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string dumpJson(const Json& json, int indent) {
    // Names come from scene files and glTF files, both UTF-8 already; replace keeps a stray
    // invalid byte from failing the export.
    return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8)
        out.push_back(std::uint8_t(v >> shift));
}

// The export never writes a file the importer refuses for its size (kMaxGltfFileBytes, well
// under the 4 GiB a .glb's 32-bit length can say).
void refuseOversized(std::size_t bytes, bool atLeast, std::size_t maxFileBytes,
                     const std::string& where) {
    if (bytes <= maxFileBytes)
        return;
    throw Error(ErrorCode::Unsupported, where + ": the file would be " +
                                            (atLeast ? "at least " : "") + std::to_string(bytes) +
                                            " bytes, more than the " +
                                            std::to_string(maxFileBytes) +
                                            " that sg reads of a glTF file; split the scene");
}

std::vector<std::uint8_t> glb(const gltfexport::GltfDocument& document, std::size_t maxFileBytes,
                              const std::string& where) {
    std::string json = dumpJson(document.json, -1);
    json.resize((json.size() + 3) & ~std::size_t(3), ' ');  // JSON chunk padded with spaces
    const std::size_t binPadded = (document.bin.size() + 3) & ~std::size_t(3);
    const std::size_t total = 12 + 8 + json.size() + (document.bin.empty() ? 0 : 8 + binPadded);
    static_assert(kMaxGltfFileBytes <= std::numeric_limits<std::uint32_t>::max());
    refuseOversized(total, false, maxFileBytes, where);  // callers pass at most kMaxGltfFileBytes
    std::vector<std::uint8_t> out;
    out.reserve(total);
    appendU32(out, kGlbMagic);
    appendU32(out, kGlbVersion);
    appendU32(out, std::uint32_t(total));
    appendU32(out, std::uint32_t(json.size()));
    appendU32(out, kChunkJson);
    out.insert(out.end(), json.begin(), json.end());
    if (!document.bin.empty()) {
        appendU32(out, std::uint32_t(binPadded));
        appendU32(out, kChunkBin);
        out.insert(out.end(), document.bin.begin(), document.bin.end());
        out.resize(total, 0);
    }
    return out;
}

// The first NaN or infinite number in the document ("" when there is none), as a JSON pointer:
// JSON has no such numbers (nlohmann writes null), so none may reach the file whatever part of
// the writer made it.
std::string firstNonFinite(const Json& json, const std::string& at) {
    if (json.is_number_float())
        return std::isfinite(json.get<double>()) ? "" : (at.empty() ? "/" : at);
    if (json.is_array()) {
        for (std::size_t i = 0; i < json.size(); ++i) {
            if (std::string found = firstNonFinite(json[i], at + "/" + std::to_string(i));
                !found.empty())
                return found;
        }
    } else if (json.is_object()) {
        for (const auto& [key, value] : json.items()) {
            if (std::string found = firstNonFinite(value, at + "/" + key); !found.empty())
                return found;
        }
    }
    return "";
}

void refuseNonFinite(const Json& json, const std::string& where) {
    const std::string at = firstNonFinite(json, "");
    if (at.empty())
        return;
    std::string node;
    if (at.starts_with("/nodes/")) {
        const std::size_t index = std::stoul(at.substr(7));
        const Json& n = json["nodes"][index];
        if (n.contains("name") && n["name"].is_string())
            node = " (node '" + n["name"].get<std::string>() + "')";
    }
    throw Error(ErrorCode::NonFinite,
                where + ": " + at + node + ": NaN or infinite, which glTF cannot hold");
}

}  // namespace

namespace gltfexport {

std::vector<std::uint8_t> encodeWithin(const Scene& scene, GltfContainer container,
                                       const GltfExportOptions& options, const std::string& where,
                                       std::size_t maxFileBytes) {
    // TransformTree's traversal is non-const only because it may rebuild its layout cache;
    // nothing observable about the scene changes here.
    Scene& readable = const_cast<Scene&>(scene);
    gltfexport::GltfDocument document = gltfexport::buildDocument(readable, options, where);
    refuseNonFinite(document.json, where);
    if (!document.bin.empty()) {
        Json buffer = {{"byteLength", document.bin.size()}};
        if (container == GltfContainer::Json) {
            // The buffer's text alone may be over the limit: refused before it is made.
            constexpr std::string_view kPrefix = "data:application/octet-stream;base64,";
            refuseOversized(kPrefix.size() + (document.bin.size() + 2) / 3 * 4, true, maxFileBytes,
                            where);
            buffer["uri"] = std::string(kPrefix) + base64(document.bin);
        }
        document.json["buffers"] = Json::array({std::move(buffer)});
    }
    if (container == GltfContainer::Binary)
        return glb(document, maxFileBytes, where);
    const std::string text = dumpJson(document.json, 2) + "\n";
    refuseOversized(text.size(), false, maxFileBytes, where);
    return {text.begin(), text.end()};
}

}  // namespace gltfexport

std::vector<std::uint8_t> encodeGltf(const Scene& scene, GltfContainer container,
                                     const GltfExportOptions& options) {
    return gltfexport::encodeWithin(scene, container, options, "encodeGltf()", kMaxGltfFileBytes);
}

void exportGltf(const Scene& scene, const std::filesystem::path& out,
                const GltfExportOptions& options) {
    const std::string where = "exportGltf(): '" + out.string() + "'";
    const std::string ext = asciiLowerCase(out.extension().string());
    if (ext != ".gltf" && ext != ".glb") {
        throw Error(ErrorCode::Unsupported, where + ": unknown extension '" +
                                                out.extension().string() +
                                                "' (expected .gltf or .glb)");
    }
    const GltfContainer container = ext == ".glb" ? GltfContainer::Binary : GltfContainer::Json;
    const std::vector<std::uint8_t> bytes =
        gltfexport::encodeWithin(scene, container, options, where, kMaxGltfFileBytes);
    writeWholeFile(out, std::as_bytes(std::span(bytes)), where, MissingFolders::Create);
}

}  // namespace sg
