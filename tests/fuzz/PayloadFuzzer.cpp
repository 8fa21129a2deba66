// libFuzzer entry point that mutates compressed payloads inside valid files. The container
// files (the .gltf files of tests/data/compressed and tests/fuzz/payload-containers) are read
// once; each holds "slots": a Draco primitive's bufferView, a
// meshopt bufferView's compressed range, a WebP, AVIF or KTX2 image's bufferView. An input is one
// byte that picks the slot and the payload bytes, spliced into that slot as a new data-URI
// buffer; the JSON around it stays valid, so every mutation reaches the decoder instead of
// dying in the JSON or container checks. LoaderFuzzer.cpp fuzzes whole files.
//
// The first byte is the slot's number among all slots (sorted by file), so a saved input means
// the same in the libFuzzer binary and in the CTest replay. The fuzzer's custom mutator
// mutates the payload bytes only and keeps the slot, one of the kind chosen by
// PENUMBRA_PAYLOAD_KIND=draco|meshopt|webp|avif|ktx2 (all when unset). PENUMBRA_PAYLOAD_SEEDS=DIR
// writes one seed input per chosen slot (the container's own payload) into DIR at start-up
// (scripts/fuzz-payloads.sh uses both).

#include "FuzzOptions.h"
#include "scenegraph/DataUri.h"
#include "scenegraph/GltfLoader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct Slot {
    const json* container = nullptr;
    std::string kind;          // draco, meshopt, webp, avif, ktx2, image
    json::json_pointer target; // the object whose buffer/byteOffset/byteLength is the payload
    std::vector<uint8_t> seed; // the container's own payload
};

struct Containers {
    std::vector<json> files;
    std::vector<Slot> slots;    // every slot; an input's first byte modulo their number
    std::vector<size_t> chosen; // the slots of PENUMBRA_PAYLOAD_KIND
};

std::vector<uint8_t> bufferBytes(const json& doc, size_t index) {
    const std::string uri = doc["buffers"].at(index).value("uri", "");
    return penumbra::decodeDataUri(uri, size_t(1) << 26).bytes;
}

std::vector<uint8_t> rangeBytes(const json& doc, const json& range) {
    const std::vector<uint8_t> buffer = bufferBytes(doc, range.at("buffer").get<size_t>());
    const size_t offset = range.value("byteOffset", size_t(0));
    const size_t length = range.at("byteLength").get<size_t>();
    if (offset + length > buffer.size())
        return {};
    return {buffer.begin() + long(offset), buffer.begin() + long(offset + length)};
}

std::string imageKind(const json& image) {
    const std::string type = image.value("mimeType", "");
    return type == "image/webp"   ? "webp"
           : type == "image/avif" ? "avif"
           : type == "image/ktx2" ? "ktx2"
                                  : "image";
}

void addSlots(const json& doc, std::vector<Slot>& slots) {
    const auto add = [&](const std::string& kind, const std::string& pointer) {
        json::json_pointer target(pointer);
        slots.push_back({&doc, kind, target, rangeBytes(doc, doc.at(target))});
    };
    if (doc.contains("meshes"))
        for (size_t m = 0; m < doc["meshes"].size(); ++m)
            for (const json& prim : doc["meshes"][m].value("primitives", json::array())) {
                const json* draco = prim.contains("extensions") && prim["extensions"].contains(
                                                                       "KHR_draco_mesh_compression")
                                        ? &prim["extensions"]["KHR_draco_mesh_compression"]
                                        : nullptr;
                if (draco)
                    add("draco",
                        "/bufferViews/" + std::to_string(draco->at("bufferView").get<int>()));
            }
    if (doc.contains("bufferViews"))
        for (size_t v = 0; v < doc["bufferViews"].size(); ++v) {
            const json& view = doc["bufferViews"][v];
            for (const char* name : {"EXT_meshopt_compression", "KHR_meshopt_compression"})
                if (view.contains("extensions") && view["extensions"].contains(name))
                    add("meshopt", "/bufferViews/" + std::to_string(v) + "/extensions/" + name);
        }
    if (doc.contains("images"))
        for (const json& image : doc["images"])
            if (image.contains("bufferView"))
                add(imageKind(image),
                    "/bufferViews/" + std::to_string(image["bufferView"].get<int>()));
}

