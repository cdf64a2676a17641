// The model's decoding budget (kMaxGltfDecodedBytes), checked from the accessors' counts after
// the rest of the validator and before anything is decoded. What it counts is what
// gltf_vertex_accessors.hpp and gltf_mesh.cpp allocate: an accessor several primitives use is
// decoded once and kept to the end; a primitive that shares one keeps at most as many vertices
// as it has indices, holding one of its own accessors whole and a 4-byte new index per vertex
// while it picks them out; flat normals expand the vertices to one per corner; a skin's
// matrices sit beside the flat array they are read from. An accessor without
// a bufferView costs nothing in the file, so a file of a few kilobytes could otherwise ask for any
// amount of memory.
#include <algorithm>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "io/gltf_validate.hpp"
#include "sg/io/gltf_import.hpp"

namespace sg::gltf {
namespace {

// Saturating arithmetic: a sum past SIZE_MAX is over any budget anyway.
std::size_t plus(std::size_t a, std::size_t b) {
    std::size_t out = 0;
    return addSize(a, b, out) ? out : SIZE_MAX;
}
std::size_t times(std::size_t a, std::size_t b) {
    std::size_t out = 0;
    return mulSize(a, b, out) ? out : SIZE_MAX;
}

// The bytes one decoded element of an attribute takes in MeshData (0: not imported).
std::size_t decodedBytes(const std::string& semantic) {
    if (semantic == "POSITION" || semantic == "NORMAL")
        return 12;
    if (semantic == "TEXCOORD_0" || semantic == "TEXCOORD_1")
        return 8;
    if (semantic == "TANGENT" || semantic == "COLOR_0" || semantic == "WEIGHTS_0")
        return 16;
    if (semantic == "JOINTS_0")
        return 8 + 16;  // u16vec4, read through a u32 array
    return 0;
}

// Calls visit(accessor, bytes per decoded element) for each vertex accessor the import decodes
// for the primitive: its attributes and its morph targets' positions, normals and tangents.
template <typename F>
void forEachVertexAccessor(const tinygltf::Primitive& primitive, F&& visit) {
    for (const auto& [semantic, accessor] : primitive.attributes) {
        if (decodedBytes(semantic) > 0)
            visit(accessor, decodedBytes(semantic));
    }
    for (const auto& target : primitive.targets) {
        for (const auto& [semantic, accessor] : target) {
            if (semantic == "POSITION" || semantic == "NORMAL" || semantic == "TANGENT")
                visit(accessor, std::size_t(12));
        }
    }
}

// Indices after strips, loops and fans become lists (gltf_mesh.cpp's toLists()).
std::size_t listIndices(int mode, std::size_t n) {
    switch (mode) {
        case TINYGLTF_MODE_LINE_LOOP:
            return times(2, n);
        case TINYGLTF_MODE_LINE_STRIP:
            return n < 2 ? 0 : times(2, n - 1);
        case TINYGLTF_MODE_TRIANGLE_STRIP:
        case TINYGLTF_MODE_TRIANGLE_FAN:
            return n < 3 ? 0 : times(3, n - 2);
        default:
            return n;
    }
}

class Budget {
  public:
    Budget(const tinygltf::Model& model, const Context& context)
        : model_(model),
          context_(context),
          same_(sameGeometryAs(model)),
          uses_(vertexAccessorUses(model, same_)) {}

    void primitive(std::size_t m, std::size_t p) {
        if (same_[m][p] != PrimitiveAt{m, p})
            return;  // shares an earlier primitive's geometry
        const tinygltf::Primitive& primitive = model_.meshes[m].primitives[p];
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end())
            return;
        const std::size_t vertices = count(position->second);
        std::size_t perVertex = 0;
        for (const auto& [semantic, accessor] : primitive.attributes)
            perVertex = plus(perVertex, decodedBytes(semantic));
        for (const auto& target : primitive.targets)
            perVertex = plus(perVertex, times(12, target.size()));
        std::size_t shared = 0;   // accessors other primitives use too, first seen here
        std::size_t ownMost = 0;  // the largest accessor only this primitive uses
        forEachVertexAccessor(primitive, [&](int accessor, std::size_t elementBytes) {
            if (!valid(accessor))
                return;
            const std::size_t whole = times(count(accessor), elementBytes);
            if (uses_[std::size_t(accessor)] < 2)
                ownMost = std::max(ownMost, whole);
            else if (!counted_[std::size_t(accessor)]) {
                counted_[std::size_t(accessor)] = true;
                shared = plus(shared, whole);
            }
        });
        const std::size_t indices = primitive.indices >= 0 ? count(primitive.indices) : vertices;
        const std::size_t lists = listIndices(primitive.mode, indices);
        // Sharing, the primitive keeps at most as many vertices as it has indices. Without
        // normals every attribute is then expanded to one vertex per corner, next to the
        // original, and the normals are added.
        const bool picks = primitive.indices >= 0 && sharesVertexAccessors(primitive, uses_);
        const std::size_t kept = picks ? std::min(vertices, indices) : vertices;
        const bool flat = primitive.attributes.count("NORMAL") == 0;
        const std::size_t decoded = flat ? plus(kept, lists) : kept;
        const std::size_t bytes =
            plus(times(decoded, plus(perVertex, flat ? 12 : 0)), times(plus(indices, lists), 4));
        const std::size_t peak = picks ? plus(plus(bytes, times(vertices, 4)), ownMost) : bytes;
        add(plus(bytes, shared), plus(peak, shared), ptr("meshes", m, "primitives", p));
    }

