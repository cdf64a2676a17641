#include "render_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/common.hpp>

#include "sg/io/image.hpp"

namespace sg::viewer {

namespace {

std::string sizeText(glm::ivec2 size) {
    return std::to_string(size.x) + "x" + std::to_string(size.y);
}

bool fits(glm::ivec2 size, int maxSide) {
    return size.x <= maxSide && size.y <= maxSide &&
           std::size_t(size.x) * std::size_t(size.y) <= kMaxImagePixels;
}

}  // namespace

glm::ivec2 drawableSize(glm::ivec2 wanted, int maxSide) {
    wanted = glm::max(wanted, glm::ivec2(1));
    maxSide = maxSide < 1 ? kMaxImageDimension : std::min(maxSide, kMaxImageDimension);
    if (fits(wanted, maxSide))
        return wanted;
    const double w = double(wanted.x), h = double(wanted.y);
    const double scale = std::min(
        {double(maxSide) / w, double(maxSide) / h, std::sqrt(double(kMaxImagePixels) / (w * h))});
    glm::ivec2 size(std::max(1, int(std::floor(w * scale))),
                    std::max(1, int(std::floor(h * scale))));
    // The square root may round up by a pixel's worth: take the longer side in until it fits.
    while (!fits(size, maxSide)) {
        if (size.x >= size.y)
            --size.x;
        else
            --size.y;
    }
    return size;
}

std::string scaledViewNote(glm::ivec2 wanted, glm::ivec2 drawn) {
    return "The view is " + sizeText(wanted) + " pixels, more than can be drawn: drawn at " +
           sizeText(drawn) + " and shown scaled";
}

}  // namespace sg::viewer
