# penumbra-render: main.cpp parses the flags; the sequence (--path) and scene-test (--compare,
# --suite) commands are parts of their own, on top of render/sequence.
add_executable(penumbra-render
    main.cpp
    ProgressBar.cpp
    ReferenceCommand.cpp
    SceneTestCommand.cpp
    SequenceCommand.cpp
    SequenceRenderer.cpp
    VideoEncoder.cpp
)
target_link_libraries(penumbra-render PRIVATE render render_platform render_sequence render_reference
    scenegraph
    penumbra_cli)
target_compile_definitions(penumbra-render PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_VERSION="${PROJECT_VERSION}")

# penumbra-slurm (docs/farms.md): penumbra-render as a Slurm array job. A bash script, copied
# beside penumbra-render (it runs the one next to it) and installed with it.
configure_file(penumbra-slurm "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/penumbra-slurm" COPYONLY)
