#include "SequenceCommand.h"

#include "ProgressBar.h"
#include "SequenceRenderer.h"
#include "VideoEncoder.h"

#include "render/image/ImageIo.h"
#include "render/sequence/FrameSequence.h"
#include "scenegraph/CameraPathJson.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <unordered_set>
#include <vector>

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
    app.add_flag("--skip-existing", options.skipExisting,
                 "keep the frames whose files exist (a resumed or retried run: frames are "
                 "written whole or not at all) and render the others");
    app.add_flag("--print-frames", options.printFrames,
                 "print the first and last frame of the range (--frames, else the whole "
                 "sequence) as 'FIRST LAST' and exit; renders nothing (for job scripts)");
    app.add_flag("--check-frames", options.checkFrames,
                 "render nothing: check that every frame of the range exists (exit 1 naming "
                 "the missing ones), remove temporary files that killed renders left, then "
                 "encode --video if given");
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

// A camera, the sequence's frames and the range asked for; nullopt after printing the error.
struct SequencePlan {
    CameraSource camera;
    FrameSequence sequence;
    FrameRange range;
};

std::optional<SequencePlan> planSequence(Scene& scene, NodeId cameraNode,
                                         const SequenceOptions& options, const std::string& pattern,
                                         double fps) {
    if (std::string problem = checkFramePattern(pattern); !problem.empty()) {
        std::cerr << "error: -o: " << problem << "\n";
        return std::nullopt;
    }
    std::string error;
    std::optional<CameraSource> camera = pathCameraSource(options.path, cameraNode, error);
    if (!camera) {
        std::cerr << "error: " << error << "\n";
        return std::nullopt;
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
            return std::nullopt;
        }
    }
    sequence.count = framesFor(duration, fps, loops);
    FrameRange range = sequence.all();
    if (!options.frames.empty()) {
        std::optional<FrameRange> parsed = parseFrameRange(options.frames, sequence.count, error);
        if (!parsed) {
            std::cerr << "error: " << error << "\n";
            return std::nullopt;
        }
        range = *parsed;
    }
    return SequencePlan{std::move(*camera), sequence, range};
}

// Removes the temporary files (ImageIo.h) of the range's frames that renders killed mid-write
// left behind; returns how many.
int removeTemporaryFrames(const std::string& pattern, FrameRange range) {
    std::unordered_set<std::string> frames;
    std::set<std::filesystem::path> folders;
    for (int f = range.first; f <= range.last; ++f) {
        const std::filesystem::path file = frameFileName(pattern, f);
        frames.insert(file.lexically_normal().string());
        folders.insert(file.has_parent_path() ? file.parent_path() : ".");
    }
    int removed = 0;
    for (const std::filesystem::path& folder : folders) {
        std::error_code ec;
        for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
            const std::string name = entry.path().filename().string();
            const size_t mark = name.find(kTemporaryImageMark);
            if (name.empty() || name[0] != '.' || mark == std::string::npos)
                continue;
            // ".<stem>.partial-<pid><ext>" belongs to "<stem><ext>".
            const std::filesystem::path final =
                folder / (name.substr(1, mark - 1) + entry.path().extension().string());
            if (frames.count(final.lexically_normal().string()) &&
                std::filesystem::remove(entry.path(), ec))
                ++removed;
        }
    }
    return removed;
}

