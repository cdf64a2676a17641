// The inspector's behaviour section: each behaviour on the node with its enabled switch and its
// parameters, as the behaviour lists them (Behaviour::parameters(), sg/behaviours/behaviour.hpp):
// the same names and units as scene files, edited in place while the scene runs (a typed number
// when it is committed, ui_fields.hpp).
#include <string>
#include <variant>

#include <imgui.h>

#include "edit_checks.hpp"
#include "panels.hpp"
#include "sg/core/error.hpp"
#include "ui_fields.hpp"

namespace sg::viewer {

namespace {

void tooltip(std::string_view text) {
    if (!text.empty() && ImGui::IsItemHovered())
        ImGui::SetTooltip("%.*s", int(text.size()), text.data());
}

// False, with the reason in the status bar, for numbers typed that no parameter may hold
// (checkParameterNumbers, edit_checks.hpp).
bool acceptsNumbers(ViewerSession& session, const std::string& label, const float* values,
                    int count) {
    try {
        checkParameterNumbers(label, values, count);
        return true;
    } catch (const Error& e) {
        session.fail(e.what());
        return false;
    }
}

// A reference is shown as its path; typing another path (Enter) retargets it, unless the
// parameter must stay outside `node`'s subtree and that path is below it.
void referenceField(ViewerSession& session, const std::string& label, const Parameter& parameter,
                    NodeReference& reference, const Transform& node) {
    const bool alive = reference.node && reference.node.alive();
    std::string path = alive ? reference.node.path() : std::string();
    if (enteredText(label.c_str(), path)) {
        const Transform target = session.scene().find(path);
        if (!target) {
            session.fail("No node at path '" + path + "'");
        } else if (parameter.outsideSubtree && target != node && target.isChildOf(node)) {
            session.fail(label + " cannot be '" + target.path() + "', below '" + node.path() +
                         "': it would move with it");
        } else {
            reference.node = target;
            session.checkReferenceCycles();
        }
    }
}

// A vec3 or dvec3, edited in ImGui's float boxes. A box the user leaves alone keeps the number it
// had (a dvec3 the double of a scene file: a large angle's digits below a turn, which its float
// loses); an edited one takes the float typed or dragged.
template <typename Vector>
void vectorField(ViewerSession& session, const std::string& label, const Parameter& parameter,
                 Vector& vector) {
    const glm::vec3 shown(vector);
    glm::vec3 edited = shown;
    if (!dragFloats(label.c_str(), &edited.x, 3, parameter.eulerDegrees ? 0.5f : 0.01f, 0.0f, 0.0f,
                    parameter.eulerDegrees ? "%.1f deg" : "%.3f")) {
        return;
    }
    if (!acceptsNumbers(session, label, &edited.x, 3))
        return;
    Vector next = vector;
    for (int i = 0; i < 3; ++i) {
        if (edited[i] != shown[i])
            next[i] = edited[i];
    }
    // A direction dragged or typed to zero has none: keep the last one rather than let the
    // behaviour fail (and pause the scene) on its next step.
    if (parameter.direction && next == Vector(0) && vector != Vector(0))
        session.fail(label + " is a direction and cannot be (0, 0, 0)");
    else
        vector = next;
}

void parameterField(ViewerSession& session, const Parameter& parameter, const Transform& node) {
    const std::string label(parameter.name);
    if (float* const* value = std::get_if<float*>(&parameter.value)) {
        float edited = **value;
        if (dragFloats(label.c_str(), &edited, 1, 0.1f, 0.0f, 0.0f, "%.3f") &&
            acceptsNumbers(session, label, &edited, 1)) {
            **value = edited;
        }
    } else if (bool* const* flag = std::get_if<bool*>(&parameter.value)) {
        ImGui::Checkbox(label.c_str(), *flag);
    } else if (glm::vec3* const* vector = std::get_if<glm::vec3*>(&parameter.value)) {
        vectorField(session, label, parameter, **vector);
    } else if (glm::dvec3* const* wide = std::get_if<glm::dvec3*>(&parameter.value)) {
        vectorField(session, label, parameter, **wide);
    } else if (NodeReference* const* reference = std::get_if<NodeReference*>(&parameter.value)) {
        referenceField(session, label, parameter, **reference, node);
    } else {
        ImGui::TextDisabled("%s: (not editable here)", label.c_str());
    }
    tooltip(parameter.description);
}

}  // namespace

void drawBehaviourParameters(ViewerSession& session, const Transform& node) {
    const std::vector<Behaviour*> behaviours = session.scene().behavioursOf(node);
    if (behaviours.empty()) {
        ImGui::TextDisabled("none");
        return;
    }
    for (std::size_t i = 0; i < behaviours.size(); ++i) {
        Behaviour& behaviour = *behaviours[i];
        ImGui::PushID(int(i));
        const std::string title(behaviour.typeName());
        if (ImGui::Checkbox("##enabled", &behaviour.enabled))
            session.checkReferenceCycles();  // enabled, it may close a cycle of references
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("enabled");
        ImGui::SameLine();
        if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
            // Parameter names run longer than the Transform's labels ("objectToOrbit").
            ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.0f);
            for (const Parameter& parameter : behaviour.parameters())
                parameterField(session, parameter, node);
            ImGui::PopItemWidth();
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

}  // namespace sg::viewer
