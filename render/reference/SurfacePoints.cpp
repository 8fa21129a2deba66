#include "render/reference/SurfacePoints.h"

#include "render/reference/EmbreeScene.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

namespace penumbra {

SurfacePoints traceSurfacePoints(const Scene& scene, const CameraView& camera, int width,
                                 int height) {
    if (width < 1 || height < 1)
        throw std::invalid_argument("traceSurfacePoints(): image " + std::to_string(width) + "x" +
                                    std::to_string(height) + ": both must be >= 1");
    const EmbreeScene rtc(scene, camera.position(), "traceSurfacePoints()");
    const PrimaryRays primary(camera, width, height);
    SurfacePoints out;
    out.width = width;
    out.height = height;
    out.points.assign(size_t(width) * size_t(height), glm::vec3(0.0f));
    out.hit.assign(out.points.size(), 0);

    std::atomic<int> nextRow{0};
    auto work = [&] {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (int y = nextRow++; y < height; y = nextRow++) {
            for (int x = 0; x < width; ++x) {
                glm::vec3 origin, direction;
                primary.make(x + 0.5, y + 0.5, origin, direction);
                const std::optional<SurfaceHit> hit =
                    rtc.intersect(context, origin, direction, primary.tnear, primary.tfar);
                if (!hit)
                    continue;
                out.points[out.index(x, y)] = hit->point;
                out.hit[out.index(x, y)] = 1;
            }
        }
    };
    runOnEveryCore(work);
    rtc.check("rtcIntersect1");
    return out;
}

} // namespace penumbra
