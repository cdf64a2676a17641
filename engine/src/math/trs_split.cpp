// splitAffine(): an affine matrix as the product of two TRS, by the singular value decomposition
// of its 3x3 part, A = U * S * V^T, computed in double from the eigenvectors of A^T * A (cyclic
// Jacobi: a 3x3 needs a handful of sweeps and never fails to converge).
#include <algorithm>
#include <cmath>
#include <utility>

#include "sg/math/rotation_matrix.hpp"
#include "sg/math/trs.hpp"

namespace sg {
namespace {

using Mat3 = glm::dmat3;
using Vec3 = glm::dvec3;

// Eigenvalues (descending) and unit eigenvectors (the columns of `vectors`, det +1) of a
// symmetric 3x3 matrix.
void symmetricEigen(Mat3 a, Vec3& values, Mat3& vectors) {
    vectors = Mat3(1.0);
    for (int sweep = 0; sweep < 32; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double diagonal = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= 1e-32 * diagonal || off == 0.0)
            break;
        for (const auto& [p, q] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
            if (a[p][q] == 0.0)
                continue;
            // The rotation in the (p, q) plane that zeroes a[p][q] (Golub and Van Loan, 8.5.2).
            const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            const double t =
                std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
            const double c = 1.0 / std::sqrt(t * t + 1.0);
            const double s = t * c;
            Mat3 j(1.0);
            j[p][p] = c;
            j[q][q] = c;
            j[q][p] = s;  // column q, row p
            j[p][q] = -s;
            a = glm::transpose(j) * a * j;
            vectors = vectors * j;
        }
    }
    values = {a[0][0], a[1][1], a[2][2]};
    // Descending, so that any zero singular values come last.
    for (int i = 0; i < 2; ++i) {
        for (int k = 0; k < 2 - i; ++k) {
            if (values[k] < values[k + 1]) {
                std::swap(values[k], values[k + 1]);
                std::swap(vectors[k], vectors[k + 1]);
            }
        }
    }
    if (glm::determinant(vectors) < 0.0)
        vectors[2] = -vectors[2];
}

// A unit vector orthogonal to the unit vector u.
Vec3 anyOrthogonal(const Vec3& u) {
    const Vec3 other = std::abs(u.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(u, other));
}

}  // namespace

template <typename T>
TrsSplit<T> splitAffine(const glm::mat<4, 4, T>& m) {
    TrsSplit<T> split;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                split.status = TrsStatus::NonFinite;
                return split;
            }
        }
    }
    if (m[0][3] != T(0) || m[1][3] != T(0) || m[2][3] != T(0) || m[3][3] != T(1)) {
        split.status = TrsStatus::Projection;
        return split;
    }
    const Mat3 a{glm::dmat4(m)};
    Vec3 eigenvalues;
    Mat3 v;
    symmetricEigen(glm::transpose(a) * a, eigenvalues, v);
    Vec3 sigma;
    for (int i = 0; i < 3; ++i)
        sigma[i] = std::sqrt(std::max(eigenvalues[i], 0.0));

    // U's columns are A v / sigma where sigma is not negligible; the rest complete a rotation.
    Mat3 u;
    int known = 0;
    const double negligible = std::max(sigma[0], 1e-300) * 1e-12;
    for (; known < 3 && sigma[known] > negligible; ++known)
        u[known] = glm::normalize(a * v[known]);
    if (known == 0)
        u[0] = Vec3(1, 0, 0);
    if (known <= 1)
        u[1] = anyOrthogonal(u[0]);
    if (known <= 2)
        u[2] = glm::cross(u[0], u[1]);
    for (int i = known; i < 3; ++i)
        sigma[i] = 0.0;
    // A mirror: U has det -1, which its last column and singular value absorb.
    if (glm::determinant(u) < 0.0) {
        u[2] = -u[2];
        sigma[2] = -sigma[2];
    }

    split.outer.translation = glm::vec<3, T>(m[3]);
    split.outer.rotation = glm::qua<T>(toQuat(u));
    split.outer.scale = glm::vec<3, T>(sigma);
    split.inner = glm::qua<T>(toQuat(glm::transpose(v)));
    return split;
}

template TrsSplit<float> splitAffine<float>(const glm::mat<4, 4, float>&);
template TrsSplit<double> splitAffine<double>(const glm::mat<4, 4, double>&);

}  // namespace sg
