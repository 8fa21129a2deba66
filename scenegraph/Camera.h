#pragma once
// glTF cameras. The view matrix is the inverse of the camera node's world matrix; projections
// follow OpenGL's clip convention (right-handed view space looking down -Z, depth in [-1, 1]), or
// reversed-Z with depth in [0, 1].

#include <glm/glm.hpp>

#include <limits>
#include <string>

namespace penumbra {

struct Camera {
    enum class Type { Perspective, Orthographic };

    std::string name;
    Type type = Type::Perspective;
    double yfov = 0.8;        // radians (perspective)
    double aspectRatio = 0.0; // 0: use the viewport's
    double xmag = 1.0;        // half width (orthographic)
    double ymag = 1.0;        // half height (orthographic)
    double znear = 0.01;
    double zfar = std::numeric_limits<double>::infinity(); // glTF: zfar absent means infinite

    bool infiniteFar() const { return zfar == std::numeric_limits<double>::infinity(); }
    // Projection for a viewport of the given width / height.
    glm::dmat4 projection(double viewportAspect) const;
    // The same frustum for reversed-Z with a 0..1 clip depth (glClipControl GL_ZERO_TO_ONE):
    // near -> 1, far -> 0 (infinity -> 0 when zfar is absent), x and y as projection().
    glm::dmat4 reversedZProjection(double viewportAspect) const;
};

} // namespace penumbra
