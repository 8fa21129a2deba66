#include "Etc1sDecoder.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace penumbra {
namespace {

// Bad BasisLZ data; caught in decodeEtc1sLevel, which returns its message.
struct Etc1sError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A BasisLZ bit stream: read from each byte's least significant bit on.
class BitStream {
public:
    BitStream(const uint8_t* data, size_t size, const char* what)
        : data_(data), bits_(size * 8), what_(what) {}
    uint32_t read(uint32_t count) {
        if (count > bits_ - at_)
            throw Etc1sError(std::string(what_) + " ends early (at bit " + std::to_string(at_) +
                             " of " + std::to_string(bits_) + ")");
        uint32_t value = 0;
        for (uint32_t i = 0; i < count; ++i, ++at_)
            value |= uint32_t(data_[at_ >> 3] >> (at_ & 7) & 1) << i;
        return value;
    }
    const char* what() const { return what_; }

private:
    const uint8_t* data_;
    size_t bits_;
    size_t at_ = 0;
    const char* what_;
};

// A canonical Huffman code (codes of each length counted up from the previous length's end,
// symbols in order within a length), read one bit at a time, most significant code bit first.
class HuffmanCode {
public:
    static constexpr uint32_t kMaxCodeBits = 16;

    explicit HuffmanCode(const std::vector<uint8_t>& sizes) {
        for (uint8_t size : sizes)
            ++count_[size];
        count_[0] = 0;
        // Over-subscribed lengths (more codes than the bits hold) are not a prefix code.
        uint64_t room = 1;
        for (uint32_t bits = 1; bits <= kMaxCodeBits; ++bits) {
            room <<= 1;
            if (count_[bits] > room)
                throw Etc1sError("Huffman table's code lengths are over-subscribed at " +
                                 std::to_string(bits) + " bits");
            room -= count_[bits];
        }
        uint32_t offset[kMaxCodeBits + 2] = {};
        for (uint32_t bits = 1; bits <= kMaxCodeBits; ++bits)
            offset[bits + 1] = offset[bits] + count_[bits];
        symbols_.resize(offset[kMaxCodeBits + 1]);
        for (size_t symbol = 0; symbol < sizes.size(); ++symbol)
            if (sizes[symbol])
                symbols_[offset[sizes[symbol]]++] = uint16_t(symbol);
    }

