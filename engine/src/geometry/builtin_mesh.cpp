#include "sg/geometry/builtin_mesh.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sg/core/error.hpp"

namespace sg {

namespace {

constexpr int kSegments = 32;     // around the Y axis
constexpr int kSphereRings = 16;  // pole to pole
constexpr int kCapsuleRings = 8;  // per hemisphere
constexpr float kPi = std::numbers::pi_v<float>;

std::uint32_t addVertex(MeshData& mesh, const glm::vec3& position, const glm::vec3& normal) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    return std::uint32_t(mesh.positions.size() - 1);
}

void addTriangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A flat square face of half-size `half` centred at `center` facing `normal`. `up` is any unit
// vector perpendicular to the normal. With right = up x normal, right x up = normal, so the
// corners taken in the order below run counter-clockwise seen from the normal's side.
void addFace(MeshData& mesh, const glm::vec3& center, const glm::vec3& normal, const glm::vec3& up,
             float half) {
    const glm::vec3 right = glm::cross(up, normal) * half;
    const glm::vec3 v = up * half;
    const std::uint32_t a = addVertex(mesh, center - right - v, normal);
    const std::uint32_t b = addVertex(mesh, center + right - v, normal);
    const std::uint32_t c = addVertex(mesh, center + right + v, normal);
    const std::uint32_t d = addVertex(mesh, center - right + v, normal);
    addTriangle(mesh, a, b, c);
    addTriangle(mesh, a, c, d);
}

MeshData makeCube() {
    MeshData mesh;
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    for (float s : {1.0f, -1.0f}) {
        addFace(mesh, 0.5f * s * x, s * x, y, 0.5f);
        addFace(mesh, 0.5f * s * y, s * y, z, 0.5f);
        addFace(mesh, 0.5f * s * z, s * z, y, 0.5f);
    }
    return mesh;
}

MeshData makeSingleFace(const glm::vec3& normal, const glm::vec3& up, float half) {
    MeshData mesh;
    addFace(mesh, glm::vec3(0), normal, up, half);
    return mesh;
}

// One point of a surface of revolution's profile, in the (radius, y) half-plane: where it is,
// and the surface normal there as (radial, axial) components.
struct ProfilePoint {
    float radius;
    float y;
    float normalRadial;
    float normalY;
};

// Revolves a profile, given top to bottom, around the Y axis. A point with radius 0 is a pole
// (one vertex, joined to its neighbour ring by a fan); two consecutive points at the same place
// are a hard edge (different normals, no strip between them).
//
// Winding: going down the profile is -Y and increasing angle moves a point from +X toward -Z,
// and (-Y) x (-Z) = +X points outward, so (upper j, lower j, lower j+1) is counter-clockwise
// from outside.
MeshData revolve(const std::vector<ProfilePoint>& profile) {
    MeshData mesh;
    std::vector<std::uint32_t> previous;  // ring of the previous profile point
    for (std::size_t i = 0; i < profile.size(); ++i) {
        const ProfilePoint& p = profile[i];
        std::vector<std::uint32_t> ring;
        if (p.radius == 0.0f) {
            ring.push_back(addVertex(mesh, glm::vec3(0, p.y, 0), glm::vec3(0, p.normalY, 0)));
        } else {
            for (int j = 0; j < kSegments; ++j) {
                const float angle = 2.0f * kPi * float(j) / float(kSegments);
                const float c = std::cos(angle), s = -std::sin(angle);
                ring.push_back(
                    addVertex(mesh, glm::vec3(p.radius * c, p.y, p.radius * s),
                              glm::vec3(p.normalRadial * c, p.normalY, p.normalRadial * s)));
            }
        }
        const bool hardEdge = i > 0 && profile[i - 1].radius == p.radius && profile[i - 1].y == p.y;
        if (i > 0 && !hardEdge) {
            for (int j = 0; j < kSegments; ++j) {
                const int k = (j + 1) % kSegments;
                const auto at = [](const std::vector<std::uint32_t>& r, int n) {
                    return r.size() == 1 ? r[0] : r[std::size_t(n)];
                };
                const std::uint32_t a = at(previous, j), b = at(ring, j), c = at(ring, k),
                                    d = at(previous, k);
                if (previous.size() > 1)
                    addTriangle(mesh, a, c, d);
                if (ring.size() > 1)
                    addTriangle(mesh, a, b, c);
            }
        }
        previous = std::move(ring);
    }
    return mesh;
}

// Points on a circle arc of the profile: the sphere of radius 0.5 shifted by yOffset, polar
// angle from `from` to `to` (0 = top pole) in `steps` steps, both ends included.
void addArc(std::vector<ProfilePoint>& profile, float yOffset, float from, float to, int steps) {
    for (int k = 0; k <= steps; ++k) {
        const float phi = from + (to - from) * float(k) / float(steps);
        float s = std::sin(phi), c = std::cos(phi);
        if (phi == 0.0f || phi == kPi)
            s = 0.0f;  // exact poles, exact axial normals
        if (phi == kPi)
            c = -1.0f;
        profile.push_back({0.5f * s, yOffset + 0.5f * c, s, c});
    }
}

MeshData makeSphere() {
    std::vector<ProfilePoint> profile;
    addArc(profile, 0.0f, 0.0f, kPi, kSphereRings);
    return revolve(profile);
}

MeshData makeCapsule() {
    std::vector<ProfilePoint> profile;
    addArc(profile, 0.5f, 0.0f, 0.5f * kPi, kCapsuleRings);
    addArc(profile, -0.5f, 0.5f * kPi, kPi, kCapsuleRings);  // the straight band joins the arcs
    return revolve(profile);
}

MeshData makeCylinder() {
    return revolve({
        {0.0f, 1.0f, 0.0f, 1.0f},  // top cap
        {0.5f, 1.0f, 0.0f, 1.0f},
        {0.5f, 1.0f, 1.0f, 0.0f},  // side
        {0.5f, -1.0f, 1.0f, 0.0f},
        {0.5f, -1.0f, 0.0f, -1.0f},  // bottom cap
        {0.0f, -1.0f, 0.0f, -1.0f},
    });
}

}  // namespace

