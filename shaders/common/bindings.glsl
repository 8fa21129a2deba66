// Binding points shared by the shaders and the C++ code, which #includes this file itself
// (render/passes/ForwardPhongPass.h and the passes' .cpp files), so each number exists once.
// Only #defines here.
#define ATTRIBUTE_POSITION 0
#define ATTRIBUTE_NORMAL 1
#define ATTRIBUTE_TANGENT 2
#define ATTRIBUTE_TEXCOORD0 3
#define ATTRIBUTE_TEXCOORD1 4
#define ATTRIBUTE_COLOR 5

#define BUFFER_LIGHTS 0
// Deformed geometry (render/DeformationBuffers.h): per frame the joint matrices and active morph
// weights of every draw, per primitive its skin influences and morph displacements, per node
// its instance matrices.
#define BUFFER_JOINTS 1
#define BUFFER_SKIN_INFLUENCES 2
#define BUFFER_MORPH_TARGETS 3
#define BUFFER_MORPH_WEIGHTS 4
#define BUFFER_INSTANCES 5
// Clustered light lists and the lights' range spheres (render/core/LightClusters.h),
// CLUSTERED_LIGHTS variants only.
#define BUFFER_LIGHT_CLUSTERS 6
#define BUFFER_LIGHT_SPHERES 7

#define TEXTURE_BASE_COLOR 0
#define TEXTURE_EMISSIVE 1
#define TEXTURE_NORMAL 2
#define TEXTURE_METALLIC_ROUGHNESS 3
#define TEXTURE_SHADOW_2D_FIRST 4
#define MAX_SHADOW_MAPS_2D 8
#define TEXTURE_SHADOW_CUBE_FIRST 12
#define MAX_SHADOW_CUBES 4
// Past the shadow units: GL 4.5 promises 16 fragment texture units, desktop drivers and
// llvmpipe have 32. Only OCCLUSION_TEXTURE and SPECULAR_(COLOR_)TEXTURE variants use them.
#define TEXTURE_OCCLUSION 16
#define TEXTURE_SPECULAR 17
#define TEXTURE_SPECULAR_COLOR 18
// The layered material extensions (common/material_layers.glsl), their variants only.
#define TEXTURE_CLEARCOAT 19
#define TEXTURE_CLEARCOAT_ROUGHNESS 20
#define TEXTURE_CLEARCOAT_NORMAL 21
#define TEXTURE_SHEEN_COLOR 22
#define TEXTURE_SHEEN_ROUGHNESS 23
#define TEXTURE_TRANSMISSION 24
#define TEXTURE_THICKNESS 25
#define TEXTURE_DIFFUSE_TRANSMISSION 26

#define TEXTURE_POST_COLOR 0
#define TEXTURE_POST_VELOCITY 1
#define TEXTURE_POST_DEPTH 2
#define TEXTURE_POST_TILES 3

#define OUTPUT_COLOR 0
#define OUTPUT_VELOCITY 1
#define OUTPUT_SHADOW_FACTORS 2
