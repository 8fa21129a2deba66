# Runs `penumbra-bench --city-tables` on a 1000-building city at 64x36 into OUTPUT and checks the
# rows it wrote to city.csv: the light counts clustered and (up to 1) unclustered, ratios read
# against their references, the culled city drawing exactly its visible buildings and the ground,
# the unculled one every building, no heap allocation in the timed frames, and in
# city-shadows.csv the shadowed street lamps' maps and depth renders.
file(REMOVE_RECURSE "${OUTPUT}")
execute_process(COMMAND "${BENCH}" --city-tables --width 64 --height 36 --warmup 1 --frames 1
                        --city-buildings 1000 --city-max-buildings 1000 --city-full-loop-max 1
                        -o "${OUTPUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "penumbra-bench --city-tables exited ${rc}:\n${out}${err}")
endif()
foreach(heading IN ITEMS "## Street lights (1000 buildings" "## Buildings and the visible fraction (256 street lights")
    string(FIND "${out}" "${heading}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "no table headed '${heading}' printed:\n${out}")
    endif()
endforeach()

file(STRINGS "${OUTPUT}/city.csv" lines)
list(LENGTH lines count)
# Lights: 0, 1 (clustered and not), 4, 16, 64, 256, 1024; buildings: visible-only, on, off.
if(NOT count EQUAL 12)
    message(FATAL_ERROR "city.csv has ${count} lines, expected a header and 11 rows:\n${lines}")
endif()
list(GET lines 0 header)
if(NOT header STREQUAL "table,city,buildings,visible_buildings,visible_pct,lights,culling,clustered,main_draws,shadow_ms,main_ms,gpu_ms,wall_ms,main_ratio,wall_ratio,main_ratio_p10,main_ratio_p90,allocs_per_frame")
    message(FATAL_ERROR "unexpected CSV header: ${header}")
endif()
set(expected_lights 0 1 1 4 16 64 256 1024)
set(expected_clustered no yes no yes yes yes yes yes)
foreach(i RANGE 1 8)
    list(GET lines ${i} row)
    math(EXPR k "${i} - 1")
    list(GET expected_lights ${k} lights)
    list(GET expected_clustered ${k} clustered)
    if(NOT row MATCHES "^lights,1000,1000,[0-9]+,[0-9.]+,${lights},on,${clustered},[0-9]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,([0-9.]+),[0-9.]+,([0-9.]*),([0-9.]*),0.0$")
        message(FATAL_ERROR "lights row ${i} (${lights} lights, clustered ${clustered}): ${row}")
    endif()
    # The rows with lights are timed interleaved with the city without, so they carry the spread
    # of their per-pair ratios (the reference row has none). Whether that ratio is the median of
    # per-pair ratios is checked on known inputs, not here: BenchmarkPartsTest's "per-pair
    # ratios" and FrameMeasurementGLTest's paired measurement (with one timed frame, as here,
    # p10, median and p90 are one number, so comparing them would test nothing).
    if(i GREATER 1 AND (CMAKE_MATCH_2 STREQUAL "" OR CMAKE_MATCH_3 STREQUAL ""))
        message(FATAL_ERROR "lights row ${i}: no spread of per-pair ratios (p10 '${CMAKE_MATCH_2}', p90 '${CMAKE_MATCH_3}'): ${row}")
    endif()
endforeach()
list(GET lines 1 none)
if(NOT none MATCHES ",1.00,1.00,,,0.0$")
    message(FATAL_ERROR "the row without lights is not its own reference: ${none}")
endif()

list(GET lines 9 visible)
list(GET lines 10 culled)
list(GET lines 11 unculled)
if(NOT visible MATCHES "^visible-only,1000,([0-9]+),([0-9]+),100.0,256,on,yes,([0-9]+),.*,1.00,1.00,,,0.0$")
    message(FATAL_ERROR "visible-only row: ${visible}")
endif()
set(shown ${CMAKE_MATCH_1})
math(EXPR drawn "${shown} + 1") # the buildings and the ground
if(NOT CMAKE_MATCH_2 EQUAL shown OR NOT CMAKE_MATCH_3 EQUAL drawn OR shown LESS 50)
    message(FATAL_ERROR "the visible-only scene does not draw its ${shown} buildings: ${visible}")
endif()
if(NOT culled MATCHES "^buildings,1000,1000,${shown},[0-9.]+,256,on,yes,${drawn},.*,0.0$")
    message(FATAL_ERROR "the culled city does not draw exactly its visible buildings: ${culled}")
endif()
if(NOT unculled MATCHES "^buildings,1000,1000,${shown},[0-9.]+,256,off,yes,1001,.*,0.0$")
    message(FATAL_ERROR "the unculled city does not draw every building: ${unculled}")
endif()

# Shadowed street lamps 0, 1, 4, 8, 16: every lamp casts into its own cube (past four, a layer of
# the cube array) beside the sun's map, all rendered every frame: 1 + 6 n depth renders.
string(FIND "${out}" "## Shadowed street lamps (1000 buildings, 256 street lights" at)
if(at EQUAL -1)
    message(FATAL_ERROR "no shadowed street lamps table printed:\n${out}")
endif()
file(STRINGS "${OUTPUT}/city-shadows.csv" shadow_lines)
list(LENGTH shadow_lines count)
if(NOT count EQUAL 6)
    message(FATAL_ERROR "city-shadows.csv has ${count} lines, expected a header and 5 rows:\n${shadow_lines}")
endif()
list(GET shadow_lines 0 header)
if(NOT header STREQUAL "shadowed_lamps,shadow_maps,depth_renders,shadow_draws,shadow_mib,shadow_ms,wall_ms,shadow_ratio,wall_ratio,allocs_per_frame")
    message(FATAL_ERROR "unexpected city-shadows.csv header: ${header}")
endif()
set(i 1)
foreach(lamps IN ITEMS 0 1 4 8 16)
    list(GET shadow_lines ${i} row)
    math(EXPR maps "1 + ${lamps}")
    math(EXPR renders "1 + 6 * ${lamps}")
    if(NOT row MATCHES "^${lamps},${maps},${renders},[0-9]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,0.0$")
        message(FATAL_ERROR "shadowed lamps row ${i} (${lamps} lamps): ${row}")
    endif()
    math(EXPR i "${i} + 1")
endforeach()