    uint32_t decode(BitStream& bits) const {
        uint32_t code = 0;  // the bits read so far
        uint32_t first = 0; // the first code of the current length
        uint32_t index = 0; // symbols_ index of that first code's symbol
        for (uint32_t length = 1; length <= kMaxCodeBits; ++length) {
            code |= bits.read(1);
            if (code - first < count_[length])
                return symbols_[index + code - first];
            index += count_[length];
            first = (first + count_[length]) << 1;
            code <<= 1;
        }
        throw Etc1sError(std::string(bits.what()) + " holds a code its Huffman table lacks");
    }

private:
    uint32_t count_[kMaxCodeBits + 1] = {};
    std::vector<uint16_t> symbols_;
};

// A Huffman table as BasisLZ stores it: the code lengths, themselves Huffman coded (with zero
// runs and repeats) by a 21-symbol code whose 3-bit lengths come first.
HuffmanCode readHuffmanCode(BitStream& bits) {
    constexpr uint32_t kSmallZeroRun = 17, kBigZeroRun = 18, kSmallRepeat = 19, kBigRepeat = 20;
    constexpr uint8_t kLengthCodeOrder[21] = {kSmallZeroRun,
                                              kBigZeroRun,
                                              kSmallRepeat,
                                              kBigRepeat,
                                              0,
                                              8,
                                              7,
                                              9,
                                              6,
                                              10,
                                              5,
                                              11,
                                              4,
                                              12,
                                              3,
                                              13,
                                              2,
                                              14,
                                              1,
                                              15,
                                              16};
    const uint32_t symbolCount = bits.read(14);
    const uint32_t lengthCodeCount = bits.read(5);
    if (lengthCodeCount > 21)
        throw Etc1sError(std::string(bits.what()) + " Huffman table has " +
                         std::to_string(lengthCodeCount) + " code-length codes (at most 21)");
    std::vector<uint8_t> lengthCodeSizes(21, 0);
    for (uint32_t i = 0; i < lengthCodeCount; ++i)
        lengthCodeSizes[kLengthCodeOrder[i]] = uint8_t(bits.read(3));
    const HuffmanCode lengthCode(lengthCodeSizes);

    std::vector<uint8_t> sizes;
    sizes.reserve(symbolCount);
    while (sizes.size() < symbolCount) {
        const uint32_t code = lengthCode.decode(bits);
        uint32_t run = 1;
        uint8_t size = uint8_t(code);
        if (code == kSmallZeroRun || code == kBigZeroRun) {
            run = code == kSmallZeroRun ? 3 + bits.read(3) : 11 + bits.read(7);
            size = 0;
        } else if (code == kSmallRepeat || code == kBigRepeat) {
            if (sizes.empty() || sizes.back() == 0)
                throw Etc1sError(std::string(bits.what()) +
                                 " Huffman table repeats a code length before any non-zero one");
            run = code == kSmallRepeat ? 3 + bits.read(2) : 7 + bits.read(7);
            size = sizes.back();
        }
        if (run > symbolCount - sizes.size())
            throw Etc1sError(std::string(bits.what()) +
                             " Huffman table's code lengths run past its " +
                             std::to_string(symbolCount) + " symbols");
        sizes.insert(sizes.end(), run, size);
    }
    return HuffmanCode(sizes);
}

// BasisLZ's variable-length count: chunks of `chunkBits`, each followed by a continue bit.
uint32_t readVariableLength(BitStream& bits, uint32_t chunkBits) {
    uint32_t value = 0;
    for (uint32_t shift = 0;; shift += chunkBits) {
        if (shift >= 32)
            throw Etc1sError(std::string(bits.what()) + " holds a count longer than 32 bits");
        const uint32_t chunk = bits.read(chunkBits + 1);
        value |= (chunk & ((1u << chunkBits) - 1)) << shift;
        if (!(chunk >> chunkBits))
            return value;
    }
}

struct Endpoint {
    uint8_t color5[3];
    uint8_t intensity; // ETC1 modifier table, 0-7
};

// Four rows of four 2-bit selectors, each row a byte from its least significant bits on.
struct Selector {
    uint8_t rows[4];
};

std::vector<Endpoint> readEndpoints(const BasisLzGlobals& globals) {
    BitStream bits(globals.endpoints.data(), globals.endpoints.size(), "BasisLZ endpoint codebook");
    const HuffmanCode colorDelta[3] = {readHuffmanCode(bits), readHuffmanCode(bits),
                                       readHuffmanCode(bits)};
    const HuffmanCode intensityDelta = readHuffmanCode(bits);
    const bool grayscale = bits.read(1);
    std::vector<Endpoint> endpoints(globals.endpointCount);
    uint8_t previous[3] = {16, 16, 16};
    uint32_t previousIntensity = 0;
    for (Endpoint& e : endpoints) {
        e.intensity = uint8_t((previousIntensity + intensityDelta.decode(bits)) & 7);
        previousIntensity = e.intensity;
        for (int c = 0; c < (grayscale ? 1 : 3); ++c) {
            // The delta's table depends on where the previous value lies: 0-9, 10-21, 22-31.
            const int table = previous[c] <= 9 ? 0 : previous[c] <= 21 ? 1 : 2;
            previous[c] = uint8_t((previous[c] + colorDelta[table].decode(bits)) & 31);
            e.color5[c] = previous[c];
        }
        if (grayscale)
            e.color5[1] = e.color5[2] = e.color5[0];
    }
    return endpoints;
}

std::vector<Selector> readSelectors(const BasisLzGlobals& globals) {
    BitStream bits(globals.selectors.data(), globals.selectors.size(), "BasisLZ selector codebook");
    if (bits.read(1))
        throw Etc1sError("BasisLZ selector codebook uses the global selector palette, which "
                         "KTX2 does not allow");
    if (bits.read(1))
        throw Etc1sError("BasisLZ selector codebook uses hybrid selectors, which KTX2 does "
                         "not allow");
    std::vector<Selector> selectors(globals.selectorCount);
    if (bits.read(1)) { // raw
        for (Selector& s : selectors)
            for (uint8_t& row : s.rows)
                row = uint8_t(bits.read(8));
        return selectors;
    }
    // The first entry raw, each later row the previous entry's row XOR a Huffman-coded byte.
    const HuffmanCode delta = readHuffmanCode(bits);
    for (size_t i = 0; i < selectors.size(); ++i)
        for (int row = 0; row < 4; ++row) {
            if (i == 0) {
                selectors[i].rows[row] = uint8_t(bits.read(8));
                continue;
            }
            const uint32_t d = delta.decode(bits);
            if (d > 255)
                throw Etc1sError("BasisLZ selector codebook delta symbol " + std::to_string(d) +
                                 " is not a byte");
            selectors[i].rows[row] = uint8_t(selectors[i - 1].rows[row] ^ d);
        }
    return selectors;
}

// The tables every slice shares.
struct SliceTables {
    HuffmanCode endpointPrediction, endpointDelta, selector, selectorRunLength;
    uint32_t selectorHistorySize;
};

SliceTables readSliceTables(const BasisLzGlobals& globals) {
    BitStream bits(globals.tables.data(), globals.tables.size(), "BasisLZ slice tables");
    HuffmanCode prediction = readHuffmanCode(bits);
    HuffmanCode delta = readHuffmanCode(bits);
    HuffmanCode selector = readHuffmanCode(bits);
    HuffmanCode runLength = readHuffmanCode(bits);
    const uint32_t historySize = bits.read(13);
    return {std::move(prediction), std::move(delta), std::move(selector), std::move(runLength),
            historySize};
}

// Recently used selector indices, approximately most recent first: a new index goes in at a
// rover in the buffer's second half, a reused one swaps halfway towards the front.
class SelectorHistory {
public:
    explicit SelectorHistory(uint32_t size) : values_(size, 0), rover_(size / 2) {}
    uint32_t size() const { return uint32_t(values_.size()); }
    void add(uint16_t index) {
        values_[rover_] = index;
        if (++rover_ == values_.size())
            rover_ = values_.size() / 2;
    }
    uint16_t use(uint32_t position) {
        const uint16_t value = values_[position];
        if (position)
            std::swap(values_[position / 2], values_[position]);
        return value;
    }

private:
    std::vector<uint16_t> values_;
    size_t rover_;
};

// ETC1's intensity modifier tables, in selector order.
constexpr int kModifiers[8][4] = {{-8, -2, 2, 8},       {-17, -5, 5, 17},    {-29, -9, 9, 29},
                                  {-42, -13, 13, 42},   {-60, -18, 18, 60},  {-80, -24, 24, 80},
                                  {-106, -33, 33, 106}, {-183, -47, 47, 183}};

// An ETC1S block is ETC1 with both halves alike: one 5-bit colour (widened to 8 bits by
// replication) plus one modifier table, each selector picking a modifier.
void writeBlock(const Endpoint& e, const Selector& s, uint32_t blockX, uint32_t blockY,
                bool alphaSlice, Ktx2Image& image) {
    uint8_t colors[4][3];
    for (int sel = 0; sel < 4; ++sel)
        for (int c = 0; c < 3; ++c) {
            const int base = e.color5[c] << 3 | e.color5[c] >> 2;
            colors[sel][c] = uint8_t(std::clamp(base + kModifiers[e.intensity][sel], 0, 255));
        }
    for (uint32_t y = 0; y < 4 && blockY * 4 + y < image.height; ++y)
        for (uint32_t x = 0; x < 4 && blockX * 4 + x < image.width; ++x) {
            const uint8_t* color = colors[s.rows[y] >> (2 * x) & 3];
            uint8_t* texel =
                &image.rgba[(size_t(blockY * 4 + y) * image.width + blockX * 4 + x) * 4];
            if (alphaSlice) {
                texel[3] = color[1]; // the alpha slice carries alpha in green
            } else {
                texel[0] = color[0];
                texel[1] = color[1];
                texel[2] = color[2];
            }
        }
}

class SliceDecoder {
public:
    SliceDecoder(const BasisLzGlobals& globals)
        : endpoints_(readEndpoints(globals)), selectors_(readSelectors(globals)),
          tables_(readSliceTables(globals)) {}

