#pragma once
// penumbra-render --path: a camera path (JSON, or the glTF camera node's own animation) to an
// image sequence, optionally a video. docs/camera-paths.md has the flags and scheduler examples.

#include "render/core/RenderSettings.h"
#include "render/sequence/CameraSource.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace penumbra {

struct SequenceOptions {
    std::string path;    // a .json camera path or "gltf"; empty: render one frame
    std::string frames;  // "A:B"; empty: all
    double duration = 0; // seconds; 0: the path's (or the camera animation's) length
    std::string video;   // .mp4 etc. through ffmpeg; empty: none
    int progressEvery = 10;
    bool quiet = false;
    bool skipExisting = false; // keep frames whose files exist
    bool printFrames = false;  // print "FIRST LAST" of the range, render nothing
    bool checkFrames = false;  // check the range's files exist (then --video), render nothing
};

void addSequenceOptions(CLI::App& app, SequenceOptions& options);

// The camera for --path: the JSON path, or (for "gltf") the camera node. nullopt + error.
[[nodiscard]] std::optional<CameraSource> pathCameraSource(const std::string& path,
                                                           NodeId cameraNode, std::string& error);

// --print-frames and --check-frames, which need no GL context: their exit code, or nullopt
// when neither was asked for.
[[nodiscard]] std::optional<int> runSequenceQuery(Scene& scene, NodeId cameraNode,
                                                  const SequenceOptions& options,
                                                  const std::string& pattern, double fps);

// Renders the frames; `pattern` is the -o value with one %d field. Returns the exit code.
[[nodiscard]] int runSequence(Scene& scene, NodeId cameraNode, const SequenceOptions& options,
                              const std::string& pattern, double fps,
                              const RenderSettings& settings, const std::string& shaderDir);

} // namespace penumbra
