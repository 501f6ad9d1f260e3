// The slicing roofline's geometry: uFetches full-screen quads in one draw call, from
// gl_VertexID alone (six vertices a quad).
uniform int uFetches;  // the number of slices
out vec3 vTexture;

void main()
{
    int slice = gl_VertexID / 6;
    int corner = gl_VertexID % 6;
    // Two triangles: corners (0,0) (1,0) (1,1) and (0,0) (1,1) (0,1).
    vec2 uv = vec2(corner == 1 || corner == 2 || corner == 4 ? 1.0 : 0.0, corner == 2 || corner == 4 || corner == 5 ? 1.0 : 0.0);
    vTexture = vec3(uv, (float(slice) + 0.5) / float(uFetches));
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
