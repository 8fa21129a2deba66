#include "SequenceCommand.h"

#include "ProgressBar.h"
#include "SequenceRenderer.h"
#include "VideoEncoder.h"

#include "render/image/ImageIo.h"
#include "render/sequence/FrameSequence.h"
#include "scenegraph/CameraPathJson.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace penumbra {

void addSequenceOptions(CLI::App& app, SequenceOptions& options) {
    app.add_option("--path", options.path,
                   "render an image sequence along a camera path: a .json file "
                   "(docs/camera-paths.md) or 'gltf' for the --camera node's own animation; -o "
                   "is then a pattern such as frames/frame_%05d.png");
    app.add_option("--frames", options.frames,
                   "frames A:B (inclusive, from 0; also A:, :B, A) of the sequence: the same "
                   "names and bytes as in a full run");
    app.add_option("--duration", options.duration,
                   "sequence length in seconds (default: the path's, or the camera animation's)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--video", options.video,
                   "also encode the frames to this video with ffmpeg (when it is on PATH)");
    app.add_option("--progress-every", options.progressEvery,
                   "when stderr is not a terminal, print progress every N frames")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--quiet", options.quiet, "no progress output");
}

std::optional<CameraSource> pathCameraSource(const std::string& path, NodeId cameraNode,
                                             std::string& error) {
    if (path == "gltf") {
        if (!cameraNode.valid()) {
            error = "--path gltf needs a camera node, and the scene has none (or --camera -1)";
            return std::nullopt;
        }
        return CameraSource::fromNode(cameraNode);
    }
    std::optional<CameraPath> loaded = loadCameraPath(path, error);
    if (!loaded)
        return std::nullopt;
    return CameraSource::fromPath(std::move(*loaded));
}

namespace {

// The end of the playing animations that move the camera node (or any of its ancestors'
// channels would too, but glTF files animate the camera node itself almost always); 0 when none.
double cameraAnimationEnd(const Scene& scene, NodeId cameraNode) {
    double end = 0.0;
    scene.forEachPlayingAnimation([&](const Animation& animation) {
        for (const AnimationChannel& channel : animation.channels)
            if (channel.node == cameraNode)
                end = std::max(end, animation.endTime());
    });
    return end;
}

} // namespace

int runSequence(Scene& scene, NodeId cameraNode, const SequenceOptions& options,
                const std::string& pattern, double fps, const RenderSettings& settings,
                const std::string& shaderDir) {
    if (std::string problem = checkFramePattern(pattern); !problem.empty()) {
        std::cerr << "error: -o: " << problem << "\n";
        return 1;
    }
    std::string error;
    std::optional<CameraSource> camera = pathCameraSource(options.path, cameraNode, error);
    if (!camera) {
        std::cerr << "error: " << error << "\n";
        return 1;
    }
    FrameSequence sequence;
    sequence.fps = fps;
    bool loops = false;
    double duration = options.duration;
    if (const CameraPath* path = camera->path()) {
        sequence.start = path->startTime();
        loops = path->options().ends == PathEnds::Loop;
        if (duration == 0.0)
            duration = path->duration();
    } else if (duration == 0.0) {
        duration = cameraAnimationEnd(scene, cameraNode);
        if (duration == 0.0) {
            std::cerr << "error: --path gltf: the camera node '" << scene.node(cameraNode).name
                      << "' has no animation; give --duration to render it still\n";
            return 1;
        }
    }
    sequence.count = framesFor(duration, fps, loops);
    FrameRange range = sequence.all();
    if (!options.frames.empty()) {
        std::optional<FrameRange> parsed = parseFrameRange(options.frames, sequence.count, error);
        if (!parsed) {
            std::cerr << "error: " << error << "\n";
            return 1;
        }
        range = *parsed;
    }
    const bool exr = std::filesystem::path(pattern).extension() == ".exr";
    Renderer renderer(shaderDir);
    SequenceRenderer frames(renderer, scene, std::move(*camera), settings, fps);
    ProgressBar progress(range.count(), !options.quiet, options.progressEvery);
    for (int f = range.first; f <= range.last; ++f) {
        const std::string file = frameFileName(pattern, f);
        if (std::filesystem::path(file).has_parent_path())
            std::filesystem::create_directories(std::filesystem::path(file).parent_path());
        const RenderedFrame frame = frames.renderAt(sequence.timeOf(f), exr);
        if (std::string writeError = writeImage(file, frame.display, frame.hdr);
            !writeError.empty()) {
            progress.finish();
            std::cerr << "error: frame " << f << ": " << writeError << "\n";
            return 1;
        }
        progress.frameDone(f);
    }
    progress.finish();
    std::printf("wrote frames %d..%d of %d (%dx%d, %g fps, %.3f s/frame) to %s\n", range.first,
                range.last, sequence.count, settings.width, settings.height, fps,
                progress.secondsPerFrame(), pattern.c_str());
    std::fflush(stdout);
    if (!options.video.empty()) {
        if (std::string videoError = encodeVideo(pattern, range.first, fps, options.video);
            !videoError.empty()) {
            std::cerr << "error: " << videoError << "\n";
            return 1;
        }
        std::cout << "wrote " << options.video << "\n";
    }
    return 0;
}

} // namespace penumbra
