# The GL-free image library (render/image): files written and read back, grey and JPEG inputs,
# the errors it reports, the row flip. Links render_image alone, so a GL dependency creeping in
# would show at link time too; OpenImageIO directly only to make inputs the writer never makes.
add_executable(penumbra-image-tests ${PROJECT_SOURCE_DIR}/tests/cpu/main.cpp ImageIoTest.cpp)
target_link_libraries(penumbra-image-tests PRIVATE render_image OpenImageIO::OpenImageIO
    doctest::doctest)
target_compile_definitions(penumbra-image-tests PRIVATE
    PENUMBRA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
    PENUMBRA_CORRUPT_PNG="${PROJECT_SOURCE_DIR}/tests/scenetests/data/corrupt.png")
doctest_discover_tests(penumbra-image-tests TEST_PREFIX "image: ")

# render/image sits below everything else: no GL, and no project header outside render/image.
add_test(NAME "render/image has no GL includes and no other project headers"
    COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/render/image -DALLOWED=image/
            -DFORBIDDEN=scenegraph/|apps/|tests/
            -P ${PROJECT_SOURCE_DIR}/tests/scenetests/CheckGlFree.cmake)

# CTest splits names at ';' (see tests/cpu): refuse them here too.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/ImageIoTest.cpp" bad REGEX "TEST_CASE\\(\"[^\"]*\\;")
if(bad)
    message(FATAL_ERROR "ImageIoTest.cpp: a test name contains ';': ${bad}")
endif()
