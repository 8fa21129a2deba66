#include "render/GpuScene.h"

#include "shaders/common/bindings.glsl"

#include <algorithm>
#include <cmath>

namespace penumbra {

namespace {

template <typename T>
void addAttribute(GpuPrimitive& gpu, GLuint attribute, const std::vector<T>& data,
                  GLint components) {
    if (data.empty())
        return;
    GlBuffer buffer = GlBuffer::create();
    glNamedBufferStorage(buffer.id(), GLsizeiptr(data.size() * sizeof(T)), data.data(), 0);
    const GLuint binding = GLuint(gpu.buffers.size());
    glVertexArrayVertexBuffer(gpu.vertexArray.id(), binding, buffer.id(), 0, sizeof(T));
    glVertexArrayAttribFormat(gpu.vertexArray.id(), attribute, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(gpu.vertexArray.id(), attribute, binding);
    glEnableVertexArrayAttrib(gpu.vertexArray.id(), attribute);
    gpu.buffers.push_back(std::move(buffer));
}

GLenum drawMode(PrimitiveMode mode) {
    switch (mode) {
    case PrimitiveMode::Points:
        return GL_POINTS;
    case PrimitiveMode::Lines:
        return GL_LINES;
    case PrimitiveMode::Triangles:
        break;
    }
    return GL_TRIANGLES;
}

GLint wrapMode(Wrap wrap) {
    switch (wrap) {
    case Wrap::ClampToEdge:
        return GL_CLAMP_TO_EDGE;
    case Wrap::MirroredRepeat:
        return GL_MIRRORED_REPEAT;
    case Wrap::Repeat:
        break;
    }
    return GL_REPEAT;
}

GLint minFilter(const Sampler& s) {
    const bool linear = s.minFilter == Filter::Linear;
    switch (s.mipFilter) {
    case MipFilter::None:
        return linear ? GL_LINEAR : GL_NEAREST;
    case MipFilter::Nearest:
        return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::Linear:
        break;
    }
    return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
}

GlBuffer storageBuffer(const void* data, size_t bytes, const char* label) {
    GlBuffer buffer = GlBuffer::create();
    buffer.label(label);
    glNamedBufferStorage(buffer.id(), GLsizeiptr(bytes), data, 0);
    return buffer;
}

// Skin influences and morph displacements of one primitive (shaders/common/skinning.glsl and
// morph.glsl read them by gl_VertexID).
void uploadDeformation(GpuPrimitive& gpu, const Primitive& primitive) {
    if (primitive.skinned()) {
        static_assert(sizeof(SkinInfluence) == 32, "std430 layout of SkinInfluence");
        gpu.influences =
            storageBuffer(primitive.influences.data(),
                          primitive.influences.size() * sizeof(SkinInfluence), "skin-influences");
        gpu.influenceSets = primitive.influenceSets;
    }
    if (!primitive.morphed())
        return;
    bool normals = false, tangents = false;
    for (const MorphTarget& target : primitive.targets) {
        normals = normals || !target.normals.empty();
        tangents = tangents || !target.tangents.empty();
    }
    const size_t n = primitive.positions.size();
    gpu.vertexCount = uint32_t(n);
    gpu.morphTargets = uint32_t(primitive.targets.size());
    gpu.morphSlots = 1 + (normals ? 1 : 0) + (tangents ? 1 : 0);
    gpu.morphNormalSlot = normals ? 1 : -1;
    gpu.morphTangentSlot = tangents ? int(gpu.morphSlots) - 1 : -1;
    std::vector<glm::vec4> data(size_t(gpu.morphTargets) * gpu.morphSlots * n, glm::vec4(0.0f));
    auto fill = [&](size_t target, int slot, const std::vector<glm::vec3>& values) {
        if (slot < 0 || values.size() != n)
            return;
        glm::vec4* out = &data[(target * gpu.morphSlots + size_t(slot)) * n];
        for (size_t v = 0; v < n; ++v)
            out[v] = glm::vec4(values[v], 0.0f);
    };
    for (size_t t = 0; t < primitive.targets.size(); ++t) {
        fill(t, 0, primitive.targets[t].positions);
        fill(t, gpu.morphNormalSlot, primitive.targets[t].normals);
        fill(t, gpu.morphTangentSlot, primitive.targets[t].tangents);
    }
    gpu.morphDisplacements =
        storageBuffer(data.data(), data.size() * sizeof(glm::vec4), "morph-displacements");
}

} // namespace

GpuScene::GpuScene(const Scene& scene) : mScene(&scene) {
    mDefaultPhongMaterial = toPhongMaterial(mDefaultMaterial);
    for (const Material& material : scene.materials)
        mPhongMaterials.push_back(toPhongMaterial(material));

    mMeshes.resize(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        for (const Primitive& primitive : scene.meshes[m].primitives) {
            if (primitive.positions.empty()) {
                ++mSkippedPrimitives;
                continue;
            }
            GpuPrimitive gpu;
            gpu.vertexArray = GlVertexArray::create();
            gpu.vertexArray.label(scene.meshes[m].name.empty() ? "mesh" : scene.meshes[m].name);
            addAttribute(gpu, ATTRIBUTE_POSITION, primitive.positions, 3);
            addAttribute(gpu, ATTRIBUTE_NORMAL, primitive.normals, 3);
            addAttribute(gpu, ATTRIBUTE_TANGENT, primitive.tangents, 4);
            addAttribute(gpu, ATTRIBUTE_TEXCOORD0, primitive.texcoords[0], 2);
            addAttribute(gpu, ATTRIBUTE_TEXCOORD1, primitive.texcoords[1], 2);
            addAttribute(gpu, ATTRIBUTE_COLOR, primitive.colors, 4);
            gpu.hasTangents = primitive.tangents.size() == primitive.positions.size();
            gpu.hasColors = primitive.colors.size() == primitive.positions.size();
            if (!primitive.indices.empty()) {
                GlBuffer indices = GlBuffer::create();
                glNamedBufferStorage(indices.id(),
                                     GLsizeiptr(primitive.indices.size() * sizeof(uint32_t)),
                                     primitive.indices.data(), 0);
                glVertexArrayElementBuffer(gpu.vertexArray.id(), indices.id());
                gpu.buffers.push_back(std::move(indices));
                gpu.indexed = true;
            }
            gpu.mode = primitive.mode;
            gpu.drawMode = drawMode(primitive.mode);
            gpu.elementCount = GLsizei(primitive.elementCount());
            gpu.material = primitive.material;
            gpu.bounds = primitive.bounds;
            gpu.source = &primitive;
            uploadDeformation(gpu, primitive);
            mMeshes[m].primitives.push_back(std::move(gpu));
        }
    }

    mInstanceBuffers.resize(scene.nodeCount());
    mMirroredInstances.assign(scene.nodeCount(), 0);
    for (size_t i = 0; i < scene.nodeCount(); ++i) {
        const std::vector<glm::dmat4>& instances = scene.node(NodeId{i}).instances;
        if (instances.empty())
            continue;
        // One draw call has one winding: the mirroring instances go last, for a second run.
        std::vector<glm::mat4> matrices;
        matrices.reserve(instances.size());
        for (bool mirrored : {false, true})
            for (const glm::dmat4& instance : instances)
                if ((glm::determinant(glm::dmat3(instance)) < 0.0) == mirrored) {
                    matrices.emplace_back(instance);
                    mMirroredInstances[i] += mirrored ? 1 : 0;
                }
        mInstanceBuffers[i] = storageBuffer(matrices.data(), matrices.size() * sizeof(glm::mat4),
                                            "instance-matrices");
    }

    for (const auto& texture : scene.textures) {
        GlSampler sampler = GlSampler::create();
        glSamplerParameteri(sampler.id(), GL_TEXTURE_MIN_FILTER, minFilter(texture.sampler));
        glSamplerParameteri(sampler.id(), GL_TEXTURE_MAG_FILTER,
                            texture.sampler.magFilter == Filter::Linear ? GL_LINEAR : GL_NEAREST);
        glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_S, wrapMode(texture.sampler.wrapS));
        glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_T, wrapMode(texture.sampler.wrapT));
        mSamplers.push_back(std::move(sampler));
        mAnisotropic.push_back(texture.sampler.mipFilter != MipFilter::None &&
                               texture.sampler.magFilter == Filter::Linear);
    }
}

