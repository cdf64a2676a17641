// Test support: the 24 Euler conventions, and a convention's name ("ZXY extrinsic") for traces
// and test names.
#pragma once

#include <string>
#include <vector>

#include "sg/math/euler.hpp"

namespace sg::test {

// The 12 orders extrinsic, then the 12 intrinsic.
inline std::vector<EulerConvention> allConventions() {
    std::vector<EulerConvention> conventions;
    for (EulerFrame frame : {EulerFrame::Extrinsic, EulerFrame::Intrinsic}) {
        for (EulerOrder order : kAllEulerOrders)
            conventions.push_back({order, frame});
    }
    return conventions;
}

inline std::string conventionName(EulerConvention convention) {
    return std::string(eulerOrderName(convention.order)) + " " +
           std::string(eulerFrameName(convention.frame));
}

}  // namespace sg::test
