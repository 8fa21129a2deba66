# penumbra-view: the interactive viewer (GLFW window, Dear ImGui panel).
#
# Dear ImGui comes from Debian's libimgui-dev: the core is its libimgui.a, and the GLFW and
# OpenGL 3 backends are compiled here from the sources the package ships as examples. They are
# third-party code, referenced in place rather than copied into the tree.
set(PENUMBRA_IMGUI_BACKENDS "/usr/share/doc/libimgui-dev/examples/backends" CACHE PATH
    "Folder with Dear ImGui's imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp (libimgui-dev)")
find_path(PENUMBRA_IMGUI_INCLUDE imgui.h PATHS /usr/include/imgui NO_DEFAULT_PATH)
find_library(PENUMBRA_IMGUI_LIBRARY NAMES libimgui.a imgui)
find_library(PENUMBRA_STB_LIBRARY NAMES stb) # libimgui.a's font rasteriser (libstb-dev)
foreach(backend imgui_impl_glfw.cpp imgui_impl_opengl3.cpp)
    if(NOT EXISTS "${PENUMBRA_IMGUI_BACKENDS}/${backend}")
        message(FATAL_ERROR "penumbra-view needs Dear ImGui's backend source "
            "${PENUMBRA_IMGUI_BACKENDS}/${backend}, which Debian's libimgui-dev ships. Install "
            "it (apt-get install libimgui-dev), point PENUMBRA_IMGUI_BACKENDS at a folder that "
            "has it, or configure with -DPENUMBRA_BUILD_RENDERER=OFF.")
    endif()
endforeach()
if(NOT PENUMBRA_IMGUI_INCLUDE OR NOT PENUMBRA_IMGUI_LIBRARY OR NOT PENUMBRA_STB_LIBRARY)
    message(FATAL_ERROR "penumbra-view needs Dear ImGui (/usr/include/imgui/imgui.h and "
        "libimgui.a from libimgui-dev) and libstb (libstb-dev); found include "
        "'${PENUMBRA_IMGUI_INCLUDE}', library '${PENUMBRA_IMGUI_LIBRARY}', stb "
        "'${PENUMBRA_STB_LIBRARY}'.")
endif()

add_library(imgui_backends STATIC
    "${PENUMBRA_IMGUI_BACKENDS}/imgui_impl_glfw.cpp"
    "${PENUMBRA_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp")
target_include_directories(imgui_backends SYSTEM PUBLIC
    "${PENUMBRA_IMGUI_INCLUDE}" "${PENUMBRA_IMGUI_INCLUDE}/backends")
# The OpenGL 3 backend takes its entry points from GLEW, which the renderer has already loaded
# for this context, instead of its own embedded gl3w loader (one loader per process).
target_compile_definitions(imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(imgui_backends PRIVATE -include GL/glew.h -w) # third-party: no warnings
# Our backend objects come first on the link line, so the copies inside libimgui.a stay unused.
target_link_libraries(imgui_backends PUBLIC
    "${PENUMBRA_IMGUI_LIBRARY}" "${PENUMBRA_STB_LIBRARY}" glfw GLEW::GLEW OpenGL::OpenGL
    ${CMAKE_DL_LIBS})

add_executable(penumbra-view
    main.cpp
    AnimationClock.cpp
    CameraController.cpp
    ClipMenu.cpp
    ControlPanel.cpp
    FramePresenter.cpp
    ImGuiLayer.cpp
    PathCamera.cpp
    PathRecorder.cpp
    SceneLoadJob.cpp
    SettingsPanelModel.cpp
    SettingsWidgets.cpp
    ViewerApp.cpp
)
target_link_libraries(penumbra-view PRIVATE
    render render_platform scenegraph imgui_backends glfw penumbra_cli Threads::Threads)
target_compile_definitions(penumbra-view PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}")
