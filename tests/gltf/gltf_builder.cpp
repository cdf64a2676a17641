#include "gltf_builder.hpp"

namespace sg::test {

GltfBuilder::GltfBuilder() {
    doc = {{"asset", {{"version", "2.0"}}},
           {"scene", 0},
           {"scenes",
            nlohmann::json::array({nlohmann::json::object({{"nodes", nlohmann::json::array()}})})},
           {"nodes", nlohmann::json::array()}};
}

int GltfBuilder::addView(const void* data, std::size_t bytes, std::size_t stride) {
    while (bin.size() % 4 != 0)
        bin.push_back(0);
    const std::size_t offset = bin.size();
    const auto* begin = static_cast<const std::uint8_t*>(data);
    bin.insert(bin.end(), begin, begin + bytes);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (stride != 0)
        view["byteStride"] = stride;
    doc["bufferViews"].push_back(view);
    return int(doc["bufferViews"].size()) - 1;
}

int GltfBuilder::addNode(nlohmann::json node) {
    doc["nodes"].push_back(std::move(node));
    return int(doc["nodes"].size()) - 1;
}

void GltfBuilder::addRoot(int node, int scene) {
    doc["scenes"][scene]["nodes"].push_back(node);
}

int GltfBuilder::addMesh(nlohmann::json attributes, int indices, int mode) {
    nlohmann::json primitive = {{"attributes", std::move(attributes)}, {"mode", mode}};
    if (indices >= 0)
        primitive["indices"] = indices;
    doc["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    return int(doc["meshes"].size()) - 1;
}

int GltfBuilder::addTriangleMesh() {
    const int positions = addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    return addMesh({{"POSITION", positions}});
}

std::string base64(const std::uint8_t* data, std::size_t size) {
    static constexpr char kDigits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < size; i += 3) {
        const std::uint32_t n = std::uint32_t(data[i]) << 16 |
                                (i + 1 < size ? std::uint32_t(data[i + 1]) << 8 : 0) |
                                (i + 2 < size ? std::uint32_t(data[i + 2]) : 0);
        out += kDigits[n >> 18 & 63];
        out += kDigits[n >> 12 & 63];
        out += i + 1 < size ? kDigits[n >> 6 & 63] : '=';
        out += i + 2 < size ? kDigits[n & 63] : '=';
    }
    return out;
}

std::string GltfBuilder::gltf() const {
    nlohmann::json out = doc;
    if (!bin.empty() && !out.contains("buffers")) {
        out["buffers"] = {
            {{"byteLength", bin.size()},
             {"uri", "data:application/octet-stream;base64," + base64(bin.data(), bin.size())}}};
    }
    return out.dump();
}

std::vector<std::uint8_t> GltfBuilder::glb() const {
    nlohmann::json out = doc;
    std::vector<std::uint8_t> body = bin;
    while (body.size() % 4 != 0)
        body.push_back(0);
    if (!body.empty() && !out.contains("buffers"))
        out["buffers"] = {{{"byteLength", bin.size()}}};
    std::string json = out.dump();
    while (json.size() % 4 != 0)
        json += ' ';
    std::vector<std::uint8_t> glb;
    const auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i)
            glb.push_back(std::uint8_t(v >> (8 * i)));
    };
    const std::size_t total = 12 + 8 + json.size() + (body.empty() ? 0 : 8 + body.size());
    u32(0x46546C67);
    u32(2);
    u32(std::uint32_t(total));
    u32(std::uint32_t(json.size()));
    u32(0x4E4F534A);
    glb.insert(glb.end(), json.begin(), json.end());
    if (!body.empty()) {
        u32(std::uint32_t(body.size()));
        u32(0x004E4942);
        glb.insert(glb.end(), body.begin(), body.end());
    }
    return glb;
}

}  // namespace sg::test
