#include "sg/render/camera.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include "render/finite.hpp"
#include "sg/core/error.hpp"

namespace sg::render {

glm::mat4 perspective(float verticalFov, float aspect, float zNear, float zFar) {
    if (!(verticalFov > 0.0f && verticalFov < std::numbers::pi_v<float>)) {
        throw Error(ErrorCode::InvalidArgument, "perspective(): vertical field of view " +
                                                    std::to_string(verticalFov) +
                                                    " rad is outside (0, pi)");
    }
    if (!(aspect > 0.0f && std::isfinite(aspect))) {
        throw Error(ErrorCode::InvalidArgument,
                    "perspective(): aspect ratio " + std::to_string(aspect) + " is not positive");
    }
    if (!(zNear > 0.0f && std::isfinite(zNear) && zFar > zNear)) {
        throw Error(ErrorCode::InvalidArgument,
                    "perspective(): clip planes near " + std::to_string(zNear) + ", far " +
                        std::to_string(zFar) + " do not satisfy 0 < near < far");
    }
    if (std::isinf(zFar))
        return glm::infinitePerspective(verticalFov, aspect, zNear);
    return glm::perspective(verticalFov, aspect, zNear, zFar);
}

glm::mat4 orthographic(float halfHeight, float aspect, float zNear, float zFar) {
    if (!(halfHeight > 0.0f && std::isfinite(halfHeight))) {
        throw Error(
            ErrorCode::InvalidArgument,
            "orthographic(): half height " + std::to_string(halfHeight) + " is not positive");
    }
    if (!(aspect > 0.0f && std::isfinite(aspect))) {
        throw Error(ErrorCode::InvalidArgument,
                    "orthographic(): aspect ratio " + std::to_string(aspect) + " is not positive");
    }
    if (!(zNear >= 0.0f && zFar > zNear && std::isfinite(zFar))) {
        throw Error(ErrorCode::InvalidArgument,
                    "orthographic(): clip planes near " + std::to_string(zNear) + ", far " +
                        std::to_string(zFar) + " do not satisfy 0 <= near < far");
    }
    const float halfWidth = halfHeight * aspect;
    return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, zNear, zFar);
}

glm::mat4 viewFromCameraWorld(const glm::mat4& cameraWorld) {
    if (!isFinite(cameraWorld)) {
        throw Error(ErrorCode::NonFinite,
                    "viewFromCameraWorld(): the camera's world matrix has NaN or infinite entries");
    }
    const glm::mat4 view = glm::inverse(cameraWorld);
    if (glm::determinant(glm::mat3(cameraWorld)) == 0.0f || !isFinite(view)) {
        throw Error(ErrorCode::InvalidArgument,
                    "viewFromCameraWorld(): the camera's world matrix is singular (zero scale?)");
    }
    return view;
}

}  // namespace sg::render
