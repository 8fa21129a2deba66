// Generated from this test's own figures (its MESSAGE lines) on the committed mapping: a
// ratio may move 0.05 beyond its measured value away from 1 and any distance towards 1 (a
// model outside the 0.8-1.25 target may improve); SSIM may drop by 0.03.
// model, file, luminance ratio range, channel ratio range, minimum SSIM
{"CesiumMilkTruck", "CesiumMilkTruck/glTF/CesiumMilkTruck.gltf", {0.950, 1.123}, {0.950, 1.124}, 0.685}, // measured 1.073, RGB 1.072 1.072 1.074, SSIM 0.715
{"DamagedHelmet", "DamagedHelmet/glTF-Binary/DamagedHelmet.glb", {0.783, 1.050}, {0.746, 1.050}, 0.884}, // measured 0.833, RGB 0.796 0.840 0.852, SSIM 0.914
{"LightsPunctualLamp", "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", {0.269, 1.050}, {0.224, 1.050}, 0.276}, // measured 0.319, RGB 0.274 0.330 0.401, SSIM 0.306
{"TextureTransformTest", "TextureTransformTest/glTF/TextureTransformTest.gltf", {0.950, 1.116}, {0.950, 1.127}, 0.955}, // measured 1.066, RGB 1.077 1.064 1.063, SSIM 0.985
{"MetalRoughSpheresNoTextures", "MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf", {0.950, 1.058}, {0.950, 1.061}, 0.873}, // measured 1.008, RGB 1.000 1.010 1.011, SSIM 0.903
{"Avocado", "Avocado/glTF/Avocado.gltf", {0.950, 1.113}, {0.950, 1.187}, 0.959}, // measured 1.063, RGB 1.064 1.061 1.137, SSIM 0.989
{"BoxTextured", "BoxTextured/glTF/BoxTextured.gltf", {0.950, 1.104}, {0.950, 1.106}, 0.938}, // measured 1.054, RGB 1.056 1.054 1.050, SSIM 0.968
