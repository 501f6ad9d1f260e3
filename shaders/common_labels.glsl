// A label layer (core/scene/label_layer.h, its CPU twin): a label volume on its own grid, read in
// its own normalised coordinates through uBoxToLabel from the intensity box's. Ids are never
// interpolated: texelFetch of the nearest voxel, clamped to the edge as the twin clamps. The
// table is a 256-wide 2D texture of straight colour and opacity by id (opacity 0: not shown).
// Features:
//   LABELS_TINT     labelTint: a sample's colour is its label's where that is shown, its opacity
//                   the transfer function's times the label's
//   LABELS_MASK     labelMask: the transfer function's sample kept only where its label is shown
//   LABELS_SURFACE  the shown set's indicator (uLabelInside, trilinear) crosses 1/2 at the
//                   regions' boundary: labelCrossing refines a crossing between two samples by
//                   bisection and labelSurface colours (the nearest shown label, uLabelIds holds
//                   it for the surface style) and lights it (always: a flat surface shows no shape)
#if defined(LABELS_TINT) || defined(LABELS_SURFACE) || defined(LABELS_MASK)
uniform usampler3D uLabelIds;
uniform sampler2D uLabelTable;
uniform mat4 uBoxToLabel;

vec3 labelCoordinate(vec3 p)
{
    return (uBoxToLabel * vec4(p, 1.0)).xyz;
}

int labelIdAt(vec3 p)
{
    ivec3 dims = textureSize(uLabelIds, 0);
    ivec3 v = clamp(ivec3(floor(labelCoordinate(p) * vec3(dims))), ivec3(0), dims - 1);
    return int(texelFetch(uLabelIds, v, 0).r);
}

vec4 labelEntry(int id)
{
    ivec2 size = textureSize(uLabelTable, 0);
    if (id >= size.x * size.y)
        return vec4(0.0);
    return texelFetch(uLabelTable, ivec2(id % 256, id / 256), 0);
}
#endif

#ifdef LABELS_TINT
// c: the transfer function's straight colour and opacity at p, before opacity correction.
vec4 labelTint(vec3 p, vec4 c)
{
    vec4 label = labelEntry(labelIdAt(p));
    return label.a > 0.0 ? vec4(label.rgb, c.a * label.a) : c;
}
#endif

#ifdef LABELS_MASK
vec4 labelMask(vec3 p, vec4 c)
{
    return labelEntry(labelIdAt(p)).a > 0.0 ? c : vec4(c.rgb, 0.0);
}
#endif

#ifdef LABELS_SURFACE
uniform sampler3D uLabelInside;
uniform vec3 uLabelDelta;      // the gradient's half-step along each box axis, box coordinates
uniform float uLabelDistance;  // that step in world units

float labelIndicator(vec3 p)
{
    return texture(uLabelInside, labelCoordinate(p)).r;
}

bool labelCrosses(float a, float b)
{
    return (a - 0.5) * (b - 0.5) < 0.0;
}

// The boundary between a (indicator ia) and b, whose indicators lie either side of 1/2.
vec3 labelCrossing(vec3 a, float ia, vec3 b)
{
    for (int i = 0; i < 12; ++i) {
        vec3 m = 0.5 * (a + b);
        float im = labelIndicator(m);
        if (labelCrosses(ia, im)) {
            b = m;
        } else {
            a = m;
            ia = im;
        }
    }
    return 0.5 * (a + b);
}

vec3 labelGradient(vec3 p)
{
    vec3 dx = vec3(uLabelDelta.x, 0.0, 0.0), dy = vec3(0.0, uLabelDelta.y, 0.0), dz = vec3(0.0, 0.0, uLabelDelta.z);
    return vec3(labelIndicator(p + dx) - labelIndicator(p - dx), labelIndicator(p + dy) - labelIndicator(p - dy),
                labelIndicator(p + dz) - labelIndicator(p - dz)) / (2.0 * uLabelDistance);
}

// The surface at `hit`, premultiplied: the region's colour, lit (common_shade.glsl's Blinn-Phong
// without its threshold: a boundary always has a gradient), at the region's opacity.
vec4 labelSurface(vec3 hit, vec3 toEye)
{
    vec4 label = labelEntry(labelIdAt(hit));
    vec2 light = blinnPhongAbove(labelGradient(hit), toEye, 0.0);
    return vec4((label.rgb * light.x + vec3(light.y)) * label.a, label.a);
}
#endif