Containers loadContainers() {
    Containers out;
    std::vector<fs::path> paths;
    const fs::path source = PENUMBRA_SOURCE_DIR;
    for (const fs::path& folder :
         {source / "tests/data/compressed", source / "tests/fuzz/payload-containers"})
        if (fs::is_directory(folder))
            for (const auto& entry : fs::directory_iterator(folder))
                if (entry.path().extension() == ".gltf")
                    paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end()); // slot numbers stay put between runs
    out.files.reserve(paths.size());       // slots point into it
    for (const fs::path& path : paths) {
        std::ifstream in(path);
        out.files.push_back(json::parse(in));
        addSlots(out.files.back(), out.slots);
    }
    const char* kind = std::getenv("PENUMBRA_PAYLOAD_KIND");
    for (size_t i = 0; i < out.slots.size() && i < 256; ++i)
        if (!kind || out.slots[i].kind == kind)
            out.chosen.push_back(i);
    if (out.chosen.empty()) {
        std::fprintf(stderr, "payload fuzzer: no container slot of kind %s\n",
                     kind ? kind : "(any)");
        std::exit(1);
    }
    return out;
}

const Containers& containers() {
    static const Containers loaded = loadContainers();
    return loaded;
}

void writeSeeds(const char* folder) {
    const Containers& c = containers();
    fs::create_directories(folder);
    for (size_t i : c.chosen) {
        const Slot& slot = c.slots[i];
        std::ofstream out(fs::path(folder) / (slot.kind + "-" + std::to_string(i)),
                          std::ios::binary);
        out.put(char(i));
        out.write(reinterpret_cast<const char*>(slot.seed.data()),
                  std::streamsize(slot.seed.size()));
    }
}

fs::path emptyFolder() {
    static const fs::path folder = [] {
        auto dir = fs::temp_directory_path() / "penumbra-fuzz-empty";
        fs::create_directories(dir);
        return dir;
    }();
    return folder;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (const char* folder = std::getenv("PENUMBRA_PAYLOAD_SEEDS"))
        writeSeeds(folder);
    return 0;
}

#ifdef PENUMBRA_LIBFUZZER
extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

// Keeps the first byte on a chosen slot and lets libFuzzer mutate the payload after it.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize,
                                          unsigned int seed) {
    const Containers& c = containers();
    if (maxSize < 2)
        return size;
    if (size == 0) {
        data[0] = 0;
        size = 1;
    }
    const size_t slot = data[0] % c.slots.size();
    if (std::find(c.chosen.begin(), c.chosen.end(), slot) == c.chosen.end())
        data[0] = uint8_t(c.chosen[seed % c.chosen.size()]);
    return 1 + LLVMFuzzerMutate(data + 1, size - 1, maxSize - 1);
}
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    const auto& slots = containers().slots;
    const Slot& slot = slots[data[0] % slots.size()];
    const std::span<const uint8_t> payload(data + 1, size - 1);

    json doc = *slot.container;
    doc["buffers"].push_back(
        {{"byteLength", payload.size()},
         {"uri", "data:application/octet-stream;base64," + penumbra::encodeBase64(payload)}});
    json& target = doc.at(slot.target);
    target["buffer"] = doc["buffers"].size() - 1;
    target["byteOffset"] = 0;
    target["byteLength"] = payload.size();
    const std::string text = doc.dump();

    static const penumbra::LoadOptions options = penumbra::fuzz::fuzzOptions();
    penumbra::LoadReport report;
    auto scene =
        penumbra::loadGltfFromMemory({reinterpret_cast<const uint8_t*>(text.data()), text.size()},
                                     emptyFolder(), "payload.gltf", report, options);
    if (scene)
        (void)scene->triangleCount();
    return 0;
}
