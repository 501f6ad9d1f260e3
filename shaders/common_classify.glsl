// Classification shared by every GPU renderer (docs/cli.md): value -> window (common_window.glsl) ->
// t -> transfer function -> opacity correction. The C++ twin is core/scene/classifier.h.
// Features: OPACITY_CORRECTION, PRECLASSIFIED, FILTER_EXACT (the range the exact filter reads).
uniform sampler1D uTransferFunction;
uniform float uTransferSize;  // entries of the lookup table, sampled at t = i / (size - 1)

vec4 transferFunction(float t)
{
    return texture(uTransferFunction, (t * (uTransferSize - 1.0) + 0.5) / uTransferSize);
}

// Straight colour and opacity for one sample; distanceRatio = ds / ds0, the distance this sample
// stands for over the reference distance. a' = 1 - (1 - a)^(ds/ds0) (Engel et al., Real-Time
// Volume Graphics, 9.1), exact at a = 0 and a = 1.
vec4 correctOpacity(vec4 c, float distanceRatio)
{
    float a = clamp(c.a, 0.0, 1.0);
#ifdef OPACITY_CORRECTION
    a = a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - a, distanceRatio);
#endif
    return vec4(c.rgb, a);
}

vec4 classify(float value, float distanceRatio)
{
    return correctOpacity(transferFunction(applyWindow(value)), distanceRatio);
}

vec4 premultiply(vec4 c)
{
    return vec4(c.rgb * c.a, c.a);
}

#ifdef PRECLASSIFIED
// For renderers whose samples all stand for the same distance: the transfer function classified
// on the CPU for that distance (core::classifiedLookupTable: premultiplied, opacity corrected),
// indexed by the texture value itself. uClassifiedMap folds the window and the table's texel
// centres into one multiply-add, and clamp-to-edge does the window's clamp; one fetch, no pow.
uniform sampler1D uClassified;
uniform vec2 uClassifiedMap;

vec4 classifyPremultiplied(float value)
{
    return texture(uClassified, value * uClassifiedMap.x + uClassifiedMap.y);
}
#endif

#ifdef FILTER_EXACT
// The texture values between which the classification changes, widened by the texture unit's
// error (core::steepRange): a value the unit filtered outside it classifies as the exact one.
uniform vec2 uSteepRange;

bool nearSteep(float lo, float hi)
{
    return hi >= uSteepRange.x && lo <= uSteepRange.y;
}
#endif
