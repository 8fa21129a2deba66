#include "CameraImport.h"

#include "LoadError.h"

#include <numbers>

namespace penumbra {

std::vector<Camera> importCameras(const tinygltf::Model& model) {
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
            if (!(cam.yfov > 0.0 && cam.yfov < std::numbers::pi))
                throw LoadError(where + ": yfov " + std::to_string(cam.yfov) +
                                " is outside (0, pi)");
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
