// The inspector's Euler conversions: typed angles survive the lock, the warning's thresholds, and
// the gimbal rings' axes coincide exactly at the lock, in all 12 orders and both frames; the
// boxes' axis labels.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "euler_editor.hpp"
#include "sg/math/quaternion.hpp"
#include "support/expect_error.hpp"

namespace sg::viewer {
namespace {

constexpr EulerConvention kIntrinsicXYZ{EulerOrder::XYZ, EulerFrame::Intrinsic};
const TransformHandle kNode{3, 1};

TEST(EulerEditor, ShowsTheRotationsAnglesWhenNothingWasTyped) {
    const EulerEditor editor;
    const glm::quat q = toQuat(unityEuler(glm::vec3(20.0f, 30.0f, 10.0f)));
    const glm::vec3 shown = editor.displayedDegrees(kNode, q, kUnityEuler);
    // Unity's (x, y, z) = (20, 30, 10) is extrinsic ZXY (10, 20, 30).
    EXPECT_NEAR(shown.x, 10.0f, 1e-3f);
    EXPECT_NEAR(shown.y, 20.0f, 1e-3f);
    EXPECT_NEAR(shown.z, 30.0f, 1e-3f);
}

TEST(EulerEditor, TypedAnglesStayAtTheLock) {
    EulerEditor editor;
    // The lecture's example: read back, intrinsic XYZ (30, 90, 20) is (50, 90, 0).
    const glm::quat set = editor.edit(kNode, {30.0f, 90.0f, 20.0f}, kIntrinsicXYZ);
    const glm::vec3 shown = editor.displayedDegrees(kNode, set, kIntrinsicXYZ);
    EXPECT_EQ(shown, glm::vec3(30.0f, 90.0f, 20.0f));
    // -q is the same rotation, as a node may store it.
    EXPECT_EQ(editor.displayedDegrees(kNode, -set, kIntrinsicXYZ), shown);
    // Another node, another convention, or a rotation changed elsewhere: read afresh.
    EXPECT_NE(editor.displayedDegrees({4, 1}, set, kIntrinsicXYZ), shown);
    const glm::vec3 other = editor.displayedDegrees(kNode, set, kUnityEuler);
    EXPECT_NE(other, shown);
    const glm::quat turned = set * glm::angleAxis(0.1f, glm::vec3(0, 0, 1));
    EXPECT_NE(editor.displayedDegrees(kNode, turned, kIntrinsicXYZ), shown);
}

// An infinite angle (1e39 typed) is refused and not kept: the boxes showed "Z inf" from then on,
// over every turn of the node, since a NaN rotation compared as the same as any.
TEST(EulerEditor, RefusedAnglesAreNotKept) {
    EulerEditor editor;
    const glm::quat set = editor.edit(kNode, {30.0f, 90.0f, 20.0f}, kIntrinsicXYZ);
    EXPECT_TRUE(sg::test::throwsError(
        [&] {
            editor.edit(kNode, {30.0f, 90.0f, std::numeric_limits<float>::infinity()},
                        kIntrinsicXYZ);
        },
        ErrorCode::InvalidArgument,
        "Euler XYZ (30, 90, inf) deg is no rotation; kept the old one"));
    EXPECT_EQ(editor.displayedDegrees(kNode, set, kIntrinsicXYZ), glm::vec3(30.0f, 90.0f, 20.0f));
    const glm::quat turned = glm::angleAxis(0.5f, glm::vec3(1, 0, 0));
    EXPECT_NEAR(editor.displayedDegrees(kNode, turned, kIntrinsicXYZ).x, glm::degrees(0.5f), 1e-3f);
    // Nor is a NaN rotation the one the editor gave.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec3 shown =
        editor.displayedDegrees(kNode, glm::quat(nan, nan, nan, nan), kIntrinsicXYZ);
    EXPECT_NE(shown, glm::vec3(30.0f, 90.0f, 20.0f));
}

TEST(EulerEditor, EditGivesTheConventionsRotation) {
    EulerEditor editor;
    for (EulerOrder order : kAllEulerOrders) {
        for (EulerFrame frame : {EulerFrame::Extrinsic, EulerFrame::Intrinsic}) {
            const EulerConvention convention{order, frame};
            const glm::vec3 degrees(25.0f, 40.0f, -70.0f);
            const glm::quat q = editor.edit(kNode, degrees, convention);
            const glm::quat expected =
                toQuat(EulerAngles<float>{glm::radians(degrees), convention});
            EXPECT_NEAR(sg::angleBetween(q, expected), 0.0f, 1e-5f);
        }
    }
}

// Each box says which axis its angle turns about, in sequence order: ZXY's boxes are not Unity's
// (x, y, z), and a proper order's repeated axis is told apart by its place.
TEST(EulerBoxLabels, NameTheAxesInSequenceOrder) {
    const struct {
        EulerOrder order;
        std::array<std::string, 3> labels;
    } cases[] = {
        {EulerOrder::ZXY, {"Z", "X", "Y"}},   {EulerOrder::XYZ, {"X", "Y", "Z"}},
        {EulerOrder::YZX, {"Y", "Z", "X"}},   {EulerOrder::ZXZ, {"Z1", "X", "Z2"}},
        {EulerOrder::XYX, {"X1", "Y", "X2"}}, {EulerOrder::YZY, {"Y1", "Z", "Y2"}},
    };
    for (const auto& c : cases)
        EXPECT_EQ(eulerBoxLabels(c.order), c.labels) << eulerOrderName(c.order);
}

TEST(GimbalStatus, Thresholds) {
    const auto status = [](float middle) {
        return gimbalStatus(
            EulerAngles<float>{glm::radians(glm::vec3(10.0f, middle, 20.0f)), kIntrinsicXYZ});
    };
    EXPECT_EQ(status(90.0f).state, GimbalState::Locked);
    EXPECT_EQ(status(-90.0f).state, GimbalState::Locked);
    EXPECT_EQ(status(85.0f).state, GimbalState::Near);
    EXPECT_NEAR(status(85.0f).distanceDegrees, 5.0f, 1e-3f);
    EXPECT_EQ(status(45.0f).state, GimbalState::Free);
    // Proper Euler orders lock at 0 and 180.
    const auto proper = [](float middle) {
        return gimbalStatus(EulerAngles<float>{glm::radians(glm::vec3(10.0f, middle, 20.0f)),
                                               {EulerOrder::ZXZ, EulerFrame::Extrinsic}})
            .state;
    };
    EXPECT_EQ(proper(0.0f), GimbalState::Locked);
    EXPECT_EQ(proper(180.0f), GimbalState::Locked);
    EXPECT_EQ(proper(90.0f), GimbalState::Free);
}

// The thresholds hold on both sides of every singular value in every convention, for angles typed
// exactly at them (docs/viewer.md: red within 0.01 degree, yellow within 10): 80 used to show
// no warning while 100 showed one, and 89.99 was yellow while 90.01 was red.
TEST(GimbalStatus, ThresholdsHoldOnBothSidesOfTheLock) {
    const struct {
        float offset;  // degrees from the singular value, either way
        GimbalState state;
    } kCases[] = {{0.0f, GimbalState::Locked}, {0.01f, GimbalState::Locked},
                  {0.011f, GimbalState::Near}, {5.0f, GimbalState::Near},
                  {10.0f, GimbalState::Near},  {10.01f, GimbalState::Free},
                  {30.0f, GimbalState::Free}};
    for (EulerOrder order : kAllEulerOrders) {
        for (EulerFrame frame : {EulerFrame::Extrinsic, EulerFrame::Intrinsic}) {
            const std::vector<float> singular = isProperEuler(order)
                                                    ? std::vector{0.0f, 180.0f, -180.0f, 360.0f}
                                                    : std::vector{90.0f, -90.0f, 270.0f, 450.0f};
            for (const float lock : singular) {
                for (const auto& c : kCases) {
                    for (const float side : {-1.0f, 1.0f}) {
                        const float middle = lock + side * c.offset;
                        const GimbalStatus status = gimbalStatus(
                            {glm::radians(glm::vec3(10.0f, middle, 20.0f)), {order, frame}});
                        EXPECT_EQ(status.state, c.state) << eulerOrderName(order) << " "
                                                         << eulerFrameName(frame) << " " << middle;
                    }
                }
            }
        }
    }
}

TEST(GimbalRings, InnerAxisMeetsOuterAxisAtTheLockInEveryConvention) {
    for (EulerOrder order : kAllEulerOrders) {
        for (EulerFrame frame : {EulerFrame::Extrinsic, EulerFrame::Intrinsic}) {
            const float singular = isProperEuler(order) ? 0.0f : 90.0f;
            const EulerConvention convention{order, frame};
            const GimbalRings locked =
                gimbalRings({glm::radians(glm::vec3(30.0f, singular, 20.0f)), convention});
            // The sine of the angle between the axes: float's radians(90) is 4e-8 off pi / 2, and
            // the rings' axes round a few times more (1 - |dot| <= 1e-5 let 4.5 mrad through).
            EXPECT_LE(glm::length(glm::cross(locked.axes[0], locked.axes[2])), 4e-7f)
                << eulerOrderName(order) << " " << eulerFrameName(frame);
            const GimbalRings free =
                gimbalRings({glm::radians(glm::vec3(30.0f, singular + 40.0f, 20.0f)), convention});
            EXPECT_LT(std::abs(glm::dot(free.axes[0], free.axes[2])), 0.95f);
        }
    }
}

TEST(GimbalRings, TheLecturesExample) {
    // Intrinsic XYZ (30, 90, 0): the turned Z axis lies on the original X axis.
    const GimbalRings rings =
        gimbalRings({glm::radians(glm::vec3(30.0f, 90.0f, 0.0f)), kIntrinsicXYZ});
    EXPECT_EQ(rings.names[0], Axis::X);
    EXPECT_EQ(rings.names[2], Axis::Z);
    EXPECT_NEAR(rings.axes[2].x, 1.0f, 1e-6f);
    // Extrinsic XYZ turns about world Z last, so Z is the outer gimbal.
    const GimbalRings extrinsic =
        gimbalRings({glm::vec3(0.0f), {EulerOrder::XYZ, EulerFrame::Extrinsic}});
    EXPECT_EQ(extrinsic.names[0], Axis::Z);
    EXPECT_EQ(extrinsic.names[2], Axis::X);
}

}  // namespace
}  // namespace sg::viewer
