// libFuzzer entry point for the glTF loader: any bytes, as .gltf or .glb, must give a scene or
// an error message, never a crash, a hang, a sanitizer report or an out-of-memory.
// Built with clang's -fsanitize=fuzzer by the `fuzz` preset; ReplayMain.cpp runs the same
// function over saved inputs in the ordinary test build.

#include "FuzzOptions.h"
#include "scenegraph/GltfLoader.h"

#include <cstdint>
#include <filesystem>

namespace {

std::filesystem::path emptyFolder() {
    // External URIs resolve in an empty folder: the fuzzer explores the parser, not the disk.
    static const std::filesystem::path folder = [] {
        auto dir = std::filesystem::temp_directory_path() / "penumbra-fuzz-empty";
        std::filesystem::create_directories(dir);
        return dir;
    }();
    return folder;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const penumbra::LoadOptions options = penumbra::fuzz::fuzzOptions();
    // The first byte picks the name, so the .glb-by-extension path is explored too.
    const char* name = size > 0 && (data[0] & 1) ? "input.glb" : "input.gltf";
    penumbra::LoadReport report;
    auto scene = penumbra::loadGltfFromMemory({data, size}, emptyFolder(), name, report, options);
    if (scene) {
        // Exercise what a frame does with the loaded data.
        for (double t : {0.0, 0.37, 1e6}) {
            scene->update(t);
        }
        (void)scene->worldBounds();
        (void)scene->triangleCount();
    }
    return 0;
}
