#include "PeerTargets.h"

#include <cstdio>
#include <set>
#include <utility>

namespace penumbra::test {

const std::vector<PeerCase>& peerCases() {
    static const std::vector<PeerCase> cases = {
        {"CesiumMilkTruck", "CesiumMilkTruck/glTF/CesiumMilkTruck.gltf"},
        {"DamagedHelmet", "DamagedHelmet/glTF-Binary/DamagedHelmet.glb"},
        {"LightsPunctualLamp", "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"},
        {"TextureTransformTest", "TextureTransformTest/glTF/TextureTransformTest.gltf"},
        {"MetalRoughSpheresNoTextures",
         "MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf"},
        {"Avocado", "Avocado/glTF/Avocado.gltf"},
        {"BoxTextured", "BoxTextured/glTF/BoxTextured.gltf"},
        {"SpecularTest", "SpecularTest/glTF/SpecularTest.gltf"},
        {"BoxVertexColors", "BoxVertexColors/glTF/BoxVertexColors.gltf"},
        {"VertexColorTest", "VertexColorTest/glTF/VertexColorTest.gltf"},
        // EXT_mesh_gpu_instancing: the independent check of the animation suite's instancing
        // reference (tests/references.json), which Embree's rest-pose meshes cannot check.
        {"SimpleInstancing", "SimpleInstancing/glTF/SimpleInstancing.gltf"},
    };
    return cases;
}

const std::vector<PeerKnownGap>& peerKnownGaps() {
    // Measured on llvmpipe against tests/data/threejs (PeerComparisonGLTest's MESSAGE lines,
    // 2026-12-24). The other nine models meet the target on every figure.
    static const std::string smoothMetals = "issue 22 (smooth metals)";
    static const std::vector<PeerKnownGap> gaps = {
        // Smooth bronze a few centimetres from 15-180 cd lights: GGX's power-law tail makes
        // three.js's arm glow where the classic lobe has fallen off (docs/threejs-comparison.md).
        // Re-measured after the shade's KHR_materials_transmission became see-through (0.292,
        // R 0.255, G 0.302, B 0.361, SSIM 0.302 before); still the default single lobe: the
        // second, --specular-lobes 2, brings it to 0.503 only (docs/materials.md).
        {"LightsPunctualLamp", PeerFigure::Luminance, 0.441, smoothMetals},
        {"LightsPunctualLamp", PeerFigure::Red, 0.382, smoothMetals},
        {"LightsPunctualLamp", PeerFigure::Green, 0.456, smoothMetals},
        {"LightsPunctualLamp", PeerFigure::Blue, 0.542, smoothMetals},
        {"LightsPunctualLamp", PeerFigure::Ssim, 0.319, smoothMetals},
        // Metal lit only by the sun: the missing tail light is mostly red (its F0 is highest in
        // R); luminance 0.809, G 0.817 and B 0.831 are inside the target.
        {"DamagedHelmet", PeerFigure::Red, 0.768, smoothMetals},
    };
    return gaps;
}

const char* peerFigureName(PeerFigure figure) {
    switch (figure) {
    case PeerFigure::Luminance:
        return "luminance ratio";
    case PeerFigure::Red:
        return "R ratio";
    case PeerFigure::Green:
        return "G ratio";
    case PeerFigure::Blue:
        return "B ratio";
    case PeerFigure::Ssim:
        return "SSIM";
    }
    return "?";
}

double peerFigureValue(const PeerFigures& figures, PeerFigure figure) {
    switch (figure) {
    case PeerFigure::Luminance:
        return figures.luminanceRatio;
    case PeerFigure::Red:
        return figures.channelRatio[0];
    case PeerFigure::Green:
        return figures.channelRatio[1];
    case PeerFigure::Blue:
        return figures.channelRatio[2];
    case PeerFigure::Ssim:
        return figures.ssim;
    }
    return 0.0;
}

double peerDistanceFromTarget(PeerFigure figure, double value) {
    if (figure == PeerFigure::Ssim)
        return value < kPeerSsimFloor ? kPeerSsimFloor - value : 0.0;
    if (value < kPeerRatioLow)
        return kPeerRatioLow - value;
    if (value > kPeerRatioHigh)
        return value - kPeerRatioHigh;
    return 0.0;
}

namespace {

std::string targetText(PeerFigure figure) {
    char text[64];
    if (figure == PeerFigure::Ssim)
        std::snprintf(text, sizeof text, ">= %.2f", kPeerSsimFloor);
    else
        std::snprintf(text, sizeof text, "%.2f-%.2f", kPeerRatioLow, kPeerRatioHigh);
    return text;
}

const PeerFigure kAllFigures[] = {PeerFigure::Luminance, PeerFigure::Red, PeerFigure::Green,
                                  PeerFigure::Blue, PeerFigure::Ssim};

} // namespace

std::vector<std::string> peerTargetFailures(const std::string& model, const PeerFigures& figures,
                                            const std::vector<PeerKnownGap>& gaps) {
    std::vector<std::string> failures;
    for (PeerFigure figure : kAllFigures) {
        const double value = peerFigureValue(figures, figure);
        const double distance = peerDistanceFromTarget(figure, value);
        const PeerKnownGap* gap = nullptr;
        for (const PeerKnownGap& g : gaps)
            if (g.model == model && g.figure == figure)
                gap = &g;
        char line[400];
        if (!gap) {
            if (distance > 0.0) {
                std::snprintf(line, sizeof line,
                              "%s: %s %.3f is outside the target %s (fix it, or list it as a known "
                              "gap with its figure and owner issue in tests/gl/PeerTargets.cpp)",
                              model.c_str(), peerFigureName(figure), value,
                              targetText(figure).c_str());
                failures.push_back(line);
            }
            continue;
        }
        if (distance == 0.0) {
            std::snprintf(line, sizeof line,
                          "%s: %s %.3f meets the target %s now (known gap at %.3f, %s): drop it "
                          "from the known gaps in tests/gl/PeerTargets.cpp",
                          model.c_str(), peerFigureName(figure), value, targetText(figure).c_str(),
                          gap->measured, gap->owner.c_str());
            failures.push_back(line);
        } else if (distance > peerDistanceFromTarget(figure, gap->measured) + kPeerGapSlack) {
            std::snprintf(line, sizeof line,
                          "%s: known gap got worse: %s %.3f against its figure %.3f (slack %.2f, "
                          "target %s, %s)",
                          model.c_str(), peerFigureName(figure), value, gap->measured,
                          kPeerGapSlack, targetText(figure).c_str(), gap->owner.c_str());
            failures.push_back(line);
        }
    }
    return failures;
}

std::vector<std::string> peerGapListProblems(const std::vector<PeerCase>& cases,
                                             const std::vector<PeerKnownGap>& gaps) {
    std::vector<std::string> problems;
    std::set<std::pair<std::string, PeerFigure>> seen;
    for (const PeerKnownGap& gap : gaps) {
        const std::string what = gap.model + " " + peerFigureName(gap.figure);
        bool known = false;
        for (const PeerCase& c : cases)
            known = known || c.model == gap.model;
        if (!known)
            problems.push_back(what + ": no such peer case");
        if (peerDistanceFromTarget(gap.figure, gap.measured) == 0.0)
            problems.push_back(what + ": its figure meets the target, so it is no gap");
        if (gap.owner.empty())
            problems.push_back(what + ": no owner issue");
        if (!seen.insert({gap.model, gap.figure}).second)
            problems.push_back(what + ": listed twice");
    }
    return problems;
}

} // namespace penumbra::test
