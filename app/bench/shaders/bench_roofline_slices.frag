// The slicing roofline: one trilinear fetch a fragment, blended front to back into the target,
// and nothing else: what this OpenGL can composite as slices, for the bench to compare the
// slicers to.
uniform sampler3D uScalar;
in vec3 vTexture;
out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(uScalar, vTexture).r * 0.01);
}
