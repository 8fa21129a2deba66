// penumbra-soak: renders the bundled scene (animation, shadows, motion blur) for many frames
// in one context and checks that resident memory stays flat after a warm-up. CTest runs a
// short version; docs/robustness.md has the 10 000-frame figure and its command.

#include "render/Renderer.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"
#include "scenegraph/GltfLoader.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

namespace {

// Resident set size in KiB, from /proc (Linux).
long residentKiB() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0)
            return std::stol(line.substr(6));
    return -1;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Render the bundled scene for many frames and check resident memory stays flat"};
    std::string scenePath = PENUMBRA_DEFAULT_SCENE;
    int frames = 10000, warmup = 200, width = 320, height = 180;
    double maxGrowthMiB = 16.0;
    app.add_option("scene", scenePath, "glTF file (default: the bundled scene)");
    app.add_option("--frames", frames, "frames to render")->check(CLI::PositiveNumber);
    app.add_option("--warmup", warmup, "frames before the baseline is taken")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--width", width)->check(CLI::Range(16, 4096));
    app.add_option("--height", height)->check(CLI::Range(16, 4096));
    app.add_option("--max-growth-mib", maxGrowthMiB,
                   "fail when RSS grows more than this after the warm-up");
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode; // a usage error exits 2, as in every program

    std::string error;
    auto context = penumbra::EglContext::tryCreate({}, error);
    if (!context || !(error = penumbra::loadGlFunctions()).empty()) {
        std::cerr << "penumbra-soak: " << error << "\n";
        return 1;
    }
    penumbra::LoadReport report;
    auto scene = penumbra::loadGltf(scenePath, report);
    if (!scene) {
        std::cerr << "penumbra-soak: " << report.error << "\n";
        return 1;
    }
    const auto cameras = scene->cameraNodes();
    penumbra::Renderer renderer(PENUMBRA_SHADER_DIR);
    penumbra::RenderSettings settings;
    settings.width = width;
    settings.height = height;
    double duration = 0.0;
    for (const auto& a : scene->animations)
        duration = std::max(duration, a.endTime());

    long baseline = 0, peak = 0;
    for (int frame = 0; frame < frames; ++frame) {
        // Time in double, looping the animations, so frame 10 000 is as precise as frame 1.
        const double t = duration > 0.0 ? std::fmod(frame / 30.0, duration) : frame / 30.0;
        scene->update(t);
        if (cameras.empty())
            renderer.render(*scene, penumbra::CameraView::framing(*scene, double(width) / height),
                            settings);
        else
            renderer.render(*scene, cameras.front(), settings);
        if (frame + 1 == warmup || (warmup == 0 && frame == 0))
            baseline = residentKiB();
        if (frame + 1 >= warmup) {
            const long rss = residentKiB();
            peak = std::max(peak, rss);
            if ((frame + 1) % 1000 == 0 || frame + 1 == frames)
                std::printf("frame %6d  rss %8.1f MiB\n", frame + 1, rss / 1024.0);
        }
    }
    const double growth = (peak - baseline) / 1024.0;
    std::printf("baseline %.1f MiB after %d frames, peak %.1f MiB, growth %.2f MiB over %d frames "
                "(bound %.1f MiB)\n",
                baseline / 1024.0, warmup, peak / 1024.0, growth, frames - warmup, maxGrowthMiB);
    if (growth > maxGrowthMiB) {
        std::fprintf(stderr, "penumbra-soak: resident memory grew %.2f MiB (> %.1f MiB)\n", growth,
                     maxGrowthMiB);
        return 1;
    }
    return 0;
}
