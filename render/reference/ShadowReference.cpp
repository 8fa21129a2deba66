#include "render/reference/ShadowReference.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace penumbra {

namespace {

// Embree reports errors through a callback; the first one is kept and thrown after the call.
struct ErrorSink {
    std::mutex mutex; // the tracing threads may report at once
    std::string message;
};

void onEmbreeError(void* user, RTCError code, const char* text) {
    auto* sink = static_cast<ErrorSink*>(user);
    std::lock_guard lock(sink->mutex);
    if (sink->message.empty())
        sink->message = "Embree error " + std::to_string(int(code)) + ": " + (text ? text : "");
}

struct DeviceDeleter {
    void operator()(RTCDeviceTy* device) const { rtcReleaseDevice(device); }
};
struct SceneDeleter {
    void operator()(RTCSceneTy* scene) const { rtcReleaseScene(scene); }
};
using DeviceHandle = std::unique_ptr<RTCDeviceTy, DeviceDeleter>;
using SceneHandle = std::unique_ptr<RTCSceneTy, SceneDeleter>;

// The triangles of one drawn primitive in camera-relative float coordinates; the buffers are
// Embree's own (alive as long as the scene).
struct TriangleSet {
    const glm::vec3* vertices = nullptr;
    const glm::uvec3* triangles = nullptr;
};

void check(const ErrorSink& sink, const char* where) {
    if (!sink.message.empty())
        throw std::runtime_error(std::string("traceShadowReference(): ") + where + ": " +
                                 sink.message);
}

// One geometry per (mesh node, triangle primitive), vertices transformed in double precision
// by the node's world matrix and moved by -cameraPosition before the conversion to float, as
// the renderer's vertex stage sees them.
std::vector<TriangleSet> buildScene(RTCDevice device, RTCScene rtcScene, const Scene& scene,
                                    const glm::dvec3& cameraPosition, ErrorSink& sink) {
    std::vector<TriangleSet> sets;
    for (NodeId id : scene.meshNodes()) {
        const Mesh& mesh = scene.meshes[scene.node(id).mesh.index()];
        const glm::dmat4 toRelative =
            glm::translate(glm::dmat4(1.0), -cameraPosition) * scene.worldMatrix(id);
        for (const Primitive& primitive : mesh.primitives) {
            const size_t triangleCount = primitive.triangleCount();
            if (triangleCount == 0)
                continue;
            RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
            check(sink, "rtcNewGeometry");
            auto* vertices = static_cast<glm::vec3*>(
                rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        sizeof(glm::vec3), primitive.positions.size()));
            auto* triangles = static_cast<glm::uvec3*>(
                rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        sizeof(glm::uvec3), triangleCount));
            check(sink, "rtcSetNewGeometryBuffer");
            for (size_t v = 0; v < primitive.positions.size(); ++v)
                vertices[v] = glm::vec3(toRelative * glm::dvec4(primitive.positions[v], 1.0));
            const uint32_t last = uint32_t(primitive.positions.size() - 1);
            for (size_t t = 0; t < triangleCount; ++t) {
                glm::uvec3 tri =
                    primitive.indices.empty()
                        ? glm::uvec3(3 * t, 3 * t + 1, 3 * t + 2)
                        : glm::uvec3(primitive.indices[3 * t], primitive.indices[3 * t + 1],
                                     primitive.indices[3 * t + 2]);
                // The loader validates indices; clamp anyway so a bad one cannot read outside.
                triangles[t] = glm::min(tri, glm::uvec3(last));
            }
            rtcCommitGeometry(geometry);
            const unsigned geometryId = rtcAttachGeometry(rtcScene, geometry);
            rtcReleaseGeometry(geometry);
            check(sink, "rtcAttachGeometry");
            if (geometryId >= sets.size())
                sets.resize(geometryId + 1);
            sets[geometryId] = {vertices, triangles};
        }
    }
    rtcCommitScene(rtcScene);
    check(sink, "rtcCommitScene");
    return sets;
}

// A primary ray for a point of the image (pixel units, y down), in camera-relative space:
// the inverse of the renderer's projection (makeFrame) applied to the NDC point.
struct PrimaryRays {
    glm::dmat4 cameraRotation; // camera world without its translation (camera-relative)
    glm::dmat4 projection;
    bool perspective = true;
    int width = 0, height = 0;
    float tnear = 0.0f, tfar = 0.0f;

    void make(double px, double py, glm::vec3& origin, glm::vec3& direction) const {
        const double ndcX = px / width * 2.0 - 1.0;
        const double ndcY = 1.0 - py / height * 2.0;
        glm::dvec4 o, d;
        if (perspective) {
            // clip.x = P00 x + P20 z, clip.w = -z: on the plane z = -1, x = (ndc.x + P20) / P00.
            o = glm::dvec4(0.0, 0.0, 0.0, 1.0);
            d = glm::dvec4((ndcX + projection[2][0]) / projection[0][0],
                           (ndcY + projection[2][1]) / projection[1][1], -1.0, 0.0);
        } else {
            o = glm::dvec4((ndcX - projection[3][0]) / projection[0][0],
                           (ndcY - projection[3][1]) / projection[1][1], 0.0, 1.0);
            d = glm::dvec4(0.0, 0.0, -1.0, 0.0);
        }
        origin = glm::vec3(cameraRotation * o);
        direction = glm::vec3(cameraRotation * d);
    }
};

