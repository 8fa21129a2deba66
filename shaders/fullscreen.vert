// One triangle that covers the viewport; vTexcoord is 0..1 across the visible part.
out vec2 vTexcoord;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vTexcoord = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
