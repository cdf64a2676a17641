// The inspector: the selected node's Transform (local and world position, rotation as Euler
// angles in any of the 12 orders and both frames, as a quaternion and as axis/angle, scale), what
// hangs on it, and its behaviours' parameters. Every field edits the node live as it is dragged;
// a typed number applies when it is committed (ui_fields.hpp).
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <imgui.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

#include "edit_checks.hpp"
#include "panels.hpp"
#include "sg/core/error.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/quaternion.hpp"
#include "ui_fields.hpp"

namespace sg::viewer {

namespace {

const ImVec4 kWarning{1.0f, 0.8f, 0.2f, 1.0f};
const ImVec4 kLocked{1.0f, 0.35f, 0.3f, 1.0f};

// Runs an edit, turning a refusal (the engine's: a NaN, a zero quaternion; or edit_checks.hpp's:
// a field of view of 0) into the status message, with nothing changed. An edit that is taken but
// leaves a scene that can no longer be drawn (a scale whose product with a child's overflows its
// world matrix, a zero scale on the camera in use) is taken back with `undo` and refused too, so
// the view never goes blank over one number.
template <typename Apply, typename Undo>
void tryEdit(ViewerSession& session, Apply&& apply, Undo&& undo) {
    try {
        apply();
    } catch (const Error& e) {
        session.fail(e.what());
        return;
    }
    if (const std::optional<std::string> problem = session.drawProblem()) {
        try {
            undo();  // the value it had, which drew
        } catch (const Error&) {
            // Cannot happen: a value the node held is taken back. The message says enough.
        }
        session.fail("Refused, the scene could not be drawn with it: " + *problem);
    }
}

void conventionPicker(EulerConvention& convention) {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    const std::string current(eulerOrderName(convention.order));
    if (ImGui::BeginCombo("order", current.c_str())) {
        for (EulerOrder order : kAllEulerOrders) {
            const std::string name(eulerOrderName(order));
            if (ImGui::Selectable(name.c_str(), order == convention.order))
                convention.order = order;
        }
        ImGui::EndCombo();
    }
    // The frame's buttons go below the order in a narrow panel, rather than off its edge.
    sameLineIfFits(radioButtonWidth("extrinsic"));
    int frame = int(convention.frame);
    ImGui::RadioButton("extrinsic", &frame, int(EulerFrame::Extrinsic));
    sameLineIfFits(radioButtonWidth("intrinsic"));
    ImGui::RadioButton("intrinsic", &frame, int(EulerFrame::Intrinsic));
    convention.frame = EulerFrame(frame);
}

// Rounding leaves -0.0001 where 0 was meant; "-0.00" in a field reads as a sign error.
float tidy(float v) {
    return std::abs(v) < 5e-4f ? 0.0f : v;
}

glm::vec3 tidy(glm::vec3 v) {
    return {tidy(v.x), tidy(v.y), tidy(v.z)};
}

const char* axisName(Axis axis) {
    return axis == Axis::X ? "X" : axis == Axis::Y ? "Y" : "Z";
}

void gimbalWarning(const EulerAngles<float>& euler) {
    const GimbalStatus status = gimbalStatus(euler);
    const auto axes = eulerAxes(euler.convention.order);
    if (status.state == GimbalState::Locked) {
        ImGui::PushStyleColor(ImGuiCol_Text, kLocked);
        ImGui::TextWrapped(
            "GIMBAL LOCK: the middle angle is at its singular value, so the first (%s) and third "
            "(%s) gimbals turn about one axis; only the sum or difference of their angles is "
            "defined, and one degree of freedom is lost.",
            axisName(axes[0]), axisName(axes[2]));
        ImGui::PopStyleColor();
    } else if (status.state == GimbalState::Near) {
        ImGui::PushStyleColor(ImGuiCol_Text, kWarning);
        ImGui::TextWrapped(
            "Near gimbal lock: the middle angle is %.2f deg from it; the first and third angles "
            "change a lot for small turns.",
            status.distanceDegrees);
        ImGui::PopStyleColor();
    }
}

void rotationSection(ViewerSession& session, InspectorState& state, Transform& node) {
    const glm::quat rotation = node.localRotation();
    ImGui::TextUnformatted("Rotation (local, degrees)");
    conventionPicker(state.convention);
    const auto axes = eulerAxes(state.convention.order);
    glm::vec3 degrees =
        tidy(state.euler.displayedDegrees(node.handle(), rotation, state.convention));
    // Short labels: the panel leaves them some 13 characters before they are cut off. Each box
    // names its axis too: beside the (x, y, z) rows, ZXY's (0, 90, 0) read as 90 about Y.
    const std::string label =
        std::string("Euler ") + axisName(axes[0]) + axisName(axes[1]) + axisName(axes[2]);
    const std::array<std::string, 3> boxLabels = eulerBoxLabels(state.convention.order);
    if (dragFloats(label.c_str(), &degrees.x, 3, 0.5f, 0.0f, 0.0f, "%.2f", boxLabels)) {
        tryEdit(
            session,
            [&] {
                node.setLocalRotation(state.euler.edit(node.handle(), degrees, state.convention));
            },
            [&] { node.setLocalRotation(rotation); });
    }
    // For the angles the boxes show next frame: an edit refused above left its typed ones in
    // `degrees` (an infinite one had the warning compute with it).
    const glm::vec3 shown =
        state.euler.displayedDegrees(node.handle(), node.localRotation(), state.convention);
    gimbalWarning(EulerAngles<float>{glm::radians(shown), state.convention});

    glm::quat q = node.localRotation();
    float xyzw[4] = {q.x, q.y, q.z, q.w};
    if (dragFloats("quat xyzw", xyzw, 4, 0.005f, -1.0f, 1.0f, "%.4f")) {
        tryEdit(
            session, [&] { node.setLocalRotation(rotationFromQuaternion(xyzw)); },
            [&] { node.setLocalRotation(q); });
    }

    AxisAngle<float> axisAngle = toAxisAngle(node.localRotation());
    float angleDegrees = glm::degrees(axisAngle.angle);
    bool changed = dragFloats("axis", &axisAngle.axis.x, 3, 0.01f, -1.0f, 1.0f, "%.3f");
    changed |= dragFloats("angle", &angleDegrees, 1, 0.5f, -360.0f, 360.0f, "%.2f");
    if (changed) {
        const glm::quat before = node.localRotation();
        tryEdit(
            session,
            [&] { node.setLocalRotation(rotationFromAxisAngle(axisAngle.axis, angleDegrees)); },
            [&] { node.setLocalRotation(before); });
    }
}

void transformSection(ViewerSession& session, InspectorState& state, Transform& node) {
    const glm::vec3 before = node.localPosition();
    glm::vec3 local = before;
    if (dragFloats("position", &local.x, 3, 0.05f, 0.0f, 0.0f, "%.3f")) {
        tryEdit(
            session, [&] { node.setLocalPosition(local); }, [&] { node.setLocalPosition(before); });
    }
    glm::vec3 world = node.position();
    if (dragFloats("world pos", &world.x, 3, 0.05f, 0.0f, 0.0f, "%.3f")) {
        const glm::vec3 localBefore = node.localPosition();
        tryEdit(
            session, [&] { node.setPosition(world); }, [&] { node.setLocalPosition(localBefore); });
    }
    ImGui::Separator();
    rotationSection(session, state, node);
    ImGui::Separator();
    const glm::vec3 scaleBefore = node.localScale();
    glm::vec3 scale = scaleBefore;
    if (dragFloats("scale", &scale.x, 3, 0.01f, 0.0f, 0.0f, "%.3f")) {
        tryEdit(
            session, [&] { node.setLocalScale(scale); }, [&] { node.setLocalScale(scaleBefore); });
    }
    const glm::vec3 unity = tidy(unityEulerDegrees(node.rotation()));
    const glm::quat w = node.rotation();
    // Wrapped, or a narrow panel would cut the lines off; at spaces, never inside a number.
    char line[160];
    textDisabledCutAtSpaces("world rotation:");
    std::snprintf(line, sizeof line, "  quat xyzw (%.3f, %.3f, %.3f, %.3f)", tidy(w.x), tidy(w.y),
                  tidy(w.z), tidy(w.w));
    textDisabledCutAtSpaces(line);
    std::snprintf(line, sizeof line, "  Unity eulerAngles (%.1f, %.1f, %.1f)", unity.x, unity.y,
                  unity.z);
    textDisabledCutAtSpaces(line);
}

void componentsSection(ViewerSession& session, Transform& node) {
    Scene& scene = session.scene();
    const TransformHandle h = node.handle();
    if (MeshComponent* mesh = scene.meshes().find(h)) {
        if (mesh->asset) {
            ImGui::Text("Mesh: %s (%zu primitives)", mesh->asset->name.c_str(),
                        mesh->asset->primitives.size());
        } else {
            ImGui::Text("Mesh: %s", std::string(builtinMeshName(mesh->mesh)).c_str());
            glm::vec3 colour = mesh->color;
            if (colourEdit3("colour (sRGB)", &colour.x))
                mesh->color = colour;
            ImGui::Checkbox("double-sided", &mesh->doubleSided);
        }
    }
    if (CameraComponent* camera = scene.cameras().find(h)) {
        const float fovBefore = camera->verticalFov;
        float fov = glm::degrees(fovBefore);
        if (dragFloats("fov (deg)", &fov, 1, 0.5f, 1.0f, 179.0f, "%.1f")) {
            tryEdit(
                session, [&] { camera->verticalFov = cameraFovFromDegrees(fov); },
                [&] { camera->verticalFov = fovBefore; });
        }
        if (ImGui::Button("Look through this camera"))
            session.useSceneCamera(node.path());
    }
    if (DirectionalLightComponent* light = scene.lights().find(h)) {
        glm::vec3 colour = light->color;
        if (colourEdit3("light colour", &colour.x))
            light->color = colour;
        const float intensityBefore = light->intensity;
        float intensity = intensityBefore;
        if (dragFloats("intensity", &intensity, 1, 0.01f, 0.0f, 100.0f, "%.2f")) {
            tryEdit(
                session, [&] { light->intensity = checkedLightIntensity(intensity); },
                [&] { light->intensity = intensityBefore; });
        }
    }
}

}  // namespace

void drawInspectorPanel(PanelContext& context, InspectorState& state) {
    placeNextPanel(PanelSlot::Inspector, context);
    if (!ImGui::Begin("Inspector")) {
        ImGui::End();
        return;
    }
    ViewerSession& session = context.session;
    Transform node = session.hasScene() ? session.selected() : Transform();
    if (!node) {
        // Wrapped: one line would be cut off at the panel's edge.
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("Nothing selected: click an object in the view or the hierarchy.");
        ImGui::PopTextWrapPos();
        ImGui::End();
        return;
    }
    const std::string path = node.path();
    ImGui::TextUnformatted(path.c_str());
    wholeTextOnHover(path);  // a deep glTF node's path runs off the panel's edge
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
    if (ImGui::CollapsingHeader("Transform", ImGuiTreeNodeFlags_DefaultOpen))
        transformSection(session, state, node);
    if (ImGui::CollapsingHeader("Components", ImGuiTreeNodeFlags_DefaultOpen))
        componentsSection(session, node);
    if (ImGui::CollapsingHeader("Behaviours", ImGuiTreeNodeFlags_DefaultOpen))
        drawBehaviourParameters(session, node);
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace sg::viewer
