// Enum values the shaders share with the C++ enums they mirror: render/ShaderConstants.h
// includes this file from C++ and static_asserts each value against its enum. Only #defines.
#ifndef PENUMBRA_CONSTANTS_GLSL
#define PENUMBRA_CONSTANTS_GLSL

// Light::cone.w (scenegraph LightType).
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

// PCF_MODE (ShadowSettings::pcf, PcfMode).
#define PCF_HARDWARE_2X2 0
#define PCF_GRID_4 1
#define PCF_GRID_16 2
#define PCF_GRID_64 3
#define PCF_POISSON 4
#define PCF_NEAREST 5

// TONE_MAPPING (RenderSettings::toneMapping, ToneMapping).
#define TONE_MAPPING_CLAMP 0
#define TONE_MAPPING_REINHARD 1
#define TONE_MAPPING_ACES 2

// VELOCITY_SOURCE: where the blur's velocity comes from (MotionBlurSettings::source). Object and
// shutter velocities are both written by the main pass into its velocity target; camera
// velocities are reconstructed from depth.
#define VELOCITY_FROM_TARGET 0
#define VELOCITY_FROM_DEPTH 1

#endif