std::string_view builtinMeshName(BuiltinMesh mesh) {
    switch (mesh) {
        case BuiltinMesh::Cube:
            return "cube";
        case BuiltinMesh::Plane:
            return "plane";
        case BuiltinMesh::Quad:
            return "quad";
        case BuiltinMesh::Sphere:
            return "sphere";
        case BuiltinMesh::Capsule:
            return "capsule";
        case BuiltinMesh::Cylinder:
            return "cylinder";
    }
    return "unknown";
}

std::optional<BuiltinMesh> builtinMeshFromName(std::string_view name) {
    for (BuiltinMesh mesh : kBuiltinMeshes) {
        if (builtinMeshName(mesh) == name)
            return mesh;
    }
    return std::nullopt;
}

bool isClosed(BuiltinMesh mesh) {
    return mesh != BuiltinMesh::Plane && mesh != BuiltinMesh::Quad;
}

MeshData makeBuiltinMesh(BuiltinMesh mesh) {
    switch (mesh) {
        case BuiltinMesh::Cube:
            return makeCube();
        case BuiltinMesh::Plane:
            return makeSingleFace(glm::vec3(0, 1, 0), glm::vec3(0, 0, -1), 5.0f);
        case BuiltinMesh::Quad:
            return makeSingleFace(glm::vec3(0, 0, 1), glm::vec3(0, 1, 0), 0.5f);
        case BuiltinMesh::Sphere:
            return makeSphere();
        case BuiltinMesh::Capsule:
            return makeCapsule();
        case BuiltinMesh::Cylinder:
            return makeCylinder();
    }
    throw Error(ErrorCode::InvalidArgument,
                "makeBuiltinMesh(): unknown mesh kind " + std::to_string(int(mesh)));
}

const Bounds& builtinMeshBounds(BuiltinMesh mesh) {
    static const std::array<Bounds, kBuiltinMeshes.size()> bounds = [] {
        std::array<Bounds, kBuiltinMeshes.size()> result;
        for (BuiltinMesh kind : kBuiltinMeshes) {
            for (const glm::vec3& p : makeBuiltinMesh(kind).positions)
                result[std::size_t(kind)].add(p);
        }
        return result;
    }();
    const auto index = std::size_t(mesh);
    if (index >= bounds.size()) {
        throw Error(ErrorCode::InvalidArgument,
                    "builtinMeshBounds(): unknown mesh kind " + std::to_string(int(mesh)));
    }
    return bounds[index];
}

}  // namespace sg
