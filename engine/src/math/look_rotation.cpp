#include "sg/math/look_rotation.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "math/stable_length.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/math/rotation_matrix.hpp"

namespace sg {
namespace {

void report(bool* degenerate, bool value) {
    if (degenerate != nullptr)
        *degenerate = value;
}

// v / |v|, for any finite non-zero v (tiny and huge ones included); nullopt otherwise.
template <typename T>
std::optional<glm::vec<3, T>> unitDirection(const glm::vec<3, T>& v) {
    if (!detail::hasDirection(v))
        return std::nullopt;
    return detail::stableUnit(v);
}

// The coordinate axis least aligned with unit v (the first on ties).
template <typename T>
glm::vec<3, T> leastAlignedAxis(const glm::vec<3, T>& v) {
    const glm::vec<3, T> a = glm::abs(v);
    if (a.x <= a.y && a.x <= a.z)
        return glm::vec<3, T>(T(1), T(0), T(0));
    if (a.y <= a.z)
        return glm::vec<3, T>(T(0), T(1), T(0));
    return glm::vec<3, T>(T(0), T(0), T(1));
}

// The smallest rotation turning unit a onto unit b.
template <typename T>
glm::qua<T> unitFromTo(const glm::vec<3, T>& a, const glm::vec<3, T>& b) {
    const glm::vec<3, T> sum = a + b;  // exact where a and b are nearly opposite
    // Opposite to within the inputs' rounding: no plane through a and b is defined.
    if (glm::length(sum) <= T(8) * std::numeric_limits<T>::epsilon()) {
        const glm::vec<3, T> axis = glm::normalize(glm::cross(a, leastAlignedAxis(a)));
        return quatXYZW(axis.x, axis.y, axis.z, T(0));
    }
    // With s = |a x b| = r sin(angle), c = a . b = r cos(angle) and r = |a| |b|, the rotation is
    // (axis sin(angle / 2), cos(angle / 2)), proportional to (a x b, r + c) and, multiplying
    // through by (r - c), to ((a x b)(r - c), s^2). The first form cancels where a and b are
    // nearly opposite (r + c -> 0), the second where they are nearly equal: each is used where
    // it does not. a x sum is a x b without the cancellation of a x b itself, and is blind to
    // the part of sum along a, which holds the rounding of |b| = 1.
    const glm::vec<3, T> normal = glm::cross(a, sum);
    const T s = glm::length(normal);
    const T c = glm::dot(a, b);
    const T r = std::sqrt(s * s + c * c);
    const glm::vec<3, T> v = c >= T(0) ? normal : normal * (r - c);
    return sg::normalize(quatXYZW(v.x, v.y, v.z, c >= T(0) ? r + c : s * s));
}

}  // namespace

template <typename T>
glm::qua<T> lookRotation(const glm::vec<3, T>& forward, const glm::vec<3, T>& up,
                         bool* degenerate) {
    const std::optional<glm::vec<3, T>> z = unitDirection(forward);
    if (!z) {
        report(degenerate, true);
        return glm::identity<glm::qua<T>>();
    }
    if (const std::optional<glm::vec<3, T>> u = unitDirection(up)) {
        glm::vec<3, T> side = glm::cross(*u, *z);  // the result's +X times sin(up, forward)
        // cross() of nearly parallel vectors is orthogonal to them only to eps / |side|; one
        // projection restores orthogonality to rounding, so the matrix below is a rotation.
        side -= glm::dot(side, *z) * *z;
        const T sinAngle = glm::length(side);
        if (sinAngle > std::sqrt(std::numeric_limits<T>::epsilon())) {
            const glm::vec<3, T> x = side / sinAngle;
            report(degenerate, false);
            return toQuat(glm::mat<3, 3, T>(x, glm::cross(*z, x), *z));
        }
    }
    report(degenerate, true);
    return unitFromTo(glm::vec<3, T>(T(0), T(0), T(1)), *z);
}

template <typename T>
glm::qua<T> cameraLookRotation(const glm::vec<3, T>& forward, const glm::vec<3, T>& up,
                               bool* degenerate) {
    // Turning +Z onto -forward is turning -Z onto forward; the smallest turn is the same one too.
    return lookRotation(-forward, up, degenerate);
}

template <typename T>
glm::qua<T> fromToRotation(const glm::vec<3, T>& from, const glm::vec<3, T>& to, bool* degenerate) {
    const std::optional<glm::vec<3, T>> a = unitDirection(from);
    const std::optional<glm::vec<3, T>> b = unitDirection(to);
    report(degenerate, !a || !b);
    if (!a || !b)
        return glm::identity<glm::qua<T>>();
    return unitFromTo(*a, *b);
}

#define SG_INSTANTIATE_LOOK_ROTATION(T)                                                        \
    template glm::qua<T> lookRotation<T>(const glm::vec<3, T>&, const glm::vec<3, T>&, bool*); \
    template glm::qua<T> cameraLookRotation<T>(const glm::vec<3, T>&, const glm::vec<3, T>&,   \
                                               bool*);                                         \
    template glm::qua<T> fromToRotation<T>(const glm::vec<3, T>&, const glm::vec<3, T>&, bool*);
SG_INSTANTIATE_LOOK_ROTATION(float)
SG_INSTANTIATE_LOOK_ROTATION(double)
#undef SG_INSTANTIATE_LOOK_ROTATION

}  // namespace sg
