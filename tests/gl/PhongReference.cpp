#include "PhongReference.h"

#include <algorithm>
#include <cmath>

namespace penumbra::test {

std::optional<SurfaceHit> intersect(const Primitive& p, const glm::dmat4& world,
                                    const glm::dvec3& origin, const glm::dvec3& direction) {
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    double best = 1e300;
    std::optional<SurfaceHit> hit;
    const size_t count = p.elementCount();
    for (size_t t = 0; t + 2 < count; t += 3) {
        uint32_t i[3];
        for (int k = 0; k < 3; ++k)
            i[k] = p.indices.empty() ? uint32_t(t + k) : p.indices[t + size_t(k)];
        const glm::dvec3 a(world * glm::dvec4(glm::dvec3(p.positions[i[0]]), 1.0));
        const glm::dvec3 b(world * glm::dvec4(glm::dvec3(p.positions[i[1]]), 1.0));
        const glm::dvec3 c(world * glm::dvec4(glm::dvec3(p.positions[i[2]]), 1.0));
        // Moeller-Trumbore.
        const glm::dvec3 e1 = b - a, e2 = c - a;
        const glm::dvec3 pv = glm::cross(direction, e2);
        const double det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-14)
            continue;
        const glm::dvec3 tv = origin - a;
        const double u = glm::dot(tv, pv) / det;
        if (u < 0.0 || u > 1.0)
            continue;
        const glm::dvec3 qv = glm::cross(tv, e1);
        const double v = glm::dot(direction, qv) / det;
        if (v < 0.0 || u + v > 1.0)
            continue;
        const double distance = glm::dot(e2, qv) / det;
        if (distance <= 0.0 || distance >= best)
            continue;
        best = distance;
        const glm::dvec3 n = glm::dvec3(p.normals[i[0]]) * (1.0 - u - v) +
                             glm::dvec3(p.normals[i[1]]) * u + glm::dvec3(p.normals[i[2]]) * v;
        hit = SurfaceHit{origin + direction * distance, glm::normalize(normalMatrix * n)};
    }
    return hit;
}

void pixelRay(const glm::dmat4& viewProjection, int width, int height, int x, int y,
              glm::dvec3& origin, glm::dvec3& direction) {
    const glm::dmat4 inverse = glm::inverse(viewProjection);
    const double nx = (x + 0.5) / width * 2.0 - 1.0;
    const double ny = 1.0 - (y + 0.5) / height * 2.0;
    glm::dvec4 nearPoint = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
    glm::dvec4 farPoint = inverse * glm::dvec4(nx, ny, 0.5, 1.0);
    nearPoint /= nearPoint.w;
    farPoint /= farPoint.w;
    origin = glm::dvec3(nearPoint);
    direction = glm::normalize(glm::dvec3(farPoint - nearPoint));
}

glm::dvec3 evaluatePhong(const PhongMaterial& m, const std::vector<PhongLight>& lights,
                         const glm::dvec3& sceneAmbient, const glm::dvec3& position,
                         const glm::dvec3& normal, const glm::dvec3& eye, SpotFalloff falloff) {
    const glm::dvec3 N = glm::normalize(normal);
    const glm::dvec3 V = glm::normalize(eye - position);
    glm::dvec3 color = glm::dvec3(m.emission) + glm::dvec3(m.ambient) * sceneAmbient; // eq. 2.0
    for (const PhongLight& light : lights) {
        glm::dvec3 L;
        double attenuation = 1.0;
        if (light.position.w == 0.0) {
            L = glm::normalize(glm::dvec3(light.position));
        } else {
            const glm::dvec3 toLight = glm::dvec3(light.position) - position;
            const double d = glm::length(toLight);
            L = toLight / d;
            attenuation = distanceAttenuation(light, float(d));
        }
        attenuation *= spotFactor(light, float(glm::dot(-L, light.spotDirection)), falloff);
        const double NdotL = glm::dot(N, L);
        const glm::dvec3 diffuse =
            glm::dvec3(m.diffuse) * glm::dvec3(light.diffuse) * std::max(NdotL, 0.0); // 2.1
        glm::dvec3 specular(0.0);
        if (NdotL > 0.0) {
            const glm::dvec3 R = glm::reflect(-L, N);
            specular = glm::dvec3(m.specular) * glm::dvec3(light.specular) *
                       std::pow(std::max(glm::dot(R, V), 0.0), double(m.shininess)); // 2.2
        }
        color +=
            attenuation * (glm::dvec3(m.ambient) * glm::dvec3(light.ambient) + diffuse + specular);
    }
    return color;
}

int encodeSrgb8(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    const double encoded =
        linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return int(std::lround(encoded * 255.0));
}

} // namespace penumbra::test
