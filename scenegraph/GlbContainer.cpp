#include "GlbContainer.h"

#include "LoadError.h"

#include <cstring>

namespace penumbra {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A; // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;  // "BIN\0"

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + offset, 4); // GLB is little-endian, as is every target
    return v;
}

std::string chunkName(uint32_t type) {
    if (type == kChunkJson)
        return "JSON";
    if (type == kChunkBin)
        return "BIN";
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08X", type);
    return hex;
}

} // namespace

GlbChunks splitGlb(const std::vector<uint8_t>& bytes, std::vector<std::string>& warnings) {
    if (bytes.size() < 12)
        throw LoadError("GLB header is truncated (" + std::to_string(bytes.size()) +
                        " bytes, needs 12)");
    if (readU32(bytes, 0) != kGlbMagic)
        throw LoadError("not a GLB file (wrong magic)");
    const uint32_t version = readU32(bytes, 4);
    if (version != 2)
        throw LoadError("GLB version " + std::to_string(version) + " is not supported (only 2)");
    const uint32_t length = readU32(bytes, 8);
    if (length > bytes.size())
        throw LoadError("GLB header says " + std::to_string(length) + " bytes but the file has " +
                        std::to_string(bytes.size()) + " (truncated)");
    if (length < 20)
        throw LoadError("GLB header says " + std::to_string(length) +
                        " bytes, too small for a JSON chunk");
    if (length < bytes.size())
        warnings.push_back("GLB has " + std::to_string(bytes.size() - length) +
                           " bytes after its declared length " + std::to_string(length) +
                           "; they are ignored");

    GlbChunks chunks;
    bool hasJson = false;
    size_t offset = 12;
    for (size_t index = 0; offset < length; ++index) {
        const std::string where = "GLB chunk " + std::to_string(index);
        if (length - offset < 8)
            throw LoadError(where + ": header is truncated (" + std::to_string(length - offset) +
                            " bytes left, needs 8)");
        const uint32_t chunkLength = readU32(bytes, offset);
        const uint32_t type = readU32(bytes, offset + 4);
        const std::string name = where + " (" + chunkName(type) + ")";
        if (chunkLength > length - offset - 8)
            throw LoadError(name + ": length " + std::to_string(chunkLength) +
                            " runs past the end of the file");
        if (chunkLength % 4 != 0)
            throw LoadError(name + ": length " + std::to_string(chunkLength) +
                            " is not a multiple of 4");
        const uint8_t* data = bytes.data() + offset + 8;
        if (index == 0 && type != kChunkJson)
            throw LoadError("GLB first chunk is " + chunkName(type) + ", not JSON");
        if (type == kChunkJson) {
            if (hasJson)
                throw LoadError(name + ": a second JSON chunk");
            if (chunkLength == 0)
                throw LoadError(name + ": the JSON chunk is empty");
            chunks.json = std::string_view(reinterpret_cast<const char*>(data), chunkLength);
            hasJson = true;
        } else if (type == kChunkBin) {
            if (chunks.hasBin)
                throw LoadError(name + ": a second BIN chunk");
            if (index != 1)
                throw LoadError(name + ": the BIN chunk must be the second chunk");
            chunks.bin = std::span<const uint8_t>(data, chunkLength);
            chunks.hasBin = true;
        } else {
            warnings.push_back(name + ": unknown chunk type, ignored");
        }
        offset += 8 + size_t(chunkLength);
    }
    if (!hasJson)
        throw LoadError("GLB has no JSON chunk");
    return chunks;
}

} // namespace penumbra
