// One planar slice through the volume, windowed to grey: the 2D view a radiology viewer shows,
// and the check that the whole path (upload, normalisation, window, float target) is right.
// The plane comes as an origin and two directions in texture coordinates (core::SliceFrame), so
// one program draws every plane in either convention. LABELS_TINT: a label layer's shown regions
// over the grey, outlined. OVERLAYS, OVERLAY_OPS: each overlay painted over the grey by its
// opacity (a mask keeps the grey only where the overlay passes). Leaves out: transfer function, lighting, compositing (those are the
// volume renderers').
uniform sampler2DArray uLayers;  // the two voxel layers around the plane (one in a volume one layer deep)
uniform int uAxis;               // the plane's texture axis: the layers lie along it
uniform float uWeight;           // of the second layer, where the plane lies between them
uniform vec3 uOrigin;          // texture coordinate of the slice's lower left corner
uniform vec3 uAcross, uUp;     // texture coordinates per unit of image uv, across and up
uniform vec4 uImageToSlice;    // (scale.xy, offset.xy): image uv -> slice-plane uv
#ifdef LABELS_TINT
uniform vec3 uPixelAcross, uPixelUp;  // one pixel of the image across and up, texture coordinates
#endif
in vec2 vUv;
out vec4 fragColor;

void main()
{
    vec2 uv = vUv * uImageToSlice.xy + uImageToSlice.zw;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
        fragColor = vec4(0.0);
        return;
    }
    vec3 p = uOrigin + uv.x * uAcross + uv.y * uUp;
    // Within a layer the other two axes in order (core/gl/texture_upload.h's stacks).
    vec2 q = uAxis == 0 ? p.yz : uAxis == 1 ? p.xz : p.xy;
    float value = mix(texture(uLayers, vec3(q, 0.0)).r, texture(uLayers, vec3(q, 1.0)).r, uWeight);
    float t = applyWindow(value);
    fragColor = vec4(vec3(t), 1.0);
#ifdef LABELS_TINT
    // The label layer (common_labels.glsl): each shown region in its colour, outlined where a
    // neighbouring pixel holds another label.
    int id = labelIdAt(p);
    vec4 label = labelEntry(id);
    if (label.a > 0.0) {
        bool edge = labelIdAt(p + uPixelAcross) != id || labelIdAt(p - uPixelAcross) != id || labelIdAt(p + uPixelUp) != id ||
                    labelIdAt(p - uPixelUp) != id;
        fragColor.rgb = mix(fragColor.rgb, edge ? 0.5 * label.rgb : label.rgb, label.a);
    }
#endif
#if defined(OVERLAYS) && OVERLAYS > 0
    // The overlays (common_layers.glsl), each over what is below it by its opacity.
    fragColor = withOverlays(p, fragColor, true);
#endif
}
