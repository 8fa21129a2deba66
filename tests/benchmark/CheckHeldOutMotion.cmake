# The presets and the default blur knobs were chosen on the motion scene (docs/benchmark.md,
# docs/performance.md steps 9 and 11). This checks them on the held-out motion scene
# (buildHeldOutMotionScene(): another room, camera, set of movers and sun, no sample models), at
# the benchmark's 1280x720, t = 1.3 s, K = 64, each configuration against its own accumulated
# reference. PSNR and misclassification are deterministic on llvmpipe (the same on every run).
#
# Measured (llvmpipe, Mesa 22.3.6), dB: unblurred 24.18; fast 32.20, balanced 34.74, accurate
# 34.43; defaults (12 bilinear, 32 px clamp, 1 tap per pixel of blur) 35.13, 6 samples 34.96,
# 32 samples 35.15, clamp 16 32.26, clamp 64 35.13, taps per pixel off 35.13. Misclassified:
# fast 0.511%, balanced 0.585%, accurate 0.080%; defaults 0.526%, PCF early-out off 0.526%, no
# bias 5.733%.
#
# What is asserted, and why:
# - Every preset keeps its figure within kStep = 0.15 dB: less than one knob step at these knobs
#   (6 -> 12 blur samples: 0.17 dB here; 6 -> 8 at balanced's shading: 0.21 dB on the motion
#   scene), so a change that costs as much as halving the samples fails, while another
#   rasteriser's last-digit differences do not. The same step as CheckBalancedMotion.cmake.
# - balanced's 38 dB target (issue 14, met on the motion scene) is a known gap here, owned by
#   issue 23 (the blur and the presets' re-choice on the motion scene): no blur knob
#   reaches it (the best, 32 samples, is 35.15 dB); the error sits on the silhouettes of objects
#   moving against the pan (the gather does not spread a moving object's blur past its edge:
#   docs/performance.md step 3, "Not done"). The check fails if it gets worse and also if it
#   reaches 38 dB, so that the gap's entry (here and in docs/benchmark.md) is updated.
# - The claims the knobs were chosen by, on a scene they were not chosen on: 32 blur samples add
#   less than 0.25 dB to the default 12 (the knee; the motion scene: 0.10 dB); a 64-pixel clamp
#   adds at most 0.05 dB to the default 32 (motion scene: -0.18) while 16 loses at least 1 dB
#   (motion scene: 5.7), so the clamp binds here and 32 is long enough; fast is the least
#   accurate preset; accurate's 4096 map misclassifies least (its shadows were chosen on the
#   bundled scene) and fast's nearest tap less than balanced's hw tap at the same 512 map.
# - The defaults chosen on the bundled scene: 1 tap per pixel of blur loses at most 0.05 dB
#   against every pixel taking all its samples (bundled scene: it gained 0.05); the PCF early-out
#   adds no misclassified pixel (docs/performance.md step 1); without any bias at least 3x the
#   defaults' pixels are misclassified (acne; bundled scene: 8.6x).
execute_process(
    COMMAND "${BENCH}" --scenes motion-heldout --sections presets,defaults --warmup 0 --frames 1
            -o "${OUTPUT}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "penumbra-bench failed (${status}):\n${out}\n${err}")
endif()

# A row's PSNR in hundredths of a dB and its misclassification in thousandths of a percent, so
# CMake's integer math can take differences.
function(read_row label out_psnr out_misclassified)
    string(REPLACE "." "\\." pattern "${label}")
    if(NOT out MATCHES "motion-heldout ${pattern}: [^\n]*misclassified ([0-9]+)\\.([0-9][0-9][0-9])%, PSNR ([0-9]+)\\.([0-9][0-9]) dB")
        message(FATAL_ERROR "no row '${label}' with a PSNR on the held-out scene:\n${out}")
    endif()
    math(EXPR psnr "${CMAKE_MATCH_3} * 100 + 1${CMAKE_MATCH_4} - 100")
    math(EXPR misclassified "${CMAKE_MATCH_1} * 1000 + 1${CMAKE_MATCH_2} - 1000")
    set(${out_psnr} ${psnr} PARENT_SCOPE)
    set(${out_misclassified} ${misclassified} PARENT_SCOPE)
endfunction()

# Hundredths of a dB as "34.74" (non-negative values).
function(as_db hundredths out_text)
    math(EXPR whole "${hundredths} / 100")
    math(EXPR part "${hundredths} % 100 + 100")
    string(SUBSTRING "${part}" 1 2 part)
    set(${out_text} "${whole}.${part}" PARENT_SCOPE)
endfunction()

set(failures "")
set(report "")
set(kStep 15) # hundredths of a dB
# name, measured (hundredths of a dB)
foreach(entry IN ITEMS "fast;3220" "balanced;3474" "accurate;3443")
    list(GET entry 0 preset)
    list(GET entry 1 measured)
    read_row("preset preset=${preset}" psnr misclassified_${preset})
    set(psnr_${preset} ${psnr})
    math(EXPR floor "${measured} - ${kStep}")
    math(EXPR margin "${psnr} - ${floor}")
    as_db(${psnr} psnr_text)
    as_db(${floor} floor_text)
    as_db(${measured} measured_text)
    string(APPEND report "  ${preset}: ${psnr_text} dB, floor ${floor_text} dB (measured ${measured_text} less 0.15), margin ${margin} x0.01 dB\n")
    if(psnr LESS floor)
        string(APPEND failures "${preset} scores ${psnr_text} dB on the held-out scene, under its floor ${floor_text} dB (measured ${measured_text})\n")
    endif()
endforeach()
if(NOT psnr_balanced LESS 3800)
    string(APPEND failures "balanced reaches the 38 dB target on the held-out scene (${psnr_balanced} x0.01 dB): the known gap is closed, update this check and docs/benchmark.md\n")
endif()
if(NOT psnr_fast LESS psnr_balanced OR NOT psnr_fast LESS psnr_accurate)
    string(APPEND failures "fast (${psnr_fast}) is not the least accurate preset (balanced ${psnr_balanced}, accurate ${psnr_accurate})\n")
endif()
if(NOT misclassified_accurate LESS misclassified_fast OR NOT misclassified_fast LESS misclassified_balanced)
    string(APPEND failures "misclassification (x0.001 %) not accurate < fast < balanced: ${misclassified_accurate}, ${misclassified_fast}, ${misclassified_balanced}\n")
endif()

read_row("defaults defaults=-" defaults ignored)
read_row("defaults motionBlur.samples=32" samples32 ignored)
read_row("defaults motionBlur.maxBlurPixels=16" clamp16 ignored)
read_row("defaults motionBlur.maxBlurPixels=64" clamp64 ignored)
math(EXPR knee "${samples32} - ${defaults}")
math(EXPR longer "${clamp64} - ${defaults}")
math(EXPR shorter "${defaults} - ${clamp16}")
string(APPEND report "  defaults ${defaults}; 32 samples +${knee}; clamp 64 +${longer}; clamp 16 -${shorter} (x0.01 dB)\n")
if(NOT knee LESS 25)
    string(APPEND failures "32 blur samples add ${knee} x0.01 dB to the default 12: the default is not at the knee here\n")
endif()
if(longer GREATER 5)
    string(APPEND failures "a 64-pixel clamp adds ${longer} x0.01 dB to the default 32: the clamp cuts real motion here\n")
endif()
if(shorter LESS 100)
    string(APPEND failures "a 16-pixel clamp loses only ${shorter} x0.01 dB: the held-out scene's blurs are too short to test the clamp\n")
endif()

read_row("defaults motionBlur.tapsPerPixel=off" allTaps ignored)
math(EXPR perPixelLoss "${allTaps} - ${defaults}")
string(APPEND report "  taps per pixel off: ${perPixelLoss} x0.01 dB better than 1 per pixel\n")
if(perPixelLoss GREATER 5)
    string(APPEND failures "1 tap per pixel of blur loses ${perPixelLoss} x0.01 dB against all samples\n")
endif()
# The shadow rows have no PSNR: misclassification only (thousandths of a percent).
function(read_misclassified label out_value)
    string(REPLACE "." "\\." pattern "${label}")
    if(NOT out MATCHES "motion-heldout ${pattern}: [^\n]*misclassified ([0-9]+)\\.([0-9][0-9][0-9])%")
        message(FATAL_ERROR "no row '${label}' with a misclassification on the held-out scene:\n${out}")
    endif()
    math(EXPR value "${CMAKE_MATCH_1} * 1000 + 1${CMAKE_MATCH_2} - 1000")
    set(${out_value} ${value} PARENT_SCOPE)
endfunction()
read_row("defaults defaults=-" ignored defaultsMisclassified)
read_misclassified("defaults shadows.adaptivePcf=off" noEarlyOut)
read_misclassified("defaults shadows.bias=none" noBias)
string(APPEND report "  misclassified (x0.001 %): defaults ${defaultsMisclassified}, early-out off ${noEarlyOut}, no bias ${noBias}\n")
if(defaultsMisclassified GREATER noEarlyOut)
    string(APPEND failures "the PCF early-out adds misclassified pixels: ${defaultsMisclassified} against ${noEarlyOut} without it (x0.001 %)\n")
endif()
math(EXPR acneFloor "3 * ${defaultsMisclassified}")
if(noBias LESS acneFloor)
    string(APPEND failures "without bias only ${noBias} x0.001 % misclassified, under 3x the defaults' ${defaultsMisclassified}: the bias no longer matters here\n")
endif()

if(failures)
    message(FATAL_ERROR "${failures}\n${report}\n${out}")
endif()
message(STATUS "the held-out motion scene:\n${report}")
