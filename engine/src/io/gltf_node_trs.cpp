// The TRS a glTF node becomes (from its translation, rotation and scale, or from its matrix), and
// the validator's checks that these and the world matrices they make are finite in float.
#include "io/gltf_node_trs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "math/stable_length.hpp"
#include "scene/affine.hpp"
#include "sg/core/number_text.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/math/rotation_matrix.hpp"

namespace sg::gltf {
namespace {

// The TRS nearest to a matrix that is none (shear, projection, a zero axis): translation, axis
// lengths as the scale (the first negated for a mirror), and the rotation of the Gram-Schmidt
// orthonormalized axes.
TRS<float> closestTrs(const glm::mat4& m) {
    TRS<float> trs;
    trs.translation = glm::vec3(m[3]);
    glm::vec3 axes[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
    // stableLength: glm::length() squares, so an axis of length 1e20 came out infinite (and the
    // file was refused as overflowing) and one of 1e-25 zero.
    for (int i = 0; i < 3; ++i)
        trs.scale[i] = detail::stableLength(axes[i]);
    // The determinant's sign in double, where a product of three floats neither underflows nor
    // overflows: in float, axes of 1e-25 multiply to 1e-75, which rounds to -0, and the mirror was
    // lost (the z axis came out turned half round instead).
    if (glm::determinant(
            glm::dmat3(glm::dvec3(axes[0]), glm::dvec3(axes[1]), glm::dvec3(axes[2]))) < 0.0) {
        trs.scale.x = -trs.scale.x;
        axes[0] = -axes[0];
    }
    const auto unit = [](glm::vec3 v, glm::vec3 fallback) {
        return detail::hasDirection(v) ? detail::stableUnit(v) : fallback;
    };
    const glm::vec3 x = unit(axes[0], {1, 0, 0});
    glm::vec3 y = unit(axes[1] - glm::dot(axes[1], x) * x, glm::vec3(0.0f));
    if (y == glm::vec3(0.0f))
        y = unit(glm::cross(std::abs(x.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), x),
                 {0, 1, 0});
    const glm::vec3 z = glm::cross(x, y);
    trs.rotation = toQuat(glm::mat3(x, y, z));
    return trs;
}

// What Transform::setLocalRotation() stores (it normalizes what it is given), so that the world
// matrices below are the engine's to the bit.
glm::quat stored(const glm::quat& q) {
    return sg::normalize(q);
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string format(const glm::vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g)", double(v.x), double(v.y), double(v.z));
    return text;
}

// The first part of a TRS that Transform's setters would refuse, as "scale (3e+38, inf, 1)";
// "" when there is none.
std::string trsProblem(const TRS<float>& trs) {
    if (!finite(trs.translation))
        return "translation " + format(trs.translation);
    bool degenerate = false;
    sg::normalize(trs.rotation, &degenerate);
    if (degenerate)
        return "rotation (not a finite, non-zero quaternion)";
    if (!finite(trs.scale))
        return "scale " + format(trs.scale);
    return "";
}

}  // namespace

std::string worldProblem(const affine::Affine& world) {
    static constexpr const char* kNames[] = {"x axis", "y axis", "z axis"};
    if (!finite(affine::translation(world)))
        return "translation " + format(affine::translation(world));
    for (int c = 0; c < 3; ++c) {
        if (!finite(affine::column(world, c)))
            return std::string(kNames[c]) + " " + format(affine::column(world, c));
    }
    return "";
}

affine::Affine worldOf(const affine::Affine& parentWorld, const TRS<float>& local) {
    return affine::multiply(
        parentWorld, affine::compose(local.translation, stored(local.rotation), local.scale));
}

std::vector<char> animatedNodes(const tinygltf::Model& model) {
    std::vector<char> animated(model.nodes.size(), 0);
    for (const tinygltf::Animation& animation : model.animations) {
        for (const tinygltf::AnimationChannel& channel : animation.channels) {
            // Collecting, the validator reaches the channels later: the index is not checked yet.
            if (channel.target_node >= 0 && std::size_t(channel.target_node) < animated.size())
                animated[std::size_t(channel.target_node)] = 1;
        }
    }
    return animated;
}

NodeTrs nodeTrs(const tinygltf::Model& model, std::size_t index, bool animated) {
    const tinygltf::Node& n = model.nodes[index];
    NodeTrs out;
    if (!n.matrix.empty()) {
        glm::mat4 m;
        for (int c = 0; c < 16; ++c)
            glm::value_ptr(m)[c] = float(n.matrix[std::size_t(c)]);
        const TrsDecomposition<float> decomposed = decompose(m);
        if (decomposed) {
            out.outer = decomposed.trs;
            return out;
        }
        out.status = decomposed.status;
        const TrsSplit<float> split = splitAffine(m);
        if (!split || animated) {
            out.form = NodeTrs::Form::Closest;
            out.outer = closestTrs(m);
            return out;
        }
        out.form = NodeTrs::Form::KeptMatrix;
        out.outer = split.outer;
        out.inner = split.inner;
        return out;
    }
    if (n.translation.size() == 3)
        out.outer.translation = {float(n.translation[0]), float(n.translation[1]),
                                 float(n.translation[2])};
    if (n.rotation.size() == 4)
        // sg::normalize: glm::normalize overflows on huge (finite) components.
        out.outer.rotation = sg::normalize(quatXYZW(float(n.rotation[0]), float(n.rotation[1]),
                                                    float(n.rotation[2]), float(n.rotation[3])));
    if (n.scale.size() == 3)
        out.outer.scale = {float(n.scale[0]), float(n.scale[1]), float(n.scale[2])};
    return out;
}

std::string shortRotationProblem(std::span<const double, 4> q, bool floats) {
    double lengthSquared = 0.0;
    for (double c : q)
        lengthSquared += c * c;
    if (lengthSquared > 1e-12)
        return "";
    double largest = 0.0;
    for (double c : q)
        largest = std::max(largest, std::abs(c));
    if (!(largest > 0.0))
        return "is a zero quaternion";
    // Scaled by the largest component first, so that a length of 1e-200 does not underflow.
    double scaled = 0.0;
    for (double c : q)
        scaled += (c / largest) * (c / largest);
    const double length = largest * std::sqrt(scaled);
    return "has length " + (floats ? floatText(float(length)) : numberText(length)) +
           ", too short to normalize (1e-06 or less; glTF requires unit quaternions)";
}

void checkNodeTrs(const tinygltf::Model& model, std::size_t index, bool animated,
                  const Context& context) {
    if (model.nodes[index].matrix.empty())
        return;  // finite as floats (checkNumbers), rotation not zero: nothing can overflow
    const NodeTrs trs = nodeTrs(model, index, animated);
    if (const std::string problem = trsProblem(trs.outer); !problem.empty()) {
        context.fail(ptr("nodes", index, "matrix"),
                     "taken apart into translation, rotation and scale, the matrix overflows "
                     "32-bit floats: " +
                         problem);
    }
}

void checkWorldMatrices(const tinygltf::Model& model, const std::vector<int>& parent,
                        const std::vector<char>& nodeOk, const std::vector<char>& animated,
                        const Context& context) {
    const std::size_t n = model.nodes.size();
    // The children of each node, from the validated links (a node with two parents in the file
    // has one here), in index order: first[i] .. first[i + 1] in `children`.
    std::vector<std::size_t> first(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (parent[i] >= 0)
            ++first[std::size_t(parent[i]) + 1];
    }
    for (std::size_t i = 0; i < n; ++i)
        first[i + 1] += first[i];
    std::vector<std::size_t> children(first[n]);
    std::vector<std::size_t> filled(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        if (parent[i] >= 0)
            children[filled[std::size_t(parent[i])]++] = i;
    }

    struct Pending {
        std::size_t node;
        affine::Affine parentWorld;
    };
    std::vector<Pending> stack;
    for (std::size_t root = n; root-- > 0;) {
        if (parent[root] < 0)
            stack.push_back({root, affine::identity()});
    }
    while (!stack.empty()) {
        const Pending pending = stack.back();
        stack.pop_back();
        const std::size_t i = pending.node;
        if (!nodeOk[i])
            continue;  // reported by its own checks; its numbers are not to be trusted
        const NodeTrs trs = nodeTrs(model, i, animated[i]);
        affine::Affine world = worldOf(pending.parentWorld, trs.outer);
        if (trs.form == NodeTrs::Form::KeptMatrix) {
            world = affine::multiply(
                world, affine::compose(glm::vec3(0.0f), stored(trs.inner), glm::vec3(1.0f)));
        }
        if (const std::string problem = worldProblem(world); !problem.empty()) {
            // Its subtree overflows too: one error for the node where it starts.
            context.check([&] {
                context.fail(ptr("nodes", i), "its world matrix overflows 32-bit floats (" +
                                                  problem +
                                                  "): the translations and scales of the node "
                                                  "and its ancestors are too large together");
            });
            continue;
        }
        for (std::size_t c = first[i + 1]; c-- > first[i];)
            stack.push_back({children[c], world});
    }
}

}  // namespace sg::gltf
