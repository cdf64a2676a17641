#include "picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "sg/geometry/builtin_mesh.hpp"

namespace sg::viewer {

namespace {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};
    bool empty() const { return lo.x > hi.x; }
    void add(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// The mesh's box in its node's frame: the built-in shape's, or the union of a glTF mesh's
// primitives (computed per call: picking runs once per click, not per frame).
Box localBox(const MeshComponent& mesh) {
    Box box;
    if (mesh.asset) {
        for (const MeshPrimitive& primitive : mesh.asset->primitives) {
            for (const glm::vec3& p : primitive.geometry.positions)
                box.add(p);
        }
        return box;
    }
    const MeshBounds& bounds = builtinMeshBounds(mesh.mesh);
    box.lo = bounds.min;
    box.hi = bounds.max;
    return box;
}

bool isFiniteMatrix(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r]))
                return false;
        }
    }
    return true;
}

// Every mesh of the scene on a live node, with its node.
template <typename F>
void forEachMesh(Scene& scene, F&& visit) {
    TransformTree& tree = scene.transforms();
    const auto handles = scene.meshes().handles();
    const auto values = scene.meshes().values();
    for (std::size_t i = 0; i < handles.size(); ++i) {
        if (tree.contains(handles[i]))
            visit(Transform(tree, handles[i]), values[i]);
    }
}

}  // namespace

Ray rayThroughPixel(const glm::mat4& view, const glm::mat4& projection, const glm::vec2& pixel,
                    const glm::vec2& viewSize) {
    const glm::vec2 ndc(2.0f * pixel.x / viewSize.x - 1.0f, 1.0f - 2.0f * pixel.y / viewSize.y);
    const glm::mat4 inverse = glm::inverse(projection * view);
    // The second point halfway in depth, not on the far plane: a camera without a far plane
    // (glTF's infinite perspective) puts that at infinity.
    const glm::vec4 nearPoint = inverse * glm::vec4(ndc, -1.0f, 1.0f);
    const glm::vec4 deeperPoint = inverse * glm::vec4(ndc, 0.0f, 1.0f);
    const glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w;
    const glm::vec3 b = glm::vec3(deeperPoint) / deeperPoint.w;
    return {a, glm::normalize(b - a)};
}

std::optional<float> intersectBox(const Ray& ray, const glm::vec3& lo, const glm::vec3& hi) {
    float enter = 0.0f;
    float exit = std::numeric_limits<float>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        const float o = ray.origin[axis], d = ray.direction[axis];
        if (d == 0.0f) {
            if (o < lo[axis] || o > hi[axis])
                return std::nullopt;
            continue;
        }
        float t0 = (lo[axis] - o) / d, t1 = (hi[axis] - o) / d;
        if (t0 > t1)
            std::swap(t0, t1);
        enter = std::max(enter, t0);
        exit = std::min(exit, t1);
        if (enter > exit)
            return std::nullopt;
    }
    return enter;
}

std::optional<PickHit> pickNode(Scene& scene, const Ray& ray) {
    std::optional<PickHit> best;
    forEachMesh(scene, [&](const Transform& node, const MeshComponent& mesh) {
        const glm::mat4 world = node.localToWorldMatrix();
        if (glm::determinant(glm::mat3(world)) == 0.0f)
            return;
        const glm::mat4 toLocal = glm::inverse(world);
        if (!isFiniteMatrix(toLocal))
            return;
        const Box box = localBox(mesh);
        if (box.empty())
            return;
        // The local ray keeps the world ray's parameter: p(t) = o + t d maps to o' + t d'. Its
        // direction is not unit length, which the slab test does not need.
        const Ray local{glm::vec3(toLocal * glm::vec4(ray.origin, 1.0f)),
                        glm::vec3(toLocal * glm::vec4(ray.direction, 0.0f))};
        const std::optional<float> t = intersectBox(local, box.lo, box.hi);
        if (t && (!best || *t < best->distance))
            best = PickHit{node, *t};
    });
    return best;
}

render::BoundingSphere subtreeBounds(Scene& scene, const Transform& root) {
    Box world;
    forEachMesh(scene, [&](const Transform& node, const MeshComponent& mesh) {
        if (!node.isChildOf(root))
            return;
        const glm::mat4 m = node.localToWorldMatrix();
        const Box local = localBox(mesh);
        if (local.empty())
            return;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? local.hi.x : local.lo.x,
                              (corner & 2) ? local.hi.y : local.lo.y,
                              (corner & 4) ? local.hi.z : local.lo.z);
            world.add(glm::vec3(m * glm::vec4(p, 1.0f)));
        }
    });
    if (world.empty() || !std::isfinite(world.lo.x + world.lo.y + world.lo.z + world.hi.x +
                                        world.hi.y + world.hi.z)) {
        return {root.position(), 1.0f};
    }
    const glm::vec3 center = 0.5f * (world.lo + world.hi);
    return {center, std::max(glm::length(world.hi - center), 1e-3f)};
}

}  // namespace sg::viewer
