// Private: the values of a glTF document that tinygltf keeps as tinygltf::Value, counted before
// tinygltf sees it (kMaxGltfExtrasValues).
#pragma once

#include <cstddef>

#include "io/gltf_context.hpp"

namespace sg::gltf {

// At most `limit` values (of every kind, arrays and objects included) under the "extras" and
// "extensions" keys of `document`, at any level (the key's own value included): fails with
// "<pointer>: more values in extras and extensions than the limit of <limit> ..." at the first
// value past it, in file order.
void checkExtrasValues(const json::Json& document, std::size_t limit, const Context& context);

}  // namespace sg::gltf
