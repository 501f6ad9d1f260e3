// A sample's classification from every layer of the scene (core/scene/overlay_layer.h and
// core/scene/transfer_function_2d.h, its CPU twins): the intensity's value through its window
// and its 1D function, or a 2D function of (t, g) with g the gradient magnitude over the largest;
// Levoy's gradient-magnitude opacity; the label layer's tint or mask (common_labels.glsl); then each
// overlay, sampled in its own coordinates through uBoxToOverlay[i], classified by its own window
// and function, and combined with what is below by its operator. Opacity correction comes last,
// once, for the combined sample.
// Features:
//   TF2D N            the 2D function's N boxes (uniform arrays, loops unrolled) in place of uTransferFunction
//   GRADIENT_OPACITY  opacity times g
//   OVERLAYS N        N overlays (unrolled; their samplers indexed by constants)
//   OVERLAY_OPS D     digit i (from the right) the operator of overlay i: 0 mix, 1 max, 2 mask,
//                     3 sum, 4 over (constant, so each combination folds to one operator)
#if defined(TF2D) || defined(GRADIENT_OPACITY)
vec3 sampleGradient(vec3 p);  // the stage's: a gradient texture, or differences on the fly
uniform float uGradientMagnitudeScale;  // 1 / the largest gradient magnitude (world units)

float gradientMagnitude(vec3 p)
{
    return length(sampleGradient(p)) * uGradientMagnitudeScale;
}
#endif

#ifdef TF2D
uniform vec4 uBoxRange[TF2D];   // t0, t1, g0, g1
uniform vec4 uBoxColour[TF2D];  // straight colour, opacity at ds0
uniform float uBoxSoft[TF2D];

float boxWeight(float x, vec2 range, float soft)
{
    if (!(x >= range.x && x <= range.y))
        return 0.0;
    if (!(soft > 0.0))
        return 1.0;
    return min(min(x - range.x, range.y - x) / (0.5 * soft * (range.y - range.x)), 1.0);
}

vec4 transferFunction2D(float t, float g)
{
    vec3 colour = vec3(0.0);
    float weights = 0.0, clear = 1.0;
    for (int i = 0; i < TF2D; ++i) {
        float a = uBoxColour[i].a * boxWeight(t, uBoxRange[i].xy, uBoxSoft[i]) * boxWeight(g, uBoxRange[i].zw, uBoxSoft[i]);
        colour += uBoxColour[i].rgb * a;
        weights += a;
        clear *= 1.0 - a;
    }
    return weights > 0.0 ? vec4(colour / weights, 1.0 - clear) : vec4(0.0);
}
#endif

// The intensity's straight colour and opacity at ds0 (core::classifyValue). A sample that no box
// covers, or whose 1D opacity is 0 before the gradient's modulation, is transparent without the
// gradient's fetch.
vec4 classifyValue(vec3 p, float value)
{
    float t = applyWindow(value);
#ifdef TF2D
    bool covered = false;
    for (int i = 0; i < TF2D; ++i)
        covered = covered || (t >= uBoxRange[i].x && t <= uBoxRange[i].y);
    if (!covered)
        return vec4(0.0);
    float g = gradientMagnitude(p);
    vec4 c = transferFunction2D(t, g);
#else
    vec4 c = transferFunction(t);
#endif
#ifdef GRADIENT_OPACITY
#ifndef TF2D
    if (!(c.a > 0.0))
        return c;
    float g = gradientMagnitude(p);
#endif
    c.a *= clamp(g, 0.0, 1.0);
#endif
    return c;
}

#if defined(OVERLAYS) && OVERLAYS > 0
uniform sampler3D uOverlay[OVERLAYS];
uniform sampler1D uOverlayTf[OVERLAYS];
uniform mat4 uBoxToOverlay[OVERLAYS];
uniform vec2 uOverlayWindow[OVERLAYS];    // texture units of the overlay's own texture
uniform float uOverlayThreshold[OVERLAYS];  // mask, texture units
uniform float uOverlayWeight[OVERLAYS];

const float kMixOpacityLimit = 1.0 - 1.0 / 4096.0;

float extinction(float alpha)
{
    return -log(1.0 - clamp(alpha, 0.0, kMixOpacityLimit));
}

vec4 straightOf(vec4 p)
{
    return p.a > 0.0 ? vec4(clamp(p.rgb / p.a, 0.0, 1.0), clamp(p.a, 0.0, 1.0)) : vec4(0.0);
}

