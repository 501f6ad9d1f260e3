// Empty-space skipping for view-aligned planes: the visible bricks' faces that face away from the
// camera write their offset along the planes' normal, blended to the largest: the farthest
// visible point along each ray. The saturation pass marks a pixel done once the planes pass it.
in vec3 vWorld;
out vec4 fragColor;
uniform vec3 uPlaneNormal;

void main()
{
    fragColor = vec4(dot(vWorld, uPlaneNormal));
}
