// Generated from this test's own figures (its MESSAGE lines) on the committed mapping: a
// ratio may move 0.05 beyond its measured value away from 1 and any distance towards 1 (a
// model outside the 0.8-1.25 target may improve); SSIM may drop by 0.03.
// model, file, luminance ratio range, channel ratio range, minimum SSIM
{"CesiumMilkTruck", "CesiumMilkTruck/glTF/CesiumMilkTruck.gltf", {0.950, 1.079}, {0.950, 1.079}, 0.948}, // measured 1.029, RGB 1.028 1.029 1.029, SSIM 0.978
{"DamagedHelmet", "DamagedHelmet/glTF-Binary/DamagedHelmet.glb", {0.759, 1.050}, {0.718, 1.050}, 0.885}, // measured 0.809, RGB 0.768 0.817 0.831, SSIM 0.915
{"LightsPunctualLamp", "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", {0.249, 1.050}, {0.212, 1.050}, 0.275}, // measured 0.292, RGB 0.255 0.302 0.361, SSIM 0.302 (all five lights shadowed; 0.299, SSIM 0.305 with four)
{"TextureTransformTest", "TextureTransformTest/glTF/TextureTransformTest.gltf", {0.950, 1.084}, {0.950, 1.084}, 0.968}, // measured 1.034, RGB 1.034 1.034 1.033, SSIM 0.998
{"MetalRoughSpheresNoTextures", "MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf", {0.881, 1.050}, {0.876, 1.050}, 0.903}, // measured 0.931, RGB 0.926 0.932 0.939, SSIM 0.933
{"Avocado", "Avocado/glTF/Avocado.gltf", {0.950, 1.090}, {0.950, 1.093}, 0.961}, // measured 1.040, RGB 1.042 1.039 1.043, SSIM 0.991
{"BoxTextured", "BoxTextured/glTF/BoxTextured.gltf", {0.950, 1.082}, {0.950, 1.083}, 0.940}, // measured 1.032, RGB 1.028 1.033 1.032, SSIM 0.970
{"SpecularTest", "SpecularTest/glTF/SpecularTest.gltf", {0.950, 1.084}, {0.950, 1.085}, 0.911}, // measured 1.034, RGB 1.034 1.034 1.035, SSIM 0.941
{"BoxVertexColors", "BoxVertexColors/glTF/BoxVertexColors.gltf", {0.935, 1.050}, {0.930, 1.067}, 0.951}, // measured 0.985, RGB 0.980 0.980 1.017, SSIM 0.981
{"VertexColorTest", "VertexColorTest/glTF/VertexColorTest.gltf", {0.950, 1.085}, {0.950, 1.102}, 0.893}, // measured 1.035, RGB 1.052 1.049 1.009, SSIM 0.923
