#include "AssetPath.h"

#include "LoadError.h"

#include <cctype>
#include <fstream>
#include <system_error>

namespace penumbra {

std::string percentDecode(const std::string& uri) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    };
    std::string out;
    out.reserve(uri.size());
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            const int hi = hex(uri[i + 1]);
            const int lo = hex(uri[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out += char(hi * 16 + lo);
                i += 2;
                continue;
            }
        }
        out += uri[i];
    }
    return out;
}

std::string uriRefusal(const std::string& uri) {
    if (uri.rfind("data:", 0) == 0)
        return {};
    if (uri.empty())
        return "empty URI";
    // RFC 3986 scheme: a letter, then letters, digits, '+', '-' or '.', then ':'. This also
    // catches Windows drive letters ("C:").
    size_t i = 0;
    if (std::isalpha(static_cast<unsigned char>(uri[0]))) {
        while (i < uri.size() && (std::isalnum(static_cast<unsigned char>(uri[i])) ||
                                  uri[i] == '+' || uri[i] == '-' || uri[i] == '.'))
            ++i;
        if (i < uri.size() && uri[i] == ':')
            return "URI scheme '" + uri.substr(0, i + 1) +
                   "' is not allowed (only relative paths and data: URIs)";
    }
    const std::string path = percentDecode(uri);
    if (path.find('\0') != std::string::npos)
        return "URI contains a NUL byte";
    if (path[0] == '/' || path[0] == '\\')
        return "absolute paths are not allowed";
    // Lexical walk: ".." may go back down into the folder ("a/../b") but never above it.
    int depth = 0;
    size_t start = 0;
    while (start <= path.size()) {
        size_t end = path.find_first_of("/\\", start);
        if (end == std::string::npos)
            end = path.size();
        const std::string segment = path.substr(start, end - start);
        if (segment == "..") {
            if (--depth < 0)
                return "'..' climbs out of the asset folder";
        } else if (!segment.empty() && segment != ".") {
            ++depth;
        }
        start = end + 1;
    }
    return {};
}

bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder) {
    std::error_code ec;
    const auto target = std::filesystem::weakly_canonical(path, ec);
    if (ec)
        return false;
    const auto root = std::filesystem::weakly_canonical(folder, ec);
    if (ec)
        return false;
    auto t = target.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++t) {
        if (r->empty()) // a trailing separator on the folder
            continue;
        if (t == target.end() || *t != *r)
            return false;
    }
    return true;
}

std::vector<uint8_t> readFile(const std::filesystem::path& path, size_t maxBytes) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw LoadError(std::filesystem::exists(path, ec) ? "is not a regular file"
                                                          : "file not found");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        throw LoadError("cannot read its size: " + ec.message());
    if (size > maxBytes)
        throw LoadError(std::to_string(size) + " bytes exceed the limit of " +
                        std::to_string(maxBytes));
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> bytes(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        throw LoadError("cannot read the file");
    return bytes;
}

} // namespace penumbra
