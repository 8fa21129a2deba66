#include "CameraImport.h"

#include "LoadError.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace penumbra {
namespace {

// 179 degrees: what a yfov of pi or more is clamped to.
constexpr double kWidestYfov = std::numbers::pi * 179.0 / 180.0;

} // namespace

std::vector<Camera> importCameras(const tinygltf::Model& model,
                                  std::vector<std::string>& warnings) {
    std::vector<Camera> cameras;
    for (size_t i = 0; i < model.cameras.size(); ++i) {
        const auto& src = model.cameras[i];
        const std::string where = indexed("camera", i);
        Camera cam;
        cam.name = src.name;
        if (src.type == "orthographic") {
            cam.type = Camera::Type::Orthographic;
            cam.xmag = src.orthographic.xmag;
            cam.ymag = src.orthographic.ymag;
            cam.znear = src.orthographic.znear;
            cam.zfar = src.orthographic.zfar;
            if (!(cam.zfar > cam.znear) || cam.znear < 0.0)
                throw LoadError(where + ": orthographic znear " + std::to_string(cam.znear) +
                                " / zfar " + std::to_string(cam.zfar) + " are invalid");
            if (cam.xmag == 0.0 || cam.ymag == 0.0)
                throw LoadError(where + ": xmag and ymag must not be zero");
        } else if (src.type == "perspective") {
            cam.yfov = src.perspective.yfov;
            cam.aspectRatio = src.perspective.aspectRatio;
            cam.znear = src.perspective.znear;
            if (src.perspective.zfar > 0.0)
                cam.zfar = src.perspective.zfar;
            if (!(cam.yfov > 0.0) || !std::isfinite(cam.yfov))
                throw LoadError(where + ": yfov " + std::to_string(cam.yfov) +
                                " is not a positive number");
            if (cam.yfov >= std::numbers::pi) {
                // The schema only asks yfov > 0; the spec says it SHOULD be less than pi and
                // the validator warns (CAMERA_YFOV_GEQUAL_PI). A projection needs
                // tan(yfov / 2) finite and positive, so the view is made as wide as usable.
                std::ostringstream text;
                text << where << ": yfov " << cam.yfov
                     << " is not less than pi; clamped to 179 degrees (" << kWidestYfov << ")";
                warnings.push_back(text.str());
                cam.yfov = kWidestYfov;
            }
            if (!(cam.znear > 0.0) || !(cam.zfar > cam.znear))
                throw LoadError(where + ": znear " + std::to_string(cam.znear) + " / zfar " +
                                std::to_string(cam.zfar) + " are invalid");
        } else {
            throw LoadError(where + ": unknown type '" + src.type + "'");
        }
        cameras.push_back(cam);
    }
    return cameras;
}

} // namespace penumbra
