# Issue 14's target for the balanced preset on the motion scene: at least 38 dB against the
# accumulated reference (its own shading, K = 64 sub-frames), at the benchmark's 1280x720 and
# t = 1.3 s (PSNR is deterministic; frame times are not and are not checked here). SAMPLES, when
# set, adds the running Fox as in docs/benchmark.md; the bench refuses a folder that is missing.
set(samples_args)
if(SAMPLES)
    set(samples_args --samples "${SAMPLES}")
endif()
execute_process(
    COMMAND "${BENCH}" --scenes motion --sections presets --presets balanced --warmup 0
            --frames 1 ${samples_args} -o "${OUTPUT}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "penumbra-bench failed (${status}):\n${out}\n${err}")
endif()
if(SAMPLES AND NOT out MATCHES "a running Fox")
    message(FATAL_ERROR "the motion scene has no Fox although SAMPLES is ${SAMPLES}:\n${out}")
endif()
if(NOT out MATCHES "motion preset preset=balanced: [^\n]*PSNR ([0-9.]+) dB")
    message(FATAL_ERROR "no PSNR for the balanced preset on the motion scene:\n${out}")
endif()
set(psnr "${CMAKE_MATCH_1}")
if(psnr LESS 38.0)
    message(FATAL_ERROR "balanced scores ${psnr} dB on the motion scene, under 38 dB:\n${out}")
endif()
message(STATUS "balanced on the motion scene: ${psnr} dB (>= 38)")
