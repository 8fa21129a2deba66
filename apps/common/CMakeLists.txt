# What every program shares: the command-line convention (CommandLine.h).
add_library(penumbra_cli INTERFACE)
target_include_directories(penumbra_cli INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(penumbra_cli INTERFACE CLI11::CLI11)
