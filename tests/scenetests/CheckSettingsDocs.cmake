# docs/rendering.md's settings table is the one penumbra-render --settings-markdown prints from
# the settings schema: fails, with both tables, when a setting changed and the docs did not.
#   cmake -DRENDER=penumbra-render -DDOC=docs/rendering.md -P CheckSettingsDocs.cmake
execute_process(COMMAND ${RENDER} --settings-markdown RESULT_VARIABLE rc OUTPUT_VARIABLE printed
                ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${RENDER} --settings-markdown exited ${rc}: ${err}")
endif()
file(READ "${DOC}" doc)
set(begin "<!-- settings table: penumbra-render --settings-markdown -->\n")
set(end "<!-- end of the settings table -->")
string(FIND "${doc}" "${begin}" first)
string(FIND "${doc}" "${end}" last)
if(first EQUAL -1 OR last EQUAL -1 OR last LESS first)
    message(FATAL_ERROR "${DOC}: the settings table's markers are missing: '${begin}' ... '${end}'")
endif()
string(LENGTH "${begin}" beginLength)
math(EXPR start "${first} + ${beginLength}")
math(EXPR length "${last} - ${start}")
string(SUBSTRING "${doc}" ${start} ${length} documented)
if(NOT documented STREQUAL printed)
    message(FATAL_ERROR "${DOC}'s settings table is out of date. Replace it with the output of "
        "penumbra-render --settings-markdown.\nIn the docs:\n${documented}\nFrom the schema:\n${printed}")
endif()
message(STATUS "${DOC}: the settings table matches the schema")
