// The upsampling of a reduced-resolution render (core/gl/reduced_resolution.h): one bilinear
// fetch a pixel, at the pixel centre mapped into the reduced image, edges clamped.
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D uReduced;

void main()
{
    fragColor = texture(uReduced, vUv);
}
