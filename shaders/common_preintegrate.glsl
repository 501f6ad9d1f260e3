// Pre-integrated classification (Engel, Kraus, Ertl 2001), shared by the ray caster and the
// slicers: a segment over which the scalar runs linearly from a front to a back value is
// classified as a whole from a 2D table of the transfer function integrated between every pair of
// window coordinates (core::preintegrationTable): straight colour and mean extinction per ds0, so
// a segment of any length d has alpha = 1 - exp(-extinction d), exactly. The window's clamp cuts
// a segment into up to three pieces (below the window, inside it, above it), each classified for
// its own length; outside [0,1] the function is constant (uBelowWindow, uAboveWindow). A zero
// width is a step, crossed in no distance. Needs common_window.glsl. Feature: PREINTEGRATED.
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
#endif
