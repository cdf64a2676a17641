// Private: the translation-rotation-scale a glTF node becomes, shared by the scene builder, which
// sets it on the node's Transforms, and the validator, which checks beforehand that those values
// and the world matrices they make are finite in float: a matrix with shear whose decomposition
// overflows, or translations of 3e38 on a parent and its child, are finite numbers in the file
// that only overflow once the engine has taken them apart or multiplied them, and would
// otherwise fail in a Transform setter or in `sg dump` without naming the node's pointer.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "io/gltf_context.hpp"
#include "scene/affine.hpp"
#include "sg/math/trs.hpp"

namespace sg::gltf {

struct NodeTrs {
    enum class Form : std::uint8_t {
        Trs,         // translation, rotation and scale, or a matrix that decomposes into them
        KeptMatrix,  // a matrix that is not a TRS, kept as a parent (outer) and the node (inner)
        Closest,     // a matrix that cannot be kept that way: the closest TRS instead
    };
    Form form = Form::Trs;
    TRS<float> outer;  // the node's own TRS, or its "<name> (matrix)" parent's (KeptMatrix)
    glm::quat inner = quatXYZW(0.0f, 0.0f, 0.0f, 1.0f);  // KeptMatrix: the node's own rotation
    TrsStatus status = TrsStatus::Ok;  // why a matrix is not a TRS (KeptMatrix, Closest)
};

// Whether an animation channel targets each node (glTF forbids a matrix there, so a matrix that
// is not a TRS becomes the closest TRS on such a node: the animated TRS must be its own).
std::vector<char> animatedNodes(const tinygltf::Model& model);

// Node `index` of a validated model (its numbers finite as floats, its rotation not zero).
NodeTrs nodeTrs(const tinygltf::Model& model, std::size_t index, bool animated);

// What keeps a rotation's four components (x, y, z, w) from being normalized, as the import
// normalizes a rotation that is not of unit length: "" when its length is above 1e-6, else "is a
// zero quaternion" or "has length 1e-07, too short to normalize (...)". `floats`: the components
// are a float accessor's, and the length is shown as a float.
std::string shortRotationProblem(std::span<const double, 4> q, bool floats);

// Fails at "/nodes/<index>/matrix" when the TRS a node's matrix becomes is not finite in float
// (a matrix with shear whose singular values overflow, say).
void checkNodeTrs(const tinygltf::Model& model, std::size_t index, bool animated,
                  const Context& context);

// A node's world matrix as the engine makes it from the node's TRS (its rotation normalized as
// Transform::setLocalRotation() does), and the first non-finite part of one, as "translation
// (inf, 0, 0)" ("" for none). The exporter checks what it writes with these too.
affine::Affine worldOf(const affine::Affine& parentWorld, const TRS<float>& local);
std::string worldProblem(const affine::Affine& world);

// Every node's world matrix, computed as the engine computes it (float, parent * local, each
// local T * R * S; a file's scene roots under an identity), finite: each node whose world matrix
// overflows while its parent's does not is reported at "/nodes/<i>" (collecting: one error per
// such node; its subtree, which overflows too, is not). `parent` is the validated graph's (-1
// for a root; nodes on a cycle are never reached), `nodeOk` whether each node passed its own
// checks (a failed one and its subtree are skipped: their numbers are not to be trusted),
// `animated` animatedNodes(). Iterative: chains of any depth.
void checkWorldMatrices(const tinygltf::Model& model, const std::vector<int>& parent,
                        const std::vector<char>& nodeOk, const std::vector<char>& animated,
                        const Context& context);

}  // namespace sg::gltf
