#include "sg/math/rotation_matrix.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "math/matrix_rows.hpp"
#include "math/stable_length.hpp"
#include "sg/core/error.hpp"

namespace sg {

template <typename T>
glm::mat<3, 3, T> rotationX(T angle) {
    const T c = std::cos(angle), s = std::sin(angle);
    return detail::matrixFromRows<T>(1, 0, 0,   //
                                     0, c, -s,  //
                                     0, s, c);
}

template <typename T>
glm::mat<3, 3, T> rotationY(T angle) {
    const T c = std::cos(angle), s = std::sin(angle);
    return detail::matrixFromRows<T>(c, 0, s,  //
                                     0, 1, 0,  //
                                     -s, 0, c);
}

template <typename T>
glm::mat<3, 3, T> rotationZ(T angle) {
    const T c = std::cos(angle), s = std::sin(angle);
    return detail::matrixFromRows<T>(c, -s, 0,  //
                                     s, c, 0,   //
                                     0, 0, 1);
}

template <typename T>
glm::mat<3, 3, T> rotationAbout(Axis axis, T angle) {
    switch (axis) {
        case Axis::X:
            return rotationX(angle);
        case Axis::Y:
            return rotationY(angle);
        case Axis::Z:
            return rotationZ(angle);
    }
    throw Error(ErrorCode::InvalidArgument, "rotationAbout(): axis is not X, Y or Z");
}

template <typename T>
glm::mat<3, 3, T> toMat3(const glm::qua<T>& rotation) {
    glm::vec<4, T> q(rotation.x, rotation.y, rotation.z, rotation.w);
    // Inside this range no product below over- or underflows enough to matter; outside it (or for
    // a zero or non-finite q) normalize the slow way first.
    static const T kSafeLow = std::sqrt(std::numeric_limits<T>::min());
    static const T kSafeHigh = std::sqrt(std::numeric_limits<T>::max());
    T norm2 = glm::dot(q, q);
    if (!(norm2 >= kSafeLow && norm2 <= kSafeHigh)) {
        if (!detail::hasDirection(q))
            return glm::mat<3, 3, T>(T(1));
        q = detail::stableUnit(q);
        norm2 = glm::dot(q, q);
    }
    // The lecture's unit-quaternion formula with 2 replaced by s = 2 / |q|^2 is exactly
    // "normalize, then apply it", with one division instead of a square root and four.
    const T s = T(2) / norm2;
    const T x = q.x, y = q.y, z = q.z, w = q.w;
    return detail::matrixFromRows<T>(
        T(1) - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),  //
        s * (x * y + w * z), T(1) - s * (x * x + z * z), s * (y * z - w * x),  //
        s * (x * z - w * y), s * (y * z + w * x), T(1) - s * (x * x + y * y));
}

template <typename T>
glm::mat<4, 4, T> toMat4(const glm::qua<T>& rotation) {
    return glm::mat<4, 4, T>(toMat3(rotation));
}

template <typename T>
glm::qua<T> toQuat(const glm::mat<3, 3, T>& rotation) {
    // R(row, column), as the lecture writes it; GLM stores m[column][row].
    const auto r = [&rotation](int row, int column) { return rotation[column][row]; };
    // 4 w^2, 4 x^2, 4 y^2, 4 z^2 from the diagonal. They sum to 4, so the largest is >= 1 and
    // the divisions below are by at least 1 (the lecture's w-only formula divides by w, which can
    // be 0).
    const std::array<T, 4> fourSquared = {
        T(1) + r(0, 0) + r(1, 1) + r(2, 2),
        T(1) + r(0, 0) - r(1, 1) - r(2, 2),
        T(1) - r(0, 0) + r(1, 1) - r(2, 2),
        T(1) - r(0, 0) - r(1, 1) + r(2, 2),
    };
    std::size_t largest = 0;
    for (std::size_t i = 1; i < fourSquared.size(); ++i) {
        if (fourSquared[i] > fourSquared[largest])
            largest = i;
    }
    const T twice = std::sqrt(fourSquared[largest]);  // 2 |component|
    const T quarter = T(1) / (T(2) * twice);          // 1 / (4 |component|)
    const T big = twice / T(2);
    // Off the diagonal, R(2, 1) - R(1, 2) = 4 w x and so on: divided by 4 |largest| they give the
    // other three components.
    const T wx = (r(2, 1) - r(1, 2)) * quarter, wy = (r(0, 2) - r(2, 0)) * quarter,
            wz = (r(1, 0) - r(0, 1)) * quarter, xy = (r(0, 1) + r(1, 0)) * quarter,
            xz = (r(0, 2) + r(2, 0)) * quarter, yz = (r(1, 2) + r(2, 1)) * quarter;
    glm::vec<4, T> q;  // (x, y, z, w)
    switch (largest) {
        case 0:
            q = {wx, wy, wz, big};
            break;
        case 1:
            q = {big, xy, xz, wx};
            break;
        case 2:
            q = {xy, big, yz, wy};
            break;
        default:
            q = {xz, yz, big, wz};
            break;
    }
    if (q.w < T(0))
        q = -q;
    // Exact rotations give |q| = 1 to rounding; nearly orthonormal ones need the division.
    q = detail::stableUnit(q);
    return glm::qua<T>(q.w, q.x, q.y, q.z);  // (w, x, y, z)
}

template <typename T>
glm::qua<T> toQuat(const glm::mat<4, 4, T>& rotation) {
    return toQuat(glm::mat<3, 3, T>(rotation));
}

template <typename T>
bool isRotationMatrix(const glm::mat<3, 3, T>& m, T tolerance) {
    // Written as "within tolerance" (not "outside") so that NaN entries fail every test.
    for (int i = 0; i < 3; ++i) {
        if (!(std::abs(glm::length(m[i]) - T(1)) <= tolerance))
            return false;
        for (int j = i + 1; j < 3; ++j) {
            if (!(std::abs(glm::dot(m[i], m[j])) <= tolerance))
                return false;
        }
    }
    return glm::determinant(m) > T(0);
}

#define SG_INSTANTIATE_ROTATION_MATRIX(T)                     \
    template glm::mat<3, 3, T> rotationX<T>(T);               \
    template glm::mat<3, 3, T> rotationY<T>(T);               \
    template glm::mat<3, 3, T> rotationZ<T>(T);               \
    template glm::mat<3, 3, T> rotationAbout<T>(Axis, T);     \
    template glm::mat<3, 3, T> toMat3<T>(const glm::qua<T>&); \
    template glm::mat<4, 4, T> toMat4<T>(const glm::qua<T>&); \
    template glm::qua<T> toQuat<T>(const glm::mat<3, 3, T>&); \
    template glm::qua<T> toQuat<T>(const glm::mat<4, 4, T>&); \
    template bool isRotationMatrix<T>(const glm::mat<3, 3, T>&, T);
SG_INSTANTIATE_ROTATION_MATRIX(float)
SG_INSTANTIATE_ROTATION_MATRIX(double)
#undef SG_INSTANTIATE_ROTATION_MATRIX

}  // namespace sg
