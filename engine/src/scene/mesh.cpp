#include "sg/scene/mesh.hpp"

#include "sg/core/error.hpp"

namespace sg {

MeshPrimitive::MeshPrimitive(std::shared_ptr<const MeshData> geometry,
                             std::shared_ptr<const Material> material)
    : geometry(std::move(geometry)), material(std::move(material)) {
    // Every consumer reads the geometry; the other constructors cannot leave it null.
    if (this->geometry == nullptr)
        throw Error(ErrorCode::InvalidArgument, "MeshPrimitive::MeshPrimitive(): geometry is null");
}

}  // namespace sg
