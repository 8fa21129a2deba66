#include "DeformationHelpers.h"

#include "render/core/ShaderSource.h"
#include "render/gl/ShaderLibrary.h"
#include "render/passes/ForwardPhongPass.h"
#include "render/passes/PhongVariant.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <map>
#include <memory>

namespace penumbra::test {

Scene loadSample(const std::string& model) {
    // The glTF variant, else the binary one (some models have only that).
    const std::filesystem::path folder =
        std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) / "Models" / model;
    std::filesystem::path path = folder / "glTF" / (model + ".gltf");
    if (!std::filesystem::exists(path))
        path = folder / "glTF-Binary" / (model + ".glb");
    LoadReport report;
    std::optional<Scene> scene = loadGltf(path, report);
    INFO(path.string() << ": " << report.error);
    REQUIRE(scene);
    return std::move(*scene);
}

glm::dvec3 referencePosition(const Scene& scene, NodeId node, const Primitive& primitive,
                             size_t vertex, const std::vector<float>& weights,
                             const std::vector<glm::dmat4>& world, const glm::dmat4& instance) {
    glm::dvec3 p(primitive.positions[vertex]);
    for (size_t t = 0; t < primitive.targets.size() && t < weights.size(); ++t)
        if (!primitive.targets[t].positions.empty())
            p += double(weights[t]) * glm::dvec3(primitive.targets[t].positions[vertex]);
    const Node& n = scene.node(node);
    if (!n.skin.valid() || primitive.influenceSets == 0)
        return glm::dvec3(world[node.index()] * instance * glm::dvec4(p, 1.0));
    const Skin& skin = scene.skins[n.skin.index()];
    glm::dvec3 out(0.0);
    for (uint32_t s = 0; s < primitive.influenceSets; ++s) {
        const SkinInfluence& influence = primitive.influences[vertex * primitive.influenceSets + s];
        for (int c = 0; c < 4; ++c) {
            const uint32_t j = influence.joints[c];
            const glm::dmat4 joint = world[skin.joints[j].index()] * skin.inverseBindMatrices[j];
            out += double(influence.weights[c]) * glm::dvec3(joint * glm::dvec4(p, 1.0));
        }
    }
    return out;
}

