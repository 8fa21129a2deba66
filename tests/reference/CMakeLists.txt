# The GL-free references on scenes with known answers (Embree shadow footprints, surface points
# and the light-list coverage) and the error metrics. Under the ASan preset these run through
# ctest with the GL suites' options (see docs/references.md: Embree's TBB worker threads and
# leak checking).
add_executable(penumbra-reference-tests
    ../cpu/main.cpp
    ../gl/TestScenes.cpp
    ErrorMetricsTest.cpp
    LightListCoverageTest.cpp
    ShadowReferenceTest.cpp
)
target_link_libraries(penumbra-reference-tests PRIVATE render_reference scenegraph doctest::doctest)
doctest_discover_tests(penumbra-reference-tests TEST_PREFIX "reference: ")

# render/reference must stay GL-free like render/core (the same check as render/sequence's).
add_test(NAME "render/reference has no GL includes"
    COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/render/reference
            -P ${PROJECT_SOURCE_DIR}/tests/scenetests/CheckGlFree.cmake)

foreach(source IN ITEMS ErrorMetricsTest.cpp LightListCoverageTest.cpp ShadowReferenceTest.cpp)
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" bad REGEX "TEST_CASE\\(\"[^\"]*\\;")
    if(bad)
        message(FATAL_ERROR "${source}: a test name contains ';': ${bad}")
    endif()
endforeach()
