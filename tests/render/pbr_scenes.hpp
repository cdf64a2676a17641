// render/pbr_scenes.hpp: small glTF-style meshes, materials and images built in code, for the
// PBR renderer tests and the glTF golden images (which must not wait for the importer).
//
// The standard view is orthographic, looking down -Z at the origin with half height 1, so on a
// square image the quad() below fills the picture exactly and pixel (x, y) of an N x N image
// shows world point (-1 + (x + 0.5) * 2 / N, 1 - (y + 0.5) * 2 / N). The view direction is the
// same (+Z) everywhere, which keeps the lighting maths in the tests to one set of dot products.
#pragma once

#include <memory>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "sg/io/image.hpp"
#include "sg/render/camera.hpp"
#include "sg/render/frame.hpp"
#include "sg/scene/mesh.hpp"

namespace sg::test {

// A square facing +Z in the XY plane, centred on (0, 0, z), `half` from the centre to each side.
// glTF UVs: (0, 0) at the top-left corner, (1, 1) at the bottom-right.
inline MeshData quad(float half = 1.0f, float z = 0.0f) {
    MeshData mesh;
    mesh.positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
    mesh.normals.assign(4, glm::vec3(0, 0, 1));
    mesh.texcoords0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

inline std::shared_ptr<const Mesh> meshOf(MeshData geometry, Material material,
                                          const char* name = "test") {
    auto mesh = std::make_shared<Mesh>();
    mesh->name = name;
    mesh->primitives.push_back(
        {std::move(geometry), std::make_shared<const Material>(std::move(material))});
    return mesh;
}

inline Material unlit(const glm::vec4& color) {
    Material m;
    m.baseColorFactor = color;
    m.unlit = true;
    return m;
}

inline Material pbr(const glm::vec4& color, float metallic, float roughness) {
    Material m;
    m.baseColorFactor = color;
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    return m;
}

// An image of `width` x `height` texels given row by row, top row first.
inline std::shared_ptr<const Image> imageOf(int width, int height, std::span<const Rgba8> texels) {
    auto image = std::make_shared<Image>(makeImage(width, height));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x)
            image->setPixel(x, y, texels[std::size_t(y * width + x)]);
    }
    return image;
}

inline TextureSlot slotOf(std::shared_ptr<const Image> image, Sampler sampler = {}) {
    auto texture = std::make_shared<Texture>();
    texture->image = std::move(image);
    texture->sampler = sampler;
    texture->name = "test texture";
    TextureSlot slot;
    slot.texture = std::move(texture);
    return slot;
}

inline constexpr Sampler kNearestClamp{TextureFilter::Nearest, TextureFilter::Nearest,
                                       TextureWrap::ClampToEdge, TextureWrap::ClampToEdge};

// The standard orthographic view (see the top), no light, no ambient, dark blue background.
inline render::Frame orthoFrame(std::span<const render::MeshDrawItem> items, float aspect = 1.0f) {
    render::Frame frame;
    frame.view = render::viewFromCameraWorld(glm::translate(glm::mat4(1), glm::vec3(0, 0, 5)));
    frame.projection = render::orthographic(1.0f, aspect, 0.1f, 100.0f);
    frame.light.intensity = 0.0f;
    frame.ambient = glm::vec3(0.0f);
    frame.clearColor = glm::vec4(0.1f, 0.2f, 0.4f, 1.0f);
    frame.meshItems = items;
    return frame;
}

inline render::MeshDrawItem itemOf(std::shared_ptr<const Mesh> mesh,
                                   const glm::mat4& world = glm::mat4(1.0f)) {
    render::MeshDrawItem item;
    item.mesh = std::move(mesh);
    item.world = world;
    return item;
}

}  // namespace sg::test
