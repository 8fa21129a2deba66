# Hostile compressed streams (tests/data/bad/, written by make_hostile_streams.py there): tiny
# files whose Draco or meshopt counts declare gigabytes. penumbra-info runs each under an
# address-space limit (prlimit, util-linux) a little above what it needs for a small file, so a
# decoder that allocates from the hostile count fails with "out of memory" instead of the
# expected message. Exit code 1 and the exact message are asserted.
#
# Sanitizer builds reserve terabytes of shadow address space, so there the same runs go
# without the limit (ASan's own allocator then reports any huge allocation as a failure).
find_program(PRLIMIT prlimit REQUIRED)
set(address_space_mib 768)
math(EXPR address_space_bytes "${address_space_mib} * 1024 * 1024")
set(limit ${PRLIMIT} --as=${address_space_bytes}) # ~480 MiB are mapped before the file is read
set(variant "under a ${address_space_mib} MiB address-space limit")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set(limit "")
    set(variant "(sanitizer build: no address-space limit)")
endif()

set(bad ${PROJECT_SOURCE_DIR}/tests/data/bad)
set(draco "mesh 0 primitive 0 KHR_draco_mesh_compression bufferView 0")
set(hostile_files
    "draco_faces_huge.gltf|${draco}: the Draco stream declares 1431655765 faces \\(4294967295 indices\\), but indices accessor 3 has count 24"
    "draco_points_huge.gltf|${draco}: the Draco stream declares 500000000 points, but accessor 1 \\(NORMAL\\) has count 9"
    "draco_attribute_sets.gltf|${draco}: the Draco stream declares 200 attribute connectivity sets, more than the 3 attributes the extension maps"
    "meshopt_count_huge.gltf|bufferView 0 EXT_meshopt_compression: the compressed stream \\(103 bytes\\) is too short for count 100000000 \\(ATTRIBUTES needs at least 18750033 bytes\\)")
foreach(entry IN LISTS hostile_files)
    string(FIND "${entry}" "|" bar)
    string(SUBSTRING "${entry}" 0 ${bar} file)
    math(EXPR after "${bar} + 1")
    string(SUBSTRING "${entry}" ${after} -1 message)
    add_test(NAME "hostile stream ${file} is refused with its count ${variant}"
        COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${limit};$<TARGET_FILE:penumbra-info>;${bad}/${file}"
                -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=^error: [^\n]*${file}: ${message}\n$"
                -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
endforeach()

# The limit itself: a valid compressed file loads under it (so the refusals above are the
# checks, not the limit).
foreach(file IN ITEMS grid-draco.gltf grid-draco-sequential.gltf grid-meshopt.gltf)
    add_test(NAME "valid compressed ${file} loads ${variant}"
        COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${limit};$<TARGET_FILE:penumbra-info>;${PROJECT_SOURCE_DIR}/tests/data/compressed/${file}"
                -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=triangles: +8\n"
                -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
endforeach()

# An image header of 100000 x 100000 pixels: refused on its header (a warning; the model loads
# without the texture) before a pixel buffer exists, so decoding stays under the same limit.
add_test(NAME "hostile image header image_huge.gltf is refused before decoding ${variant}"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${limit};$<TARGET_FILE:penumbra-info>;--decode-images;${bad}/image_huge.gltf"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=warning: image_huge.gltf: image 0 \\(huge.png\\): 100000x100000 pixels exceeds the limit of 268435456 pixels; drawn without it\n"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
