#include "VideoEncoder.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace penumbra {

namespace {

std::string quoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

} // namespace

std::string findOnPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::istringstream folders(path ? path : "");
    for (std::string folder; std::getline(folders, folder, ':');) {
        const std::filesystem::path candidate = std::filesystem::path(folder) / program;
        if (!folder.empty() && access(candidate.c_str(), X_OK) == 0)
            return candidate.string();
    }
    return {};
}

std::string encodeVideo(const std::string& pattern, int firstFrame, double fps,
                        const std::string& video) {
    const std::string ffmpeg = findOnPath("ffmpeg");
    if (ffmpeg.empty())
        return "--video " + video +
               ": ffmpeg is not on PATH, so no video was made (the frames are written; install "
               "ffmpeg, e.g. apt-get install ffmpeg, or encode them yourself)";
    std::ostringstream command;
    // yuv420p with even sizes plays everywhere; the scale filter rounds odd sizes down.
    command << quoted(ffmpeg) << " -hide_banner -loglevel error -y -framerate " << fps
            << " -start_number " << firstFrame << " -i " << quoted(pattern)
            << " -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -pix_fmt yuv420p "
            << quoted(video);
    if (const int status = std::system(command.str().c_str()); status != 0)
        return "--video " + video + ": ffmpeg failed (exit status " + std::to_string(status) +
               "): " + command.str();
    return {};
}

} // namespace penumbra
