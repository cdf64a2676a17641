// Overlay lines: projection, clipping at the near plane, the grid and the rings' circles.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "overlay_geometry.hpp"
#include "sg/math/angle.hpp"
#include "sg/render/camera.hpp"

namespace sg::viewer {
namespace {

using namespace sg::literals;

const glm::mat4 kViewProjection =
    render::perspective(90_deg, 1.0f, 1.0f, 100.0f) *
    glm::lookAt(glm::vec3(0, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
const glm::vec2 kSize(200.0f, 200.0f);

TEST(OverlayGeometry, ProjectsIntoPixels) {
    const auto s = projectSegment(kViewProjection, {0, 0, -10}, {10, 10, -10}, kSize);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->a.x, 100.0f, 1e-3f);
    EXPECT_NEAR(s->a.y, 100.0f, 1e-3f);
    EXPECT_NEAR(s->b.x, 200.0f, 1e-3f);  // 90 degrees: x = -z is the right edge
    EXPECT_NEAR(s->b.y, 0.0f, 1e-3f);    // y up is the top (pixel rows run down)
}

TEST(OverlayGeometry, BehindTheCameraIsDroppedOrCut) {
    EXPECT_FALSE(projectSegment(kViewProjection, {0, 0, 5}, {1, 0, 5}, kSize));
    // From behind to in front: cut at the near plane (z = -1), where x = 1 lands on the edge.
    const auto s = projectSegment(kViewProjection, {1, 0, 3}, {1, 0, -5}, kSize);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->a.x, 200.0f, 0.05f);
    EXPECT_NEAR(s->b.x, 120.0f, 0.05f);  // x = 1 at z = -5: 1/5 of the half width
}

TEST(OverlayGeometry, Grid) {
    const std::vector<Line3> lines = groundGrid(10.0f, 1.0f);
    EXPECT_EQ(lines.size(), 2u * 21u);
    int major = 0;
    for (const Line3& l : lines) {
        EXPECT_EQ(l.a.y, 0.0f);
        major += l.major ? 1 : 0;
    }
    EXPECT_EQ(major, 6);  // -10, 0, 10 each way
    EXPECT_TRUE(groundGrid(0.0f, 1.0f).empty());
    EXPECT_FLOAT_EQ(gridSpacingFor(20.0f), 1.0f);
    EXPECT_FLOAT_EQ(gridSpacingFor(300.0f), 10.0f);
    EXPECT_FLOAT_EQ(gridSpacingFor(-1.0f), 1.0f);
}

TEST(OverlayGeometry, CircleAroundItsAxis) {
    const glm::vec3 center(1, 2, 3), axis(0, 2, 0);
    const std::vector<glm::vec3> points = circle(center, axis, 0.5f, 16);
    ASSERT_EQ(points.size(), 17u);
    EXPECT_EQ(points.front(), points.back());
    for (const glm::vec3& p : points) {
        EXPECT_NEAR(glm::distance(p, center), 0.5f, 1e-5f);
        EXPECT_NEAR(glm::dot(p - center, glm::normalize(axis)), 0.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace sg::viewer
