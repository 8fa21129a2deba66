#pragma once
// Optional video from the rendered frames through the ffmpeg program, when it is on PATH
// (ffmpeg is not a dependency: without it the frames are still there and the message says so).

#include <string>

namespace penumbra {

// The full path of `program` found on PATH, or "".
[[nodiscard]] std::string findOnPath(const std::string& program);

// Runs ffmpeg over frames first..first+count-1 of `pattern` (printf style). "" or the error.
[[nodiscard]] std::string encodeVideo(const std::string& pattern, int firstFrame, double fps,
                                      const std::string& video);

} // namespace penumbra
