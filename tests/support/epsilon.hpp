// Test support: machine epsilon, the unit the math tests state their tolerances in.
#pragma once

#include <limits>

namespace sg::test {

template <typename T>
inline constexpr T kEpsilon = std::numeric_limits<T>::epsilon();

}  // namespace sg::test