struct LightRay {
    glm::vec3 direction{0.0f}; // unit, towards the light
    float distance = 0.0f;     // to the light (infinity: directional)
    bool reaches = false;      // false outside a spot's cone or beyond the range
};

LightRay towardsLight(const PhongLight& light, const glm::vec3& lightPosition,
                      const glm::vec3& point) {
    LightRay ray;
    if (light.position.w == 0.0) {
        ray.direction = glm::normalize(glm::vec3(light.position));
        ray.distance = std::numeric_limits<float>::infinity();
        ray.reaches = true;
        return ray;
    }
    const glm::vec3 toLight = lightPosition - point;
    ray.distance = glm::length(toLight);
    ray.direction = toLight / std::max(ray.distance, 1e-30f);
    ray.reaches = !(light.range > 0.0f && ray.distance >= light.range);
    if (light.type == LightType::Spot &&
        glm::dot(-ray.direction, glm::vec3(light.spotDirection)) <= light.cosOuterCone)
        ray.reaches = false;
    return ray;
}

PrimaryRays primaryRaysFor(const CameraView& camera, int width, int height) {
    PrimaryRays primary;
    primary.cameraRotation = camera.world;
    primary.cameraRotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    Camera projection = camera.camera;
    projection.aspectRatio = 0.0; // the image's aspect wins, as in Renderer's makeFrame
    primary.projection = projection.projection(double(width) / double(height));
    primary.perspective = camera.camera.type == Camera::Type::Perspective;
    primary.width = width;
    primary.height = height;
    primary.tnear = float(camera.camera.znear);
    primary.tfar = camera.camera.infiniteFar() ? std::numeric_limits<float>::infinity()
                                               : float(camera.camera.zfar);
    return primary;
}

// Where a primary ray meets the scene, with the normal of the side the camera sees.
struct SurfacePoint {
    glm::vec3 point{0.0f}, normal{0.0f};
};

// What the tracing threads share (read-only while they run).
struct Tracer {
    RTCScene scene = nullptr;
    const std::vector<TriangleSet>& sets;
    const PrimaryRays& primary;
    const std::vector<PhongLight>& lights;
    const std::vector<glm::vec3>& lightPositions; // camera-relative
    float relativeOffset = 0.0f;

    bool intersect(RTCIntersectContext& context, const glm::vec3& origin,
                   const glm::vec3& direction, SurfacePoint& surface) const {
        RTCRayHit rayHit{};
        rayHit.ray.org_x = origin.x;
        rayHit.ray.org_y = origin.y;
        rayHit.ray.org_z = origin.z;
        rayHit.ray.dir_x = direction.x;
        rayHit.ray.dir_y = direction.y;
        rayHit.ray.dir_z = direction.z;
        rayHit.ray.tnear = primary.tnear;
        rayHit.ray.tfar = primary.tfar;
        rayHit.ray.mask = ~0u;
        rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rayHit);
        if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID)
            return false;
        // The hit from the triangle's own vertices and barycentrics, more exact than
        // origin + t * direction far from the camera.
        const TriangleSet& set = sets[rayHit.hit.geomID];
        const glm::uvec3 tri = set.triangles[rayHit.hit.primID];
        const glm::vec3 a = set.vertices[tri.x], b = set.vertices[tri.y], c = set.vertices[tri.z];
        const float u = rayHit.hit.u, v = rayHit.hit.v;
        surface.point = a * (1.0f - u - v) + b * u + c * v;
        glm::vec3 normal = glm::cross(b - a, c - a);
        const float length = glm::length(normal);
        normal = length > 0.0f ? normal / length : -glm::normalize(direction);
        if (glm::dot(normal, direction) > 0.0f)
            normal = -normal; // the side the camera sees
        surface.normal = normal;
        return true;
    }

    // Whether nothing blocks light `l` from `surface`; `cosine` is N.L, which side of the
    // surface the shadow ray starts on.
    bool unoccluded(RTCIntersectContext& context, const SurfacePoint& surface, size_t l,
                    const LightRay& toLight, float cosine) const {
        const glm::vec3& point = surface.point;
        const float scale =
            std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z), 1e-4f});
        // Off the surface on the light's side, so the ray cannot hit the triangle it starts on.
        const glm::vec3 start =
            point + (cosine >= 0.0f ? surface.normal : -surface.normal) * (relativeOffset * scale);
        RTCRay ray{};
        ray.org_x = start.x;
        ray.org_y = start.y;
        ray.org_z = start.z;
        ray.dir_x = toLight.direction.x;
        ray.dir_y = toLight.direction.y;
        ray.dir_z = toLight.direction.z;
        ray.tnear = 0.0f;
        ray.tfar = std::isinf(toLight.distance)
                       ? toLight.distance
                       : glm::length(lightPositions[l] - start) * (1.0f - 1e-6f);
        ray.mask = ~0u;
        rtcOccluded1(scene, &context, &ray);
        // Embree sets tfar to -inf when the ray is blocked.
        return ray.tfar >= 0.0f;
    }

    // n x n primary rays through pixel (x, y): per light, how many of the hits it lights
    // (`lit`) and the sum of their N.L (`facing`). Returns the hits.
    int tracePixel(RTCIntersectContext& context, int x, int y, int n, std::vector<float>& lit,
                   std::vector<float>& facing, size_t& primaryRays, size_t& shadowRays) const {
        std::fill(lit.begin(), lit.end(), 0.0f);
        std::fill(facing.begin(), facing.end(), 0.0f);
        int hits = 0;
        for (int sy = 0; sy < n; ++sy) {
            for (int sx = 0; sx < n; ++sx) {
                glm::vec3 origin, direction;
                primary.make(x + (sx + 0.5) / n, y + (sy + 0.5) / n, origin, direction);
                SurfacePoint surface;
                ++primaryRays;
                if (!intersect(context, origin, direction, surface))
                    continue;
                ++hits;
                for (size_t l = 0; l < lights.size(); ++l) {
                    const LightRay toLight =
                        towardsLight(lights[l], lightPositions[l], surface.point);
                    const float cosine = glm::dot(surface.normal, toLight.direction);
                    facing[l] += toLight.reaches ? cosine : 0.0f;
                    ++shadowRays;
                    if (unoccluded(context, surface, l, toLight, cosine))
                        lit[l] += 1.0f;
                }
            }
        }
        return hits;
    }
};

