#pragma once
// The shaders' enum values (shaders/common/constants.glsl), included from C++ and checked here
// against the enums they mirror, so a reordered enum fails to compile instead of drawing wrong.

#include "render/core/RenderSettings.h"
#include "scenegraph/Light.h"
#include "shaders/common/constants.glsl"

namespace penumbra {

static_assert(int(LightType::Directional) == LIGHT_DIRECTIONAL);
static_assert(int(LightType::Point) == LIGHT_POINT);
static_assert(int(LightType::Spot) == LIGHT_SPOT);

static_assert(int(PcfMode::Hardware2x2) == PCF_HARDWARE_2X2);
static_assert(int(PcfMode::Grid4) == PCF_GRID_4);
static_assert(int(PcfMode::Grid16) == PCF_GRID_16);
static_assert(int(PcfMode::Grid64) == PCF_GRID_64);
static_assert(int(PcfMode::Poisson) == PCF_POISSON);
static_assert(int(PcfMode::Nearest) == PCF_NEAREST);

static_assert(int(ToneMapping::Clamp) == TONE_MAPPING_CLAMP);
static_assert(int(ToneMapping::Reinhard) == TONE_MAPPING_REINHARD);
static_assert(int(ToneMapping::Aces) == TONE_MAPPING_ACES);

// A constant's value as the text of a #define handed to a shader variant: no string is built.
#define PENUMBRA_DEFINE_TEXT_OF(value) #value
#define PENUMBRA_DEFINE_TEXT(constant) PENUMBRA_DEFINE_TEXT_OF(constant)

} // namespace penumbra
