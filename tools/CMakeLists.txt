# Developer tools that produce the project's own data. Each lives in its own folder.
add_subdirectory(make_demo_scene)
add_subdirectory(compare_peer)
add_subdirectory(compress_gltf)