// Runs `work` on up to 16 threads (the calling one included) and waits for them.
template <typename Work>
void runOnThreads(Work& work) {
    const unsigned threadCount = std::max(1u, std::min(std::thread::hardware_concurrency(), 16u));
    std::vector<std::thread> threads;
    for (unsigned i = 1; i < threadCount; ++i)
        threads.emplace_back(std::ref(work));
    work();
    for (std::thread& thread : threads)
        thread.join();
}

} // namespace

ShadowReference traceShadowReference(const Scene& scene, const CameraView& camera, int width,
                                     int height, const std::vector<PhongLight>& lights,
                                     const ShadowReferenceOptions& options) {
    if (width < 1 || height < 1 || options.samplesPerAxis < 1)
        throw std::invalid_argument("traceShadowReference(): image " + std::to_string(width) + "x" +
                                    std::to_string(height) + " with " +
                                    std::to_string(options.samplesPerAxis) +
                                    " samples per axis: all must be >= 1");
    ErrorSink sink;
    DeviceHandle device(rtcNewDevice(nullptr));
    if (!device)
        throw std::runtime_error("traceShadowReference(): rtcNewDevice failed (error " +
                                 std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(device.get(), onEmbreeError, &sink);
    SceneHandle rtcScene(rtcNewScene(device.get()));
    check(sink, "rtcNewScene");
    rtcSetSceneFlags(rtcScene.get(), RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(rtcScene.get(), RTC_BUILD_QUALITY_HIGH);
    const glm::dvec3 cameraPosition = camera.position();
    const std::vector<TriangleSet> sets =
        buildScene(device.get(), rtcScene.get(), scene, cameraPosition, sink);
    const PrimaryRays primary = primaryRaysFor(camera, width, height);
    std::vector<glm::vec3> lightPositions;
    for (const PhongLight& light : lights)
        lightPositions.push_back(glm::vec3(glm::dvec3(light.position) - cameraPosition));
    const Tracer tracer{rtcScene.get(), sets,           primary,
                        lights,         lightPositions, options.relativeOffset};

    ShadowReference out;
    out.width = width;
    out.height = height;
    out.lightCount = lights.size();
    out.visibility.assign(lights.size() * size_t(width) * size_t(height), -1.0f);
    out.nDotL.assign(out.visibility.size(), -2.0f);

    std::atomic<int> nextRow{0};
    std::atomic<size_t> primaryCount{0}, shadowCount{0};
    auto work = [&] {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        std::vector<float> lit(lights.size()), facing(lights.size());
        size_t primaryRays = 0, shadowRays = 0;
        for (int y = nextRow++; y < height; y = nextRow++) {
            for (int x = 0; x < width; ++x) {
                const int hits = tracer.tracePixel(context, x, y, options.samplesPerAxis, lit,
                                                   facing, primaryRays, shadowRays);
                if (hits == 0)
                    continue;
                for (size_t l = 0; l < lights.size(); ++l) {
                    out.visibility[out.index(l, x, y)] = lit[l] / float(hits);
                    out.nDotL[out.index(l, x, y)] = facing[l] / float(hits);
                }
            }
        }
        primaryCount += primaryRays;
        shadowCount += shadowRays;
    };
    runOnThreads(work);
    check(sink, "rtcIntersect1/rtcOccluded1");
    out.primaryRays = primaryCount;
    out.shadowRays = shadowCount;
    return out;
}

} // namespace penumbra
