#include "SceneDigest.h"

#include <bit>
#include <cstring>
#include <iomanip>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace penumbra {

namespace {

// FNV-1a, 64 bits: simple, and the same on every platform for the same bytes.
class Fnv1a {
public:
    uint64_t value() const { return mHash; }

    void bytes(const void* data, size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) {
            mHash ^= p[i];
            mHash *= 0x100000001b3ull;
        }
    }
    // Numbers by their exact bits (their object representation: no padding in these types).
    template <typename T>
    requires std::is_arithmetic_v<T> || std::is_enum_v<T>
    void add(T value) { bytes(&value, sizeof value); }
    template <typename Tag>
    void add(Id<Tag> id) {
        add(id.value);
    }
    template <glm::length_t N, typename T>
    void add(const glm::vec<N, T>& v) {
        for (glm::length_t i = 0; i < N; ++i)
            add(v[i]);
    }
    void add(const glm::dquat& q) { add(q.x), add(q.y), add(q.z), add(q.w); }
    void add(const glm::dmat4& m) {
        for (int column = 0; column < 4; ++column)
            add(m[column]);
    }
    void add(const std::string& s) {
        add(s.size());
        bytes(s.data(), s.size());
    }
    void add(const Aabb& box) { add(box.min), add(box.max); }
    void add(const SkinInfluence& influence) { add(influence.joints), add(influence.weights); }
    void add(const MorphTarget& target) {
        add(target.positions), add(target.normals), add(target.tangents);
    }
    // The size first, so [a][b, c] and [a, b][c] differ.
    template <typename T>
    void add(const std::vector<T>& values) {
        add(values.size());
        for (const T& value : values)
            add(value);
    }

private:
    uint64_t mHash = 0xcbf29ce484222325ull;
};

uint64_t hierarchyHash(const Scene& scene) {
    Fnv1a h;
    for (const Node& node : scene.nodes()) {
        h.add(node.name), h.add(node.parent), h.add(node.children);
        h.add(node.trs.translation), h.add(node.trs.rotation), h.add(node.trs.scale);
        h.add(node.matrix.has_value());
        if (node.matrix)
            h.add(*node.matrix);
        h.add(node.mesh), h.add(node.camera), h.add(node.light), h.add(node.skin);
        h.add(node.weights), h.add(node.instances);
    }
    h.add(scene.sceneRoots.size());
    for (const SceneRoots& roots : scene.sceneRoots)
        h.add(roots.name), h.add(roots.roots);
    h.add(scene.activeScene());
    return h.value();
}

uint64_t geometryHash(const Scene& scene) {
    Fnv1a h;
    for (const Mesh& mesh : scene.meshes) {
        h.add(mesh.name), h.add(mesh.weights), h.add(mesh.bounds);
        h.add(mesh.primitives.size());
        for (const Primitive& p : mesh.primitives) {
            h.add(p.mode), h.add(p.positions), h.add(p.normals), h.add(p.tangents);
            h.add(p.texcoords[0]), h.add(p.texcoords[1]), h.add(p.colors), h.add(p.indices);
            h.add(p.targets), h.add(p.influences), h.add(p.influenceSets);
            h.add(p.jointBounds), h.add(p.targetBounds), h.add(p.material), h.add(p.bounds);
            h.add(p.normalsGenerated), h.add(p.tangentsGenerated);
        }
    }
    return h.value();
}

void addTextureRef(Fnv1a& h, const TextureRef& ref) {
    h.add(ref.texture), h.add(ref.texCoord), h.add(ref.scale);
    h.add(ref.transform.offset), h.add(ref.transform.rotation), h.add(ref.transform.scale);
}

