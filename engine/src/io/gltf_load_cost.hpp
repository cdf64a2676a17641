// Private: what loading a glTF document is estimated to take, value by value, charged while our
// JSON reader parses the text and before tinygltf sees it (kMaxGltfJsonLoadBytes).
#pragma once

#include "io/json_reader.hpp"

namespace sg::gltf {

// DocumentLimits::cost for glTF: the measured worst-case cost of a value of its kind where it
// is (docs/gltf.md): an array's element or an object's member; a scalar, a string (and its
// length) or a container; in extras and extensions (which tinygltf also keeps as
// tinygltf::Value) or not; and an object that tinygltf makes a struct of (an element of
// "nodes", "materials", a mesh's "primitives" and the like) costs that struct too.
json::ValueCost gltfLoadCost(const json::ValueSite& site);

}  // namespace sg::gltf
