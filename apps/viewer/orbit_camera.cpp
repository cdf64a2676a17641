#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "sg/render/camera.hpp"

namespace sg::viewer {

namespace {
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
}  // namespace

glm::vec3 OrbitCamera::eye() const {
    const glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                           std::cos(pitch) * std::cos(yaw));
    return target + distance * offset;
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    const float nearPlane = std::max(distance * 0.01f, 1e-4f);
    const float farPlane = std::max(distance * 100.0f, 1000.0f);
    return render::perspective(verticalFov, aspect, nearPlane, farPlane);
}

void OrbitCamera::orbit(const glm::vec2& pixels, float viewHeight) {
    if (!(viewHeight > 0.0f))
        return;
    yaw = std::remainder(yaw - kTwoPi * pixels.x / viewHeight, kTwoPi);
    pitch = std::clamp(pitch + kTwoPi * pixels.y / viewHeight, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(const glm::vec2& pixels, float viewHeight) {
    if (!(viewHeight > 0.0f))
        return;
    // World units per pixel at the target's depth.
    const float scale = 2.0f * distance * std::tan(0.5f * verticalFov) / viewHeight;
    const glm::mat4 world = glm::inverse(view());
    const glm::vec3 right(world[0]);
    const glm::vec3 up(world[1]);
    target += (-pixels.x * right + pixels.y * up) * scale;
}

void OrbitCamera::zoom(float wheelSteps) {
    distance =
        std::clamp(distance * std::pow(kZoomPerWheelStep, wheelSteps), kMinDistance, kMaxDistance);
}

void OrbitCamera::frame(const render::BoundingSphere& sphere, float aspect) {
    constexpr float kMargin = 1.1f;
    const float halfVertical = 0.5f * verticalFov;
    const float halfHorizontal = std::atan(std::tan(halfVertical) * std::max(aspect, 1e-3f));
    target = sphere.center;
    distance =
        std::clamp(sphere.radius * kMargin / std::sin(std::min(halfVertical, halfHorizontal)),
                   kMinDistance, kMaxDistance);
}

OrbitCamera OrbitCamera::fromView(const glm::mat4& view, float pivotDistance, float verticalFov) {
    const glm::mat4 world = glm::inverse(view);
    const glm::vec3 eye(world[3]);
    const glm::vec3 back = glm::normalize(glm::vec3(world[2]));  // the camera looks down -Z
    OrbitCamera camera;
    camera.verticalFov = verticalFov;
    camera.distance = std::clamp(pivotDistance, kMinDistance, kMaxDistance);
    camera.target = eye - back * camera.distance;
    camera.yaw = std::atan2(back.x, back.z);
    camera.pitch = std::clamp(std::asin(std::clamp(back.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    return camera;
}

}  // namespace sg::viewer
