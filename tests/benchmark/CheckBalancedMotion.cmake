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
# The floor and its margin. With the Fox (SAMPLES) the floor is the target, 38 dB: measured
# 38.06, margin 0.06 dB (7 blur taps instead of 8 give 37.98 and fail). Without it the scene
# scores 39.44 and the target alone would let a change cost 1.4 dB unnoticed in a plain clone,
# so the floor is the figure less 0.15 dB, less than one knob step at these knobs (6 -> 8 blur
# taps: 0.21 dB), the same step as the held-out scene's check (CheckHeldOutMotion.cmake).
if(SAMPLES)
    set(measured 38.06)
    set(floor 38.00)
    set(reason "the target")
else()
    set(measured 39.44)
    set(floor 39.29)
    set(reason "the figure without the Fox less 0.15 dB")
endif()
if(psnr LESS floor)
    message(FATAL_ERROR "balanced scores ${psnr} dB on the motion scene, under its floor ${floor} dB "
        "(${reason}; measured ${measured}):\n${out}")
endif()
message(STATUS "balanced on the motion scene: ${psnr} dB, floor ${floor} dB (${reason}; measured "
    "${measured})")
