#include "render/reference/EmbreeScene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <thread>

namespace penumbra {

void EmbreeScene::onError(void* user, RTCError code, const char* text) {
    auto* sink = static_cast<ErrorSink*>(user);
    std::lock_guard lock(sink->mutex);
    if (sink->message.empty())
        sink->message = "Embree error " + std::to_string(int(code)) + ": " + (text ? text : "");
}

void EmbreeScene::check(const char* where) const {
    std::lock_guard lock(mSink->mutex);
    if (!mSink->message.empty())
        throw std::runtime_error(mCaller + ": " + where + ": " + mSink->message);
}

EmbreeScene::EmbreeScene(const Scene& scene, const glm::dvec3& cameraPosition, std::string caller)
    : mCaller(std::move(caller)), mSink(std::make_unique<ErrorSink>()) {
    mDevice.reset(rtcNewDevice(nullptr));
    if (!mDevice)
        throw std::runtime_error(mCaller + ": rtcNewDevice failed (error " +
                                 std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(mDevice.get(), onError, mSink.get());
    mScene.reset(rtcNewScene(mDevice.get()));
    check("rtcNewScene");
    rtcSetSceneFlags(mScene.get(), RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(mScene.get(), RTC_BUILD_QUALITY_HIGH);

    for (NodeId id : scene.meshNodes()) {
        const Mesh& mesh = scene.meshes[scene.node(id).mesh.index()];
        const glm::dmat4 toRelative =
            glm::translate(glm::dmat4(1.0), -cameraPosition) * scene.worldMatrix(id);
        for (const Primitive& primitive : mesh.primitives) {
            const size_t triangleCount = primitive.triangleCount();
            if (triangleCount == 0)
                continue;
            RTCGeometry geometry = rtcNewGeometry(mDevice.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
            check("rtcNewGeometry");
            auto* vertices = static_cast<glm::vec3*>(
                rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        sizeof(glm::vec3), primitive.positions.size()));
            auto* triangles = static_cast<glm::uvec3*>(
                rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        sizeof(glm::uvec3), triangleCount));
            check("rtcSetNewGeometryBuffer");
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
            const unsigned geometryId = rtcAttachGeometry(mScene.get(), geometry);
            rtcReleaseGeometry(geometry);
            check("rtcAttachGeometry");
            if (geometryId >= mSets.size())
                mSets.resize(geometryId + 1);
            mSets[geometryId] = {vertices, triangles};
        }
    }
    rtcCommitScene(mScene.get());
    check("rtcCommitScene");
}

std::optional<SurfaceHit> EmbreeScene::intersect(RTCIntersectContext& context,
                                                 const glm::vec3& origin,
                                                 const glm::vec3& direction, float tnear,
                                                 float tfar) const {
    RTCRayHit rayHit{};
    rayHit.ray.org_x = origin.x;
    rayHit.ray.org_y = origin.y;
    rayHit.ray.org_z = origin.z;
    rayHit.ray.dir_x = direction.x;
    rayHit.ray.dir_y = direction.y;
    rayHit.ray.dir_z = direction.z;
    rayHit.ray.tnear = tnear;
    rayHit.ray.tfar = tfar;
    rayHit.ray.mask = ~0u;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(mScene.get(), &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return std::nullopt;
    const TriangleSet& set = mSets[rayHit.hit.geomID];
    const glm::uvec3 tri = set.triangles[rayHit.hit.primID];
    const glm::vec3 a = set.vertices[tri.x], b = set.vertices[tri.y], c = set.vertices[tri.z];
    const float u = rayHit.hit.u, v = rayHit.hit.v;
    SurfaceHit hit;
    hit.point = a * (1.0f - u - v) + b * u + c * v;
    glm::vec3 normal = glm::cross(b - a, c - a);
    const float length = glm::length(normal);
    normal = length > 0.0f ? normal / length : -glm::normalize(direction);
    if (glm::dot(normal, direction) > 0.0f)
        normal = -normal; // the side the ray sees
    hit.normal = normal;
    return hit;
}

bool EmbreeScene::occluded(RTCIntersectContext& context, const glm::vec3& origin,
                           const glm::vec3& direction, float tnear, float tfar) const {
    RTCRay ray{};
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.tnear = tnear;
    ray.tfar = tfar;
    ray.mask = ~0u;
    rtcOccluded1(mScene.get(), &context, &ray);
    return !(ray.tfar >= 0.0f); // Embree sets tfar to -inf when the ray is blocked
}

PrimaryRays::PrimaryRays(const CameraView& camera, int imageWidth, int imageHeight)
    : width(imageWidth), height(imageHeight) {
    cameraRotation = camera.world;
    cameraRotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    Camera parameters = camera.camera;
    parameters.aspectRatio = 0.0; // the image's aspect wins, as in makeFrame
    projection = parameters.projection(double(width) / double(height));
    perspective = camera.camera.type == Camera::Type::Perspective;
    tnear = float(camera.camera.znear);
    tfar = camera.camera.infiniteFar() ? std::numeric_limits<float>::infinity()
                                       : float(camera.camera.zfar);
}

void PrimaryRays::make(double px, double py, glm::vec3& origin, glm::vec3& direction) const {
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

void runOnEveryCore(const std::function<void()>& work) {
    const unsigned threadCount = std::max(1u, std::min(std::thread::hardware_concurrency(), 16u));
    std::vector<std::thread> threads;
    for (unsigned i = 1; i < threadCount; ++i)
        threads.emplace_back(work);
    work();
    for (std::thread& thread : threads)
        thread.join();
}

} // namespace penumbra
