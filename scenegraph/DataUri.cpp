#include "DataUri.h"

#include "AssetPath.h"

namespace penumbra {
namespace {

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z')
        return c - 'A';
    if (c >= 'a' && c <= 'z')
        return c - 'a' + 26;
    if (c >= '0' && c <= '9')
        return c - '0' + 52;
    if (c == '+' || c == '-') // '-' and '_': the URL-safe alphabet (RFC 4648, 5)
        return 62;
    if (c == '/' || c == '_')
        return 63;
    return -1;
}

// Strict base64: padding only at the end, no other characters (whitespace included).
std::string decodeBase64(const std::string& text, std::vector<uint8_t>& out) {
    size_t end = text.size();
    size_t padding = 0;
    while (end > 0 && text[end - 1] == '=' && padding < 2)
        --end, ++padding;
    if (padding > 0 && text.size() % 4 != 0)
        return "base64 padding at a length that is not a multiple of 4";
    uint32_t bits = 0;
    int held = 0;
    for (size_t i = 0; i < end; ++i) {
        const int v = base64Value(text[i]);
        if (v < 0)
            return "invalid base64 character '" + std::string(1, text[i]) + "' at offset " +
                   std::to_string(i);
        bits = (bits << 6) | uint32_t(v);
        held += 6;
        if (held >= 8) {
            held -= 8;
            out.push_back(uint8_t(bits >> held));
        }
    }
    if (held >= 6) // one lone character cannot hold a byte
        return "base64 data ends in the middle of a byte";
    return {};
}

} // namespace

DataUri decodeDataUri(const std::string& uri, size_t maxBytes) {
    DataUri result;
    const size_t comma = uri.find(',');
    if (uri.rfind("data:", 0) != 0 || comma == std::string::npos) {
        result.error = "a data URI needs the form data:[<media type>][;base64],<data>";
        return result;
    }
    std::string header = uri.substr(5, comma - 5);
    bool base64 = false;
    if (header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0) {
        base64 = true;
        header.resize(header.size() - 7);
    }
    result.mediaType = header.substr(0, header.find(';'));
    // Both forms may carry %XX escapes (RFC 2397 data is a URI, so it is percent-encoded).
    const std::string data = percentDecode(uri.substr(comma + 1));
    // Each 4 base64 characters are at most 3 bytes: check the size before decoding.
    const size_t upperBound = base64 ? data.size() / 4 * 3 + 3 : data.size();
    if (upperBound > maxBytes + 3) {
        result.error = "its data (" + std::to_string(data.size()) +
                       " characters) exceeds the limit of " + std::to_string(maxBytes) + " bytes";
        return result;
    }
    if (base64) {
        result.bytes.reserve(upperBound);
        result.error = decodeBase64(data, result.bytes);
    } else {
        result.bytes.assign(data.begin(), data.end());
    }
    if (result.error.empty() && result.bytes.size() > maxBytes)
        result.error = std::to_string(result.bytes.size()) + " bytes exceed the limit of " +
                       std::to_string(maxBytes);
    return result;
}

std::string encodeBase64(std::span<const uint8_t> bytes) {
    static constexpr char kTable[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = uint32_t(bytes[i]) << 16 |
                           (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
        out += kTable[n >> 18 & 63];
        out += kTable[n >> 12 & 63];
        out += i + 1 < bytes.size() ? kTable[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? kTable[n & 63] : '=';
    }
    return out;
}

} // namespace penumbra
