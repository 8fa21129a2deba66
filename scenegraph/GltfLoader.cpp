#include "GltfLoader.h"

#include "AccessorReader.h"
#include "AnimationImport.h"
#include "AssetPath.h"
#include "CameraImport.h"
#include "GlbContainer.h"
#include "GltfPrecheck.h"
#include "LightImport.h"
#include "LoadError.h"
#include "MaterialImport.h"
#include "MeshDecompression.h"
#include "MeshImport.h"
#include "NodeImport.h"
#include "ReferenceCheck.h"
#include "SkinImport.h"
#include "TextureImport.h"
#include "TinygltfInput.h"
#include "TinygltfParse.h"

#include <tiny_gltf.h>

#include <algorithm>

namespace penumbra {

const std::vector<std::string>& supportedExtensions() {
    static const std::vector<std::string> list = {
        "EXT_mesh_gpu_instancing",
        "EXT_meshopt_compression",
        "EXT_texture_avif",
        "EXT_texture_webp",
        "KHR_draco_mesh_compression",
        "KHR_lights_punctual",
        "KHR_materials_anisotropy",
        "KHR_materials_clearcoat",
        "KHR_materials_diffuse_transmission",
        "KHR_materials_dispersion",
        "KHR_materials_emissive_strength",
        "KHR_materials_ior",
        "KHR_materials_iridescence",
        "KHR_materials_sheen",
        "KHR_materials_specular",
        "KHR_materials_transmission",
        "KHR_materials_unlit",
        "KHR_materials_variants",
        "KHR_materials_volume",
        "KHR_mesh_quantization",
        "KHR_meshopt_compression",
        "KHR_texture_basisu",
        "KHR_texture_transform",
    };
    return list;
}

namespace {

namespace fs = std::filesystem;

// Our scene from tinygltf's model, one object kind after another, each kind after those it
// refers to (a material's textures, a node's mesh); the order also decides which of several
// errors a file reports.
Scene importModel(const tinygltf::Model& model, const AccessorNotes& notes,
                  const std::vector<std::string>& imageProblems,
                  std::vector<std::vector<std::vector<uint8_t>>>& imageMipLevels,
                  const LoadOptions& options, std::vector<std::string>& warnings) {
    const AccessorReader accessors(model, options.limits, notes);
    Scene scene;
    scene.images = importImages(model, imageProblems, warnings);
    for (size_t i = 0; i < imageMipLevels.size() && i < scene.images.size(); ++i)
        if (scene.images[i].decoded())
            scene.images[i].mipLevels = std::move(imageMipLevels[i]);
    scene.textures = importTextures(model, imageProblems, warnings);
    scene.materials = importMaterials(model, scene.textures, scene.images, warnings);
    scene.materialVariants = importMaterialVariantNames(model, warnings);
    if (options.progress)
        options.progress->begin(LoadStage::BuildingMeshes, model.meshes.size());
    scene.meshes = importMeshes(model, accessors, scene.materials, warnings, options.progress);
    if (options.progress)
        options.progress->begin(LoadStage::Finishing, 0);
    scene.cameras = importCameras(model, warnings);
    ImportedLights lights = importLights(model, warnings);
    scene.lights = std::move(lights.lights);
    importNodes(model, accessors, lights.byFileIndex, scene);
    importAnimations(model, accessors, scene, warnings);
    scene.sceneRoots = importSceneRoots(model, scene.nodeCount());
    scene.skins = importSkins(model, accessors, scene.nodeCount());
    checkSkinnedMeshes(scene);
    const std::string problem = scene.finalize();
    if (!problem.empty())
        throw LoadError(problem);
    if (model.defaultScene >= 0) {
        if (size_t(model.defaultScene) >= scene.sceneRoots.size())
            throw LoadError("scene " + std::to_string(model.defaultScene) +
                            " (the default) does not exist");
        if (std::string problem = scene.setActiveScene(size_t(model.defaultScene));
            !problem.empty())
            throw LoadError(problem); // not reached: the index was checked above
    }
    return scene;
}

// The one loading path: bytes of a .gltf or .glb whose external files live in `folder`.
Scene loadFromBytes(const std::vector<uint8_t>& bytes, bool glbName, const fs::path& folder,
                    const LoadOptions& options, std::vector<std::string>& warnings) {
    // The magic decides; a .glb name with other bytes gets the GLB container's error.
    const bool glbMagic = bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4,
                                                          reinterpret_cast<const uint8_t*>("glTF"));
    const bool isGlb = glbMagic || glbName;
    GlbChunks chunks;
    if (isGlb)
        chunks = splitGlb(bytes, warnings);
    else
        chunks.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (chunks.json.starts_with("\xEF\xBB\xBF")) {
        // glTF 2.0, 3.2: "JSON MUST use UTF-8 encoding without BOM", and "client
        // implementations MAY ignore the presence of a byte order mark". The validator reports
        // it as an error in a GLB; a .gltf text file commonly gets one from an editor.
        if (isGlb)
            throw LoadError("GLB JSON chunk starts with a UTF-8 byte-order mark (glTF forbids it)");
        warnings.push_back("the JSON starts with a UTF-8 byte-order mark, which glTF forbids; "
                           "it is ignored");
        chunks.json.remove_prefix(3);
    }
    nlohmann::json doc =
        precheckJson(chunks.json, isGlb ? &chunks : nullptr, options.limits, warnings);
    checkReferences(doc);
    if (options.progress) {
        const auto images = doc.find("images");
        options.progress->begin(LoadStage::DecodingImages,
                                images != doc.end() && images->is_array() ? images->size() : 0);
    }
    TinygltfInput input =
        prepareTinygltfInput(std::move(doc), isGlb ? &chunks : nullptr, options.limits);