    void animationSampler(std::size_t a, std::size_t s) {
        const tinygltf::AnimationSampler& sampler = model_.animations[a].samplers[s];
        const std::size_t bytes =
            plus(times(count(sampler.input), 4), times(values(sampler.output), 4));
        add(bytes, bytes, ptr("animations", a, "samplers", s));
    }

    // A matrix per joint is kept (identity without inverseBindMatrices), and the accessor is
    // read whole into a flat array beside them before they are filled from it.
    void skin(std::size_t s) {
        const tinygltf::Skin& skin = model_.skins[s];
        const std::size_t kept = times(skin.joints.size(), 64);
        const std::size_t flat =
            skin.inverseBindMatrices >= 0 ? times(count(skin.inverseBindMatrices), 64) : 0;
        add(kept, plus(kept, flat), ptr("skins", s));
    }

  private:
    bool valid(int accessor) const {
        return accessor >= 0 && std::size_t(accessor) < model_.accessors.size();
    }
    std::size_t count(int accessor) const {
        return valid(accessor) ? model_.accessors[std::size_t(accessor)].count : 0;
    }
    std::size_t values(int accessor) const {
        return valid(accessor) ? times(count(accessor),
                                       componentCount(model_.accessors[std::size_t(accessor)].type))
                               : 0;
    }
    // `bytes` stay allocated after this part is decoded; `peak` are held while it is.
    void add(std::size_t bytes, std::size_t peak, const std::string& at) {
        const std::size_t most = plus(total_, peak);
        if (most > kMaxGltfDecodedBytes) {
            context_.fail(at, "decoding the model up to here takes " + str(most) +
                                  " bytes, which exceeds the model's budget of " +
                                  str(kMaxGltfDecodedBytes) + " bytes");
        }
        total_ = plus(total_, bytes);
    }

    const tinygltf::Model& model_;
    const Context& context_;
    SameGeometry same_;  // before uses_, which is counted from it
    std::vector<int> uses_;
    std::vector<bool> counted_ = std::vector<bool>(model_.accessors.size(), false);
    std::size_t total_ = 0;
};

}  // namespace

SameGeometry sameGeometryAs(const tinygltf::Model& model) {
    const auto less = [](const tinygltf::Primitive* a, const tinygltf::Primitive* b) {
        return std::tie(a->attributes, a->indices, a->mode, a->targets) <
               std::tie(b->attributes, b->indices, b->mode, b->targets);
    };
    std::map<const tinygltf::Primitive*, PrimitiveAt, decltype(less)> first(less);
    SameGeometry out(model.meshes.size());
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const std::vector<tinygltf::Primitive>& primitives = model.meshes[m].primitives;
        out[m].reserve(primitives.size());
        for (std::size_t p = 0; p < primitives.size(); ++p)
            out[m].push_back(first.try_emplace(&primitives[p], PrimitiveAt{m, p}).first->second);
    }
    return out;
}

std::vector<int> vertexAccessorUses(const tinygltf::Model& model, const SameGeometry& same) {
    std::vector<int> uses(model.accessors.size(), 0);
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            if (same[m][p] != PrimitiveAt{m, p})
                continue;
            forEachVertexAccessor(model.meshes[m].primitives[p], [&](int accessor, std::size_t) {
                if (accessor >= 0 && std::size_t(accessor) < uses.size())
                    ++uses[std::size_t(accessor)];
            });
        }
    }
    return uses;
}

bool sharesVertexAccessors(const tinygltf::Primitive& primitive, const std::vector<int>& uses) {
    bool shared = false;
    forEachVertexAccessor(primitive, [&](int accessor, std::size_t) {
        shared = shared || (accessor >= 0 && std::size_t(accessor) < uses.size() &&
                            uses[std::size_t(accessor)] > 1);
    });
    return shared;
}

void checkDecodingBudget(const tinygltf::Model& model, const Context& context) {
    context.check([&] {
        Budget budget(model, context);
        for (std::size_t m = 0; m < model.meshes.size(); ++m) {
            for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
                budget.primitive(m, p);
        }
        for (std::size_t a = 0; a < model.animations.size(); ++a) {
            for (std::size_t s = 0; s < model.animations[a].samplers.size(); ++s)
                budget.animationSampler(a, s);
        }
        for (std::size_t s = 0; s < model.skins.size(); ++s)
            budget.skin(s);
    });
}

}  // namespace sg::gltf
