#pragma once
// The numbers glTF 2.0 takes from OpenGL, named: accessor component types, primitive modes,
// sampler filters and wraps, bufferView targets (glTF 2.0, 5.1.2, 5.24.2, 5.26.1, 5.11.2).
// Written out here rather than taken from a GL header because scenegraph/ knows nothing of
// OpenGL; tests/cpu/GltfConstantsTest.cpp checks each against tinygltf's own definitions.
//
// tinygltf hands them over as plain ints; convert once where a field is read
// (`const auto type = gltf::ComponentType(accessor.componentType);`) and compare named values.
// A value outside the list is still representable, so a switch needs its default case.

#include <cstdint>
#include <string_view>

namespace penumbra::gltf {

// accessor.componentType and sparse.indices.componentType
enum class ComponentType : int {
    Byte = 5120,
    UnsignedByte = 5121,
    Short = 5122,
    UnsignedShort = 5123,
    UnsignedInt = 5125,
    Float = 5126,
};

// One of the six component types glTF 2.0 lists.
constexpr bool isComponentType(int64_t type) {
    return (type >= int64_t(ComponentType::Byte) &&
            type <= int64_t(ComponentType::UnsignedShort)) ||
           type == int64_t(ComponentType::UnsignedInt) || type == int64_t(ComponentType::Float);
}

// accessor.type: one of the seven element types glTF 2.0 lists.
constexpr bool isAccessorType(std::string_view type) {
    return type == "SCALAR" || type == "VEC2" || type == "VEC3" || type == "VEC4" ||
           type == "MAT2" || type == "MAT3" || type == "MAT4";
}

// The component types indices may have (mesh.primitive.indices, sparse.indices).
constexpr bool isIndexType(ComponentType type) {
    return type == ComponentType::UnsignedByte || type == ComponentType::UnsignedShort ||
           type == ComponentType::UnsignedInt;
}

// mesh.primitive.mode (absent: Triangles)
enum class Mode : int {
    Points = 0,
    Lines = 1,
    LineLoop = 2,
    LineStrip = 3,
    Triangles = 4,
    TriangleStrip = 5,
    TriangleFan = 6,
};

// sampler.magFilter (the first two only) and sampler.minFilter
enum class SamplerFilter : int {
    Nearest = 9728,
    Linear = 9729,
    NearestMipmapNearest = 9984,
    LinearMipmapNearest = 9985,
    NearestMipmapLinear = 9986,
    LinearMipmapLinear = 9987,
};

// sampler.wrapS and sampler.wrapT (absent: Repeat)
enum class SamplerWrap : int {
    Repeat = 10497,
    ClampToEdge = 33071,
    MirroredRepeat = 33648,
};

// bufferView.target
enum class BufferTarget : int {
    ArrayBuffer = 34962,
    ElementArrayBuffer = 34963,
};

} // namespace penumbra::gltf
