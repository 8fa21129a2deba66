# penumbra-compare-peer: masked figures and pictures for scripts/compare-threejs.sh.
add_executable(penumbra-compare-peer main.cpp)
target_link_libraries(penumbra-compare-peer PRIVATE render penumbra_cli)
