#include "UastcBlock.h"

#include <array>

namespace penumbra {
namespace {

// Reads a 128-bit block from its first byte's least significant bit on.
class BlockBits {
public:
    explicit BlockBits(const uint8_t* block) : block_(block) {}
    uint32_t read(uint32_t count) {
        uint32_t value = 0;
        for (uint32_t i = 0; i < count; ++i, ++at_) {
            if (at_ < 128 && (block_[at_ >> 3] >> (at_ & 7) & 1))
                value |= 1u << i;
        }
        return value;
    }
    void skip(uint32_t count) { at_ += count; }

private:
    const uint8_t* block_;
    uint32_t at_ = 0;
};

enum class Channels { Rgb, Rgba, La };

struct Mode {
    uint8_t code;          // the mode's code in the block's low bits
    uint8_t codeBits;      // its length (the mode field is a prefix code)
    uint8_t hintBits;      // BC1/ETC1/ETC2 transcoding hints, which RGBA decoding skips
    uint8_t endpointRange; // ASTC's BISE range index of the endpoints
    uint8_t weightBits;    // per weight; the anchor texels' have one bit less
    uint8_t subsets;
    uint8_t planes;
    Channels channels;
};

// UASTC's modes 0-18 (the specification's mode table). Mode 8 is the solid colour block;
// its other fields are unused.
constexpr std::array<Mode, 19> kModes = {{
    {1, 4, 15, 19, 4, 1, 1, Channels::Rgb},   // 0
    {53, 6, 15, 20, 2, 1, 1, Channels::Rgb},  // 1
    {29, 5, 15, 8, 3, 2, 1, Channels::Rgb},   // 2
    {3, 5, 15, 7, 2, 3, 1, Channels::Rgb},    // 3
    {19, 5, 15, 12, 2, 2, 1, Channels::Rgb},  // 4
    {11, 5, 15, 20, 3, 1, 1, Channels::Rgb},  // 5
    {27, 5, 15, 18, 2, 1, 2, Channels::Rgb},  // 6
    {7, 5, 15, 12, 2, 2, 1, Channels::Rgb},   // 7
    {23, 5, 0, 0, 0, 0, 0, Channels::Rgba},   // 8
    {15, 5, 23, 8, 2, 2, 1, Channels::Rgba},  // 9
    {2, 3, 17, 13, 4, 1, 1, Channels::Rgba},  // 10
    {0, 2, 17, 13, 2, 1, 2, Channels::Rgba},  // 11
    {6, 3, 17, 19, 3, 1, 1, Channels::Rgba},  // 12
    {31, 5, 23, 20, 1, 1, 2, Channels::Rgba}, // 13
    {13, 5, 23, 20, 2, 1, 1, Channels::Rgba}, // 14
    {5, 7, 23, 20, 4, 1, 1, Channels::La},    // 15
    {21, 6, 23, 20, 2, 2, 1, Channels::La},   // 16
    {37, 6, 23, 20, 2, 1, 2, Channels::La},   // 17
    {9, 4, 15, 11, 5, 1, 1, Channels::Rgb},   // 18
}};
constexpr uint32_t kSolidMode = 8;

// The mode each 7-bit value of the block's first bits names (-1: the reserved code 69).
std::array<int8_t, 128> modeByCode() {
    std::array<int8_t, 128> table{};
    table.fill(-1);
    for (uint32_t m = 0; m < kModes.size(); ++m) {
        const uint32_t step = 1u << kModes[m].codeBits;
        for (uint32_t code = kModes[m].code; code < 128; code += step)
            table[code] = int8_t(m);
    }
    return table;
}

// The partition patterns UASTC shares with BC7 and ASTC, texels in raster order, subset
// numbers as ASTC assigns them: 30 two-subset patterns (modes 2, 4, 9, 16), 11 three-subset
// patterns (mode 3), and 19 two-subset patterns of BC7's three-subset table (mode 7).
constexpr const char* kPatterns2[30] = {
    "0011001100110011", "0001000100010001", "1000100010001000", "0001001100110111",
    "1111111011101100", "0011011101111111", "1110110010000000", "1111111011001000",
    "0000000000010011", "1100100000000000", "0000000101111111", "1111111111101000",
    "1110100000000000", "1111111100000000", "0000111111111111", "1111111111110000",
    "1000111011111111", "1111111101110001", "0111001100010000", "0011000100000000",
    "0000100011001110", "1111111101110011", "1000110011001110", "0011000100010000",
    "1111011101110011", "0110011001100110", "1111000000001111", "1010101010101010",
    "1111000011110000", "1001001101101100"};
constexpr const char* kPatterns3[11] = {"0000000011221122", "1111111100002222", "1111000000002222",
                                        "1111222200000000", "1120112011201120", "0112011201120112",
                                        "0211021102110211", "2000200021112111", "2012201220122012",
                                        "1111000022221111", "0022001100110022"};
constexpr const char* kPatterns2Of3[19] = {
    "0000111100000000", "0010001000100010", "1100110010000000", "0000000100110011",
    "1111111100001111", "0100010001000100", "0001001111111111", "0111001100110011",
    "1100000000111100", "0111011100000000", "0000000011101110", "1100000000001100",
    "0111001100000000", "0000000111111111", "1111111111110110", "1100110011001000",
    "1111111110001000", "0011011011001000", "1111011100000000"};

const char* pattern(uint32_t mode, uint32_t index) {
    if (mode == 7)
        return index < 19 ? kPatterns2Of3[index] : nullptr;
    if (kModes[mode].subsets == 3)
        return index < 11 ? kPatterns3[index] : nullptr;
    return index < 30 ? kPatterns2[index] : nullptr;
}

// ASTC's integer sequence ranges (ASTC specification, table C.2.7) by index: trits, quints
// and plain bits of each value.
struct BiseRange {
    uint8_t trits, quints, bits;
};
constexpr std::array<BiseRange, 21> kRanges = {
    {{0, 0, 1}, {1, 0, 0}, {0, 0, 2}, {0, 1, 0}, {1, 0, 1}, {0, 0, 3}, {0, 1, 1},
     {1, 0, 2}, {0, 0, 4}, {0, 1, 2}, {1, 0, 3}, {0, 0, 5}, {0, 1, 3}, {1, 0, 4},
     {0, 0, 6}, {0, 1, 4}, {1, 0, 5}, {0, 0, 7}, {0, 1, 5}, {1, 0, 6}, {0, 0, 8}}};

// ASTC's colour endpoint unquantization (table C.2.16): the 9-bit B from the value's bits
// ('b' is bit 1, 'c' bit 2, ..., '0' a zero), most significant first, and the factor C.
struct Unquantization {
    const char* b;
    uint32_t c;
};
Unquantization tritUnquantization(uint32_t bits) {
    constexpr Unquantization table[7] = {{"", 0},           {"000000000", 204}, {"b000b0bb0", 93},
                                         {"cb000cbcb", 44}, {"dcb000dcb", 22},  {"edcb000ed", 11},
                                         {"fedcb000f", 5}};
    return table[bits];
}
Unquantization quintUnquantization(uint32_t bits) {
    constexpr Unquantization table[6] = {{"", 0},           {"000000000", 113}, {"b0000bb00", 54},
                                         {"cb0000cbc", 26}, {"dcb0000dc", 13},  {"edcb0000e", 6}};
    return table[bits];
}

uint32_t unquantizeEndpoint(uint32_t digit, uint32_t bits, const BiseRange& range) {
    if (range.trits == 0 && range.quints == 0) {
        // Plain bits: replicate them down to 8.
        uint32_t value = 0;
        for (int shift = 8 - range.bits; shift > -int(range.bits); shift -= range.bits)
            value |= shift >= 0 ? bits << shift : bits >> -shift;
        return value & 0xFF;
    }
    const Unquantization u =
        range.trits ? tritUnquantization(range.bits) : quintUnquantization(range.bits);
    uint32_t b = 0;
    for (const char* p = u.b; *p; ++p)
        b = b << 1 | (*p == '0' ? 0 : bits >> (*p - 'a') & 1);
    const uint32_t a = (bits & 1) ? 0x1FF : 0;
    const uint32_t t = (digit * u.c + b) ^ a;
    return (a & 0x80) | (t >> 2);
}

// UASTC packs an endpoint sequence as all its trit (or quint) groups first, each group a plain
// base-3 (base-5) number of 8 (7) bits, a short last group in fewer bits, then every value's
// plain bits in order.
void readEndpoints(BlockBits& bits, const BiseRange& range, uint32_t count, uint8_t* out) {
    uint32_t digits[18] = {};
    if (range.trits || range.quints) {
        const uint32_t base = range.trits ? 3 : 5;
        const uint32_t perGroup = range.trits ? 5 : 3;
        // Bits for a group of 1..perGroup digits: ceil(n * log2(base)).
        constexpr uint32_t tritGroupBits[6] = {0, 2, 4, 5, 7, 8};
        constexpr uint32_t quintGroupBits[4] = {0, 3, 5, 7};
        for (uint32_t first = 0; first < count; first += perGroup) {
            const uint32_t n = std::min(perGroup, count - first);
            uint32_t group = bits.read(range.trits ? tritGroupBits[n] : quintGroupBits[n]);
            for (uint32_t i = 0; i < n; ++i, group /= base)
                digits[first + i] = group % base;
        }
    }
    for (uint32_t i = 0; i < count; ++i)
        out[i] = uint8_t(unquantizeEndpoint(digits[i], bits.read(range.bits), range));
}

// ASTC's weight unquantization for plain-bit weights: replicate to 6 bits, then 0..64.
uint32_t unquantizeWeight(uint32_t value, uint32_t bits) {
    uint32_t w = 0;
    for (int shift = 6 - int(bits); shift > -int(bits); shift -= int(bits))
        w |= shift >= 0 ? value << shift : value >> -shift;
    w &= 0x3F;
    return w > 32 ? w + 1 : w;
}

// ASTC's LDR interpolation of one channel (linear, not sRGB: endpoints widened by
// replication, the 16-bit result's high byte).
uint8_t interpolate(uint32_t low, uint32_t high, uint32_t weight) {
    low = low << 8 | low;
    high = high << 8 | high;
    return uint8_t(((low * (64 - weight) + high * weight + 32) >> 6) >> 8);
}

} // namespace

int uastcBlockMode(const uint8_t block[16]) {
    static const std::array<int8_t, 128> kModeByCode = modeByCode();
    return kModeByCode[block[0] & 0x7F];
}

std::string decodeUastcBlock(const uint8_t block[16], uint8_t rgba[64]) {
    BlockBits bits(block);
    const int modeIndex = uastcBlockMode(block);
    if (modeIndex < 0)
        return "UASTC block uses the reserved mode code " + std::to_string(block[0] & 0x7F);
    const Mode& mode = kModes[size_t(modeIndex)];
    bits.skip(mode.codeBits);
    if (uint32_t(modeIndex) == kSolidMode) {
        const uint8_t color[4] = {uint8_t(bits.read(8)), uint8_t(bits.read(8)),
                                  uint8_t(bits.read(8)), uint8_t(bits.read(8))};
        for (int texel = 0; texel < 16; ++texel)
            for (int c = 0; c < 4; ++c)
                rgba[texel * 4 + c] = color[c];
        return {};
    }
    bits.skip(mode.hintBits);

    // The dual-plane modes name the channel their second weight plane drives; the
    // luminance-alpha one always drives alpha with it.
    uint32_t secondPlaneChannel = 4; // none
    if (mode.planes == 2)
        secondPlaneChannel = mode.channels == Channels::La ? 3 : bits.read(2);

    const char* subsetOf = nullptr;
    if (mode.subsets > 1) {
        const uint32_t index = bits.read(mode.subsets == 3 ? 4 : 5);
        subsetOf = pattern(uint32_t(modeIndex), index);
        if (!subsetOf)
            return "UASTC mode " + std::to_string(modeIndex) + " block names partition pattern " +
                   std::to_string(index) + ", past its table";
    }

    const uint32_t valuesPerEndpointPair = mode.channels == Channels::Rgb    ? 6
                                           : mode.channels == Channels::Rgba ? 8
                                                                             : 4;
    uint8_t values[18];
    readEndpoints(bits, kRanges[mode.endpointRange], valuesPerEndpointPair * mode.subsets, values);
    // Endpoint pairs per subset as RGBA: the values run low, high per channel.
    uint8_t low[3][4], high[3][4];
    for (uint32_t s = 0; s < mode.subsets; ++s) {
        const uint8_t* v = values + s * valuesPerEndpointPair;
        for (uint32_t c = 0; c < 4; ++c) {
            uint32_t from = c; // the channel whose values this one takes
            if (mode.channels == Channels::La)
                from = c < 3 ? 0 : 1;
            if (mode.channels == Channels::Rgb && c == 3) {
                low[s][c] = high[s][c] = 255;
                continue;
            }
            low[s][c] = v[2 * from];
            high[s][c] = v[2 * from + 1];
        }
    }

    // Each subset's first texel (its anchor) stores its weights with one bit less.
    bool anchor[16] = {};
    if (!subsetOf) {
        anchor[0] = true;
    } else {
        bool seen[3] = {};
        for (int texel = 0; texel < 16; ++texel) {
            const int s = subsetOf[texel] - '0';
            if (!seen[s])
                anchor[texel] = seen[s] = true;
        }
    }
    uint32_t weights[16][2] = {};
    for (int texel = 0; texel < 16; ++texel)
        for (uint32_t plane = 0; plane < mode.planes; ++plane)
            weights[texel][plane] = unquantizeWeight(
                bits.read(mode.weightBits - (anchor[texel] ? 1 : 0)), mode.weightBits);

    for (int texel = 0; texel < 16; ++texel) {
        const int s = subsetOf ? subsetOf[texel] - '0' : 0;
        for (uint32_t c = 0; c < 4; ++c) {
            const uint32_t w = weights[texel][c == secondPlaneChannel ? 1 : 0];
            rgba[texel * 4 + c] = interpolate(low[s][c], high[s][c], w);
        }
    }
    return {};
}

} // namespace penumbra
