// Pre-integrated classification (Engel, Kraus, Ertl 2001), shared by the ray caster and the
// slicers: a segment over which the scalar runs linearly from a front to a back value is
// classified as a whole from a 2D table of the transfer function integrated between every pair of
// window coordinates (core::preintegrationTable): straight colour and mean extinction per ds0, so
// a segment of any length d has alpha = 1 - exp(-extinction d), exactly. The window's clamp cuts
// a segment into up to three pieces (below the window, inside it, above it), each classified for
// its own length; outside [0,1] the function is constant (uBelowWindow, uAboveWindow). A zero
// width is a step, crossed in no distance. Needs common_window.glsl. Features: PREINTEGRATED;
// FILTER_EXACT, segments that follow the field (preintegrateField).
#ifdef PREINTEGRATED
uniform sampler2D uPreintegration;  // x: front t, y: back t, entries at t = i / (size - 1)
uniform float uPreintegrationSize;
uniform vec4 uBelowWindow;          // straight colour and extinction per ds0 at t <= 0
uniform vec4 uAboveWindow;          // at t >= 1

// Premultiplied colour and opacity of a stretch of `length` ds0 with this colour and extinction.
vec4 segmentPiece(vec4 colourExtinction, float length)
{
    // No length, no opacity, even for an opaque colour's infinite extinction (inf * 0 is NaN).
    float a = length > 0.0 ? 1.0 - exp(-colourExtinction.a * length) : 0.0;
    return vec4(colourExtinction.rgb * a, a);
}

// Premultiplied colour and opacity of a segment of `length` ds0 whose texture value runs
// linearly from `front` to `back`.
vec4 preintegrate(float front, float back, float length)
{
    float width = max(uWindow.y, 1e-7);
    vec2 t = (vec2(front, back) - (uWindow.x - 0.5 * width)) / width;  // unclamped
    float d = t.y - t.x;
    float inverse = 1.0 / (d >= 0.0 ? max(d, 1e-20) : min(d, -1e-20));
    // Where t crosses 0 and 1, as fractions of the segment: the part inside the window.
    vec2 u = clamp((vec2(0.0, 1.0) - t.x) * inverse, 0.0, 1.0);
    float enter = min(u.x, u.y), leave = max(u.x, u.y);
    vec2 inside = clamp(t, 0.0, 1.0);
    vec4 table = texture(uPreintegration, (inside * (uPreintegrationSize - 1.0) + 0.5) / uPreintegrationSize);
    vec4 first = segmentPiece(t.x < 0.0 ? uBelowWindow : uAboveWindow, enter * length);
    vec4 middle = segmentPiece(table, (leave - enter) * length);
    vec4 last = segmentPiece(t.y < 0.0 ? uBelowWindow : uAboveWindow, (1.0 - leave) * length);
    vec4 c = first + (1.0 - first.a) * middle;
    return c + (1.0 - c.a) * last;
}

#ifdef FILTER_EXACT
float exactScalar(vec3 p);          // the stage's: the field at texture coordinates p, float weights
uniform float uClassificationSlope; // the classification's largest change per texture unit (core::classificationSlope)

// A stretch of `length` ds0 within one cell of voxel centres, from `front` through `middle` to
// `back`: the trilinear field along a line in a cell is a polynomial, taken as the quadratic
// through the three values. The quadratic, evaluated (no more fetches), is cut into linear pieces
// short enough that the slope times its distance from each piece's chord stays under half an
// 8-bit level per ds0.
vec4 curvedPiece(float front, float middle, float back, float length)
{
    float bow = middle - 0.5 * (front + back);  // the quadratic's distance from the chord at the middle
    float pieces = clamp(ceil(sqrt(abs(bow) * uClassificationSlope * length / 0.002)), 1.0, 8.0);
    if (pieces == 1.0)
        return preintegrate(front, back, length);
    vec4 c = vec4(0.0);
    float f0 = front;
    for (float i = 1.0; i <= pieces; ++i) {
        float u = i / pieces;
        float f1 = front + (back - front) * u + 4.0 * bow * u * (1.0 - u);
        c += (1.0 - c.a) * preintegrate(f0, f1, length / pieces);
        f0 = f1;
    }
    return c;
}

// The segment from texture point a (value fa) to b (fb), `length` ds0, following the field as the
// reference does: cut where it crosses a plane of voxel centres (grid: the volume's voxels), where
// trilinear interpolation has its kinks; between them, along a line that turns through more than
// one axis, the field bows (curvedPiece), and along one axis it is linear. Premultiplied.
vec4 preintegrateField(vec3 a, float fa, vec3 b, float fb, float length, vec3 grid)
{
    vec3 va = a * grid - 0.5;        // voxel-centre coordinates: the planes at whole numbers
    vec3 d = b * grid - 0.5 - va;
    vec3 dd = abs(d);
    bool curved = dd.x * dd.y + dd.y * dd.z + dd.x * dd.z > 1e-8 * dot(d, d);
    // Each axis's next crossing and the distance between its crossings, as fractions of the segment.
    vec3 inverse = 1.0 / max(dd, vec3(1e-30));
    vec3 next = mix(va - (ceil(va) - 1.0), floor(va) + 1.0 - va, step(vec3(0.0), d)) * inverse;
    next = mix(vec3(2.0), next, greaterThan(dd, vec3(1e-12)));  // a parallel axis never crosses
    vec4 c = vec4(0.0);
    float s0 = 0.0, f0 = fa;
    for (int i = 0; i < 16 && s0 < 1.0; ++i) {
        float s1 = i == 15 ? 1.0 : min(min(min(next.x, next.y), next.z), 1.0);
        float f1 = s1 >= 1.0 ? fb : exactScalar(mix(a, b, s1));
        if (s1 - s0 > 1e-5) {
            float piece = length * (s1 - s0);
            c += (1.0 - c.a) * (curved ? curvedPiece(f0, exactScalar(mix(a, b, 0.5 * (s0 + s1))), f1, piece)
                                       : preintegrate(f0, f1, piece));
        }
        next += inverse * vec3(lessThanEqual(next, vec3(s1)));
        s0 = s1;
        f0 = f1;
    }
    return c;
}

#endif
#endif