void GpuScene::setMaxAnisotropy(int samples) {
    if (samples == mMaxAnisotropy)
        return;
    mMaxAnisotropy = samples;
    GLfloat driverMax = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &driverMax);
    const float value = std::min(float(samples), std::max(driverMax, 1.0f));
    for (size_t i = 0; i < mSamplers.size(); ++i)
        if (mAnisotropic[i])
            glSamplerParameterf(mSamplers[i].id(), GL_TEXTURE_MAX_ANISOTROPY, value);
}

void GpuScene::syncMaterials() {
    for (GpuMesh& mesh : mMeshes)
        for (GpuPrimitive& primitive : mesh.primitives)
            primitive.material = primitive.source->material;
}

const Material& GpuScene::material(MaterialId id) const {
    return id.valid() && id.index() < mScene->materials.size() ? mScene->materials[id.index()]
                                                               : mDefaultMaterial;
}

const PhongMaterial& GpuScene::phongMaterial(MaterialId id) const {
    return id.valid() && id.index() < mPhongMaterials.size() ? mPhongMaterials[id.index()]
                                                             : mDefaultPhongMaterial;
}

GLuint GpuScene::texture(TextureId id, bool srgb) {
    // Only the upload's textures: each needs the sampler made for it.
    if (!id.valid() || id.index() >= mSamplers.size() || id.index() >= mScene->textures.size())
        return 0;
    const auto key = std::make_pair(id.value, srgb);
    if (auto found = mTextures.find(key); found != mTextures.end())
        return found->second.id();
    const ImageId imageId = mScene->textures[id.index()].image;
    if (!imageId.valid() || imageId.index() >= mScene->images.size())
        return 0;
    const Image& image = mScene->images[imageId.index()];
    if (!image.decoded() || image.width <= 0 || image.height <= 0)
        return 0;
    GlTexture texture = GlTexture::create(GL_TEXTURE_2D);
    texture.label(image.name.empty() ? image.source : image.name);
    const int levels = 1 + int(std::floor(std::log2(std::max(image.width, image.height))));
    glTextureStorage2D(texture.id(), levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image.width,
                       image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows top to bottom land at t = 0 first, which is where glTF puts uv (0, 0).
    glTextureSubImage2D(texture.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        image.pixels.data());
    // The file's own chain (a KTX2 image's levels, filtered by its encoder) when it has one.
    if (image.mipLevels.size() == size_t(levels - 1)) {
        for (int level = 1; level < levels; ++level) {
            const int w = std::max(1, image.width >> level);
            const int h = std::max(1, image.height >> level);
            glTextureSubImage2D(texture.id(), level, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE,
                                image.mipLevels[size_t(level - 1)].data());
        }
    } else {
        glGenerateTextureMipmap(texture.id());
    }
    return mTextures.emplace(key, std::move(texture)).first->second.id();
}

} // namespace penumbra
