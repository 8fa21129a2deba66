#include "AnimationImport.h"

#include "LoadError.h"

#include <glm/gtx/matrix_decompose.hpp>

#include <cmath>

namespace penumbra {
namespace {

class AnimationImporter {
public:
    AnimationImporter(const tinygltf::Model& model, const AccessorReader& accessors, Scene& scene,
                      std::vector<std::string>& warnings)
        : mModel(model), mAccessors(accessors), mScene(scene), mWarnings(warnings) {}

    void run() {
        for (size_t a = 0; a < mModel.animations.size(); ++a) {
            const auto& src = mModel.animations[a];
            const std::string where = indexed("animation", a);
            Animation anim;
            anim.name = src.name;
            for (size_t s = 0; s < src.samplers.size(); ++s)
                anim.samplers.push_back(
                    importSampler(src.samplers[s], where + " sampler " + std::to_string(s)));
            for (size_t c = 0; c < src.channels.size(); ++c) {
                const auto& ch = src.channels[c];
                const std::string w = where + " channel " + std::to_string(c);
                if (ch.target_node < 0) {
                    mWarnings.push_back(w + " has no target node and is ignored");
                    continue;
                }
                if (size_t(ch.target_node) >= mScene.nodeCount())
                    throw LoadError(w + ": target node " + std::to_string(ch.target_node) +
                                    " does not exist");
                if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size())
                    throw LoadError(w + ": sampler " + std::to_string(ch.sampler) +
                                    " does not exist");
                AnimationChannel channel;
                channel.node = NodeId{uint32_t(ch.target_node)};
                channel.sampler = uint32_t(ch.sampler);
                uint32_t expected = 0;
                if (ch.target_path == "translation") {
                    channel.path = AnimationPath::Translation, expected = 3;
                } else if (ch.target_path == "rotation") {
                    channel.path = AnimationPath::Rotation, expected = 4;
                } else if (ch.target_path == "scale") {
                    channel.path = AnimationPath::Scale, expected = 3;
                } else if (ch.target_path == "weights") {
                    channel.path = AnimationPath::Weights;
                } else {
                    mWarnings.push_back(w + ": target path '" + ch.target_path +
                                        "' is not supported and is ignored");
                    continue;
                }
                const auto& sampler = anim.samplers[channel.sampler];
                if (expected != 0 && sampler.components != expected)
                    throw LoadError(w + ": " + ch.target_path + " needs " +
                                    std::to_string(expected) + " components per key, sampler has " +
                                    std::to_string(sampler.components));
                if (expected != 0)
                    makeAnimatable(channel.node);
                anim.channels.push_back(channel);
            }
            mScene.animations.push_back(std::move(anim));
        }
    }

private:
    // The spec forbids animating a node that has a matrix; files that do it anyway get their
    // matrix split into TRS so the animation has something to replace.
    void makeAnimatable(NodeId id) {
        const Node& node = mScene.node(id);
        if (!node.matrix)
            return;
        Transform trs;
        glm::dvec3 skew;
        glm::dvec4 perspective;
        glm::decompose(*node.matrix, trs.scale, trs.rotation, trs.translation, skew, perspective);
        mWarnings.push_back("node " + std::to_string(id.value) +
                            " is animated but has a matrix; the matrix is split into TRS");
        mScene.setTransform(id, trs);
    }

    AnimationSampler importSampler(const tinygltf::AnimationSampler& src,
                                   const std::string& where) {
        AnimationSampler s;
        if (src.interpolation == "STEP")
            s.interpolation = Interpolation::Step;
        else if (src.interpolation == "CUBICSPLINE")
            s.interpolation = Interpolation::CubicSpline;
        else if (!src.interpolation.empty() && src.interpolation != "LINEAR")
            throw LoadError(where + ": unknown interpolation '" + src.interpolation + "'");
        s.times = mAccessors.readFloats(src.input, 1, where + " input");
        if (s.times.empty())
            throw LoadError(where + ": input has no keys");
        for (size_t k = 0; k < s.times.size(); ++k) {
            if (!std::isfinite(s.times[k]))
                throw LoadError(where + ": key time " + std::to_string(k) + " is not finite");
            if (k > 0 && !(s.times[k] > s.times[k - 1]))
                throw LoadError(where + ": key times are not increasing (key " + std::to_string(k) +
                                ": " + std::to_string(s.times[k]) + " after " +
                                std::to_string(s.times[k - 1]) + ")");
        }
        const int comps = mAccessors.components(src.output, where + " output");
        const size_t perKey = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
        const size_t outputCount = mAccessors.count(src.output, where + " output");
        size_t components = size_t(comps);
        if (comps == 1) { // morph weights: one scalar per target per key
            if (outputCount % (s.times.size() * perKey) != 0)
                throw LoadError(where + ": output count " + std::to_string(outputCount) +
                                " is not a multiple of the key count");
            components = outputCount / (s.times.size() * perKey);
        } else if (outputCount != s.times.size() * perKey) {
            throw LoadError(where + ": output has " + std::to_string(outputCount) +
                            " elements, expected " + std::to_string(s.times.size() * perKey));
        }
        s.components = uint32_t(components);
        s.values = mAccessors.readFloats(src.output, comps, where + " output");
        for (float v : s.values)
            if (!std::isfinite(v))
                throw LoadError(where + ": output has a non-finite value");
        return s;
    }

    const tinygltf::Model& mModel;
    const AccessorReader& mAccessors;
    Scene& mScene;
    std::vector<std::string>& mWarnings;
};

} // namespace

void importAnimations(const tinygltf::Model& model, const AccessorReader& accessors, Scene& scene,
                      std::vector<std::string>& warnings) {
    AnimationImporter(model, accessors, scene, warnings).run();
}

} // namespace penumbra