uint64_t appearanceHash(const Scene& scene) {
    Fnv1a h;
    for (const Material& m : scene.materials) {
        h.add(m.name), h.add(m.baseColorFactor), h.add(m.metallicFactor), h.add(m.roughnessFactor);
        h.add(m.emissiveFactor), h.add(m.emissiveStrength), h.add(m.ior), h.add(m.specularFactor);
        h.add(m.specularColorFactor), h.add(m.transmission), h.add(m.alphaMode);
        h.add(m.alphaCutoff), h.add(m.doubleSided), h.add(m.unlit);
        for (const TextureRef* ref :
             {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture,
              &m.occlusionTexture, &m.emissiveTexture, &m.specularTexture, &m.specularColorTexture})
            addTextureRef(h, *ref);
    }
    for (const Texture& t : scene.textures) {
        h.add(t.name), h.add(t.image), h.add(t.sampler.magFilter), h.add(t.sampler.minFilter);
        h.add(t.sampler.mipFilter), h.add(t.sampler.wrapS), h.add(t.sampler.wrapT);
    }
    for (const Image& image : scene.images) {
        h.add(image.name), h.add(image.source), h.add(image.width), h.add(image.height);
        h.add(image.colorSpace), h.add(image.pixels);
    }
    return h.value();
}

uint64_t lightsCamerasHash(const Scene& scene) {
    Fnv1a h;
    for (const Light& l : scene.lights) {
        h.add(l.name), h.add(l.type), h.add(l.color), h.add(l.intensity), h.add(l.range);
        h.add(l.innerConeAngle), h.add(l.outerConeAngle), h.add(l.castsShadows);
    }
    for (const Camera& c : scene.cameras) {
        h.add(c.name), h.add(c.type), h.add(c.yfov), h.add(c.aspectRatio), h.add(c.xmag);
        h.add(c.ymag), h.add(c.znear), h.add(c.zfar);
    }
    return h.value();
}

uint64_t animationHash(const Scene& scene) {
    Fnv1a h;
    for (const Animation& a : scene.animations) {
        h.add(a.name), h.add(a.samplers.size());
        for (const AnimationSampler& s : a.samplers)
            h.add(s.times), h.add(s.values), h.add(s.components), h.add(s.interpolation);
        h.add(a.channels.size());
        for (const AnimationChannel& c : a.channels)
            h.add(c.sampler), h.add(c.node), h.add(c.path);
    }
    return h.value();
}

uint64_t skinHash(const Scene& scene) {
    Fnv1a h;
    for (const Skin& skin : scene.skins)
        h.add(skin.name), h.add(skin.joints), h.add(skin.inverseBindMatrices), h.add(skin.skeleton);
    return h.value();
}

} // namespace

SceneDigest digestScene(Scene& scene, std::initializer_list<double> times) {
    SceneDigest d;
    d.nodes = scene.nodeCount();
    d.meshes = scene.meshes.size();
    d.materials = scene.materials.size();
    d.textures = scene.textures.size();
    d.images = scene.images.size();
    d.cameras = scene.cameras.size();
    d.lights = scene.lights.size();
    d.animations = scene.animations.size();
    d.skins = scene.skins.size();
    d.hierarchy = hierarchyHash(scene);
    Fnv1a world;
    for (double t : times) {
        scene.update(t);
        world.add(scene.worldMatrices());
    }
    d.worldMatrices = world.value();
    d.geometry = geometryHash(scene);
    d.appearance = appearanceHash(scene);
    d.lightsCameras = lightsCamerasHash(scene);
    d.animationKeys = animationHash(scene);
    d.skinning = skinHash(scene);
    return d;
}

std::ostream& operator<<(std::ostream& out, const SceneDigest& d) {
    out << "nodes " << d.nodes << ", meshes " << d.meshes << ", materials " << d.materials
        << ", textures " << d.textures << ", images " << d.images << ", cameras " << d.cameras
        << ", lights " << d.lights << ", animations " << d.animations << ", skins " << d.skins
        << "\n";
    const std::ios::fmtflags flags = out.flags();
    out << std::hex << std::setfill('0');
    out << "hierarchy 0x" << std::setw(16) << d.hierarchy << "\n";
    out << "worldMatrices 0x" << std::setw(16) << d.worldMatrices << "\n";
    out << "geometry 0x" << std::setw(16) << d.geometry << "\n";
    out << "appearance 0x" << std::setw(16) << d.appearance << "\n";
    out << "lightsCameras 0x" << std::setw(16) << d.lightsCameras << "\n";
    out << "animationKeys 0x" << std::setw(16) << d.animationKeys << "\n";
    out << "skinning 0x" << std::setw(16) << d.skinning << "\n";
    out.flags(flags);
    return out;
}

} // namespace penumbra
