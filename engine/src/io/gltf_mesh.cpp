// glTF meshes to sg::Mesh: attributes to MeshData arrays, strips, loops and fans to lists, flat
// normals where the file has none (as glTF requires), index values checked.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string_view>

#include <glm/geometric.hpp>

#include "io/gltf_accessor.hpp"
#include "io/gltf_prepare.hpp"
#include "io/gltf_validate.hpp"

namespace sg::gltf {
namespace {

// Every component finite (the renderer draws nothing of a NaN vertex, the exporter refuses it),
// and for weights not negative (glTF 2.0 §3.7.3.3): checked in one branch-free pass, the first
// bad element looked for only when there is one.
template <typename V>
void checkValues(const std::vector<V>& values, int accessor, std::string_view semantic,
                 const Context& context) {
    const bool weights = semantic == "WEIGHTS_0";
    const auto bad = [&](const V& v) {
        bool out = false;
        for (typename V::length_type c = 0; c < V::length(); ++c)
            out |= !std::isfinite(v[c]) || (weights && v[c] < 0.0f);
        return out;
    };
    bool any = false;
    for (const V& v : values)
        any |= bad(v);
    if (!any)
        return;
    const std::size_t e =
        std::size_t(std::find_if(values.begin(), values.end(), bad) - values.begin());
    bool allFinite = true;
    for (typename V::length_type c = 0; c < V::length(); ++c)
        allFinite = allFinite && std::isfinite(values[e][c]);
    context.fail(ptr("accessors", accessor),
                 std::string(semantic) + " element " + str(e) +
                     (allFinite ? " has a negative weight" : " is not finite"));
}

template <typename V>
void readAttribute(const tinygltf::Primitive& primitive, const char* semantic,
                   const ParsedGltf& parsed, const Context& context, std::vector<V>& out) {
    const auto found = primitive.attributes.find(semantic);
    if (found == primitive.attributes.end())
        return;
    out = readVectors<V>(parsed, found->second, context);
    checkValues(out, found->second, semantic, context);
}

// glTF 2.0 §3.7.2.1: strips and fans keep the winding of their first triangle. Lists are
// returned as they came (moved, not copied).
std::vector<std::uint32_t> toLists(int mode, std::vector<std::uint32_t> in,
                                   PrimitiveMode& listMode) {
    const std::size_t n = in.size();
    std::vector<std::uint32_t> out;
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            listMode = PrimitiveMode::Points;
            return in;
        case TINYGLTF_MODE_LINE:
            listMode = PrimitiveMode::Lines;
            return in;
        case TINYGLTF_MODE_LINE_LOOP:
        case TINYGLTF_MODE_LINE_STRIP:
            listMode = PrimitiveMode::Lines;
            out.reserve(2 * n);
            for (std::size_t i = 0; i + 1 < n; ++i)
                out.insert(out.end(), {in[i], in[i + 1]});
            if (mode == TINYGLTF_MODE_LINE_LOOP)
                out.insert(out.end(), {in[n - 1], in[0]});
            return out;
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            listMode = PrimitiveMode::Triangles;
            out.reserve(3 * n);
            for (std::size_t i = 0; i + 2 < n; ++i) {
                out.insert(out.end(), {in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]});
            }
            return out;
        case TINYGLTF_MODE_TRIANGLE_FAN:
            listMode = PrimitiveMode::Triangles;
            out.reserve(3 * n);
            for (std::size_t i = 0; i + 2 < n; ++i)
                out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
            return out;
        default:
            listMode = PrimitiveMode::Triangles;
            return in;
    }
}

template <typename V>
void expand(std::vector<V>& values, const std::vector<std::uint32_t>& indices) {
    if (values.empty())
        return;
    std::vector<V> out;
    out.reserve(indices.size());
    for (std::uint32_t i : indices)
        out.push_back(values[i]);
    values = std::move(out);
}

// Flat normals need a vertex per triangle corner: every attribute is expanded by the indices.
void generateFlatNormals(MeshData& mesh) {
    expand(mesh.positions, mesh.indices);
    expand(mesh.tangents, mesh.indices);
    expand(mesh.texcoords0, mesh.indices);
    expand(mesh.texcoords1, mesh.indices);
    expand(mesh.colors, mesh.indices);
    expand(mesh.joints, mesh.indices);
    expand(mesh.weights, mesh.indices);
    for (MorphTarget& target : mesh.morphTargets) {
        expand(target.positions, mesh.indices);
        expand(target.normals, mesh.indices);
        expand(target.tangents, mesh.indices);
    }
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        mesh.indices[i] = std::uint32_t(i);
    if (mesh.mode != PrimitiveMode::Triangles)
        return;  // points and lines have no face to take a normal from: +Z
    for (std::size_t t = 0; t + 2 < mesh.positions.size(); t += 3) {
        const glm::vec3 n = glm::cross(mesh.positions[t + 1] - mesh.positions[t],
                                       mesh.positions[t + 2] - mesh.positions[t]);
        const float length = glm::length(n);
        const glm::vec3 unit =
            length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1);
        mesh.normals[t] = mesh.normals[t + 1] = mesh.normals[t + 2] = unit;
    }
}

