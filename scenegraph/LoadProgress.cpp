#include "LoadProgress.h"

#include <algorithm>

namespace penumbra {

namespace {
// Layout of the packed word: stage in bits 56..63, done in 28..55, total in 0..27.
constexpr uint64_t kCountMask = (uint64_t(1) << 28) - 1;
} // namespace

const char* loadStageName(LoadStage stage) {
    switch (stage) {
    case LoadStage::Reading:
        return "reading";
    case LoadStage::DecodingImages:
        return "decoding images";
    case LoadStage::BuildingMeshes:
        return "building meshes";
    case LoadStage::Finishing:
        return "finishing";
    case LoadStage::Done:
        return "done";
    }
    return "?";
}

uint64_t LoadProgress::pack(Snapshot s) {
    return uint64_t(s.stage) << 56 | (uint64_t(s.done) & kCountMask) << 28 |
           (uint64_t(s.total) & kCountMask);
}

LoadProgress::Snapshot LoadProgress::unpack(uint64_t word) {
    return {LoadStage(word >> 56), uint32_t(word >> 28 & kCountMask), uint32_t(word & kCountMask)};
}

void LoadProgress::begin(LoadStage stage, size_t total) {
    const uint32_t clamped = uint32_t(std::min<size_t>(total, kCountMask));
    mState.store(pack({stage, 0, clamped}), std::memory_order_relaxed);
}

void LoadProgress::step() {
    // Only the loading thread writes, so read-modify-write needs no compare-exchange.
    Snapshot s = unpack(mState.load(std::memory_order_relaxed));
    if (s.done < kCountMask)
        ++s.done;
    mState.store(pack(s), std::memory_order_relaxed);
}

LoadProgress::Snapshot LoadProgress::snapshot() const {
    return unpack(mState.load(std::memory_order_relaxed));
}

} // namespace penumbra
