// Every model of a glTF-Sample-Assets folder (Models/<Model>/<variant>/<file>): it loads, or it
// is refused because it requires an extension we do not support. For each loaded model the
// counts, triangles, bounds, animations, cameras and lights are compared with facts computed
// here independently, straight from the file's JSON.

#include "scenegraph/AnimationSelection.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

using namespace penumbra;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path sampleRoot() {
    // The environment variable wins, so a built test can be pointed at another clone.
    const char* env = std::getenv("PENUMBRA_SAMPLE_ASSETS");
    return env && *env ? fs::path(env) : fs::path(PENUMBRA_SAMPLE_ASSETS);
}

std::vector<fs::path> entryFiles() {
    std::vector<fs::path> files;
    const fs::path models = sampleRoot() / "Models";
    REQUIRE_MESSAGE(fs::is_directory(models),
                    "PENUMBRA_SAMPLE_ASSETS has no Models/ folder: ", models.string());
    for (const auto& model : fs::directory_iterator(models))
        for (const auto& variant : fs::directory_iterator(model.path()))
            if (variant.is_directory())
                for (const auto& file : fs::directory_iterator(variant.path()))
                    if (file.path().extension() == ".gltf" || file.path().extension() == ".glb")
                        files.push_back(file.path());
    std::sort(files.begin(), files.end());
    return files;
}

json readJson(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    if (path.extension() == ".glb") {
        uint32_t length;
        std::memcpy(&length, bytes.data() + 12, 4);
        return json::parse(bytes.substr(20, length));
    }
    return json::parse(bytes);
}

glm::dmat4 localMatrix(const json& node) {
    if (node.contains("matrix")) {
        glm::dmat4 m;
        for (int i = 0; i < 16; ++i)
            m[i / 4][i % 4] = node["matrix"][i].get<double>();
        return m;
    }
    glm::dmat4 m(1.0);
    if (node.contains("translation"))
        m = glm::translate(
            m, {node["translation"][0], node["translation"][1], node["translation"][2]});
    if (node.contains("rotation")) {
        const auto& r = node["rotation"];
        m = m * glm::mat4_cast(glm::normalize(glm::dquat(r[3], r[0], r[1], r[2])));
    }
    if (node.contains("scale"))
        m = glm::scale(m, {node["scale"][0], node["scale"][1], node["scale"][2]});
    return m;
}

// Facts of the default scene, from the JSON alone.
struct JsonFacts {
    size_t triangles = 0;
    glm::dvec3 min{1e300}, max{-1e300};
    size_t lightNodes = 0, cameraNodes = 0;
};

