#include "ImageFormat.h"

#include "Ktx2Container.h"

#include <cstddef>
#include <cstring>
#include <optional>

namespace penumbra {
namespace {

bool startsWith(const uint8_t* bytes, size_t size, const void* prefix, size_t length) {
    return size >= length && std::memcmp(bytes, prefix, length) == 0;
}

uint32_t bigEndian32(const uint8_t* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// One ISO-BMFF box (ISO/IEC 14496-12, 4.2) inside [begin, end): its type and its payload.
struct Box {
    char type[4];
    const uint8_t* payload;
    const uint8_t* end;
};

// The box at `at`, or nothing when its header or declared size does not fit before `end`.
std::optional<Box> readBox(const uint8_t* at, const uint8_t* end) {
    if (end - at < 8)
        return std::nullopt;
    uint64_t size = bigEndian32(at);
    size_t header = 8;
    if (size == 1) { // a 64-bit size follows the type
        if (end - at < 16)
            return std::nullopt;
        size = uint64_t(bigEndian32(at + 8)) << 32 | bigEndian32(at + 12);
        header = 16;
    } else if (size == 0) { // the box runs to the end of its container
        size = uint64_t(end - at);
    }
    if (size < header || size > uint64_t(end - at))
        return std::nullopt;
    Box box;
    std::memcpy(box.type, at + 4, 4);
    box.payload = at + header;
    box.end = at + size;
    return box;
}

bool isType(const Box& box, const char* type) {
    return std::memcmp(box.type, type, 4) == 0;
}

// The first child of type `type` among the boxes in [begin, end).
std::optional<Box> findChild(const uint8_t* begin, const uint8_t* end, const char* type) {
    for (const uint8_t* at = begin; at < end;) {
        const std::optional<Box> box = readBox(at, end);
        if (!box)
            return std::nullopt;
        if (isType(*box, type))
            return box;
        at = box->end;
    }
    return std::nullopt;
}

bool hasImageBrand(const Box& ftyp) {
    // major_brand, minor_version, then compatible brands, four bytes each.
    for (const uint8_t* brand = ftyp.payload; ftyp.end - brand >= 4; brand += 4) {
        if (brand == ftyp.payload + 4)
            continue; // minor_version, not a brand
        for (const char* wanted : {"avif", "avis", "mif1"})
            if (std::memcmp(brand, wanted, 4) == 0)
                return true;
    }
    return false;
}

// Whether the `meta` box's item information (`iinf`, ISO/IEC 14496-12, 8.11.6) lists an item
// of type av01.
bool hasAv1Item(const Box& meta) {
    if (meta.end - meta.payload < 4)
        return false;
    const std::optional<Box> iinf = findChild(meta.payload + 4, meta.end, "iinf"); // a FullBox
    if (!iinf || iinf->end - iinf->payload < 4)
        return false;
    const ptrdiff_t entries = 4 + (iinf->payload[0] == 0 ? 2 : 4); // past entry_count
    if (iinf->end - iinf->payload < entries)
        return false;
    for (const uint8_t* at = iinf->payload + entries; at < iinf->end;) {
        const std::optional<Box> infe = readBox(at, iinf->end);
        if (!infe)
            return false;
        at = infe->end;
        if (!isType(*infe, "infe") || infe->end - infe->payload < 4)
            continue;
        // Versions 2 and 3 carry item_type after item_ID (16 or 32 bits) and
        // item_protection_index (16 bits); earlier versions have no item type.
        const uint8_t infeVersion = infe->payload[0];
        if (infeVersion < 2)
            continue;
        const ptrdiff_t type = 4 + (infeVersion == 2 ? 2 : 4) + 2;
        if (infe->end - infe->payload >= type + 4 &&
            std::memcmp(infe->payload + type, "av01", 4) == 0)
            return true;
    }
    return false;
}

bool isAvif(const uint8_t* bytes, size_t size) {
    const uint8_t* end = bytes + size;
    const std::optional<Box> ftyp = readBox(bytes, end);
    if (!ftyp || !isType(*ftyp, "ftyp") || !hasImageBrand(*ftyp))
        return false;
    const std::optional<Box> meta = findChild(ftyp->end, end, "meta");
    return meta && hasAv1Item(*meta);
}

} // namespace

ImageFormat detectImageFormat(const uint8_t* bytes, size_t size) {
    static const uint8_t png[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    static const uint8_t jpeg[] = {0xFF, 0xD8, 0xFF};
    if (startsWith(bytes, size, png, sizeof(png)))
        return ImageFormat::Png;
    if (startsWith(bytes, size, jpeg, sizeof(jpeg)))
        return ImageFormat::Jpeg;
    // RIFF, a 32-bit little-endian length, then the form type WEBP.
    if (size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0)
        return ImageFormat::WebP;
    if (isAvif(bytes, size))
        return ImageFormat::Avif;
    if (hasKtx2Identifier(bytes, size))
        return ImageFormat::Ktx2;
    return ImageFormat::Unknown;
}

} // namespace penumbra
