#pragma once
// Strongly typed indices into the Scene's arrays. A MeshId cannot be passed where a NodeId is
// expected, and every id has an explicit invalid state instead of glTF's "-1".

#include <compare>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace penumbra {

template <typename Tag>
struct Id {
    static constexpr uint32_t kInvalid = std::numeric_limits<uint32_t>::max();
    uint32_t value = kInvalid;

    constexpr Id() = default;
    constexpr explicit Id(uint32_t v) : value(v) {}
    constexpr explicit Id(size_t v) : value(static_cast<uint32_t>(v)) {}

    static constexpr Id invalid() { return Id{}; }
    constexpr bool valid() const { return value != kInvalid; }
    constexpr explicit operator bool() const { return valid(); }
    constexpr size_t index() const { return value; }
    constexpr auto operator<=>(const Id&) const = default;
};

using NodeId = Id<struct NodeTag>;
using MeshId = Id<struct MeshTag>;
using MaterialId = Id<struct MaterialTag>;
using TextureId = Id<struct TextureTag>;
using ImageId = Id<struct ImageTag>;
using CameraId = Id<struct CameraTag>;
using LightId = Id<struct LightTag>;
using AnimationId = Id<struct AnimationTag>;
using SkinId = Id<struct SkinTag>;

} // namespace penumbra