JsonFacts factsFromJson(const json& doc) {
    JsonFacts f;
    const json& nodes = doc.value("nodes", json::array());
    std::vector<std::pair<size_t, glm::dmat4>> stack;
    if (doc.contains("scenes") && !doc["scenes"].empty()) {
        const json& scene = doc["scenes"][doc.value("scene", 0)];
        for (const auto& n : scene.value("nodes", json::array()))
            stack.emplace_back(n.get<size_t>(), glm::dmat4(1.0));
    } else {
        std::vector<bool> isChild(nodes.size(), false);
        for (const auto& n : nodes)
            for (const auto& c : n.value("children", json::array()))
                isChild[c.get<size_t>()] = true;
        for (size_t i = 0; i < nodes.size(); ++i)
            if (!isChild[i])
                stack.emplace_back(i, glm::dmat4(1.0));
    }
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        const json& node = nodes[index];
        const glm::dmat4 world = parent * localMatrix(node);
        if (node.contains("camera"))
            ++f.cameraNodes;
        if (node.contains("extensions") && node["extensions"].contains("KHR_lights_punctual"))
            ++f.lightNodes;
        if (node.contains("mesh")) {
            for (const auto& prim : doc["meshes"][node["mesh"].get<size_t>()]["primitives"]) {
                const auto& attributes = prim["attributes"];
                if (!attributes.contains("POSITION"))
                    continue;
                const json& pos = doc["accessors"][attributes["POSITION"].get<size_t>()];
                const size_t count =
                    prim.contains("indices")
                        ? doc["accessors"][prim["indices"].get<size_t>()]["count"].get<size_t>()
                        : pos["count"].get<size_t>();
                const int mode = prim.value("mode", 4);
                f.triangles += mode == 4                               ? count / 3
                               : (mode == 5 || mode == 6) && count > 2 ? count - 2
                                                                       : 0;
                for (int corner = 0; corner < 8; ++corner) {
                    const glm::dvec3 c(pos["min"][0].get<double>(), pos["min"][1].get<double>(),
                                       pos["min"][2].get<double>());
                    const glm::dvec3 d(pos["max"][0].get<double>(), pos["max"][1].get<double>(),
                                       pos["max"][2].get<double>());
                    const glm::dvec3 p(corner & 1 ? d.x : c.x, corner & 2 ? d.y : c.y,
                                       corner & 4 ? d.z : c.z);
                    const glm::dvec3 w = glm::dvec3(world * glm::dvec4(p, 1.0));
                    f.min = glm::min(f.min, w);
                    f.max = glm::max(f.max, w);
                }
            }
        }
        for (const auto& c : node.value("children", json::array()))
            stack.emplace_back(c.get<size_t>(), world);
    }
    return f;
}

std::string unsupportedRequired(const json& doc) {
    const auto& supported = supportedExtensions();
    for (const auto& e : doc.value("extensionsRequired", json::array()))
        if (std::find(supported.begin(), supported.end(), e.get<std::string>()) == supported.end())
            return e.get<std::string>();
    return {};
}

std::optional<Scene> load(const fs::path& path, bool decodeImages = false) {
    LoadReport report;
    LoadOptions options;
    options.decodeImages = decodeImages;
    auto scene = loadGltf(path, report, options);
    INFO(report.error);
    REQUIRE(scene);
    return scene;
}

} // namespace