    // One slice (the RGB or alpha half of an image): per 2x2 block group a Huffman-coded
    // prediction symbol says, for each block, whether its endpoint index repeats the left,
    // upper or upper-left block's or comes as a delta from the previous one; then each block's
    // selector index comes from the codebook, the history buffer, or a run of its front.
    void decode(const uint8_t* data, size_t size, bool alphaSlice, Ktx2Image& image) const {
        BitStream bits(data, size, alphaSlice ? "BasisLZ alpha slice" : "BasisLZ RGB slice");
        const uint32_t blocksX = (image.width + 3) / 4;
        const uint32_t blocksY = (image.height + 3) / 4;
        const uint32_t endpointCount = uint32_t(endpoints_.size());
        const uint32_t selectorCount = uint32_t(selectors_.size());
        const uint32_t historyRunSymbol = selectorCount + tables_.selectorHistorySize;
        constexpr uint32_t kRepeatPredictionSymbol = 256;
        SelectorHistory history(tables_.selectorHistorySize);

        // Per column, for this row pair: the endpoint index of the row above and the
        // prediction bits the odd row below takes from the even row's symbol.
        std::vector<uint32_t> aboveEndpoint[2] = {std::vector<uint32_t>(blocksX),
                                                  std::vector<uint32_t>(blocksX)};
        std::vector<uint32_t> lowerPrediction(blocksX);
        uint32_t predictionBits = 0, previousPredictionSymbol = 0, predictionRepeats = 0;
        uint32_t previousEndpoint = 0, selectorRun = 0;

        for (uint32_t by = 0; by < blocksY; ++by) {
            std::vector<uint32_t>& current = aboveEndpoint[by & 1];
            const std::vector<uint32_t>& above = aboveEndpoint[(by & 1) ^ 1];
            for (uint32_t bx = 0; bx < blocksX; ++bx) {
                if ((bx & 1) == 0) {
                    if ((by & 1) == 0) {
                        if (predictionRepeats) {
                            --predictionRepeats;
                            predictionBits = previousPredictionSymbol;
                        } else {
                            const uint32_t symbol = tables_.endpointPrediction.decode(bits);
                            if (symbol == kRepeatPredictionSymbol) {
                                predictionRepeats = readVariableLength(bits, 4) + 3 - 1;
                                predictionBits = previousPredictionSymbol;
                            } else if (symbol > kRepeatPredictionSymbol) {
                                throw Etc1sError(std::string(bits.what()) +
                                                 " endpoint prediction symbol " +
                                                 std::to_string(symbol) + " is past 256");
                            } else {
                                predictionBits = previousPredictionSymbol = symbol;
                            }
                        }
                        lowerPrediction[bx] = predictionBits >> 4;
                    } else {
                        predictionBits = lowerPrediction[bx];
                    }
                }
                const uint32_t prediction = predictionBits & 3;
                predictionBits >>= 2;

                uint32_t endpoint = 0;
                const auto where = [&] {
                    return std::string(bits.what()) + " block (" + std::to_string(bx) + ", " +
                           std::to_string(by) + ")";
                };
                if (prediction == 0) { // the left block's
                    if (bx == 0)
                        throw Etc1sError(where() + " repeats the endpoint of a block left of it");
                    endpoint = previousEndpoint;
                } else if (prediction == 1) { // the upper block's
                    if (by == 0)
                        throw Etc1sError(where() + " repeats the endpoint of a block above it");
                    endpoint = above[bx];
                } else if (prediction == 2) { // the upper-left block's
                    if (bx == 0 || by == 0)
                        throw Etc1sError(where() +
                                         " repeats the endpoint of a block above-left of it");
                    endpoint = above[bx - 1];
                } else {
                    const uint32_t delta = tables_.endpointDelta.decode(bits);
                    endpoint = previousEndpoint + delta;
                    if (endpoint >= endpointCount)
                        endpoint -= endpointCount;
                    if (endpoint >= endpointCount)
                        throw Etc1sError(where() + " endpoint delta " + std::to_string(delta) +
                                         " is past the codebook's " +
                                         std::to_string(endpointCount) + " entries");
                }
                current[bx] = previousEndpoint = endpoint;

                uint32_t symbol = selectorCount; // the front of the history
                if (selectorRun) {
                    --selectorRun;
                } else {
                    symbol = tables_.selector.decode(bits);
                    if (symbol == historyRunSymbol) {
                        const uint32_t run = tables_.selectorRunLength.decode(bits);
                        constexpr uint32_t kLongRun = 63;
                        selectorRun = 3 + (run == kLongRun ? readVariableLength(bits, 7) : run) - 1;
                        symbol = selectorCount;
                    } else if (symbol > historyRunSymbol) {
                        throw Etc1sError(where() + " selector symbol " + std::to_string(symbol) +
                                         " is past the codebook and history");
                    }
                }
                uint32_t selector = symbol;
                if (symbol >= selectorCount) {
                    const uint32_t position = symbol - selectorCount;
                    if (position >= history.size())
                        throw Etc1sError(where() + " uses selector history entry " +
                                         std::to_string(position) + " of " +
                                         std::to_string(history.size()));
                    selector = history.use(position);
                } else if (history.size()) {
                    history.add(uint16_t(symbol));
                }
                writeBlock(endpoints_[endpoint], selectors_[selector], bx, by, alphaSlice, image);
            }
        }
    }

private:
    std::vector<Endpoint> endpoints_;
    std::vector<Selector> selectors_;
    SliceTables tables_;
};

} // namespace

std::string decodeEtc1sLevel(const Ktx2Texture& texture, uint32_t level,
                             std::vector<Ktx2Image>& images) {
    try {
        for (const auto& [key, value] : texture.keyValues)
            if (key == "KTXanimData")
                throw Etc1sError("KTX2 KTXanimData: ETC1S video (frames that refer to the "
                                 "previous one) is not a glTF texture");
        const SliceDecoder decoder(texture.basisLz);
        const std::vector<uint8_t>& data = texture.levels[level];
        for (uint32_t i = 0; i < texture.imagesPerLevel(); ++i) {
            const uint32_t index = level * texture.imagesPerLevel() + i;
            const Etc1sImageDesc& desc = texture.basisLz.images[index];
            decoder.decode(data.data() + desc.rgbSliceOffset, desc.rgbSliceLength, false,
                           images[i]);
            if (texture.hasAlpha)
                decoder.decode(data.data() + desc.alphaSliceOffset, desc.alphaSliceLength, true,
                               images[i]);
        }
    } catch (const Etc1sError& e) {
        return "KTX2 level " + std::to_string(level) + ": " + e.what();
    }
    return {};
}

} // namespace penumbra
