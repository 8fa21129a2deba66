#include "Camera.h"

#include <cmath>

namespace penumbra {

glm::dmat4 Camera::projection(double viewportAspect) const {
    const double aspect = aspectRatio > 0.0 ? aspectRatio : viewportAspect;
    glm::dmat4 p(0.0);
    if (type == Type::Perspective) {
        // glTF 2.0, section 3.10.3: infinite and finite perspective projections.
        const double f = 1.0 / std::tan(0.5 * yfov);
        p[0][0] = f / aspect;
        p[1][1] = f;
        p[2][3] = -1.0;
        if (infiniteFar()) {
            p[2][2] = -1.0;
            p[3][2] = -2.0 * znear;
        } else {
            p[2][2] = (zfar + znear) / (znear - zfar);
            p[3][2] = 2.0 * zfar * znear / (znear - zfar);
        }
    } else {
        const double far = infiniteFar() ? 1e9 : zfar; // orthographic cameras need a finite far
        p[0][0] = 1.0 / xmag;
        p[1][1] = 1.0 / ymag;
        p[2][2] = 2.0 / (znear - far);
        p[3][2] = (far + znear) / (znear - far);
        p[3][3] = 1.0;
    }
    return p;
}

glm::dmat4 Camera::reversedZProjection(double viewportAspect) const {
    glm::dmat4 p = projection(viewportAspect);
    // Only the depth row changes: z_clip = a z_view + b (w_clip = -z_view for perspective).
    if (type == Type::Perspective) {
        // depth = (a z + b) / -z: 1 at z = -near, 0 at z = -far (or as z -> -infinity).
        const bool infinite = infiniteFar();
        p[2][2] = infinite ? 0.0 : znear / (zfar - znear);
        p[3][2] = infinite ? znear : zfar * znear / (zfar - znear);
    } else {
        const double far = infiniteFar() ? 1e9 : zfar;
        p[2][2] = 1.0 / (far - znear);
        p[3][2] = far / (far - znear);
    }
    return p;
}

} // namespace penumbra
