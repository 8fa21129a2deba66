// penumbra-publishing-check: draws each original model and its optimized copy (gltf-transform,
// gltfpack) with the same camera and sun, the three.js harness's set-up (tests/gl/PeerScene.h)
// framed on the ORIGINAL's bounds for both, and measures the copy against the original on the
// pixels either covers (render/core/PeerComparison.h). One process and one GL context for a
// whole list of pairs; scripts/publishing-suite.py turns the figures into verdicts.
//
//     penumbra-publishing-check --width 192 --height 108 --out DIR PAIRS.tsv [--no-shadows]
//
// (--no-shadows: both drawings without shadow maps, to tell a difference in the shadows from
// one in the shading.)
//
// PAIRS.tsv: one "NAME<TAB>ORIGINAL<TAB>OUTPUT" line per pair. For each it prints one line,
//     NAME mask=N psnr=P psnr1px=Q drawn=D originalDrawn=O warnings=W
// (PeerFigures; D and O: the pixels the output and the original cover, W: the output's loader
// warnings)
// or NAME error=WHY (the original or the copy does not load or draw), and writes
// DIR/NAME.original.png and DIR/NAME.output.png. Exit 0 when every line was measured.

#include "PeerScene.h" // tests/gl

#include "render/Renderer.h"
#include "render/core/PeerComparison.h"
#include "render/image/ImageIo.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"

#include "scenegraph/GltfLoader.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

struct Pair {
    std::string name;
    fs::path original, output;
};

std::vector<Pair> readPairs(const fs::path& file, std::string& error) {
    std::ifstream in(file);
    if (!in) {
        error = file.string() + ": cannot be read";
        return {};
    }
    std::vector<Pair> pairs;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty())
            continue;
        std::istringstream fields(line);
        Pair p;
        std::string original, output;
        if (!std::getline(fields, p.name, '\t') || !std::getline(fields, original, '\t') ||
            !std::getline(fields, output, '\t') || p.name.empty()) {
            error = file.string() + ":" + std::to_string(number) +
                    ": expected NAME<TAB>ORIGINAL<TAB>OUTPUT, got '" + line + "'";
            return {};
        }
        p.original = original;
        p.output = output;
        pairs.push_back(std::move(p));
    }
    return pairs;
}

// What one scene looks like with the harness's set-up (framed on `framing` when given).
struct Drawing {
    RgbaImage8 image;
    Aabb framed;
    size_t warnings = 0;
};

std::optional<Drawing> draw(Renderer& renderer, const fs::path& file, int width, int height,
                            bool shadows, const std::optional<Aabb>& framing, std::string& error) {
    LoadReport report;
    std::optional<Scene> scene = loadGltf(file, report);
    if (!scene) {
        error = "does not load: " + report.error;
        return std::nullopt;
    }
    test::PeerStage stage = test::stageLikeThreeJs(*scene, width, height, framing);
    stage.settings.shadows.enabled = shadows;
    scene->update(0.0);
    GpuSceneHandle upload = renderer.upload(*scene);
    renderer.render(upload, stage.view, stage.settings);
    return Drawing{renderer.readDisplay(), stage.framed, report.warnings.size()};
}

// Pixels of `image` that the model covers (differ from the background), as modelMask counts them.
size_t coveredPixels(const RgbaImage8& image, const uint8_t background[3]) {
    size_t covered = 0;
    for (uint8_t inside : modelMask(image, image, background))
        covered += inside;
    return covered;
}

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\t')
            c = ' ';
    return text;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Each original model against its optimized copy, drawn with the same camera"};
    int width = 192, height = 108;
    bool noShadows = false;
    fs::path pairsFile, outFolder;
    app.add_option("pairs", pairsFile, "NAME<TAB>ORIGINAL<TAB>OUTPUT lines")->required();
    app.add_option("--width", width, "image width")->check(CLI::Range(16, 4096));
    app.add_option("--height", height, "image height")->check(CLI::Range(16, 4096));
    app.add_option("--out", outFolder, "folder for the renders")->required();
    app.add_flag("--no-shadows", noShadows, "draw both without shadows");
    if (std::optional<int> exitCode = parseCommandLine(app, argc, argv))
        return *exitCode;

    std::string error;
    const std::vector<Pair> pairs = readPairs(pairsFile, error);
    if (!error.empty()) {
        std::cerr << error << "\n";
        return 2;
    }
    auto context = EglContext::tryCreate({}, error);
    if (!context || !(error = loadGlFunctions()).empty()) {
        std::cerr << "error: OpenGL context: " << error << "\n";
        return 1;
    }
    fs::create_directories(outFolder);
    Renderer renderer;
    const uint8_t background[3] = {196, 203, 212}; // the harness's, 8-bit sRGB
    bool allMeasured = true;
    for (const Pair& p : pairs) {
        try {
            std::optional<Drawing> original =
                draw(renderer, p.original, width, height, !noShadows, std::nullopt, error);
            if (!original)
                throw std::runtime_error("original " + error);
            std::optional<Drawing> output =
                draw(renderer, p.output, width, height, !noShadows, original->framed, error);
            if (!output)
                throw std::runtime_error("output " + error);
            for (const auto& [image, suffix] :
                 {std::pair{&original->image, ".original.png"}, {&output->image, ".output.png"}})
                if (std::string e = writeImage8(outFolder / (p.name + suffix), *image); !e.empty())
                    throw std::runtime_error(e);
            const PeerFigures f =
                comparePeer(original->image, output->image,
                            modelMask(original->image, output->image, background));
            std::printf("%s mask=%zu psnr=%.2f psnr1px=%.2f drawn=%zu originalDrawn=%zu "
                        "warnings=%zu\n",
                        p.name.c_str(), f.maskedPixels, f.psnr, f.psnrWithin1px,
                        coveredPixels(output->image, background),
                        coveredPixels(original->image, background), output->warnings);
        } catch (const std::exception& e) {
            std::printf("%s error=%s\n", p.name.c_str(), oneLine(e.what()).c_str());
            allMeasured = false;
        }
        std::fflush(stdout);
    }
    return allMeasured ? 0 : 1;
}
