// The headless context and GL entry-point loading, including the errors a missing or wrong
// context gives.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/platform/GlLoader.h"

#include <doctest/doctest.h>

#include <GL/glew.h>

using namespace penumbra;
using namespace penumbra::test;

TEST_SUITE("gl") {

    TEST_CASE("EGL device context is OpenGL 4.5 core") {
        EglContext& context = requireGlContext();
        GLint major = 0, minor = 0, profile = 0;
        glGetIntegerv(GL_MAJOR_VERSION, &major);
        glGetIntegerv(GL_MINOR_VERSION, &minor);
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
        CHECK(major * 10 + minor >= 45);
        CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
        CHECK(context.framebufferSize() == glm::ivec2(0, 0));
        CHECK(context.description().find("EGL") == 0);
    }

    TEST_CASE("loading GL functions without a current context names the fix") {
        EglContext& context = requireGlContext();
        context.doneCurrent();
        const std::string error = loadGlFunctions();
        CHECK(context.makeCurrent());
        CHECK(error.find("no OpenGL 4.x context: install Mesa's EGL or a GPU driver") == 0);
        // With the context current again, loading succeeds (GLEW_ERROR_NO_GLX_DISPLAY accepted).
        CHECK(loadGlFunctions() == "");
    }

    TEST_CASE("asking for an EGL device that does not exist gives a clear error") {
        std::string error;
        auto context = EglContext::tryCreate({.deviceIndex = 1000}, error);
        CHECK(context == nullptr);
        CHECK(error.find("no OpenGL 4.x context: EGL device 1000 requested but only") == 0);
    }

    TEST_CASE("GPU pass timers report plausible times") {
        requireGlContext();
        // A small lit box: an empty frame (clears only) makes Mesa 22.3's llvmpipe leak two small
        // blocks from its JIT code, which LeakSanitizer reports.
        SceneBuilder builder;
        builder.addMesh(makeBox(glm::vec3(0.5f)),
                        builder.addMaterial(matteMaterial({0.5f, 0.5f, 0.5f})), glm::dvec3(0.0));
        Camera camera;
        camera.znear = 0.1;
        camera.zfar = 10.0;
        const NodeId cameraNode =
            builder.addCamera(camera, glm::dvec3(1.0, 1.0, 3.0), glm::dvec3(0.0));
        Scene scene = builder.finish();
        scene.update(0.0);
        RenderSettings settings;
        settings.width = settings.height = 64;
        settings.skipUnneededWork = false; // a still frame would skip the blur and its timer
        Renderer renderer;
        for (int frame = 0; frame < 4; ++frame) {
            // Frames 2 and 3: the blur as its own pass, with a timer of its own; before, it is
            // gathered inside the display pass and timed with it.
            const bool separateBlur = frame >= 2;
            settings.motionBlur.fuseWithDisplay = !separateBlur;
            const FrameStats stats = renderer.render(scene, cameraNode, settings);
            CAPTURE(frame);
            REQUIRE(stats.gpuTimes.size() == (separateBlur ? 4u : 3u));
            CHECK(std::string(stats.gpuTimes[0].pass) == "shadow");
            CHECK(std::string(stats.gpuTimes[1].pass) == "main");
            if (separateBlur)
                CHECK(std::string(stats.gpuTimes[2].pass) == "motion-blur");
            CHECK(std::string(stats.gpuTimes[stats.gpuTimes.size() - 1].pass) == "display");
            for (const auto& time : stats.gpuTimes) {
                CAPTURE(time.pass);
                CHECK(time.milliseconds >= 0.0);
                CHECK(time.milliseconds < 10000.0);
            }
            CHECK(stats.gpuMilliseconds("main") > 0.0);
        }
        settings.gpuTimers = false;
        CHECK(renderer.render(scene, cameraNode, settings).gpuTimes.empty());
    }

} // TEST_SUITE
