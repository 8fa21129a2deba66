#include "render/sequence/FrameSequence.h"

#include <cmath>
#include <cstdio>
#include <regex>
#include <vector>

namespace penumbra {

int framesFor(double duration, double fps, bool loops) {
    // The small epsilon keeps 2.0 s * 30 fps at 60 intervals despite rounding.
    const double intervals = duration * fps;
    if (loops)
        return std::max(1, int(std::ceil(intervals - 1e-9)));
    return int(std::floor(intervals + 1e-9)) + 1;
}

std::optional<FrameRange> parseFrameRange(const std::string& text, int frameCount,
                                          std::string& error) {
    static const std::regex form(R"(^\s*(\d*)\s*(:?)\s*(\d*)\s*$)");
    std::smatch match;
    if (!std::regex_match(text, match, form) ||
        (match[1].length() == 0 && match[3].length() == 0)) {
        error = "--frames '" + text + "': expected A:B, A:, :B or A (frame numbers from 0)";
        return std::nullopt;
    }
    const bool colon = match[2].length() > 0;
    FrameRange range;
    range.first = match[1].length() ? std::stoi(match[1]) : 0;
    range.last = match[3].length() ? std::stoi(match[3]) : (colon ? frameCount - 1 : range.first);
    if (!colon)
        range.last = range.first;
    if (range.first > range.last || range.last >= frameCount) {
        error = "--frames '" + text + "': frames " + std::to_string(range.first) + ".." +
                std::to_string(range.last) + " are not inside the sequence's 0.." +
                std::to_string(frameCount - 1);
        return std::nullopt;
    }
    return range;
}

std::string checkFramePattern(const std::string& pattern) {
    static const std::regex field(R"(%0?\d*d)");
    const auto count = std::distance(std::sregex_iterator(pattern.begin(), pattern.end(), field),
                                     std::sregex_iterator());
    size_t percents = 0;
    for (size_t i = 0; i < pattern.size(); ++i)
        if (pattern[i] == '%') {
            if (i + 1 < pattern.size() && pattern[i + 1] == '%')
                ++i; // "%%" is a literal percent sign
            else
                ++percents;
        }
    if (count != 1 || percents != 1)
        return "output pattern '" + pattern +
               "' needs exactly one frame-number field such as %05d (and %% for a literal %)";
    return {};
}

std::string frameFileName(const std::string& pattern, int frame) {
    std::vector<char> buffer(pattern.size() + 32);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), frame);
    return buffer.data();
}

} // namespace penumbra
