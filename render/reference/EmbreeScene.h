#pragma once
// The scene's triangles in an Intel Embree 3 BVH, in the renderer's camera-relative float
// coordinates, and the renderer's primary rays: what the GL-free references trace against
// (ShadowReference.h, SurfacePoints.h). Internal to render/reference: its .cpp files only.

#include "render/core/CameraView.h"
#include "scenegraph/Scene.h"

#include <embree3/rtcore.h>

#include <functional>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

// A ray's nearest hit: the point from the triangle's own vertices and barycentrics (more exact
// than origin + t * direction far from the camera) and the unit geometric normal turned
// towards the side the ray came from.
struct SurfaceHit {
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f};
};

class EmbreeScene {
public:
    // Every mesh node of the active scene at its current world matrix, one geometry per
    // triangle primitive; vertices transformed in double precision and moved by
    // -cameraPosition before the conversion to float, as the renderer's vertex stage sees
    // them. Errors throw std::runtime_error starting with `caller` and naming the call.
    EmbreeScene(const Scene& scene, const glm::dvec3& cameraPosition, std::string caller);
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // The nearest hit in [tnear, tfar], both faces; `context` is the calling thread's.
    std::optional<SurfaceHit> intersect(RTCIntersectContext& context, const glm::vec3& origin,
                                        const glm::vec3& direction, float tnear, float tfar) const;
    // Whether anything lies on the ray in [tnear, tfar].
    bool occluded(RTCIntersectContext& context, const glm::vec3& origin, const glm::vec3& direction,
                  float tnear, float tfar) const;
    // Throws the first error Embree reported (tracing threads report through a callback).
    void check(const char* where) const;

private:
    struct DeviceDeleter {
        void operator()(RTCDeviceTy* device) const { rtcReleaseDevice(device); }
    };
    struct SceneDeleter {
        void operator()(RTCSceneTy* scene) const { rtcReleaseScene(scene); }
    };
    // The triangles of one geometry; the buffers are Embree's own (alive with the scene).
    struct TriangleSet {
        const glm::vec3* vertices = nullptr;
        const glm::uvec3* triangles = nullptr;
    };
    struct ErrorSink {
        std::mutex mutex; // the tracing threads may report at once
        std::string message;
    };
    static void onError(void* user, RTCError code, const char* text);

    std::string mCaller;
    std::unique_ptr<ErrorSink> mSink; // its address is the callback's, so it never moves
    std::unique_ptr<RTCDeviceTy, DeviceDeleter> mDevice;
    std::unique_ptr<RTCSceneTy, SceneDeleter> mScene;
    std::vector<TriangleSet> mSets; // by geometry id
};

// A primary ray for a point of the image (pixel units, y down), in camera-relative space: the
// inverse of the renderer's projection (makeFrame: the image's aspect wins over the camera's
// aspectRatio) applied to the NDC point.
struct PrimaryRays {
    glm::dmat4 cameraRotation; // camera world without its translation (camera-relative)
    glm::dmat4 projection;
    bool perspective = true;
    int width = 0, height = 0;
    float tnear = 0.0f, tfar = 0.0f; // the camera's near and far planes

    PrimaryRays(const CameraView& camera, int width, int height);
    void make(double px, double py, glm::vec3& origin, glm::vec3& direction) const;
};

// Runs `work` on every core (at most 16): the calling thread plus the others, joined before
// it returns. `work` takes its rows from a shared counter, so each call does a share.
void runOnEveryCore(const std::function<void()>& work);

} // namespace penumbra
