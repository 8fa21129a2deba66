// Clustered light lists (render/core/LightClusters.h documents the layout and the margins): the
// fragment's cluster from its pixel's screen tile and its view depth's slice, and a cursor that
// walks the unranged lights and the cluster's ranged lights merged in light order, so the sum
// adds the same terms in the same order as the loop over every light. Needs vPosition.

layout(std430, binding = BUFFER_LIGHT_CLUSTERS) readonly buffer LightClusters {
    uint clusterData[];
};

// Per light: xyz its position, w its range grown by 0.1%, squared (-1: no range).
layout(std430, binding = BUFFER_LIGHT_SPHERES) readonly buffer LightSpheres {
    vec4 lightSpheres[];
};

uniform ivec3 uClusterGrid;    // tiles across, tiles up, depth slices
uniform ivec2 uClusterTile;    // tile size in pixels
uniform vec2 uClusterDepth;    // 1 / first slice depth, slices per unit of log depth
uniform vec3 uViewForward;     // camera-relative view axis: depth = dot(vPosition, uViewForward)
uniform int uGlobalLightCount; // unranged lights, listed from clusterData[2 * clusters]

struct LightCursor {
    uint global, globalEnd; // into clusterData: the unranged lights
    uint local, localEnd;   // the cluster's ranged lights
};

LightCursor clusterLights() {
    ivec2 tile = min(ivec2(gl_FragCoord.xy) / uClusterTile, uClusterGrid.xy - 1);
    float depth = dot(vPosition, uViewForward);
    float slice = floor(log(max(depth * uClusterDepth.x, 1e-30)) * uClusterDepth.y);
    int z = int(clamp(slice, 0.0, float(uClusterGrid.z - 1)));
    int cluster = (z * uClusterGrid.y + tile.y) * uClusterGrid.x + tile.x;
    LightCursor cursor;
    cursor.global = uint(2 * uClusterGrid.x * uClusterGrid.y * uClusterGrid.z);
    cursor.globalEnd = cursor.global + uint(uGlobalLightCount);
    cursor.local = clusterData[2 * cluster];
    cursor.localEnd = cursor.local + clusterData[2 * cluster + 1];
    return cursor;
}

// The next light index in light order, or -1 when both lists are done.
int nextLight(inout LightCursor cursor) {
    uint g = cursor.global < cursor.globalEnd ? clusterData[cursor.global] : 0xffffffffu;
    uint l = cursor.local < cursor.localEnd ? clusterData[cursor.local] : 0xffffffffu;
    if (g == l)
        return -1; // both done (a light is never in both lists)
    if (g < l) {
        ++cursor.global;
        return int(g);
    }
    ++cursor.local;
    return int(l);
}

// False when vPosition lies outside light i's grown range sphere: incidence() would find the
// range window 0 there (d > range), so skipping the light changes no bit of the sum, and costs
// 16 bytes instead of the 192-byte Light.
bool mayReach(int i) {
    vec4 sphere = lightSpheres[i];
    vec3 d = sphere.xyz - vPosition;
    return sphere.w < 0.0 || dot(d, d) <= sphere.w;
}