MeshData preparePrimitive(const ParsedGltf& parsed, std::size_t m, std::size_t p,
                          const Context& context) {
    const tinygltf::Primitive& primitive = parsed.model.meshes[m].primitives[p];
    const std::string at = ptr("meshes", m, "primitives", p);
    MeshData mesh;
    readAttribute(primitive, "POSITION", parsed, context, mesh.positions);
    readAttribute(primitive, "NORMAL", parsed, context, mesh.normals);
    readAttribute(primitive, "TANGENT", parsed, context, mesh.tangents);
    readAttribute(primitive, "TEXCOORD_0", parsed, context, mesh.texcoords0);
    readAttribute(primitive, "TEXCOORD_1", parsed, context, mesh.texcoords1);
    readAttribute(primitive, "COLOR_0", parsed, context, mesh.colors);
    readAttribute(primitive, "WEIGHTS_0", parsed, context, mesh.weights);
    if (const auto joints = primitive.attributes.find("JOINTS_0");
        joints != primitive.attributes.end()) {
        const std::vector<std::uint32_t> flat = readUints(parsed, joints->second, context);
        mesh.joints.resize(flat.size() / 4);
        for (std::size_t i = 0; i < mesh.joints.size(); ++i) {
            mesh.joints[i] =
                glm::u16vec4(flat[4 * i], flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]);
        }
    }
    for (const auto& target : primitive.targets) {
        MorphTarget& morph = mesh.morphTargets.emplace_back();
        for (const auto& [semantic, index] : target) {
            std::vector<glm::vec3>* out = semantic == "POSITION"  ? &morph.positions
                                          : semantic == "NORMAL"  ? &morph.normals
                                          : semantic == "TANGENT" ? &morph.tangents
                                                                  : nullptr;
            if (out != nullptr) {
                *out = readVectors<glm::vec3>(parsed, index, context);
                checkValues(*out, index, "morph target " + semantic, context);
            }
        }
    }
    const std::size_t vertices = mesh.positions.size();
    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        IndexValues read = readIndices(parsed, primitive.indices, vertices, context);
        indices = std::move(read.values);
        if (!read.allBelowVertexCount) {
            const auto bad = std::find_if(indices.begin(), indices.end(),
                                          [&](std::uint32_t index) { return index >= vertices; });
            context.fail(at + "/indices", "index " + std::to_string(*bad) + " (number " +
                                              str(std::size_t(bad - indices.begin())) +
                                              ") is not below the vertex count " + str(vertices));
        }
    } else {
        indices.resize(vertices);
        for (std::size_t i = 0; i < vertices; ++i)
            indices[i] = std::uint32_t(i);
    }
    mesh.indices = toLists(primitive.mode, std::move(indices), mesh.mode);
    if (mesh.normals.empty())
        generateFlatNormals(mesh);
    // The rest of describeMeshDataProblem() holds by construction: the validator checked every
    // attribute's count against POSITION and the index count against the mode, the indices were
    // checked above, and toLists() makes whole primitives. Only this pair is not validated.
    if (mesh.joints.empty() != mesh.weights.empty())
        context.fail(at, "inconsistent mesh: joints and weights: one is given without the other");
    assert(describeMeshDataProblem(mesh).empty());
    return mesh;
}

}  // namespace

std::vector<std::shared_ptr<const Mesh>> prepareMeshes(
    const ParsedGltf& parsed, const std::vector<std::shared_ptr<const Material>>& materials,
    const Context& context) {
    const tinygltf::Model& model = parsed.model;
    std::vector<std::shared_ptr<const Mesh>> meshes;
    meshes.reserve(model.meshes.size());
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& source = model.meshes[m];
        auto mesh = std::make_shared<Mesh>();
        mesh->name = source.name;
        for (std::size_t p = 0; p < source.primitives.size(); ++p) {
            MeshPrimitive& primitive = mesh->primitives.emplace_back();
            // Collecting, a primitive that fails is left empty (nothing is built then).
            context.check([&] { primitive.geometry = preparePrimitive(parsed, m, p, context); });
            const int material = source.primitives[p].material;
            if (material >= 0)
                primitive.material = materials[std::size_t(material)];
        }
        mesh->defaultWeights.assign(morphTargetCount(source), 0.0f);
        for (std::size_t w = 0; w < source.weights.size(); ++w)
            mesh->defaultWeights[w] = float(source.weights[w]);
        meshes.push_back(std::move(mesh));
    }
    return meshes;
}

}  // namespace sg::gltf
