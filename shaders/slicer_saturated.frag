// Early termination for the slicers: between batches of planes, the pixels whose composited
// opacity has reached uEarlyExit keep their fragment, which writes the stencil; the slices after
// it fail the stencil test there before their fragment shader runs. Discarded elsewhere.
out vec4 fragColor;
uniform sampler2D uComposite;  // the target so far
uniform float uEarlyExit;

void main()
{
    if (texelFetch(uComposite, ivec2(gl_FragCoord.xy), 0).a < uEarlyExit)
        discard;
    fragColor = vec4(0.0);  // no colour buffer is bound: only the stencil is written
}
