# Developer tools that produce the project's own data. Each lives in its own folder.
add_subdirectory(make_demo_scene)
if(PENUMBRA_BUILD_RENDERER)
    add_subdirectory(compare_peer) # renders Penumbra's side of the three.js comparison
endif()
add_subdirectory(compress_gltf)
