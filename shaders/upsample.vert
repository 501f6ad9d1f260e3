// The viewport as a quad (two triangles, a strip of four vertices from gl_VertexID): llvmpipe
// draws a screen-aligned rectangle whose fragment shader only copies a texel on its fast linear
// path, and an oversized triangle never qualifies.
out vec2 vUv;

void main()
{
    vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    vUv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
