#include "render/reference/ShadowReference.h"

#include "render/reference/EmbreeScene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace penumbra {

namespace {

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

// What the tracing threads share (read-only while they run): the scene, the camera's rays and
// the lights at their camera-relative positions.
struct ShadowTracer {
    const EmbreeScene& rtc;
    const PrimaryRays& primary;
    const std::vector<PhongLight>& lights;
    const std::vector<glm::vec3>& lightPositions;
    float relativeOffset = 0.0f;

    // Whether nothing blocks light `l` from `hit`; `cosine` is N.L, which side of the surface
    // the shadow ray starts on.
    bool unoccluded(RTCIntersectContext& context, const SurfaceHit& hit, size_t l,
                    const LightRay& toLight, float cosine) const {
        const glm::vec3 point = hit.point, normal = hit.normal;
        const float scale =
            std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z), 1e-4f});
        // Off the surface on the light's side, so the ray cannot hit the triangle it starts on.
        const glm::vec3 start =
            point + (cosine >= 0.0f ? normal : -normal) * (relativeOffset * scale);
        const float tfar = std::isinf(toLight.distance)
                               ? toLight.distance
                               : glm::length(lightPositions[l] - start) * (1.0f - 1e-6f);
        return !rtc.occluded(context, start, toLight.direction, 0.0f, tfar);
    }

    // n x n primary rays through pixel (x, y): per light, how many of the hits it lights
    // (`lit`) and the sum of their N.L where it reaches (`facing`). Returns the hits.
    int tracePixel(RTCIntersectContext& context, int x, int y, int n, std::vector<float>& lit,
                   std::vector<float>& facing, size_t& primaryRays, size_t& shadowRays) const {
        std::fill(lit.begin(), lit.end(), 0.0f);
        std::fill(facing.begin(), facing.end(), 0.0f);
        int hits = 0;
        for (int sy = 0; sy < n; ++sy) {
            for (int sx = 0; sx < n; ++sx) {
                glm::vec3 origin, direction;
                primary.make(x + (sx + 0.5) / n, y + (sy + 0.5) / n, origin, direction);
                const std::optional<SurfaceHit> hit =
                    rtc.intersect(context, origin, direction, primary.tnear, primary.tfar);
                ++primaryRays;
                if (!hit)
                    continue;
                ++hits;
                for (size_t l = 0; l < lights.size(); ++l) {
                    const LightRay toLight = towardsLight(lights[l], lightPositions[l], hit->point);
                    const float cosine = glm::dot(hit->normal, toLight.direction);
                    facing[l] += toLight.reaches ? cosine : 0.0f;
                    ++shadowRays;
                    if (unoccluded(context, *hit, l, toLight, cosine))
                        lit[l] += 1.0f;
                }
            }
        }
        return hits;
    }
};

} // namespace

ShadowReference traceShadowReference(const Scene& scene, const CameraView& camera, int width,
                                     int height, const std::vector<PhongLight>& lights,
                                     const ShadowReferenceOptions& options) {
    if (width < 1 || height < 1 || options.samplesPerAxis < 1)
        throw std::invalid_argument("traceShadowReference(): image " + std::to_string(width) + "x" +
                                    std::to_string(height) + " with " +
                                    std::to_string(options.samplesPerAxis) +
                                    " samples per axis: all must be >= 1");
    const EmbreeScene rtc(scene, camera.position(), "traceShadowReference()");
    const glm::dvec3 cameraPosition = camera.position();
    const PrimaryRays primary(camera, width, height);

    std::vector<glm::vec3> lightPositions;
    for (const PhongLight& light : lights)
        lightPositions.push_back(glm::vec3(glm::dvec3(light.position) - cameraPosition));
    const ShadowTracer tracer{rtc, primary, lights, lightPositions, options.relativeOffset};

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
    runOnEveryCore(work);
    rtc.check("rtcIntersect1/rtcOccluded1");
    out.primaryRays = primaryCount;
    out.shadowRays = shadowCount;
    return out;
}

} // namespace penumbra
