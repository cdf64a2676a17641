// Private: the glTF validator's structural pass, run on the whole tinygltf::Model before anything
// is read or built: every object index in range, every accessor and bufferView span inside what
// it points into (overflow-checked), byteStride, the node graph (cycles, two parents, scene roots
// that are children), finite numbers in transforms (and in the TRS and world matrices the engine
// makes of them, gltf_node_trs.hpp), cameras, lights and materials, extensions.
//
// What depends on the data bytes (index values, sparse indices, animation times and values,
// images) is checked where the data is first read (gltf_accessor.cpp, gltf_prepare.cpp), which
// still happens before the scene is touched.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "io/gltf_context.hpp"
#include "io/gltf_parse.hpp"

namespace sg::gltf {

// Extensions the importer understands; any other required one is an error (Unsupported), any
// other used one a warning.
inline constexpr std::string_view kSupportedExtensions[] = {
    "KHR_lights_punctual", "KHR_materials_unlit", "KHR_mesh_quantization", "KHR_texture_transform"};

void validateModel(const ParsedGltf& parsed, const Context& context);

// The parts of validateModel() that look at one kind of object each (gltf_validate_objects.cpp).
void validateBuffersAndAccessors(const ParsedGltf& parsed, const Context& context);
void validateMaterials(const tinygltf::Model& model, const Context& context);
void validateCamerasAndLights(const tinygltf::Model& model, const Context& context);

struct PrimitiveAt {
    std::size_t mesh = 0;
    std::size_t primitive = 0;
    bool operator==(const PrimitiveAt&) const = default;
};
using SameGeometry = std::vector<std::vector<PrimitiveAt>>;
// Per mesh and primitive: the first primitive, in file order, with the same geometry (itself
// when there is none before it).
SameGeometry sameGeometryAs(const tinygltf::Model& model);

// gltf_budget.cpp: what decoding the model would allocate, from the accessors' counts, within
// kMaxGltfDecodedBytes; reported at the primitive, animation sampler or skin that goes past it.
void checkDecodingBudget(const tinygltf::Model& model, const Context& context);
// Also there: how many times each accessor is decoded as a primitive's vertex attribute or morph
// target (gltf_vertex_accessors.hpp decodes one used more than once only once), and whether one
// of a primitive's is used more than once: such a primitive keeps only the vertices its indices
// use (gltf_mesh.cpp), so that primitives sharing a vertex buffer do not each hold all of it.
// A primitive whose geometry is another's (the same attribute, index and morph target accessors
// and mode; the material aside) is not decoded or counted again: the meshes share the first
// one's MeshData (sg export writes a shape's vertices once for all its colours).
// `same` is sameGeometryAs(model), which its callers compute for their own use too.
std::vector<int> vertexAccessorUses(const tinygltf::Model& model, const SameGeometry& same);
bool sharesVertexAccessors(const tinygltf::Primitive& primitive, const std::vector<int>& uses);

// Fails unless `index` names one of `size` objects of `kind` ("accessor"); -1 (absent) passes
// when `optional`.
void checkIndex(int index, std::size_t size, const std::string& pointer, std::string_view kind,
                const Context& context, bool optional = true);
// Fails unless every number is finite and there are `size` of them (when not empty or
// `required`).
void checkNumbers(const std::vector<double>& values, std::size_t size, const std::string& pointer,
                  const Context& context, bool required = false);
// Whether checkIndex() / checkNumbers() would fail, without the pointer: checks run for every
// node test first, so that the pointer string is made only for a message.
bool indexFails(int index, std::size_t size, bool optional = true);
bool numbersFail(const std::vector<double>& values, std::size_t size, bool required = false);
// Fails unless `value` is finite and in [low, high].
void checkRange(double value, double low, double high, const std::string& pointer,
                const Context& context);
// Bytes one element of the accessor takes in a bufferView (matrix columns padded to 4 bytes).
std::size_t elementSize(const tinygltf::Accessor& accessor);

// Bytes per component (1, 2, 4) and components per element (1 to 16); 0 for invalid values.
std::size_t componentSize(int componentType);
std::size_t componentCount(int type);
// Columns (= rows) of a MAT2/3/4 type, 0 for any other; and the bytes of one column of it, which
// glTF pads to a multiple of 4.
std::size_t matrixSide(int type);
std::size_t matrixColumnBytes(int componentType, std::size_t side);

// The number of morph targets of a mesh (the same in every primitive, as validated).
std::size_t morphTargetCount(const tinygltf::Mesh& mesh);

// The node's KHR_lights_punctual extension, or null. (Node::extensions is a std::map keyed by
// std::string: find() with a string literal would build that key anew for every node.)
const tinygltf::Value* lightsExtension(const tinygltf::Node& node);

}  // namespace sg::gltf
