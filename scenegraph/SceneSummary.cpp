#include "SceneSummary.h"

#include "AnimationSelection.h"
#include "VertexBounds.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace penumbra {

SceneSummary summarize(const Scene& scene) {
    SceneSummary s;
    s.nodes = scene.nodeCount();
    s.activeNodes = scene.activeNodes().size();
    s.meshes = scene.meshes.size();
    for (const Mesh& m : scene.meshes) {
        s.primitives += m.primitives.size();
        for (const Primitive& p : m.primitives)
            s.vertices += p.vertexCount();
    }
    s.triangles = scene.triangleCount();
    s.materials = scene.materials.size();
    s.textures = scene.textures.size();
    s.images = scene.images.size();
    s.lights = scene.lightNodes().size();
    s.cameras = scene.cameraNodes().size();
    s.animations = scene.animations.size();
    for (const Animation& a : scene.animations) {
        s.animationChannels += a.channels.size();
        s.animationDuration = std::max(s.animationDuration, a.endTime());
    }
    s.bounds = exactWorldBounds(scene);
    return s;
}

namespace {
std::string vec(const glm::dvec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", v.x, v.y, v.z);
    return buf;
}
const char* lightTypeName(LightType t) {
    switch (t) {
    case LightType::Directional:
        return "directional";
    case LightType::Point:
        return "point";
    default:
        return "spot";
    }
}
std::string orUnnamed(const std::string& name) {
    return name.empty() ? "(unnamed)" : name;
}
} // namespace

std::string describe(const Scene& scene) {
    const SceneSummary s = summarize(scene);
    std::ostringstream out;
    out << "scene:       " << scene.activeScene() + 1 << " of " << scene.sceneRoots.size() << " ("
        << orUnnamed(scene.sceneRoots.empty() ? "" : scene.sceneRoots[scene.activeScene()].name)
        << ")\n";
    out << "nodes:       " << s.nodes << " (" << s.activeNodes << " in the active scene)\n";
    out << "meshes:      " << s.meshes << " (" << s.primitives << " primitives, " << s.vertices
        << " vertices)\n";
    out << "triangles:   " << s.triangles << "\n";
    out << "materials:   " << s.materials << "\n";
    out << "textures:    " << s.textures << " (" << s.images << " images)\n";
    out << "lights:      " << s.lights << "\n";
    for (NodeId id : scene.lightNodes()) {
        const Light& l = scene.lights[scene.node(id).light.index()];
        out << "  - " << orUnnamed(l.name) << ": " << lightTypeName(l.type) << ", intensity "
            << l.intensity << (l.type == LightType::Directional ? " lux" : " cd");
        if (l.type == LightType::Spot)
            out << ", cone " << l.innerConeAngle << ".." << l.outerConeAngle << " rad";
        out << ", at " << vec(glm::dvec3(scene.worldMatrix(id)[3])) << "\n";
    }
    out << "cameras:     " << s.cameras << "\n";
    for (NodeId id : scene.cameraNodes()) {
        const Camera& c = scene.cameras[scene.node(id).camera.index()];
        out << "  - " << orUnnamed(c.name) << ": ";
        if (c.type == Camera::Type::Perspective)
            out << "perspective, yfov " << c.yfov << " rad";
        else
            out << "orthographic, xmag " << c.xmag << " ymag " << c.ymag;
        out << ", znear " << c.znear << ", zfar ";
        if (c.infiniteFar())
            out << "infinite";
        else
            out << c.zfar;
        out << ", at " << vec(glm::dvec3(scene.worldMatrix(id)[3])) << "\n";
    }
    out << "animations:  " << s.animations << " (" << s.animationChannels << " channels)\n";
    // Index, name and duration as --animation and its errors name the clips.
    for (size_t i = 0; i < scene.animations.size(); ++i) {
        const Animation& a = scene.animations[i];
        char keys[64];
        std::snprintf(keys, sizeof keys, "keys %.4g .. %.4g s", a.startTime(), a.endTime());
        out << "  - " << clipLabel(scene.animations, i) << ", " << a.channels.size()
            << (a.channels.size() == 1 ? " channel, " : " channels, ") << keys << "\n";
    }
    // What moves besides nodes (docs/animation.md), only when the file has it.
    size_t morphed = 0, maxTargets = 0, instanced = 0, instances = 0;
    for (const Mesh& mesh : scene.meshes)
        for (const Primitive& p : mesh.primitives) {
            morphed += p.morphed() ? 1 : 0;
            maxTargets = std::max(maxTargets, p.targets.size());
        }
    for (const Node& node : scene.nodes()) {
        instanced += node.instances.empty() ? 0 : 1;
        instances += node.instances.size();
    }
    for (size_t i = 0; i < scene.skins.size(); ++i)
        out << (i == 0 ? "skins:       " : "             ") << orUnnamed(scene.skins[i].name)
            << ": " << scene.skins[i].joints.size() << " joints\n";
    if (morphed > 0)
        out << "morphs:      " << morphed << " primitives, up to " << maxTargets << " targets\n";
    if (instanced > 0)
        out << "instancing:  " << instanced << " nodes, " << instances << " instances\n";
    if (s.bounds.empty())
        out << "bounds:      empty\n";
    else
        out << "bounds:      min " << vec(s.bounds.min) << " max " << vec(s.bounds.max) << "\n";
    return out.str();
}

} // namespace penumbra
