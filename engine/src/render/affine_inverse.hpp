// render/affine_inverse.hpp (private): inverting a camera's world or view matrix, whose scale
// may take float's own inverse out of range on the way.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "render/finite.hpp"

namespace sg::render {

enum class InverseOutcome { Inverted, Singular, OutOfRange };

// Inverts a finite `m` into `out`. GLM's float inverse first, so every matrix it handles keeps
// the same bits as before; it fails where the determinant leaves float's range although the
// inverse does not: a uniform scale of 1e13 has a 3x3 determinant of 1e39 (infinity in float)
// and an inverse of 1e-13 a side, and 1e-13 has 1e-39, which the 1 / det turns into infinity.
// Then in double, where products of floats cannot overflow or underflow (3e38^3 is 3e115 and
// 1e-45^3 is 1e-135), so a determinant of 0 there is a true zero scale: Singular. OutOfRange:
// nonzero, but the inverse itself is beyond float (a scale of 1e-39 inverts to 1e39).
inline InverseOutcome affineInverse(const glm::mat4& m, glm::mat4& out) {
    if (glm::determinant(glm::mat3(m)) != 0.0f) {
        out = glm::inverse(m);
        if (isFinite(out))
            return InverseOutcome::Inverted;
    }
    const glm::dmat4 wide(m);
    if (glm::determinant(glm::dmat3(wide)) == 0.0)
        return InverseOutcome::Singular;
    out = glm::mat4(glm::inverse(wide));
    return isFinite(out) ? InverseOutcome::Inverted : InverseOutcome::OutOfRange;
}

}  // namespace sg::render