TEST_CASE("every sample model loads, or is refused for the extension it requires") {
    const auto files = entryFiles();
    CHECK(files.size() >= 80); // the curated subset has 84 entry files
    size_t loaded = 0, refused = 0;
    for (const fs::path& file : files) {
        CAPTURE(file.string());
        const json doc = readJson(file);
        LoadReport report;
        LoadOptions options;
        options.decodeImages = false; // sizes only: decoding is covered below
        auto scene = loadGltf(file, report, options);

        if (const std::string ext = unsupportedRequired(doc); !ext.empty()) {
            CHECK_FALSE(scene);
            CHECK(report.error == file.string() + ": requires extension " + ext +
                                      ", which Penumbra does not support");
            ++refused;
            continue;
        }
        REQUIRE_MESSAGE(scene, report.error);
        ++loaded;
        scene->update(0.0);
        for (const auto& w : report.warnings) {
            CHECK_MESSAGE(w.find("image") == std::string::npos, w);     // every image is readable
            CHECK_MESSAGE(w.find("bind pose") == std::string::npos, w); // skins are drawn posed
        }

        CHECK(scene->nodeCount() == doc.value("nodes", json::array()).size());
        CHECK(scene->meshes.size() == doc.value("meshes", json::array()).size());
        CHECK(scene->materials.size() == doc.value("materials", json::array()).size());
        CHECK(scene->textures.size() == doc.value("textures", json::array()).size());
        CHECK(scene->images.size() == doc.value("images", json::array()).size());
        CHECK(scene->cameras.size() == doc.value("cameras", json::array()).size());
        CHECK(scene->animations.size() == doc.value("animations", json::array()).size());

        // Triangles and bounds at the rest pose the JSON describes: a freshly loaded scene,
        // before any animation has been applied.
        LoadReport again;
        auto fresh = loadGltf(file, again, options);
        REQUIRE(fresh);
        const JsonFacts facts = factsFromJson(doc);
        CHECK(fresh->triangleCount() == facts.triangles);
        CHECK(fresh->lightNodes().size() == facts.lightNodes);
        CHECK(fresh->cameraNodes().size() == facts.cameraNodes);
        const Aabb bounds = fresh->worldBounds();
        // Skinned, morphed and instanced meshes are bounded as drawn (posed joint bounds, grown
        // by the morph weights, over all instances), not as the rest pose in the JSON; their
        // bounds are checked in DeformationLoadingTest.cpp and by the GL deformation tests.
        bool deformed = doc.contains("skins");
        for (const auto& node : doc.value("nodes", json::array()))
            deformed = deformed || (node.contains("extensions") &&
                                    node["extensions"].contains("EXT_mesh_gpu_instancing"));
        for (const auto& mesh : doc.value("meshes", json::array()))
            for (const auto& prim : mesh.value("primitives", json::array()))
                deformed = deformed || prim.contains("targets");
        if (facts.triangles > 0 && !deformed) {
            for (int a = 0; a < 3; ++a) {
                const double tolerance = 1e-6 * std::max(1.0, facts.max[a] - facts.min[a]);
                CHECK(bounds.min[a] == doctest::Approx(facts.min[a]).epsilon(tolerance));
                CHECK(bounds.max[a] == doctest::Approx(facts.max[a]).epsilon(tolerance));
            }
        }

        const json& animations = doc.value("animations", json::array());
        for (size_t a = 0; a < animations.size(); ++a) {
            const json& anim = animations[a];
            CHECK(scene->animations[a].channels.size() == anim["channels"].size());
            double start = 1e300, end = 0.0;
            for (const auto& s : anim["samplers"]) {
                const json& input = doc["accessors"][s["input"].get<size_t>()];
                start = std::min(start, input["min"][0].get<double>());
                end = std::max(end, input["max"][0].get<double>());
            }
            CHECK(scene->animations[a].startTime() == doctest::Approx(start));
            CHECK(scene->animations[a].endTime() == doctest::Approx(end));
        }

        const json& cameras = doc.value("cameras", json::array());
        for (size_t c = 0; c < cameras.size(); ++c) {
            const Camera& cam = scene->cameras[c];
            if (cameras[c]["type"] == "perspective") {
                const json& p = cameras[c]["perspective"];
                CHECK(cam.type == Camera::Type::Perspective);
                CHECK(cam.yfov == doctest::Approx(p["yfov"].get<double>()));
                CHECK(cam.znear == doctest::Approx(p["znear"].get<double>()));
                CHECK(cam.infiniteFar() == !p.contains("zfar"));
                CHECK(cam.aspectRatio == doctest::Approx(p.value("aspectRatio", 0.0)));
            } else {
                const json& o = cameras[c]["orthographic"];
                CHECK(cam.type == Camera::Type::Orthographic);
                CHECK(cam.xmag == doctest::Approx(o["xmag"].get<double>()));
                CHECK(cam.ymag == doctest::Approx(o["ymag"].get<double>()));
                CHECK(cam.zfar == doctest::Approx(o["zfar"].get<double>()));
            }
        }

        const json lights =
            doc.contains("extensions") && doc["extensions"].contains("KHR_lights_punctual")
                ? doc["extensions"]["KHR_lights_punctual"]["lights"]
                : json::array();
        REQUIRE(scene->lights.size() == lights.size());
        for (size_t l = 0; l < lights.size(); ++l) {
            const std::string type = lights[l]["type"];
            CHECK(scene->lights[l].type == (type == "directional" ? LightType::Directional
                                            : type == "point"     ? LightType::Point
                                                                  : LightType::Spot));
            CHECK(scene->lights[l].intensity == doctest::Approx(lights[l].value("intensity", 1.0)));
        }
    }
    MESSAGE(loaded << " files loaded, " << refused << " refused");
    CHECK(refused == 0); // IridescenceSuzanne loads since KHR_materials_iridescence is read
}

