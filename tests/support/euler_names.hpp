// Test support: an Euler convention's name ("ZXY extrinsic") for traces and test names.
#pragma once

#include <string>

#include "sg/math/euler.hpp"

namespace sg::test {

inline std::string conventionName(EulerConvention convention) {
    return std::string(eulerOrderName(convention.order)) + " " +
           std::string(eulerFrameName(convention.frame));
}

}  // namespace sg::test
