// The model's decoding budget (kMaxGltfDecodedBytes), checked from the accessors' counts after
// the rest of the validator and before anything is decoded: every primitive decodes its own
// vertices (an accessor shared by many primitives is decoded by each), flat normals expand them
// to one per corner, and an accessor without a bufferView costs nothing in the file, so a file of
// a few kilobytes could otherwise ask for any amount of memory.
#include <string>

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
        : model_(model), context_(context) {}

    void primitive(std::size_t m, std::size_t p) {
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
        const std::size_t indices = primitive.indices >= 0 ? count(primitive.indices) : vertices;
        const std::size_t lists = listIndices(primitive.mode, indices);
        // Without normals every attribute is expanded to one vertex per corner, next to the
        // original, and the normals are added.
        const bool flat = primitive.attributes.count("NORMAL") == 0;
        const std::size_t decoded = flat ? plus(vertices, lists) : vertices;
        add(plus(times(decoded, plus(perVertex, flat ? 12 : 0)), times(plus(indices, lists), 4)),
            ptr("meshes", m, "primitives", p));
    }

    void animationSampler(std::size_t a, std::size_t s) {
        const tinygltf::AnimationSampler& sampler = model_.animations[a].samplers[s];
        add(plus(times(count(sampler.input), 4), times(values(sampler.output), 4)),
            ptr("animations", a, "samplers", s));
    }

    void skin(std::size_t s) {
        if (model_.skins[s].inverseBindMatrices >= 0)
            add(times(count(model_.skins[s].inverseBindMatrices), 64), ptr("skins", s));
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
    void add(std::size_t bytes, const std::string& at) {
        total_ = plus(total_, bytes);
        if (total_ > kMaxGltfDecodedBytes) {
            context_.fail(at, "decoding the model up to here takes " + str(total_) +
                                  " bytes, which exceeds the model's budget of " +
                                  str(kMaxGltfDecodedBytes) + " bytes");
        }
    }

    const tinygltf::Model& model_;
    const Context& context_;
    std::size_t total_ = 0;
};

}  // namespace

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