TEST_CASE("IridescenceSuzanne loads: its iridescence, volume and ior read, a warning each") {
    const fs::path file =
        sampleRoot() / "Models/IridescenceSuzanne/glTF-Binary/IridescenceSuzanne.glb";
    LoadReport report;
    LoadOptions options;
    options.decodeImages = false;
    auto scene = loadGltf(file, report, options);
    INFO(report.error);
    REQUIRE(scene);
    REQUIRE(scene->materials.size() == 3);
    const Material& glass = scene->materials[2];
    CHECK(glass.iridescence.factor == 1.0f);
    CHECK(glass.iridescence.ior == doctest::Approx(1.8));
    CHECK(glass.iridescence.thicknessMinimum == 200.0f);
    CHECK(glass.iridescence.thicknessMaximum == 600.0f);
    CHECK(glass.iridescence.thicknessTexture.valid());
    CHECK(glass.transmission == 1.0f);
    CHECK(glass.volume.thicknessFactor == 2.0f);
    CHECK(scene->materials[0].ior == 2.0f);
    CHECK(scene->materials[0].iridescence.thicknessMinimum == 100.0f); // the default
    size_t iridescenceWarnings = 0;
    for (const std::string& w : report.warnings)
        iridescenceWarnings +=
            w.find("KHR_materials_iridescence is not drawn") != std::string::npos;
    CHECK(iridescenceWarnings == 3);
}

TEST_CASE("InterpolationTest: STEP, LINEAR and CUBICSPLINE through Scene::update") {
    const fs::path file = sampleRoot() / "Models/InterpolationTest/glTF/InterpolationTest.gltf";
    auto scene = load(file);
    REQUIRE(scene->animations.size() == 9);
    for (const Animation& anim : scene->animations) {
        CAPTURE(anim.name);
        REQUIRE(anim.channels.size() == 1);
        const AnimationChannel& ch = anim.channels[0];
        const AnimationSampler& s = anim.samplers[ch.sampler];
        const size_t c = s.components;
        const bool cubic = s.interpolation == Interpolation::CubicSpline;
        const size_t stride = cubic ? 3 * c : c;
        auto value = [&](size_t key, size_t comp) {
            return double(s.values[key * stride + (cubic ? c : 0) + comp]);
        };
        // Times: before the first key, at keys, between keys, after the last.
        std::vector<double> times = {s.times.front() - 1.0, double(s.times.back()) + 1.0};
        for (size_t k = 0; k + 1 < s.times.size(); ++k) {
            times.push_back(s.times[k]);
            times.push_back(s.times[k] + 0.3 * (s.times[k + 1] - s.times[k]));
            times.push_back(s.times[k] + 0.5 * (s.times[k + 1] - s.times[k]));
        }
        for (double t : times) {
            CAPTURE(t);
            scene->setPlayingAnimations({AnimationId{uint32_t(&anim - &scene->animations[0])}});
            scene->update(t);
            const Transform& trs = scene->node(ch.node).trs;
            std::vector<double> got;
            if (ch.path == AnimationPath::Rotation)
                got = {trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w};
            else if (ch.path == AnimationPath::Scale)
                got = {trs.scale.x, trs.scale.y, trs.scale.z};
            else
                got = {trs.translation.x, trs.translation.y, trs.translation.z};

            // The expected value, written independently of the sampler code.
            std::vector<double> expected(c);
            const size_t last = s.times.size() - 1;
            if (t <= s.times.front() || t >= s.times.back()) {
                const size_t key = t <= s.times.front() ? 0 : last;
                for (size_t i = 0; i < c; ++i)
                    expected[i] = value(key, i);
            } else {
                size_t k = 0;
                while (!(t >= s.times[k] && t < s.times[k + 1]))
                    ++k;
                const double dt = s.times[k + 1] - s.times[k];
                const double u = (t - s.times[k]) / dt;
                if (s.interpolation == Interpolation::Step) {
                    for (size_t i = 0; i < c; ++i)
                        expected[i] = value(k, i);
                } else if (!cubic && ch.path == AnimationPath::Rotation) {
                    const glm::dquat a(value(k, 3), value(k, 0), value(k, 1), value(k, 2));
                    const glm::dquat b(value(k + 1, 3), value(k + 1, 0), value(k + 1, 1),
                                       value(k + 1, 2));
                    const glm::dquat q = glm::slerp(glm::normalize(a), glm::normalize(b), u);
                    expected = {q.x, q.y, q.z, q.w};
                } else if (!cubic) {
                    for (size_t i = 0; i < c; ++i)
                        expected[i] = value(k, i) * (1 - u) + value(k + 1, i) * u;
                } else {
                    // Bezier control points of the Hermite segment.
                    for (size_t i = 0; i < c; ++i) {
                        const double p0 = value(k, i), p3 = value(k + 1, i);
                        const double out0 = s.values[k * stride + 2 * c + i];
                        const double in1 = s.values[(k + 1) * stride + i];
                        const double p1 = p0 + dt * out0 / 3, p2 = p3 - dt * in1 / 3, v = 1 - u;
                        expected[i] = v * v * v * p0 + 3 * v * v * u * p1 + 3 * v * u * u * p2 +
                                      u * u * u * p3;
                    }
                }
                if (ch.path == AnimationPath::Rotation) {
                    double len = 0;
                    for (double e : expected)
                        len += e * e;
                    for (double& e : expected)
                        e /= std::sqrt(len);
                }
            }
            // q and -q are the same rotation.
            if (ch.path == AnimationPath::Rotation) {
                double dot = 0;
                for (size_t i = 0; i < 4; ++i)
                    dot += expected[i] * got[i];
                if (dot < 0)
                    for (double& e : expected)
                        e = -e;
            }
            for (size_t i = 0; i < c; ++i)
                CHECK(got[i] == doctest::Approx(expected[i]).epsilon(1e-5));
        }
    }
}

