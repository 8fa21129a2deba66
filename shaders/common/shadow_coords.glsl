// Where phong.frag looks up a 2D shadow map, evaluated per vertex in phong.vert: both values
// are affine in the position (the normal offset's distance factor nearly so), so interpolating
// them is exact, and the fragment stage keeps only the division and the lookup.
// Needs common/lights.glsl.

// The normal offset in light-clip space: along unit `normal`, a number of shadow-map texels at
// this distance, so that a surface does not compare against its own texels.
vec4 shadowMapOffset(Light light, vec3 position, vec3 normal) {
    bool directional = light.position.w == 0.0;
    float distanceToLight = directional ? 1.0 : length(light.position.xyz - position);
    return light.shadowMatrix * vec4(normal * (light.shadowParams.y * distanceToLight), 0.0);
}

// The light-clip position of camera-relative `position` (before the offset).
vec4 shadowMapClip(Light light, vec3 position) {
    return light.shadowMatrix * vec4(position, 1.0);
}