// --check-frames: every frame of the range present (then the video), or the missing ones named.
int checkFrames(const SequencePlan& plan, const SequenceOptions& options,
                const std::string& pattern, double fps) {
    const int removed = removeTemporaryFrames(pattern, plan.range);
    if (removed)
        std::cout << "removed " << removed
                  << " temporary file(s) that interrupted renders left behind\n";
    std::vector<int> missing;
    for (int f = plan.range.first; f <= plan.range.last; ++f)
        if (!std::filesystem::is_regular_file(frameFileName(pattern, f)))
            missing.push_back(f);
    if (!missing.empty()) {
        std::cerr << "error: " << missing.size() << " of the " << plan.range.count() << " frames "
                  << plan.range.first << ".." << plan.range.last << " are missing, e.g. "
                  << frameFileName(pattern, missing.front()) << "; missing frames:";
        for (size_t i = 0; i < missing.size() && i < 50; ++i)
            std::cerr << " " << missing[i];
        std::cerr << (missing.size() > 50 ? " ..." : "") << "\n";
        return 1;
    }
    std::printf("all %d frames %d..%d are present in %s\n", plan.range.count(), plan.range.first,
                plan.range.last, pattern.c_str());
    std::fflush(stdout);
    if (!options.video.empty()) {
        if (std::string videoError = encodeVideo(pattern, plan.range.first, fps, options.video);
            !videoError.empty()) {
            std::cerr << "error: " << videoError << "\n";
            return 1;
        }
        std::cout << "wrote " << options.video << "\n";
    }
    return 0;
}

// Test hook for the render-farm test (tests/slurm): PENUMBRA_TEST_KILL_ONCE=FRAME:MARKER makes
// the render of FRAME die by SIGKILL, once (while the MARKER file does not exist), after
// leaving a truncated temporary file of that frame: what a task killed mid-write leaves.
void maybeDieForTest(int frame, const std::string& file, const RenderedFrame& rendered) {
    const char* hook = std::getenv("PENUMBRA_TEST_KILL_ONCE");
    if (!hook)
        return;
    const std::string text = hook;
    const size_t colon = text.find(':');
    if (colon == std::string::npos || std::to_string(frame) != text.substr(0, colon))
        return;
    const std::filesystem::path marker = text.substr(colon + 1);
    if (std::filesystem::exists(marker))
        return;
    std::ofstream(marker) << "killed frame " << frame << "\n";
    const std::filesystem::path temporary = temporaryImageName(file);
    if (writeImage(temporary, rendered.display, rendered.hdr).empty())
        std::filesystem::resize_file(temporary, std::filesystem::file_size(temporary) / 2);
    std::cerr << "PENUMBRA_TEST_KILL_ONCE: killing this render in frame " << frame << "\n";
    std::raise(SIGKILL);
}

} // namespace

std::optional<int> runSequenceQuery(Scene& scene, NodeId cameraNode, const SequenceOptions& options,
                                    const std::string& pattern, double fps) {
    if (!options.printFrames && !options.checkFrames)
        return std::nullopt;
    std::optional<SequencePlan> plan = planSequence(scene, cameraNode, options, pattern, fps);
    if (!plan)
        return 1;
    if (options.printFrames) {
        std::cout << plan->range.first << " " << plan->range.last << "\n";
        return 0;
    }
    return checkFrames(*plan, options, pattern, fps);
}

int runSequence(Scene& scene, NodeId cameraNode, const SequenceOptions& options,
                const std::string& pattern, double fps, const RenderSettings& settings,
                const std::string& shaderDir) {
    std::optional<SequencePlan> plan = planSequence(scene, cameraNode, options, pattern, fps);
    if (!plan)
        return 1;
    const FrameRange range = plan->range;
    const FrameSequence sequence = plan->sequence;
    const bool exr = std::filesystem::path(pattern).extension() == ".exr";
    Renderer renderer(shaderDir);
    SequenceRenderer frames(renderer, scene, std::move(plan->camera), settings, fps);
    ProgressBar progress(range.count(), !options.quiet, options.progressEvery);
    int skipped = 0;
    for (int f = range.first; f <= range.last; ++f) {
        const std::string file = frameFileName(pattern, f);
        if (options.skipExisting && std::filesystem::is_regular_file(file)) {
            ++skipped;
            progress.frameDone(f);
            continue;
        }
        const RenderedFrame frame = frames.renderAt(sequence.timeOf(f), exr);
        maybeDieForTest(f, file, frame);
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
    if (skipped)
        std::printf("kept %d existing frame(s) (--skip-existing)\n", skipped);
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