TEST_CASE("images decode through OpenImageIO with their colour space") {
    auto encoding =
        load(sampleRoot() / "Models/TextureEncodingTest/glTF/TextureEncodingTest.gltf", true);
    const auto it = std::find_if(encoding->images.begin(), encoding->images.end(),
                                 [](const Image& i) { return i.source == "0_136_0.png"; });
    REQUIRE(it != encoding->images.end());
    REQUIRE(it->width == 1);
    REQUIRE(it->decoded());
    // The file name is its RGB value; gamma/ICC chunks must not change what is read.
    CHECK(std::vector<int>(it->pixels.begin(), it->pixels.end()) ==
          std::vector<int>{0, 136, 0, 255});
    for (const Image& img : encoding->images)
        if (img.source.find("0_136_") == 0)
            CHECK(int(img.pixels[1]) == 136);

    auto box = load(sampleRoot() / "Models/BoxTextured/glTF-Binary/BoxTextured.glb", true);
    REQUIRE(box->images.size() == 1);
    CHECK(box->images[0].source == "bufferView 3");
    CHECK(box->images[0].decoded());
    CHECK(box->images[0].colorSpace == ColorSpace::Srgb); // used as a base colour
    CHECK(box->images[0].pixels.size() ==
          size_t(box->images[0].width) * size_t(box->images[0].height) * 4);

    auto spaces = load(sampleRoot() / "Models/Box With Spaces/glTF/Box With Spaces.gltf", true);
    for (const Image& img : spaces->images)
        CHECK(img.decoded()); // %20 in the URIs resolves to the real file names

    auto helmet = load(sampleRoot() / "Models/DamagedHelmet/glTF-Binary/DamagedHelmet.glb");
    const Material& m = helmet->materials[0];
    CHECK(helmet->images[m.baseColorTexture.texture.index()].colorSpace == ColorSpace::Srgb);
    CHECK(helmet->images[m.emissiveTexture.texture.index()].colorSpace == ColorSpace::Srgb);
    CHECK(helmet->images[m.normalTexture.texture.index()].colorSpace == ColorSpace::Linear);
}