    tinygltf::Model model = parseWithTinygltf(input, folder, options, warnings);
    restoreAfterParse(input, model);
    AccessorNotes notes;
    notes.unknownTypes = std::move(input.unknownAccessorTypes);
    decompressMeshes(model, options.limits, notes);
    return importModel(model, notes, input.imageProblem, input.imageMipLevels, options, warnings);
}

// Runs `load`, turning every failure into report.error (prefixed with `name`) and prefixing
// warnings with the file name.
template <typename Load>
std::optional<Scene> reported(const std::string& name, const std::string& fileName,
                              LoadReport& report, const LoadOptions& options, Load&& load) {
    std::vector<std::string> warnings;
    std::optional<Scene> scene;
    if (options.progress)
        options.progress->begin(LoadStage::Reading, 0);
    try {
        scene = load(warnings);
    } catch (const LoadError& e) {
        report.error = name + ": " + e.what();
    } catch (const std::bad_alloc&) {
        report.error = name + ": out of memory while loading";
    } catch (const std::exception& e) {
        report.error = name + ": " + e.what();
    }
    for (auto& w : warnings)
        report.warnings.push_back(fileName + ": " + w);
    if (options.progress)
        options.progress->begin(LoadStage::Done, 0);
    return scene;
}

} // namespace

std::optional<Scene> loadGltf(const std::filesystem::path& path, LoadReport& report,
                              const LoadOptions& options) {
    return reported(path.string(), path.filename().string(), report, options, [&](auto& warnings) {
        const std::vector<uint8_t> bytes = readFile(path, options.limits.maxFileBytes);
        std::error_code ec;
        return loadFromBytes(bytes, path.extension() == ".glb",
                             fs::absolute(path, ec).parent_path(), options, warnings);
    });
}

std::optional<Scene> loadGltfFromMemory(std::span<const uint8_t> bytes,
                                        const std::filesystem::path& folder,
                                        const std::string& name, LoadReport& report,
                                        const LoadOptions& options) {
    return reported(name, name, report, options, [&](auto& warnings) {
        if (bytes.size() > options.limits.maxFileBytes)
            throw LoadError(std::to_string(bytes.size()) + " bytes exceed the limit of " +
                            std::to_string(options.limits.maxFileBytes));
        const std::vector<uint8_t> copy(bytes.begin(), bytes.end());
        return loadFromBytes(copy, fs::path(name).extension() == ".glb", folder, options, warnings);
    });
}

} // namespace penumbra
