// glTF meshes to sg::Mesh: attributes to MeshData arrays (of a shared vertex buffer, only the
// vertices the indices use), strips, loops and fans to lists, flat normals where the file has none
// (as glTF requires), index values checked.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string_view>
#include <type_traits>

#include <glm/geometric.hpp>

#include "io/gltf_accessor.hpp"
#include "io/gltf_prepare.hpp"
#include "io/gltf_validate.hpp"
#include "io/gltf_vertex_accessors.hpp"
#include "sg/core/number_text.hpp"

namespace sg::gltf {
namespace {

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
void gather(std::vector<V>& values, const std::vector<std::uint32_t>& from) {
    if (!values.empty())
        values = gathered(values, from);
}

// Flat normals need a vertex per triangle corner: every attribute is expanded by the indices.
void expandToCorners(MeshData& mesh) {
    const std::vector<std::uint32_t>& from = mesh.indices;
    gather(mesh.positions, from);
    gather(mesh.tangents, from);
    gather(mesh.texcoords0, from);
    gather(mesh.texcoords1, from);
    gather(mesh.colors, from);
    gather(mesh.joints, from);
    gather(mesh.weights, from);
    for (MorphTarget& target : mesh.morphTargets) {
        gather(target.positions, from);
        gather(target.normals, from);
        gather(target.tangents, from);
    }
}

// The vertices the indices use, in their order, with the indices renumbered to them; empty when
// they use all `vertices`, and then the indices are left as they are. Few indices into many
// vertices (a primitive's share of a large shared buffer) are sorted, so that a thousand such
// primitives do not each walk the whole buffer; otherwise each vertex gets its new index.
std::vector<std::uint32_t> keepUsedVertices(std::size_t vertices,
                                            std::vector<std::uint32_t>& indices) {
    if (indices.size() < vertices / 4) {
        std::vector<std::uint32_t> used = indices;
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
        for (std::uint32_t& i : indices)
            i = std::uint32_t(std::lower_bound(used.begin(), used.end(), i) - used.begin());
        return used;
    }
    constexpr std::uint32_t kUnused = UINT32_MAX;
    constexpr std::uint32_t kUsed = 0;
    std::vector<std::uint32_t> newIndex(vertices, kUnused);
    for (std::uint32_t i : indices)
        newIndex[i] = kUsed;
    std::vector<std::uint32_t> used;
    for (std::uint32_t v = 0; v < vertices; ++v) {
        if (newIndex[v] == kUsed) {
            newIndex[v] = std::uint32_t(used.size());
            used.push_back(v);
        }
    }
    if (used.size() == vertices)
        return {};
    for (std::uint32_t& i : indices)
        i = newIndex[i];
    return used;
}

void generateFlatNormals(MeshData& mesh) {
    expandToCorners(mesh);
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

// glTF requires unit normals (and tangents' xyz) and colours within [0, 1]; the Khronos
// validator allows 5e-4 of length error. Values outside are made so, with one warning per
// attribute, so that the renderer shades what the file means and what sg exports is valid glTF.
constexpr float kUnitLengthTolerance = 5e-4f;

template <typename V>
void makeUnitLength(std::vector<V>& vectors, const std::string& at, const Context& context) {
    std::size_t count = 0, first = 0;
    float firstLength = 0.0f;
    for (std::size_t i = 0; i < vectors.size(); ++i) {
        glm::vec3 v(vectors[i]);
        const float length = glm::length(v);
        if (std::abs(length - 1.0f) <= kUnitLengthTolerance)
            continue;
        if (count++ == 0) {
            first = i;
            firstLength = length;
        }
        v = length > 0.0f && std::isfinite(length) ? v / length : glm::vec3(0.0f, 0.0f, 1.0f);
        for (int c = 0; c < 3; ++c)
            vectors[i][c] = v[c];
    }
    if (count > 0) {
        context.warn(at, str(count) + " of " + str(vectors.size()) +
                             " vectors are not unit length (the first, number " + str(first) +
                             ", has length " + floatText(firstLength) +
                             "); normalized (zero ones: +Z)");
    }
}

void clampColours(std::vector<glm::vec4>& colours, const std::string& at, const Context& context) {
    std::size_t count = 0;
    for (glm::vec4& c : colours) {
        const glm::vec4 clamped = glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f));
        count += clamped != c;
        c = clamped;
    }
    if (count > 0) {
        context.warn(at, str(count) + " of " + str(colours.size()) +
                             " colours have components outside [0, 1]; clamped");
    }
}

MeshData preparePrimitive(const ParsedGltf& parsed, VertexAccessors& accessors, std::size_t m,
                          std::size_t p, const Context& context) {
    const tinygltf::Primitive& primitive = parsed.model.meshes[m].primitives[p];
    const std::string at = ptr("meshes", m, "primitives", p);
    const auto position = primitive.attributes.find("POSITION");  // required: validated
    const std::size_t vertices = position == primitive.attributes.end()
                                     ? 0
                                     : parsed.model.accessors[std::size_t(position->second)].count;
    std::vector<std::uint32_t> indices;
    std::vector<std::uint32_t> used;
    if (primitive.indices >= 0) {
        IndexValues read = readIndices(parsed, primitive.indices, vertices, context);
        indices = std::move(read.values);
        if (!read.allValid) {
            const auto bad = std::find_if(indices.begin(), indices.end(), [&](std::uint32_t i) {
                return i >= vertices || i == read.restart;
            });
            const std::string which = "index " + std::to_string(*bad) + " (number " +
                                      str(std::size_t(bad - indices.begin())) + ")";
            if (*bad == read.restart) {
                const char* type = read.restart == UINT8_MAX    ? "unsigned byte"
                                   : read.restart == UINT16_MAX ? "unsigned short"
                                                                : "unsigned int";
                context.fail(at + "/indices",
                             which + " is the largest " + type +
                                 ", which glTF does not allow in indices "
                                 "(graphics APIs take it for a primitive restart)");
            }
            context.fail(at + "/indices",
                         which + " is not below the vertex count " + str(vertices));
        }
        if (accessors.shared(primitive))
            used = keepUsedVertices(vertices, indices);
    } else {
        indices.resize(vertices);
        for (std::size_t i = 0; i < vertices; ++i)
            indices[i] = std::uint32_t(i);
    }
    const std::vector<std::uint32_t>* keep = used.empty() ? nullptr : &used;

    MeshData mesh;
    const auto read = [&](const std::string& semantic, auto& out) {
        using V = typename std::decay_t<decltype(out)>::value_type;
        if (const auto found = primitive.attributes.find(semantic);
            found != primitive.attributes.end())
            out = accessors.read<V>(found->second, semantic, keep);
    };
    read("POSITION", mesh.positions);
    read("NORMAL", mesh.normals);
    read("TANGENT", mesh.tangents);
    read("TEXCOORD_0", mesh.texcoords0);
    read("TEXCOORD_1", mesh.texcoords1);
    read("COLOR_0", mesh.colors);
    read("WEIGHTS_0", mesh.weights);
    read("JOINTS_0", mesh.joints);
    makeUnitLength(mesh.normals, at + "/attributes/NORMAL", context);
    makeUnitLength(mesh.tangents, at + "/attributes/TANGENT", context);
    clampColours(mesh.colors, at + "/attributes/COLOR_0", context);
    for (const auto& target : primitive.targets) {
        MorphTarget& morph = mesh.morphTargets.emplace_back();
        for (const auto& [semantic, index] : target) {
            std::vector<glm::vec3>* out = semantic == "POSITION"  ? &morph.positions
                                          : semantic == "NORMAL"  ? &morph.normals
                                          : semantic == "TANGENT" ? &morph.tangents
                                                                  : nullptr;
            if (out != nullptr)
                *out = accessors.read<glm::vec3>(index, "morph target " + semantic, keep);
        }
    }
    mesh.indices = toLists(primitive.mode, std::move(indices), mesh.mode);
    if (mesh.normals.empty()) {
        // glTF: without normals, "the provided tangents (if present) MUST be ignored" (the
        // validator warns); they belong to the smooth normals the file did not give.
        mesh.tangents.clear();
        for (MorphTarget& target : mesh.morphTargets)
            target.tangents.clear();
        generateFlatNormals(mesh);
    }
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
    const SameGeometry same = sameGeometryAs(model);
    VertexAccessors accessors(parsed, same, context);
    std::vector<std::vector<std::shared_ptr<const MeshData>>> decoded(model.meshes.size());
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& source = model.meshes[m];
        auto mesh = std::make_shared<Mesh>();
        mesh->name = source.name;
        decoded[m].resize(source.primitives.size());
        for (std::size_t p = 0; p < source.primitives.size(); ++p) {
            MeshPrimitive& primitive = mesh->primitives.emplace_back();
            std::shared_ptr<const MeshData>& geometry = decoded[m][p];
            geometry = decoded[same[m][p].mesh][same[m][p].primitive];
            // Collecting, a primitive that fails is left empty (nothing is built then), and one
            // that shares its geometry is decoded, and reported, again.
            if (geometry == nullptr) {
                context.check([&] {
                    geometry = std::make_shared<const MeshData>(
                        preparePrimitive(parsed, accessors, m, p, context));
                });
            }
            if (geometry != nullptr)
                primitive.geometry = geometry;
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