TEST_CASE("specific models: scenes, cameras, sparse data, strips, transforms") {
    auto multiple = load(sampleRoot() / "Models/MultipleScenes/glTF/MultipleScenes.gltf");
    CHECK(multiple->sceneRoots.size() == 2);
    CHECK(multiple->activeScene() == 1); // the file's "scene": 1

    auto sparse = load(sampleRoot() / "Models/SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
    // The sparse part replaces vertices 8, 10 and 12 of a flat grid (y in {0, 1}) with
    // (1, 2, 0), (3, 3, 0) and (5, 4, 0) (read from the file's bufferViews 2 and 3). The file
    // has no normals, so vertices are unshared for flat normals: look for the values.
    const auto& pos = sparse->meshes[0].primitives[0].positions;
    REQUIRE(pos.size() == 36);
    for (const glm::vec3 lifted : {glm::vec3(1, 2, 0), glm::vec3(3, 3, 0), glm::vec3(5, 4, 0)})
        CHECK(std::find(pos.begin(), pos.end(), lifted) != pos.end());
    size_t above = 0;
    for (const auto& p : pos)
        above += p.y > 1.0f;
    CHECK(above == 9); // indices 8, 10 and 12 occur 9 times in the index buffer

    // Seven meshes over one hexagon (vertex 0 the centre, 1..6 around it), one per mode, the
    // indices as its README lists them; the lists below are worked out by hand from them.
    auto modes = load(sampleRoot() / "Models/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
    REQUIRE(modes->meshes.size() == 7);
    for (const Mesh& m : modes->meshes)
        REQUIRE(m.primitives.size() == 1);
    const auto& pointsPrim = modes->meshes[0].primitives[0];
    CHECK(pointsPrim.mode == PrimitiveMode::Points);
    CHECK(pointsPrim.indices == std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6});
    const std::vector<uint32_t> lines[] = {
        {0, 1, 0, 2, 0, 3, 0, 4, 0, 5, 0, 6},       // LINES, as stored
        {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 0}, // LINE_LOOP, closed by 6-0
        {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6},       // LINE_STRIP
    };
    for (size_t m = 1; m <= 3; ++m) {
        CAPTURE(m);
        CHECK(modes->meshes[m].primitives[0].mode == PrimitiveMode::Lines);
        CHECK(modes->meshes[m].primitives[0].indices == lines[m - 1]);
    }
    // TRIANGLES, the strip 2 3 1 4 6 5 (4 triangles) and the fan 0 1 2 3 4 5 6 1 (6): every
    // triangle faces the file's viewer (+z) only if the strip's odd triangles swap winding.
    const size_t triangles[] = {6, 4, 6};
    for (size_t m = 4; m <= 6; ++m) {
        CAPTURE(m);
        const Primitive& p = modes->meshes[m].primitives[0];
        CHECK(p.mode == PrimitiveMode::Triangles);
        CHECK(p.triangleCount() == triangles[m - 4]);
        REQUIRE(p.normalsGenerated); // no NORMAL: one flat normal per triangle
        for (const glm::vec3& n : p.normals)
            CHECK(n == glm::vec3(0.0f, 0.0f, 1.0f));
    }

    auto orientation = load(sampleRoot() / "Models/OrientationTest/glTF/OrientationTest.gltf");
    CHECK(orientation->nodeCount() > 10);
}

TEST_CASE("Box/glTF-Draco decodes to the triangles of Box/glTF, within its quantization") {
    const fs::path box = fs::path(PENUMBRA_SAMPLE_ASSETS) / "Models/Box";
    LoadReport plainReport, dracoReport;
    const auto plain = loadGltf(box / "glTF/Box.gltf", plainReport);
    const auto draco = loadGltf(box / "glTF-Draco/Box.gltf", dracoReport);
    REQUIRE_MESSAGE(plain, plainReport.error);
    REQUIRE_MESSAGE(draco, dracoReport.error);
    const Primitive& a = plain->meshes[0].primitives[0];
    const Primitive& b = draco->meshes[0].primitives[0];
    REQUIRE(a.indices.size() == b.indices.size());
    // Every Draco triangle matches one plain triangle corner for corner, in the same winding
    // (any rotation), within the quantization: positions 11 bits over the box (the file's
    // bounds say 0.50049 for 0.5), normals 7 bits.
    auto corner = [](const Primitive& p, size_t i) {
        return std::pair{p.positions[p.indices[i]], p.normals[p.indices[i]]};
    };
    auto close = [](const auto& x, const auto& y) {
        return glm::length(x.first - y.first) < 2e-3f &&
               glm::length(glm::normalize(x.second) - glm::normalize(y.second)) < 1e-2f;
    };
    size_t matched = 0;
    for (size_t t = 0; t < b.indices.size(); t += 3) {
        bool found = false;
        for (size_t u = 0; u < a.indices.size() && !found; u += 3)
            for (size_t r = 0; r < 3 && !found; ++r)
                found = close(corner(b, t), corner(a, u + r)) &&
                        close(corner(b, t + 1), corner(a, u + (r + 1) % 3)) &&
                        close(corner(b, t + 2), corner(a, u + (r + 2) % 3));
        matched += found;
    }
    CHECK(matched == b.indices.size() / 3);
}

TEST_CASE("Fox: --animation's selection plays Survey, Walk or Run alone, later ones winning") {
    auto scene = load(sampleRoot() / "Models/Fox/glTF/Fox.gltf");
    REQUIRE(scene);
    REQUIRE(scene->animations.size() == 3);
    const double t = 0.3;
    // How far the nodes' transforms are from what clip `winner`'s channels give at t.
    auto distanceTo = [&](size_t winner) {
        double worst = 0.0;
        const Animation& a = scene->animations[winner];
        for (const AnimationChannel& ch : a.channels) {
            const Transform& trs = scene->node(ch.node).trs;
            const AnimationSampler& s = a.samplers[ch.sampler];
            if (ch.path == AnimationPath::Rotation)
                worst =
                    std::max(worst, 1.0 - std::abs(glm::dot(trs.rotation, s.sampleRotation(t))));
            else if (ch.path == AnimationPath::Translation)
                worst = std::max(worst, glm::length(trs.translation - s.sampleVec3(t)));
        }
        return worst;
    };
    auto pose = [&](const char* spec) {
        std::string error;
        const auto selection = parseAnimationSelection(spec, scene->animations, error);
        INFO(spec, ": ", error);
        REQUIRE(selection);
        applyAnimationSelection(*scene, *selection);
        scene->update(t);
    };
    const char* names[] = {"Survey", "Walk", "Run"};
    for (size_t clip = 0; clip < 3; ++clip) {
        CAPTURE(names[clip]);
        CHECK(scene->animations[clip].name == names[clip]);
        pose(names[clip]);
        CHECK(distanceTo(clip) < 1e-12);
        CHECK(distanceTo((clip + 1) % 3) >
              1e-4); // the others' poses differ, so this means something
    }
    pose("Walk,Run");
    CHECK(distanceTo(2) < 1e-12);
    pose("Run,1");
    CHECK(distanceTo(1) < 1e-12);
    pose("all"); // file order: Run is last
    CHECK(distanceTo(2) < 1e-12);
}