namespace {

GLuint compileCaptureProgram(const PhongVariant& variant) {
    const bool shutter = variant.has(PhongVariant::ShutterVelocity);
    static std::map<uint64_t, GLuint> programs; // one per variant for the test process
    if (auto found = programs.find(variant.key()); found != programs.end())
        return found->second;
    std::string error;
    const auto source =
        ShaderSource::load(ShaderLibrary::defaultFolder(), "phong.vert", variant.defines(), error);
    INFO(error);
    REQUIRE(source);
    const GLuint shader = glCreateShader(GL_VERTEX_SHADER);
    const char* text = source->text().c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char log[4096] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    INFO(log);
    REQUIRE(ok == GL_TRUE);
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    const char* varyings[] = {"vPosition", "vClip", "vPreviousClip", "vCloseClip"};
    glTransformFeedbackVaryings(program, shutter ? 4 : 3, varyings, GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    INFO(log);
    REQUIRE(ok == GL_TRUE);
    glDeleteShader(shader);
    programs[variant.key()] = program;
    return program;
}

} // namespace

CapturedVertices captureVertices(GpuScene& gpuScene, const DeformationBuffers& deformation,
                                 const DrawItem& item, const FrameContext& frame,
                                 const ShutterMotion* shutter) {
    PhongVariant variant;
    if (shutter)
        variant.flags |= PhongVariant::ShutterVelocity;
    variant.flags |= ForwardPhongPass::deformationFlags(item);
    const GLuint program = compileCaptureProgram(variant);
    glUseProgram(program);
    auto setMatrix = [&](const char* name, const glm::mat4& m) {
        glProgramUniformMatrix4fv(program, glGetUniformLocation(program, name), 1, GL_FALSE,
                                  glm::value_ptr(m));
    };
    setMatrix("uModel", glm::mat4(frame.toCameraRelative() * item.world));
    const glm::mat3 normals(glm::transpose(glm::inverse(glm::dmat3(item.world))));
    glProgramUniformMatrix3fv(program, glGetUniformLocation(program, "uNormalMatrix"), 1, GL_FALSE,
                              glm::value_ptr(normals));
    setMatrix("uViewProjection", glm::mat4(frame.viewProjection() * frame.fromCameraRelative()));
    if (shutter) {
        // As ForwardPhongPass: a skinned item's open/close poses are in its joint matrices.
        const bool skinned = item.skin.valid();
        const size_t node = item.node.index();
        setMatrix("uPreviousModelViewProjection",
                  glm::mat4(frame.projection * glm::inverse(shutter->cameraOpen) *
                            (skinned ? item.world : shutter->openWorld[node])));
        setMatrix("uCloseModelViewProjection",
                  glm::mat4(frame.projection * glm::inverse(shutter->cameraClose) *
                            (skinned ? item.world : shutter->closeWorld[node])));
    } else {
        setMatrix("uPreviousModelViewProjection",
                  glm::mat4(frame.previousViewProjection() * item.previousWorld));
    }
    DeformationBuffers::Uniforms uniforms;
    uniforms.locate(program);
    deformation.bindFrame();
    DeformationBuffers::bindDraw(program, uniforms, item, gpuScene);

    const GLsizei vertices = GLsizei(item.primitive->source->positions.size());
    const GLsizei instances = GLsizei(std::max<uint32_t>(item.instanceCount, 1));
    const size_t floatsPerVertex = 3 + 4 + 4 + (shutter ? 4 : 0);
    const size_t count = size_t(vertices) * size_t(instances);
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glNamedBufferData(buffer, GLsizeiptr(count * floatsPerVertex * sizeof(float)), nullptr,
                      GL_STATIC_READ);
    while (glGetError() != GL_NO_ERROR) {
    }
    // A draw needs a complete framebuffer even with rasterization off (the headless context's
    // default one is not): a 1x1 one, made once.
    static GLuint framebuffer = [] {
        GLuint fbo = 0, color = 0;
        glCreateRenderbuffers(1, &color);
        glNamedRenderbufferStorage(color, GL_RGBA8, 1, 1);
        glCreateFramebuffers(1, &fbo);
        glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        return fbo;
    }();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glEnable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    glBeginTransformFeedback(GL_POINTS);
    glBindVertexArray(item.primitive->vertexArray.id());
    glDrawArraysInstanced(GL_POINTS, 0, vertices, instances);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    const GLenum error = glGetError();
    INFO("GL error " << error);
    CHECK(error == GL_NO_ERROR);
    std::vector<float> data(count * floatsPerVertex);
    glGetNamedBufferSubData(buffer, 0, GLsizeiptr(data.size() * sizeof(float)), data.data());
    glDeleteBuffers(1, &buffer);
    glUseProgram(0);

    CapturedVertices out;
    for (size_t i = 0; i < count; ++i) {
        const float* f = &data[i * floatsPerVertex];
        out.position.emplace_back(f[0], f[1], f[2]);
        out.clip.emplace_back(f[3], f[4], f[5], f[6]);
        out.previousClip.emplace_back(f[7], f[8], f[9], f[10]);
        if (shutter)
            out.closeClip.emplace_back(f[11], f[12], f[13], f[14]);
    }
    return out;
}

FrameContext lookingFrame(const glm::dvec3& eye, const glm::dvec3& target, double yfov) {
    FrameContext frame;
    frame.width = frame.height = 64;
    frame.cameraPosition = eye;
    frame.view = frame.previousView = glm::lookAt(eye, target, glm::dvec3(0.0, 1.0, 0.0));
    frame.projection = frame.previousProjection = glm::perspective(yfov, 1.0, 0.01, 1000.0);
    frame.nearPlane = 0.01;
    frame.farPlane = 1000.0;
    return frame;
}

void prepareFrame(GpuScene& gpuScene, const FrameContext& frame, PreparedFrame& out,
                  const ShutterMotion* shutter) {
    out.draws.rebuild(gpuScene, frame);
    out.deformation.update(gpuScene.scene(), out.draws, shutter);
}

} // namespace penumbra::test
