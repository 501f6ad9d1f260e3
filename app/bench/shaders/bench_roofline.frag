// The sampling roofline: k trilinear fetches of the 3D texture per pixel along a line through the
// volume, summed, and nothing else: what this OpenGL can fetch, for the bench to compare modes to.
uniform sampler3D uScalar;
uniform int uFetches;
in vec2 vUv;
out vec4 fragColor;

void main()
{
    float sum = 0.0;
    for (int k = 0; k < uFetches; ++k)
        sum += texture(uScalar, vec3(vUv, (float(k) + 0.5) / float(uFetches))).r;
    fragColor = vec4(sum / float(uFetches));
}
