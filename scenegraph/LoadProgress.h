#pragma once
// How far a load has come, read from another thread while loadGltf() runs (the viewer loads
// off its UI thread and draws this as a progress bar), and a request to stop it early.
//
//     LoadProgress progress;
//     LoadOptions options;
//     options.progress = &progress;
//     std::thread worker([&] { scene = loadGltf(path, report, options); });
//     ... progress.snapshot() on the UI thread, progress.requestCancel() to give up ...
//
// A cancelled load fails with the error "loading cancelled" at the next image or mesh.

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace penumbra {

enum class LoadStage : uint8_t {
    Reading,        // the file, its buffers and the JSON
    DecodingImages, // done/total: images
    BuildingMeshes, // done/total: meshes (accessors, generated normals and tangents)
    Finishing,      // nodes, animations, skins, bounds
    Done,
};

const char* loadStageName(LoadStage stage);

class LoadProgress {
public:
    struct Snapshot {
        LoadStage stage = LoadStage::Reading;
        uint32_t done = 0;
        uint32_t total = 0; // 0: the stage has no count
    };

    // The loader's side.
    void begin(LoadStage stage, size_t total);
    void step(); // one more item of the current stage done

    // Any thread. The three fields are one atomic word, so a snapshot never mixes two stages.
    Snapshot snapshot() const;
    void requestCancel() { mCancel.store(true, std::memory_order_relaxed); }
    bool cancelRequested() const { return mCancel.load(std::memory_order_relaxed); }

private:
    static uint64_t pack(Snapshot s);
    static Snapshot unpack(uint64_t word);

    std::atomic<uint64_t> mState{0};
    std::atomic<bool> mCancel{false};
};

} // namespace penumbra
