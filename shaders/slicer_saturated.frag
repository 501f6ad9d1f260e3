// Early termination for the slicers: between batches of planes, the pixels whose composited
// opacity has reached uEarlyExit keep their fragment, which writes the stencil; the slices after
// it fail the stencil test there before their fragment shader runs. Discarded elsewhere.
// FARTHEST (view-aligned planes): pixels whose ray has left the visible bricks for good (the next
// plane lies beyond the farthest visible face) are marked too: nothing is left to add there.
out vec4 fragColor;
uniform sampler2D uComposite;  // the target so far
uniform float uEarlyExit;
#ifdef FARTHEST
uniform sampler2D uFarthest;   // per pixel, the farthest visible offset along the planes' normal
uniform float uNextPlane;      // the offset of the next plane to be drawn
#endif

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    bool done = texelFetch(uComposite, pixel, 0).a >= uEarlyExit;
#ifdef FARTHEST
    done = done || texelFetch(uFarthest, pixel, 0).r < uNextPlane;
#endif
    if (!done)
        discard;
    fragColor = vec4(0.0);  // no colour buffer is bound: only the stencil is written
}
