// Writes Penumbra's bundled demo scene (assets/demo/): a textured ground, a tilted torus that
// shadows itself, a box that slides and turns, a sun and a spot light, and a camera that moves
// along an arc. The output is deterministic so that the committed copy can be checked against
// a fresh run (CTest: demo_scene_is_generated).

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace {

using Json = nlohmann::ordered_json;

constexpr double kPi = std::numbers::pi;
constexpr const char* kGltfName = "demo.gltf";
constexpr const char* kBinName = "demo.bin";
constexpr const char* kTextureName = "checker.png";

// glTF enums.
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497;

// ---------------------------------------------------------------------------------------------
// Small vector maths (double precision; only the written values are rounded to float).

struct Vec3 {
    double x = 0.0, y = 0.0, z = 0.0;
};

Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 operator*(Vec3 a, double s) {
    return {a.x * s, a.y * s, a.z * s};
}
double dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalize(Vec3 v) {
    return v * (1.0 / std::sqrt(dot(v, v)));
}
double radians(double degrees) {
    return degrees * kPi / 180.0;
}

// Unit quaternion, stored x, y, z, w as glTF wants.
struct Quat {
    double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

Quat axisAngle(Vec3 axis, double angle) {
    const Vec3 a = normalize(axis) * std::sin(angle / 2.0);
    return {a.x, a.y, a.z, std::cos(angle / 2.0)};
}

// Rotation whose columns are the given orthonormal axes (Shepperd's method).
Quat fromBasis(Vec3 xAxis, Vec3 yAxis, Vec3 zAxis) {
    const double m00 = xAxis.x, m11 = yAxis.y, m22 = zAxis.z;
    const double trace = m00 + m11 + m22;
    Quat q;
    if (trace > 0.0) {
        const double s = std::sqrt(trace + 1.0) * 2.0;
        q = {(yAxis.z - zAxis.y) / s, (zAxis.x - xAxis.z) / s, (xAxis.y - yAxis.x) / s, s / 4.0};
    } else if (m00 > m11 && m00 > m22) {
        const double s = std::sqrt(1.0 + m00 - m11 - m22) * 2.0;
        q = {s / 4.0, (yAxis.x + xAxis.y) / s, (zAxis.x + xAxis.z) / s, (yAxis.z - zAxis.y) / s};
    } else if (m11 > m22) {
        const double s = std::sqrt(1.0 + m11 - m00 - m22) * 2.0;
        q = {(yAxis.x + xAxis.y) / s, s / 4.0, (zAxis.y + yAxis.z) / s, (zAxis.x - xAxis.z) / s};
    } else {
        const double s = std::sqrt(1.0 + m22 - m00 - m11) * 2.0;
        q = {(zAxis.x + xAxis.z) / s, (zAxis.y + yAxis.z) / s, s / 4.0, (xAxis.y - yAxis.x) / s};
    }
    // One sign for every key so that neighbouring keys never take the long way round.
    if (q.w < 0.0) {
        q = {-q.x, -q.y, -q.z, -q.w};
    }
    return q;
}

// Rotation that points local -Z (where glTF cameras and lights look) along `direction`.
Quat lookAlong(Vec3 direction) {
    const Vec3 zAxis = normalize(direction) * -1.0;
    const Vec3 xAxis = normalize(cross({0.0, 1.0, 0.0}, zAxis));
    const Vec3 yAxis = cross(zAxis, xAxis);
    return fromBasis(xAxis, yAxis, zAxis);
}

// ---------------------------------------------------------------------------------------------
// Deterministic numbers: round generated data to a fixed grid before it becomes float, and
// print floats in JSON by their shortest decimal form (1.3, not 1.2999999523162842).

float roundedFloat(double value) {
    constexpr double kGrid = 1e6;
    const double rounded = std::round(value * kGrid) / kGrid;
    return static_cast<float>(rounded == 0.0 ? 0.0 : rounded); // no "-0"
}

double jsonNumber(float value) {
    std::array<char, 32> text{};
    const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
    return std::strtod(std::string(text.data(), result.ptr).c_str(), nullptr);
}

Json jsonArray(std::initializer_list<double> values) {
    Json array = Json::array();
    for (double value : values) {
        array.push_back(jsonNumber(roundedFloat(value)));
    }
    return array;
}

Json jsonVec3(Vec3 v) {
    return jsonArray({v.x, v.y, v.z});
}
Json jsonQuat(Quat q) {
    return jsonArray({q.x, q.y, q.z, q.w});
}

// ---------------------------------------------------------------------------------------------
// Meshes

struct MeshData {
    std::vector<float> positions; // xyz
    std::vector<float> normals;   // xyz
    std::vector<float> texcoords; // uv
    std::vector<std::uint16_t> indices;

    std::size_t vertexCount() const { return positions.size() / 3; }

    void addVertex(Vec3 position, Vec3 normal, double u, double v) {
        for (double value : {position.x, position.y, position.z}) {
            positions.push_back(roundedFloat(value));
        }
        for (double value : {normal.x, normal.y, normal.z}) {
            normals.push_back(roundedFloat(value));
        }
        texcoords.push_back(roundedFloat(u));
        texcoords.push_back(roundedFloat(v));
    }

    // Two counter-clockwise triangles for the quad a-b-c-d (counter-clockwise seen from the
    // front).
    void addQuad(std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
        for (std::size_t index : {a, b, c, a, c, d}) {
            indices.push_back(static_cast<std::uint16_t>(index));
        }
    }
};

// A y-up square grid centred on the origin; one cell per unit and one texture repeat every
// `unitsPerTextureRepeat` units.
MeshData makeGround(double size, int cells, double unitsPerTextureRepeat) {
    MeshData mesh;
    const int columns = cells + 1;
    for (int row = 0; row <= cells; ++row) {
        for (int column = 0; column <= cells; ++column) {
            const double x = -size / 2.0 + size * column / cells;
            const double z = size / 2.0 - size * row / cells;
            mesh.addVertex({x, 0.0, z}, {0.0, 1.0, 0.0}, (x + size / 2.0) / unitsPerTextureRepeat,
                           (z + size / 2.0) / unitsPerTextureRepeat);
        }
    }
    for (int row = 0; row < cells; ++row) {
        for (int column = 0; column < cells; ++column) {
            const std::size_t nearLeft = row * columns + column;
            const std::size_t farLeft = (row + 1) * columns + column;
            // Counter-clockwise seen from above: near-left, near-right, far-right, far-left.
            mesh.addQuad(nearLeft, nearLeft + 1, farLeft + 1, farLeft);
        }
    }
    return mesh;
}

// A torus around its local Y axis; seam vertices are doubled so the texture coordinates wrap.
MeshData makeTorus(double majorRadius, double minorRadius, int majorSegments, int minorSegments) {
    MeshData mesh;
    for (int ring = 0; ring <= majorSegments; ++ring) {
        const double around = 2.0 * kPi * ring / majorSegments;
        const Vec3 radial{std::cos(around), 0.0, -std::sin(around)};
        for (int side = 0; side <= minorSegments; ++side) {
            const double tube = 2.0 * kPi * side / minorSegments;
            const Vec3 normal = radial * std::cos(tube) + Vec3{0.0, std::sin(tube), 0.0};
            const Vec3 position = radial * majorRadius + normal * minorRadius;
            mesh.addVertex(position, normal, static_cast<double>(ring) / majorSegments,
                           static_cast<double>(side) / minorSegments);
        }
    }
    const int stride = minorSegments + 1;
    for (int ring = 0; ring < majorSegments; ++ring) {
        for (int side = 0; side < minorSegments; ++side) {
            const std::size_t current = ring * stride + side;
            const std::size_t next = (ring + 1) * stride + side;
            mesh.addQuad(current, next, next + 1, current + 1);
        }
    }
    return mesh;
}

// An axis-aligned box centred on the origin: 4 vertices per face so every face has its normal.
MeshData makeBox(double halfExtent) {
    MeshData mesh;
    struct Face {
        Vec3 normal, right, up;
    };
    const std::array<Face, 6> faces{{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    for (const Face& face : faces) {
        const std::size_t first = mesh.vertexCount();
        const Vec3 centre = face.normal * halfExtent;
        const Vec3 right = face.right * halfExtent;
        const Vec3 up = face.up * halfExtent;
        mesh.addVertex(centre - right - up, face.normal, 0.0, 1.0);
        mesh.addVertex(centre + right - up, face.normal, 1.0, 1.0);
        mesh.addVertex(centre + right + up, face.normal, 1.0, 0.0);
        mesh.addVertex(centre - right + up, face.normal, 0.0, 0.0);
        mesh.addQuad(first, first + 1, first + 2, first + 3);
    }
    return mesh;
}

// ---------------------------------------------------------------------------------------------
// Binary buffer and the glTF arrays that describe it

class GltfBuilder {
public:
    Json& document() { return document_; }
    const std::vector<std::uint8_t>& binary() const { return binary_; }

    // Appends raw data as a new bufferView (4-byte aligned, as float accessors need).
    int addBufferView(const void* data, std::size_t byteCount, int target) {
        binary_.resize((binary_.size() + 3) / 4 * 4, 0);
        Json view{{"buffer", 0}, {"byteOffset", binary_.size()}, {"byteLength", byteCount}};
        if (target != 0) {
            view["target"] = target;
        }
        const auto* bytes = static_cast<const std::uint8_t*>(data);
        binary_.insert(binary_.end(), bytes, bytes + byteCount);
        return append("bufferViews", std::move(view));
    }

    // A float accessor over `values` grouped by `components`; min/max are computed from the
    // floats themselves when `withBounds` is set (POSITION and animation inputs need them).
    int addFloatAccessor(const std::vector<float>& values, int components, bool withBounds,
                         int target = 0) {
        static const std::array<const char*, 5> kTypes{"", "SCALAR", "VEC2", "VEC3", "VEC4"};
        const std::size_t count = values.size() / components;
        const int view = addBufferView(values.data(), values.size() * sizeof(float), target);
        Json accessor{{"bufferView", view},
                      {"componentType", kFloat},
                      {"count", count},
                      {"type", kTypes.at(components)}};
        if (withBounds) {
            std::vector<float> lowest(components, std::numeric_limits<float>::max());
            std::vector<float> highest(components, std::numeric_limits<float>::lowest());
            for (std::size_t i = 0; i < values.size(); ++i) {
                lowest[i % components] = std::min(lowest[i % components], values[i]);
                highest[i % components] = std::max(highest[i % components], values[i]);
            }
            accessor["min"] = Json::array();
            accessor["max"] = Json::array();
            for (int c = 0; c < components; ++c) {
                accessor["min"].push_back(jsonNumber(lowest[c]));
                accessor["max"].push_back(jsonNumber(highest[c]));
            }
        }
        return append("accessors", std::move(accessor));
    }

    int addIndexAccessor(const std::vector<std::uint16_t>& indices) {
        const int view = addBufferView(indices.data(), indices.size() * sizeof(std::uint16_t),
                                       kElementArrayBuffer);
        return append("accessors", Json{{"bufferView", view},
                                        {"componentType", kUnsignedShort},
                                        {"count", indices.size()},
                                        {"type", "SCALAR"}});
    }

    int addMesh(const std::string& name, const MeshData& mesh, int material) {
        const int position = addFloatAccessor(mesh.positions, 3, true, kArrayBuffer);
        const int normal = addFloatAccessor(mesh.normals, 3, false, kArrayBuffer);
        const int texcoord = addFloatAccessor(mesh.texcoords, 2, false, kArrayBuffer);
        const int indices = addIndexAccessor(mesh.indices);
        Json primitive{
            {"attributes", {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", texcoord}}},
            {"indices", indices},
            {"material", material},
            {"mode", 4}};
        return append("meshes", Json{{"name", name}, {"primitives", Json::array({primitive})}});
    }

    int append(const char* arrayName, Json value) {
        Json& array = document_[arrayName];
        if (array.is_null()) {
            array = Json::array();
        }
        array.push_back(std::move(value));
        return static_cast<int>(array.size()) - 1;
    }

private:
    Json document_;
    std::vector<std::uint8_t> binary_;
};

// ---------------------------------------------------------------------------------------------
// Scene layout. The sun comes from the front left at 50 degrees elevation; the torus plane
// slopes down along the sun's heading at 60 degrees, 10 degrees off the light direction, so the
// upper arc's shadow lands on the inner face of the lower arc.

constexpr double kSunElevationDegrees = 50.0;
constexpr double kTorusTiltDegrees = 60.0;
const Vec3 kSunHeading = normalize({0.5, 0.0, -std::sqrt(3.0) / 2.0}); // horizontal travel
const Vec3 kTorusCentre{0.5, 1.5, -0.5};
const Vec3 kBoxPathCentre{-2.8, 0.5, 1.0};
constexpr double kBoxSlideAmplitude = 0.8; // units along X
constexpr double kBoxTurnAmplitude = 40.0; // degrees about Y
const Vec3 kSpotPosition{-5.5, 4.5, 3.5};
const Vec3 kCameraTarget{-1.0, 1.0, 0.0};
constexpr double kCameraOrbitRadius = 9.5;
constexpr double kCameraHeight = 3.8;
constexpr double kCameraSwingDegrees = 20.0; // each side of the +Z axis
constexpr double kAnimationSeconds = 4.0;
constexpr int kAnimationKeys = 9; // every half second, last key equal to the first

Vec3 sunDirection() {
    const double elevation = radians(kSunElevationDegrees);
    return normalize(kSunHeading * std::cos(elevation) + Vec3{0.0, -std::sin(elevation), 0.0});
}

// Tips the torus axis (local Y) towards the sun's heading by the tilt angle.
Quat torusRotation() {
    return axisAngle(cross({0.0, 1.0, 0.0}, kSunHeading), radians(kTorusTiltDegrees));
}

// Sine of the key's phase around the loop; exactly 0 at the first and last key so it closes.
double loopSine(int key) {
    const double phase = std::sin(2.0 * kPi * key / (kAnimationKeys - 1));
    return key == kAnimationKeys - 1 ? 0.0 : phase;
}

Vec3 boxPosition(int key) {
    return kBoxPathCentre + Vec3{kBoxSlideAmplitude * loopSine(key), 0.0, 0.0};
}

Quat boxRotation(int key) {
    return axisAngle({0.0, 1.0, 0.0}, radians(kBoxTurnAmplitude * loopSine(key)));
}

Vec3 cameraPosition(int key) {
    const double azimuth = radians(kCameraSwingDegrees * loopSine(key));
    return kCameraTarget + Vec3{kCameraOrbitRadius * std::sin(azimuth),
                                kCameraHeight - kCameraTarget.y,
                                kCameraOrbitRadius * std::cos(azimuth)};
}

Quat cameraRotation(int key) {
    return lookAlong(kCameraTarget - cameraPosition(key));
}

// ---------------------------------------------------------------------------------------------
// Document sections

void addMaterials(GltfBuilder& builder) {
    builder.append("samplers", Json{{"name", "GroundCheckerSampler"},
                                    {"magFilter", kLinear},
                                    {"minFilter", kLinearMipmapLinear},
                                    {"wrapS", kRepeat},
                                    {"wrapT", kRepeat}});
    builder.append("images", Json{{"name", "GroundCheckerImage"}, {"uri", kTextureName}});
    builder.append("textures",
                   Json{{"name", "GroundCheckerTexture"}, {"sampler", 0}, {"source", 0}});

    auto material = [](const char* name, Json baseColor, double roughness, double metallic) {
        Json pbr{{"baseColorFactor", std::move(baseColor)},
                 {"metallicFactor", jsonNumber(static_cast<float>(metallic))},
                 {"roughnessFactor", jsonNumber(static_cast<float>(roughness))}};
        return Json{{"name", name}, {"pbrMetallicRoughness", std::move(pbr)}};
    };
    Json ground = material("GroundChecker", jsonArray({1.0, 1.0, 1.0, 1.0}), 0.9, 0.0);
    ground["pbrMetallicRoughness"]["baseColorTexture"] = Json{{"index", 0}, {"texCoord", 0}};
    builder.append("materials", std::move(ground));
    builder.append("materials", material("TorusRed", jsonArray({0.8, 0.12, 0.1, 1.0}), 0.35, 0.0));
    builder.append("materials",
                   material("BoxBlueGrey", jsonArray({0.45, 0.52, 0.62, 1.0}), 0.5, 0.2));
}

void addMeshes(GltfBuilder& builder) {
    builder.addMesh("GroundMesh", makeGround(20.0, 20, 2.0), 0);
    builder.addMesh("TorusMesh", makeTorus(1.0, 0.3, 48, 24), 1);
    builder.addMesh("BoxMesh", makeBox(0.5), 2);
}

void addLightsAndCamera(GltfBuilder& builder) {
    Json sun{{"name", "Sun"},
             {"type", "directional"},
             {"color", jsonArray({1.0, 0.95, 0.85})},
             {"intensity", 3.0}}; // lux
    Json spot{{"name", "BoxSpot"},
              {"type", "spot"},
              {"color", jsonArray({0.75, 0.85, 1.0})},
              {"intensity", 40.0}, // candela
              {"range", 20.0},
              {"spot", {{"innerConeAngle", 0.25}, {"outerConeAngle", 0.45}}}};
    builder.document()["extensions"]["KHR_lights_punctual"]["lights"] = Json::array({sun, spot});

    builder.append("cameras", Json{{"name", "MainCamera"},
                                   {"type", "perspective"},
                                   {"perspective",
                                    {{"aspectRatio", jsonNumber(16.0f / 9.0f)},
                                     {"yfov", 0.7},
                                     {"znear", 0.1},
                                     {"zfar", 100.0}}}});
}

Json meshNode(const char* name, int mesh, Vec3 translation, Quat rotation) {
    return Json{{"name", name},
                {"mesh", mesh},
                {"rotation", jsonQuat(rotation)},
                {"translation", jsonVec3(translation)}};
}

Json lightNode(const char* name, int light, Vec3 translation, Quat rotation) {
    return Json{{"name", name},
                {"rotation", jsonQuat(rotation)},
                {"translation", jsonVec3(translation)},
                {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}};
}

void addNodes(GltfBuilder& builder) {
    builder.append("nodes", Json{{"name", "Ground"}, {"mesh", 0}});
    builder.append("nodes", meshNode("Torus", 1, kTorusCentre, torusRotation()));
    builder.append("nodes", meshNode("Box", 2, boxPosition(0), boxRotation(0)));
    // A directional light's position does not matter; this one sits up-sun for editors.
    builder.append("nodes",
                   lightNode("SunLight", 0, sunDirection() * -10.0, lookAlong(sunDirection())));
    builder.append("nodes", lightNode("SpotLight", 1, kSpotPosition,
                                      lookAlong(kBoxPathCentre - kSpotPosition)));
    builder.append("nodes", Json{{"name", "Camera"},
                                 {"camera", 0},
                                 {"rotation", jsonQuat(cameraRotation(0))},
                                 {"translation", jsonVec3(cameraPosition(0))}});
    builder.document()["scene"] = 0;
    builder.append("scenes", Json{{"name", "DemoScene"}, {"nodes", {0, 1, 2, 3, 4, 5}}});
}

constexpr int kBoxNode = 2;
constexpr int kCameraNode = 5;

// One animation moving `node` along keyed translations and rotations; LINEAR throughout.
Json translationRotationAnimation(GltfBuilder& builder, const char* name, int node, int times,
                                  Vec3 (*translationAt)(int), Quat (*rotationAt)(int)) {
    std::vector<float> translations;
    std::vector<float> rotations;
    for (int key = 0; key < kAnimationKeys; ++key) {
        const Vec3 t = translationAt(key);
        const Quat r = rotationAt(key);
        for (double value : {t.x, t.y, t.z}) {
            translations.push_back(roundedFloat(value));
        }
        for (double value : {r.x, r.y, r.z, r.w}) {
            rotations.push_back(roundedFloat(value));
        }
    }
    const int translationOutput = builder.addFloatAccessor(translations, 3, false);
    const int rotationOutput = builder.addFloatAccessor(rotations, 4, false);
    Json samplers = Json::array(
        {Json{{"input", times}, {"interpolation", "LINEAR"}, {"output", translationOutput}},
         Json{{"input", times}, {"interpolation", "LINEAR"}, {"output", rotationOutput}}});
    Json channels =
        Json::array({Json{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}},
                     Json{{"sampler", 1}, {"target", {{"node", node}, {"path", "rotation"}}}}});
    return Json{
        {"name", name}, {"channels", std::move(channels)}, {"samplers", std::move(samplers)}};
}

void addAnimations(GltfBuilder& builder) {
    std::vector<float> times;
    for (int key = 0; key < kAnimationKeys; ++key) {
        times.push_back(roundedFloat(kAnimationSeconds * key / (kAnimationKeys - 1)));
    }
    const int input = builder.addFloatAccessor(times, 1, true); // shared by both animations
    builder.append("animations", translationRotationAnimation(builder, "BoxSlideAndTurn", kBoxNode,
                                                              input, boxPosition, boxRotation));
    builder.append("animations",
                   translationRotationAnimation(builder, "CameraOrbit", kCameraNode, input,
                                                cameraPosition, cameraRotation));
}

Json buildDocument(GltfBuilder& builder) {
    Json& document = builder.document();
    document["asset"] = Json{{"version", "2.0"},
                             {"generator", "penumbra-make-demo-scene"},
                             {"copyright", "CC0 1.0, authored by the Penumbra project"}};
    document["extensionsUsed"] = Json::array({"KHR_lights_punctual"});
    addLightsAndCamera(builder);
    addMaterials(builder);
    addMeshes(builder);
    addNodes(builder);
    addAnimations(builder);
    document["buffers"] = Json::array(
        {Json{{"name", "DemoBuffer"}, {"byteLength", builder.binary().size()}, {"uri", kBinName}}});
    return document;
}

// ---------------------------------------------------------------------------------------------
// Writers

void writeBytes(const std::filesystem::path& path, const void* data, std::size_t size) {
    std::ofstream file(path, std::ios::binary);
    file.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!file) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

// A two-by-two checker (so one texture repeat covers two ground cells), sRGB.
void writeCheckerTexture(const std::filesystem::path& path) {
    constexpr int kSize = 64;
    constexpr int kChannels = 3;
    constexpr std::array<std::uint8_t, 3> kLight{205, 205, 200};
    constexpr std::array<std::uint8_t, 3> kDark{90, 92, 96};
    std::vector<std::uint8_t> pixels(kSize * kSize * kChannels);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const bool light = ((x < kSize / 2) == (y < kSize / 2));
            const auto& colour = light ? kLight : kDark;
            std::copy(colour.begin(), colour.end(), pixels.begin() + (y * kSize + x) * kChannels);
        }
    }
    auto output = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(kSize, kSize, kChannels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    if (!output || !output->open(path.string(), spec) ||
        !output->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !output->close()) {
        throw std::runtime_error("cannot write " + path.string() + ": " + OIIO::geterror());
    }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Writes Penumbra's demo scene (demo.gltf, demo.bin, checker.png)"};
    std::filesystem::path outputFolder;
    app.add_option("output-folder", outputFolder, "Folder to write the scene into")->required();
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode;

    try {
        std::filesystem::create_directories(outputFolder);
        GltfBuilder builder;
        const std::string gltf = buildDocument(builder).dump(2) + "\n";
        writeBytes(outputFolder / kGltfName, gltf.data(), gltf.size());
        writeBytes(outputFolder / kBinName, builder.binary().data(), builder.binary().size());
        writeCheckerTexture(outputFolder / kTextureName);
    } catch (const std::exception& error) {
        std::cerr << "penumbra-make-demo-scene: " << error.what() << "\n";
        return EXIT_FAILURE;
    }
    return EXIT_SUCCESS;
}