// core::combineLayer: both straight at ds0.
vec4 combineLayer(int op, vec4 below, vec4 layer, bool passes, float weight)
{
    if (op == 0) {
        float tb = extinction(below.a), tl = extinction(layer.a), total = tb + tl;
        float alpha = 1.0 - (1.0 - clamp(below.a, 0.0, 1.0)) * (1.0 - clamp(layer.a, 0.0, 1.0));
        return total > 0.0 ? vec4((below.rgb * tb + layer.rgb * tl) / total, alpha) : vec4(0.0);
    }
    if (op == 1)
        return straightOf(max(premultiply(below), premultiply(layer)));
    if (op == 2)
        return passes ? below : vec4(below.rgb, 0.0);
    if (op == 3)
        return straightOf(premultiply(below) + weight * premultiply(layer));
    return straightOf(premultiply(layer) + (1.0 - clamp(layer.a, 0.0, 1.0)) * premultiply(below));
}

// In a 2D slice the grey below is opaque: an overlay is painted over it by its opacity, and a
// mask keeps it only where the overlay passes.
int sliceOperator(int op)
{
    return op == 2 ? 2 : 4;
}

// Overlay i at p: outside its box it adds nothing (and a mask keeps nothing).
vec4 overlayLayer(int op, sampler3D volume, sampler1D tf, int i, vec3 p, vec4 below)
{
    vec3 q = (uBoxToOverlay[i] * vec4(p, 1.0)).xyz;
    if (any(lessThan(q, vec3(0.0))) || any(greaterThan(q, vec3(1.0))))
        return op == 2 ? vec4(below.rgb, 0.0) : below;
    float value = texture(volume, q).r;
    vec4 layer = vec4(0.0);
    if (op != 2) {
        float t = applyWindowOf(value, uOverlayWindow[i]);
        layer = texture(tf, (t * (uTransferSize - 1.0) + 0.5) / uTransferSize);
    }
    return combineLayer(op, below, layer, value >= uOverlayThreshold[i], uOverlayWeight[i]);
}

// The operator of the overlay whose digit of OVERLAY_OPS is at `digits` (1, 10, 100, ...):
// constant, so each combination folds to one operator.
int overlayOperator(int digits, bool slice)
{
    int op = (OVERLAY_OPS / digits) % 10;
    return slice ? sliceOperator(op) : op;
}

vec4 withOverlays(vec3 p, vec4 c, bool slice)
{
    c = overlayLayer(overlayOperator(1, slice), uOverlay[0], uOverlayTf[0], 0, p, c);
#if OVERLAYS > 1
    c = overlayLayer(overlayOperator(10, slice), uOverlay[1], uOverlayTf[1], 1, p, c);
#endif
#if OVERLAYS > 2
    c = overlayLayer(overlayOperator(100, slice), uOverlay[2], uOverlayTf[2], 2, p, c);
#endif
#if OVERLAYS > 3
    c = overlayLayer(overlayOperator(1000, slice), uOverlay[3], uOverlayTf[3], 3, p, c);
#endif
#if OVERLAYS > 4
    c = overlayLayer(overlayOperator(10000, slice), uOverlay[4], uOverlayTf[4], 4, p, c);
#endif
#if OVERLAYS > 5
    c = overlayLayer(overlayOperator(100000, slice), uOverlay[5], uOverlayTf[5], 5, p, c);
#endif
#if OVERLAYS > 6
    c = overlayLayer(overlayOperator(1000000, slice), uOverlay[6], uOverlayTf[6], 6, p, c);
#endif
#if OVERLAYS > 7
    c = overlayLayer(overlayOperator(10000000, slice), uOverlay[7], uOverlayTf[7], 7, p, c);
#endif
    return c;
}
#else
vec4 withOverlays(vec3 p, vec4 c, bool slice)
{
    return c;
}
#endif

// Classification of the sample at p (box coordinates) of `value`, straight, opacity corrected
// for distanceRatio = ds / ds0.
vec4 classifySample(vec3 p, float value, float distanceRatio)
{
    vec4 c = classifyValue(p, value);
#ifdef LABELS_TINT
    c = labelTint(p, c);
#endif
#ifdef LABELS_MASK
    c = labelMask(p, c);
#endif
    return correctOpacity(withOverlays(p, c, false), distanceRatio);
}
