#include "render/platform/EglContext.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <vector>

namespace penumbra {

namespace {

std::string eglErrorText(const char* what) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "EGL: %s failed (error 0x%04x)", what, eglGetError());
    return buffer;
}

template <typename T>
T loadEglExtension(const char* name) {
    return reinterpret_cast<T>(eglGetProcAddress(name));
}

} // namespace

std::unique_ptr<EglContext> EglContext::tryCreate(const EglContextOptions& options,
                                                  std::string& error) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!clientExtensions) {
        error = "no OpenGL 4.x context: EGL has no client extensions (is libEGL from GLVND "
                "installed with a vendor such as Mesa's libegl-mesa0?)";
        return nullptr;
    }
    auto queryDevices = loadEglExtension<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto getPlatformDisplay =
        loadEglExtension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!queryDevices || !getPlatformDisplay) {
        error = "no OpenGL 4.x context: EGL lacks EGL_EXT_device_enumeration or "
                "EGL_EXT_platform_device (install Mesa's EGL or a GPU driver)";
        return nullptr;
    }

    EGLint deviceCount = 0;
    if (!queryDevices(0, nullptr, &deviceCount) || deviceCount <= 0) {
        error = "no OpenGL 4.x context: EGL reports no devices (install Mesa's EGL or a GPU "
                "driver)";
        return nullptr;
    }
    if (options.deviceIndex < 0 || options.deviceIndex >= deviceCount) {
        error = "no OpenGL 4.x context: EGL device " + std::to_string(options.deviceIndex) +
                " requested but only " + std::to_string(deviceCount) + " found";
        return nullptr;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(deviceCount));
    queryDevices(deviceCount, devices.data(), &deviceCount);

    EGLDisplay display =
        getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[size_t(options.deviceIndex)], nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        error = "no OpenGL 4.x context: " + eglErrorText("eglInitialize on the device display");
        return nullptr;
    }

    auto fail = [&](const char* what) -> std::unique_ptr<EglContext> {
        error = "no OpenGL 4.x context: " + eglErrorText(what);
        eglTerminate(display);
        return nullptr;
    };

    if (!eglBindAPI(EGL_OPENGL_API))
        return fail("eglBindAPI(EGL_OPENGL_API)");

    // Surfaceless: a config is still needed by some drivers, any OpenGL-capable one will do.
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0)
        config = nullptr; // EGL_KHR_no_config_context: try without one

    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        options.majorVersion,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        options.minorVersion,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_CONTEXT_OPENGL_DEBUG,
                                        options.debug ? EGL_TRUE : EGL_FALSE,
                                        EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT)
        return fail("eglCreateContext (OpenGL core profile)");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        return fail("eglMakeCurrent without a surface (EGL_KHR_surfaceless_context)");
    }

    std::unique_ptr<EglContext> result(new EglContext());
    result->mDisplay = display;
    result->mContext = context;
    const char* vendor = eglQueryString(display, EGL_VENDOR);
    result->mDescription = "EGL " + std::to_string(major) + "." + std::to_string(minor) +
                           " device " + std::to_string(options.deviceIndex) + " (" +
                           (vendor ? vendor : "unknown vendor") + ")";
    return result;
}

EglContext::~EglContext() {
    if (mDisplay) {
        eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (mContext)
            eglDestroyContext(mDisplay, mContext);
        // No eglTerminate: the device display is a process-wide singleton (a later tryCreate
        // gets the same one back), and Mesa 22.3 leaks two 56-byte blocks in eglTerminate and
        // then unloads the driver, so LeakSanitizer fails every GL program without being able
        // to name the culprit. The driver's memory goes with the process.
    }
}

bool EglContext::makeCurrent() {
    return eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, mContext) == EGL_TRUE;
}

void EglContext::doneCurrent() {
    eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

GlProc EglContext::getProcAddress(const char* name) const {
    return reinterpret_cast<GlProc>(eglGetProcAddress(name));
}

} // namespace penumbra
