# penumbra_add_scene_suite(<name> <suite.json> [EXPECT_FAIL <case>...] [OUTPUT_DIR <dir>])
#
# Registers one CTest test per case of a Penumbra scene-test suite (docs/scene-tests.md), named
# <name>/<case>. Each runs
#     penumbra-render --suite <suite.json> --case <case> --output-dir <dir>
#                     --junit <dir>/<case>.junit.xml
# so it renders the case headless, compares it with its reference, writes the render, the heat
# map and a JUnit report into <dir> (default: <build folder>/<name>-scene-tests), and fails when
# a tolerance is exceeded or the case cannot run. Cases named after EXPECT_FAIL pass only when
# the comparison fails by a tolerance (not by an error such as a missing reference): a check
# that the comparison catches a known change, or a known bug kept visible. The case names are read from
# the suite at configure time; editing the suite re-runs CMake.
#
# The program is Penumbra::penumbra-render from find_package(Penumbra), or Penumbra's own
# penumbra-render target when this file is used inside Penumbra's build.
function(penumbra_add_scene_suite name suite)
    cmake_parse_arguments(PARSE_ARGV 2 arg "" "OUTPUT_DIR" "EXPECT_FAIL")
    if(arg_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "penumbra_add_scene_suite: unknown arguments ${arg_UNPARSED_ARGUMENTS}")
    endif()
    get_filename_component(suite "${suite}" ABSOLUTE)
    if(NOT EXISTS "${suite}")
        message(FATAL_ERROR "penumbra_add_scene_suite(${name}): suite file ${suite} not found")
    endif()
    if(TARGET Penumbra::penumbra-render)
        set(render Penumbra::penumbra-render)
    elseif(TARGET penumbra-render)
        set(render penumbra-render)
    else()
        message(FATAL_ERROR "penumbra_add_scene_suite(${name}): no penumbra-render target; "
            "call find_package(Penumbra) first")
    endif()
    set(out "${arg_OUTPUT_DIR}")
    if(NOT out)
        set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}-scene-tests")
    endif()

    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${suite}")
    file(READ "${suite}" text)
    string(JSON count ERROR_VARIABLE error LENGTH "${text}" cases)
    if(error)
        message(FATAL_ERROR "penumbra_add_scene_suite(${name}): ${suite}: no 'cases' array (${error})")
    endif()
    set(names "")
    if(count GREATER 0)
        math(EXPR last "${count} - 1")
        foreach(i RANGE ${last})
            string(JSON case ERROR_VARIABLE error GET "${text}" cases ${i} name)
            if(error)
                message(FATAL_ERROR "penumbra_add_scene_suite(${name}): ${suite}: case ${i} has no name")
            endif()
            list(APPEND names "${case}")
            add_test(NAME "${name}/${case}"
                COMMAND ${render} --suite "${suite}" --case "${case}" --output-dir "${out}"
                        --junit "${out}/${case}.junit.xml")
            if(case IN_LIST arg_EXPECT_FAIL)
                # Failed by a tolerance, not by an error (a missing reference, a bad scene).
                set_tests_properties("${name}/${case}" PROPERTIES
                    PASS_REGULAR_EXPRESSION "suite [^\n]*: 0 passed, [1-9][0-9]* failed, 0 errors")
            endif()
        endforeach()
    endif()
    foreach(expected IN LISTS arg_EXPECT_FAIL)
        if(NOT expected IN_LIST names)
            message(FATAL_ERROR "penumbra_add_scene_suite(${name}): EXPECT_FAIL names '${expected}', "
                "which is not a case of ${suite} (${names})")
        endif()
    endforeach()
endfunction()
