#include "sg/math/homogeneous.hpp"

#include <cmath>

#include <glm/mat3x3.hpp>

namespace sg {

template <typename T>
glm::vec<4, T> toHomogeneous(const glm::vec<3, T>& point) {
    return glm::vec<4, T>(point, T(1));
}

template <typename T>
glm::vec<3, T> fromHomogeneous(const glm::vec<4, T>& point, bool* degenerate) {
    const glm::vec<3, T> quotient = glm::vec<3, T>(point) / point.w;
    // A zero w gives infinities or NaN, an overflow infinities; NaN in, NaN out.
    const bool none = !(std::isfinite(quotient.x) && std::isfinite(quotient.y) &&
                        std::isfinite(quotient.z) && std::isfinite(point.w));
    if (degenerate)
        *degenerate = none;
    return none ? glm::vec<3, T>(T(0)) : quotient;
}

template <typename T>
glm::vec<3, T> multiplyPoint(const glm::mat<4, 4, T>& m, const glm::vec<3, T>& point,
                             bool* degenerate) {
    return fromHomogeneous(m * toHomogeneous(point), degenerate);
}

template <typename T>
glm::vec<3, T> multiplyPoint3x4(const glm::mat<4, 4, T>& m, const glm::vec<3, T>& point) {
    return glm::vec<3, T>(m[0]) * point.x + glm::vec<3, T>(m[1]) * point.y +
           glm::vec<3, T>(m[2]) * point.z + glm::vec<3, T>(m[3]);
}

template <typename T>
glm::vec<3, T> multiplyVector(const glm::mat<4, 4, T>& m, const glm::vec<3, T>& direction) {
    return glm::mat<3, 3, T>(m) * direction;
}

#define SG_INSTANTIATE_HOMOGENEOUS(T)                                                             \
    template glm::vec<4, T> toHomogeneous<T>(const glm::vec<3, T>&);                              \
    template glm::vec<3, T> fromHomogeneous<T>(const glm::vec<4, T>&, bool*);                     \
    template glm::vec<3, T> multiplyPoint<T>(const glm::mat<4, 4, T>&, const glm::vec<3, T>&,     \
                                             bool*);                                              \
    template glm::vec<3, T> multiplyPoint3x4<T>(const glm::mat<4, 4, T>&, const glm::vec<3, T>&); \
    template glm::vec<3, T> multiplyVector<T>(const glm::mat<4, 4, T>&, const glm::vec<3, T>&);
SG_INSTANTIATE_HOMOGENEOUS(float)
SG_INSTANTIATE_HOMOGENEOUS(double)
#undef SG_INSTANTIATE_HOMOGENEOUS

}  // namespace sg
