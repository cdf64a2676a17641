// sg/math/quaternion.hpp: unit-quaternion operations beyond GLM's.
//
// Quaternions are GLM's glm::qua<T>: components (x, y, z, w), w the scalar part. Pitfall: GLM's
// four-number constructor takes (w, x, y, z) (GLM 0.9.9 has no named wxyz constructor); use
// sg::quatXYZW(x, y, z, w) to be explicit. q1 * q2 applies q2 first, then q1 (as matrices do).
//
// Call these qualified (sg::slerp, sg::log): several names also exist in glm:: and std::, and an
// unqualified call with GLM arguments would find both through argument-dependent lookup.
#pragma once

#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sg {

template <typename T>
constexpr glm::qua<T> quatXYZW(T x, T y, T z, T w) {
    return glm::qua<T>(w, x, y, z);
}

// Unit length. A zero, tiny (|q|^2 below the smallest normal number, where the squares have lost
// their precision) or non-finite quaternion gives the identity and sets *degenerate (when given)
// to true; otherwise *degenerate is set to false. Never returns NaN; huge finite q are fine.
// A q with |q|^2 within 4 ulp of 1 (as every result is) comes back unchanged, so normalizing
// again, as each setLocalRotation() and glTF import does, never moves a component.
template <typename T>
glm::qua<T> normalize(const glm::qua<T>& q, bool* degenerate = nullptr);
template <typename T>
glm::qua<T> conjugate(const glm::qua<T>& q);
// conjugate / |q|^2. A zero, tiny or non-finite q gives the identity and reports it exactly like
// normalize(). Never returns NaN.
template <typename T>
glm::qua<T> inverse(const glm::qua<T>& q, bool* degenerate = nullptr);
template <typename T>
T dot(const glm::qua<T>& a, const glm::qua<T>& b);
// The angle (radians, [0, pi]) of the rotation that turns orientation a into b (both unit); q and
// -q count as the same orientation. Accurate for nearly equal inputs (no acos of a number near 1).
// This is twice the 4D angle between a and b.
template <typename T>
T angleBetween(const glm::qua<T>& a, const glm::qua<T>& b);

// exp(v, w) = e^w (v/|v| sin|v|, cos|v|). For a pure quaternion (w = 0) this is the lecture's
// exp(v theta) = (v sin theta, cos theta).
template <typename T>
glm::qua<T> exp(const glm::qua<T>& q);
// log(q) = (v/|v| atan2(|v|, w), ln|q|); for a unit quaternion a pure quaternion (axis angle/2, 0).
// w < 0 gives a half angle above pi/2 (the raw quaternion turns more than pi). With v = 0: the
// identity's log is exactly 0; q = (0, 0, 0, w < 0), a full turn, has no axis and gets (pi, 0, 0,
// ln|w|); the zero quaternion gives (0, 0, 0, -infinity).
template <typename T>
glm::qua<T> log(const glm::qua<T>& q);
// q^t = exp(t log q) for a unit q: the same axis, t times the angle. Keeps q's hemisphere (q with
// w < 0 is raised along its longer way), so pow(q, t) and pow(-q, t) are different rotations.
template <typename T>
glm::qua<T> pow(const glm::qua<T>& q, T t);

// Rotates v by the unit quaternion q (q v q*).
template <typename T>
glm::vec<3, T> rotate(const glm::qua<T>& q, const glm::vec<3, T>& v);

// Normalized linear interpolation along the shorter way (b is negated when dot(a, b) < 0; when
// the dot is zero to rounding, b's sign is chosen so its largest component is positive).
template <typename T>
glm::qua<T> lerp(const glm::qua<T>& a, const glm::qua<T>& b, T t);
// Spherical linear interpolation of unit quaternions along the shorter way, constant angular
// speed; exactly a at t = 0 and (the sign-fixed) b at t = 1. Stable for nearly equal inputs (falls
// back to linear blending where the two agree to rounding) and for opposite ones (q and -q: the
// same orientation, so the result is a). When b is half a turn from a, both ways round are
// equally short: the tie is broken by b's orientation, not its sign (see lerp), so b and -b give
// the same path. A t outside [0, 1] goes on along the same great circle, at unit length.
template <typename T>
glm::qua<T> slerp(const glm::qua<T>& a, const glm::qua<T>& b, T t);
// Turns orientation `from` towards `to` by at most `maxAngle` radians, along slerp's path (the
// shorter way), so at a constant angular speed: rotateTowards(q, target, speed * dt) each frame
// arrives after angleBetween / speed seconds, where the lecture's slerp(q, target, k dt) slows
// down as it nears and never quite arrives. Unity's Quaternion.RotateTowards, in radians. Within
// maxAngle it returns `to` itself, signed as slerp's t = 1 (nearer `from`). A negative maxAngle
// turns away from `to`, stopping half a turn from it; from == to then stays put (no way is away).
// maxAngle +inf gives `to`, NaN gives `from`. Both inputs unit.
template <typename T>
glm::qua<T> rotateTowards(const glm::qua<T>& from, const glm::qua<T>& to, T maxAngle);
// Like slerp but keeps the path from a to b as given, even the long way (used by squad): more than
// a quarter circle apart in 4D it runs in two halves meeting at the arc's midpoint, which stays
// accurate up to b = -a. For b = -a exactly there is no unique great circle: the path then goes
// through the perpendicular quaternion (-a.y, a.x, -a.w, a.z), ending exactly at b.
template <typename T>
glm::qua<T> slerpLong(const glm::qua<T>& a, const glm::qua<T>& b, T t);

// The lecture's squad: slerp(slerp(q1, q2, t), slerp(a1, a2, t), 2t(1 - t)), all three slerps
// taken without the shortest-path flip (slerpLong): a flip would make the curve jump wherever the
// two inner points cross into opposite hemispheres, and the keys' signs are the caller's choice.
template <typename T>
glm::qua<T> squad(const glm::qua<T>& q1, const glm::qua<T>& q2, const glm::qua<T>& a1,
                  const glm::qua<T>& a2, T t);
// The inner quadrangle point a_i = q_i exp(-(log(q_i^-1 q_{i-1}) + log(q_i^-1 q_{i+1})) / 4).
// Neighbours are taken in q_i's hemisphere first.
template <typename T>
glm::qua<T> squadInnerPoint(const glm::qua<T>& previous, const glm::qua<T>& current,
                            const glm::qua<T>& next);
// Squad through a sequence of unit keys at t = 0, 1, ..., keys.size() - 1 (t is clamped to that
// range, NaN counts as 0; the end keys are their own outer neighbours). The keys are first made
// hemisphere-consistent (each negated where its dot with the previous one would be < 0), so the
// curve passes through keys[i] or -keys[i] and is C1 in its quaternion components. An empty span
// gives the identity. Costs O(i) for t in segment i (the sign walk), no allocation.
template <typename T>
glm::qua<T> squadSpline(std::span<const glm::qua<T>> keys, T t);

}  // namespace sg
