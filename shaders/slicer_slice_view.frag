// One planar slice through the volume, windowed to grey: the 2D view a radiology viewer shows,
// and the check that the whole path (upload, normalisation, window, float target) is right.
// Features: SLICE_AXIS 0|1|2 (the axis the slice is perpendicular to).
// Leaves out: transfer function, lighting, compositing (those are the volume renderers').
uniform sampler3D uVolume;
uniform float uSlicePosition;  // along SLICE_AXIS, normalised texture coordinate
uniform vec4 uImageToSlice;    // (scale.xy, offset.xy): image uv -> slice-plane uv
in vec2 vUv;
out vec4 fragColor;

void main()
{
    vec2 uv = vUv * uImageToSlice.xy + uImageToSlice.zw;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
        fragColor = vec4(0.0);
        return;
    }
#if SLICE_AXIS == 0
    // Seen from +x (azimuth 90): right is -z, up is +y.
    vec3 p = vec3(uSlicePosition, uv.y, 1.0 - uv.x);
#elif SLICE_AXIS == 1
    // Seen from +y (elevation 90): right is +x, up is -z.
    vec3 p = vec3(uv.x, uSlicePosition, 1.0 - uv.y);
#else
    // Seen from +z (the default view): right is +x, up is +y.
    vec3 p = vec3(uv, uSlicePosition);
#endif
    float t = applyWindow(texture(uVolume, p).r);
    fragColor = vec4(vec3(t), 1.0);
}
