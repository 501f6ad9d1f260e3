// Slice polygons, given in world space (the CPU clips them to the proxy box).
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
uniform vec3 uBoxMin;   // the volume's box in world space
uniform vec3 uBoxSize;
out vec3 vWorld;
out vec3 vTexture;      // normalised box coordinate in [0,1]^3

void main()
{
    vWorld = aPosition;
    vTexture = (aPosition - uBoxMin) / uBoxSize;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
