// The single-pass GLSL ray caster: one ray per pixel through the box, sampled at equal steps
// with the classification every renderer shares (window, transfer function, opacity correction,
// shading). Each pixel's ray runs from the near plane towards the far plane; its span in a box is
// a slab test, so where the camera is inside the box the ray starts at the near plane.
// Features:
//   COMPOSITE_DVR | COMPOSITE_MIP | COMPOSITE_ISO  front to back with early termination, the
//                                                   maximum, or the first crossing of uIso refined by bisection
//   PRECLASSIFIED (DVR): full steps classified from the premultiplied table (common_classify.glsl)
//   PREINTEGRATED (DVR): each segment between two samples classified from its front and back
//                    value (common_preintegrate.glsl), lit with the gradient at its middle
//   ENTRY_FROM_PROXY (DVR, MIP): the ray's span comes from rasterised entry and exit points (the
//                    visible bricks' faces, raycaster/brick_proxy.h) instead of the box uRayBox;
//                    with BRICKED it bounds each brick's part
//   COUNT_SAMPLES: the samples each ray takes, into a second target
//   BRICKED: one pass a brick (core/bricks/brick_layout.h), drawn as its owned box's back faces in
//            visibility order and blended under what is in front (MIP: the maximum): the ray
//            takes only the samples of its steps that lie in the brick's part [uBrickMin,
//            uBrickMax) of the ray, half-open, reading the brick's texture (its apron holds what
//            a sample reads beyond the part); the steps are the unbricked ones, so the bricks'
//            samples are the whole volume's, none doubled or lost
//   LABELS_TINT, LABELS_SURFACE (DVR, unbricked): a label layer (common_labels.glsl) colours the
//                    samples, or its regions' boundaries are found between two steps and drawn
//                    before the later step's sample
//   FILTER_EXACT: the scalar's trilinear interpolation with float weights (common_box.glsl);
//                 pre-integrated, each segment follows the field (common_preintegrate.glsl)
//   LIGHTING, GRADIENT_RGB8 | GRADIENT_RGB16F | GRADIENT_ONTHEFLY, OPACITY_CORRECTION, JITTER, ORTHO
// Each step is an interval of the ray sampled at its middle (jittered within it with JITTER), so
// a step ds evaluates the same midpoint sum as view-aligned slices ds apart. The steps are laid
// from where the ray enters the clip box whatever span is sampled, so skipping empty space never
// moves a sample.
uniform vec2 uTargetSize;    // pixels
#ifdef BRICKED
uniform vec3 uBrickMin;      // the part of the volume the brick owns, world units
uniform vec3 uBrickMax;
uniform vec3 uVolumeDims;    // voxels of the whole volume
uniform vec3 uBrickOrigin;   // the voxel the brick's texture starts at
uniform vec3 uBrickDims;     // the brick texture's voxels
#endif
layout(location = 0) out vec4 fragColor;
#if defined(COUNT_SAMPLES) && defined(BRICKED)
layout(location = 1) out vec4 fragSampleCount;  // alpha 0: the bricks' counts add up under the blend
float fragSamples;
#elif defined(COUNT_SAMPLES)
layout(location = 1) out float fragSamples;  // the samples this ray took
#else
float fragSamples;  // counted only when asked: the second target costs a write a pixel
#endif

uniform sampler2D uEntry;
uniform sampler2D uExit;
uniform sampler3D uScalar;
uniform sampler3D uGradient;
uniform mat4 uInverseViewProjection;
uniform vec3 uBoxMin;
uniform vec3 uBoxSize;
uniform vec3 uClipMin;             // the clip box, world units
uniform vec3 uClipMax;
uniform vec3 uRayBoxMin;           // without ENTRY_FROM_PROXY: the box rays sample, inside the clip box
uniform vec3 uRayBoxMax;
uniform float uStep;               // world units
uniform float uReferenceDistance;  // ds0, world units
uniform float uEarlyExit;          // DVR stops once alpha reaches this
uniform float uIso;                // texture units
uniform vec3 uVoxel;               // one voxel in texture coordinates
uniform vec3 uSpacing;             // world units per voxel
uniform float uDataScale;          // data units per texture unit

// Samples take texture coordinates: [0,1]^3 over the volume's box.
vec3 toTexture(vec3 world)
{
    return (world - uBoxMin) / uBoxSize;
}

// Whole-volume texture coordinates -> the texture sampled (a brick's own).
vec3 texel(vec3 p)
{
#ifdef BRICKED
    return brickTexel(p, uVolumeDims, uBrickOrigin, uBrickDims);  // common_box.glsl
#else
    return p;
#endif
}

// The volume's voxels, and the first one the texture sampled holds.
vec3 volumeGrid()
{
#ifdef BRICKED
    return uVolumeDims;
#else
    return vec3(textureSize(uScalar, 0));
#endif
}

#ifdef FILTER_EXACT
float exactScalar(vec3 p)
{
#ifdef BRICKED
    return exactTrilinear(uScalar, p, uVolumeDims, uBrickOrigin);  // common_box.glsl
#else
    return exactTrilinear(uScalar, p, volumeGrid(), vec3(0.0));
#endif
}
#endif

// The texture unit's value; with FILTER_EXACT the exact one where that may classify otherwise.
float sampleScalar(vec3 p)
{
    float v = texture(uScalar, texel(p)).r;
#ifdef FILTER_EXACT
    if (nearSteep(v, v))  // common_classify.glsl
        v = exactScalar(p);
#endif
    return v;
}

// A pre-integrated segment's ends: exact with FILTER_EXACT, as the field it follows between them.
float segmentScalar(vec3 p)
{
#ifdef FILTER_EXACT
    return exactScalar(p);
#else
    return sampleScalar(p);
#endif
}

vec3 sampleGradient(vec3 p)
{
#ifdef GRADIENT_ONTHEFLY
    // Central differences in the shader, in world units, to compare with the precomputed textures.
    vec3 g;
    g.x = sampleScalar(p + vec3(uVoxel.x, 0, 0)) - sampleScalar(p - vec3(uVoxel.x, 0, 0));
    g.y = sampleScalar(p + vec3(0, uVoxel.y, 0)) - sampleScalar(p - vec3(0, uVoxel.y, 0));
    g.z = sampleScalar(p + vec3(0, 0, uVoxel.z)) - sampleScalar(p - vec3(0, 0, uVoxel.z));
    return g * uDataScale / (2.0 * uSpacing);
#else
    return decodeGradient(texture(uGradient, texel(p)).rgb);
#endif
}

float jitter()
{
#ifdef JITTER
    // A fixed hash of the pixel: deterministic, so a jittered image is reproducible.
    vec2 p = floor(gl_FragCoord.xy);
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
#else
    return 0.5;
#endif
}

// The pixel's ray: from the near plane, its span in the clip box (clip, from the ray's origin)
// and the part of it sampled (span); false where that part is empty.
struct Ray {
    vec3 origin, direction;
    vec2 clip, span;
    float offset;  // where in each step its sample lies, in [0, 1) (1/2 without JITTER)
};

bool pixelRay(out Ray ray)
{
    // The pixel's centre, from the window position (not interpolated), so that a bricked pass
    // drawing box faces casts the very ray of the full-screen pass.
    vec2 vUv = gl_FragCoord.xy / uTargetSize;
    vec4 nearPoint = uInverseViewProjection * vec4(vUv * 2.0 - 1.0, -1.0, 1.0);
    vec4 farPoint = uInverseViewProjection * vec4(vUv * 2.0 - 1.0, 1.0, 1.0);
    vec3 origin = nearPoint.xyz / nearPoint.w;
    vec3 direction = normalize(farPoint.xyz / farPoint.w - origin);
    vec2 clip = slab(origin, direction, uClipMin, uClipMax);
    clip.x = max(clip.x, 0.0);
#if defined(BRICKED) && defined(ENTRY_FROM_PROXY)
    // The brick's part, within a step of the visible bricks' span: every sample the unbricked
    // pass takes is still taken (the extra ones lie in empty space), and the bricks still part
    // the ray half-open.
    vec4 exitPoint = texture(uExit, vUv);
    if (exitPoint.a == 0.0)
        return false;
    vec2 span = slab(origin, direction, uBrickMin, uBrickMax);
    span = vec2(max(span.x, dot(texture(uEntry, vUv).xyz - origin, direction) - uStep),
                min(span.y, dot(exitPoint.xyz - origin, direction) + uStep));
#elif defined(BRICKED)
    vec2 span = slab(origin, direction, uBrickMin, uBrickMax);
#elif defined(ENTRY_FROM_PROXY)
    vec4 exitPoint = texture(uExit, vUv);
    if (exitPoint.a == 0.0)
        return false;
    vec2 span = vec2(dot(texture(uEntry, vUv).xyz - origin, direction), dot(exitPoint.xyz - origin, direction));
#else
    vec2 span = slab(origin, direction, uRayBoxMin, uRayBoxMax);
#endif
    span = vec2(max(span.x, clip.x), min(span.y, clip.y));
    ray = Ray(origin, direction, clip, span, jitter());
    return span.y > span.x;
}

// DVR: a full step's sample at p (texture coordinates), classified for uStep (from the
// premultiplied table with PRECLASSIFIED) and shaded; premultiplied.
vec4 fullStep(vec3 p, vec3 direction)
{
    float value = sampleScalar(p);
#ifdef PRECLASSIFIED
    vec4 c = classifyPremultiplied(value);
#else
    vec4 c = premultiply(classifySample(p, value, uStep / uReferenceDistance));
#endif
#ifdef LIGHTING
    if (c.a > 0.0)
        c = shadePremultiplied(c, sampleGradient(p), -direction);
#endif
    return c;
}

// DVR: the box's last, shorter step's sample, classified for its own distance over ds0.
vec4 lastStep(vec3 p, float ratio, vec3 direction)
{
    vec4 c = classifySample(p, sampleScalar(p), ratio);
#ifdef LIGHTING
    if (c.a > 0.0)
        c.rgb = shade(c.rgb, sampleGradient(p), -direction);
#endif
    return premultiply(c);
}

#ifdef LABELS_SURFACE
// The regions' boundary between the last point tested (its indicator `inside`) and p: the lit
// surface where it crosses, premultiplied, else nothing. Moves the last point to p.
vec4 regionBoundary(inout vec3 last, inout float inside, vec3 p, vec3 direction)
{
    float next = labelIndicator(p);
    vec4 c = labelCrosses(inside, next) ? labelSurface(labelCrossing(last, inside, p), -direction) : vec4(0.0);
    last = p;
    inside = next;
    return c;
}
#endif

#ifdef PREINTEGRATED
// Pre-integrated DVR: the segment from a sample at a (value `front`) to one at b (`back`),
// `ratio` its length over ds0, lit with the gradient at its middle. The exact filter follows the
// field between them (common_preintegrate.glsl).
vec4 segment(vec3 a, float front, vec3 b, float back, float ratio, vec3 direction)
{
#ifdef FILTER_EXACT
    vec4 c = preintegrateField(a, front, b, back, ratio, volumeGrid());
#else
    vec4 c = preintegrate(front, back, ratio);
#endif
#ifdef LIGHTING
    if (c.a > 0.0)
        c = shadePremultiplied(c, sampleGradient(0.5 * (a + b)), -direction);
#endif
    return c;
}

#endif

// The isosurface between a (value va) and b, the samples on either side of a crossing of uIso:
// refined by bisection, coloured by the transfer function at uIso, shaded.
vec4 surface(vec3 a, float va, vec3 b, vec3 direction)
{
    for (int i = 0; i < 10; ++i) {
        vec3 m = 0.5 * (a + b);
        float vm = sampleScalar(m);
        if ((va - uIso) * (vm - uIso) <= 0.0) {
            b = m;
        } else {
            a = m;
            va = vm;
        }
    }
    vec3 hit = 0.5 * (a + b);
    vec4 c = vec4(transferFunction(clamp(applyWindow(uIso), 0.0, 1.0)).rgb, 1.0);
#ifdef LIGHTING
    c.rgb = shade(c.rgb, sampleGradient(hit), -direction);
#endif
    return c;
}

// Step k covers [clip.x + k uStep, clip.x + (k + 1) uStep] of the clip box's span; the span
// sampled is the steps from the one holding span.x to the one holding span.y. Every step but the
// box's last is a full uStep, so it is classified for that one distance; the last for its own.
vec4 castDvr(Ray r)
{
    float boxLength = r.clip.y - r.clip.x;
    int steps = max(int(ceil(boxLength / uStep - 1e-4)), 1);
    int k = clamp(int(floor((r.span.x - r.clip.x) / uStep)), 0, steps - 1);
    int end = clamp(int(ceil((r.span.y - r.clip.x) / uStep - 1e-4)), k + 1, steps);
    vec3 first = toTexture(r.origin + r.direction * (r.clip.x + r.offset * uStep));
    vec3 delta = r.direction * uStep / uBoxSize;  // one full step in texture coordinates
    vec4 accumulated = vec4(0.0);
    int taken = 0;
#ifdef LABELS_SURFACE
    // From where the ray enters the clip box (a label scene skips no empty space: k starts at 0).
    vec3 tested = toTexture(r.origin + r.direction * r.clip.x);
    float inside = labelIndicator(tested);
#endif
    for (; k < min(end, steps - 1) && accumulated.a < uEarlyExit; ++k) {
        vec3 p = first + float(k) * delta;
#ifdef LABELS_SURFACE
        accumulated += (1.0 - accumulated.a) * regionBoundary(tested, inside, p, r.direction);
#endif
        accumulated += (1.0 - accumulated.a) * fullStep(p, r.direction);
        ++taken;
    }
    if (end == steps && accumulated.a < uEarlyExit) {
        float t0 = float(steps - 1) * uStep;
        float last = boxLength - t0;
        vec3 p = toTexture(r.origin + r.direction * (r.clip.x + t0 + r.offset * last));
#ifdef LABELS_SURFACE
        accumulated += (1.0 - accumulated.a) * regionBoundary(tested, inside, p, r.direction);
#endif
        accumulated += (1.0 - accumulated.a) * lastStep(p, last / uReferenceDistance, r.direction);
#ifdef LABELS_SURFACE
        // And from the last sample to where the ray leaves the clip box.
        accumulated += (1.0 - accumulated.a) * regionBoundary(tested, inside, toTexture(r.origin + r.direction * r.clip.y), r.direction);
#endif
        ++taken;
    }
    fragSamples = float(taken);
    return accumulated;
}

// Bricked: the unbricked steps (castDvr) whose sample lies in the brick's part [lo, hi) of the
// ray, measured from the clip box's entry.
vec4 castDvrBricked(Ray r)
{
    float lo = r.span.x - r.clip.x, hi = r.span.y - r.clip.x;
    float boxLength = r.clip.y - r.clip.x;
    int steps = max(int(ceil(boxLength / uStep - 1e-4)), 1);
    int k = clamp(int(floor(lo / uStep - r.offset)), 0, steps - 1);
    int end = clamp(int(ceil(hi / uStep - r.offset)) + 1, k, steps - 1);
    vec3 first = toTexture(r.origin + r.direction * (r.clip.x + r.offset * uStep));
    vec3 delta = r.direction * uStep / uBoxSize;
    vec4 accumulated = vec4(0.0);
    int taken = 0;
    for (; k < end && accumulated.a < uEarlyExit; ++k) {
        float t = (float(k) + r.offset) * uStep;
        if (t < lo || t >= hi)
            continue;
        accumulated += (1.0 - accumulated.a) * fullStep(first + float(k) * delta, r.direction);
        ++taken;
    }
    float t0 = float(steps - 1) * uStep;
    float lastLength = boxLength - t0;
    float tLast = t0 + r.offset * lastLength;
    if (tLast >= lo && tLast < hi && accumulated.a < uEarlyExit) {
        vec3 p = toTexture(r.origin + r.direction * (r.clip.x + tLast));
        accumulated += (1.0 - accumulated.a) * lastStep(p, lastLength / uReferenceDistance, r.direction);
        ++taken;
    }
    fragSamples = float(taken);
    return accumulated;
}

#ifdef PREINTEGRATED
// Segments between the samples post-classification takes, at B_k = (k + o - 1) uStep from the
// clip box entry (o the jitter offset, 1/2 without jitter), and from the box's entry to the first
// and from the last to its exit: the first and last are shorter, the others a full step; the
// scalar is taken as linear over each. The segments sampled are those from the one holding span.x
// to the one holding span.y; the others are empty space.
vec4 castPreintegrated(Ray r)
{
    float boxLength = r.clip.y - r.clip.x;
    float o = r.offset;
    int segments = max(int(ceil(boxLength / uStep - o + 1.0 - 1e-4)), 1);
    int k = clamp(int(floor((r.span.x - r.clip.x) / uStep - o + 1.0)), 0, segments - 1);
    int last = clamp(int(floor((r.span.y - r.clip.x) / uStep - o + 1.0)), k, segments - 1);
    vec3 entry = toTexture(r.origin + r.direction * r.clip.x);
    vec3 along = r.direction / uBoxSize;  // texture coordinates per world unit along the ray
    float b0 = clamp((float(k) + o - 1.0) * uStep, 0.0, boxLength);
    float front = segmentScalar(entry + along * b0);
    vec4 accumulated = vec4(0.0);
    int taken = 1;
    for (; k <= last && accumulated.a < uEarlyExit; ++k) {
        float b1 = k + 1 == segments ? boxLength : clamp((float(k) + o) * uStep, 0.0, boxLength);
        float back = segmentScalar(entry + along * b1);
        accumulated += (1.0 - accumulated.a) *
                       segment(entry + along * b0, front, entry + along * b1, back, (b1 - b0) / uReferenceDistance, r.direction);
        front = back;
        b0 = b1;
        ++taken;
    }
    fragSamples = float(taken);
    return accumulated;
}

// Bricked: the unbricked segments (castPreintegrated), each the brick's that holds its middle; a
// segment whose front is in the brick before reads it from the apron.
vec4 castPreintegratedBricked(Ray r)
{
    float lo = r.span.x - r.clip.x, hi = r.span.y - r.clip.x;
    float boxLength = r.clip.y - r.clip.x;
    float o = r.offset;
    int segments = max(int(ceil(boxLength / uStep - o + 1.0 - 1e-4)), 1);
    int k = clamp(int(floor(lo / uStep - o + 0.5)) - 1, 0, segments - 1);
    int last = clamp(int(floor(hi / uStep - o + 0.5)) + 1, k, segments - 1);
    vec3 entry = toTexture(r.origin + r.direction * r.clip.x);
    vec3 along = r.direction / uBoxSize;
    vec4 accumulated = vec4(0.0);
    int taken = 0, fetched = -2;
    float front = 0.0, b0 = 0.0;
    for (; k <= last && accumulated.a < uEarlyExit; ++k) {
        float start = fetched == k - 1 ? b0 : clamp((float(k) + o - 1.0) * uStep, 0.0, boxLength);
        float b1 = k + 1 == segments ? boxLength : clamp((float(k) + o) * uStep, 0.0, boxLength);
        float middle = 0.5 * (start + b1);
        if (middle < lo || middle >= hi)
            continue;
        if (fetched != k - 1) {
            front = segmentScalar(entry + along * start);
            ++taken;
        }
        float back = segmentScalar(entry + along * b1);
        accumulated += (1.0 - accumulated.a) * segment(entry + along * start, front, entry + along * b1, back,
                                                       (b1 - start) / uReferenceDistance, r.direction);
        front = back;
        b0 = b1;
        fetched = k;
        ++taken;
    }
    fragSamples = float(taken);
    return accumulated;
}

#endif

// As castDvr: step k covers [clip.x + k uStep, clip.x + (k + 1) uStep] of the clip box's span
// (the last one shorter) and is sampled at its offset point; skipping empty space samples the
// steps from the one holding span.x to the one holding span.y, so every sample stays put.
vec4 castMip(Ray r)
{
    float boxLength = r.clip.y - r.clip.x;
    int steps = max(int(ceil(boxLength / uStep - 1e-4)), 1);
    int k = clamp(int(floor((r.span.x - r.clip.x) / uStep)), 0, steps - 1);
    int end = clamp(int(ceil((r.span.y - r.clip.x) / uStep - 1e-4)), k + 1, steps);
    vec3 start = r.origin + r.direction * r.clip.x;
    float maximum = 0.0;
    for (int j = k; j < end; ++j) {
        float t0 = float(j) * uStep;
        float t1 = min(t0 + uStep, boxLength);
        maximum = max(maximum, applyWindow(sampleScalar(toTexture(start + r.direction * (t0 + r.offset * (t1 - t0))))));
    }
    fragSamples = float(end - k);
    return vec4(maximum);
}

// Bricked: the unbricked steps (castMip) whose sample is the brick's; the bricks' maxima meet in
// the blend.
vec4 castMipBricked(Ray r)
{
    float lo = r.span.x - r.clip.x, hi = r.span.y - r.clip.x;
    float boxLength = r.clip.y - r.clip.x;
    int steps = max(int(ceil(boxLength / uStep - 1e-4)), 1);
    int j = clamp(int(floor(lo / uStep)) - 1, 0, steps - 1);
    int end = clamp(int(ceil(hi / uStep)) + 1, j, steps);
    vec3 start = r.origin + r.direction * r.clip.x;
    float maximum = 0.0;
    int taken = 0;
    for (; j < end; ++j) {
        float t0 = float(j) * uStep;
        float t1 = min(t0 + uStep, boxLength);
        float t = t0 + r.offset * (t1 - t0);
        if (t < lo || t >= hi)
            continue;
        maximum = max(maximum, applyWindow(sampleScalar(toTexture(start + r.direction * t))));
        ++taken;
    }
    fragSamples = float(taken);
    return vec4(maximum);
}

// The first crossing of uIso along the span sampled, refined between the two samples around it.
vec4 castIso(Ray r)
{
    vec3 start = r.origin + r.direction * r.span.x;
    float rayLength = r.span.y - r.span.x;
    int steps = max(int(ceil(rayLength / uStep - 1e-4)), 1);
    float previous = 0.0;
    vec4 colour = vec4(0.0);
    int k = 0;
    for (; k < steps; ++k) {
        float t0 = float(k) * uStep;
        float t1 = min(t0 + uStep, rayLength);
        vec3 b = toTexture(start + r.direction * (t0 + r.offset * (t1 - t0)));
        float value = sampleScalar(b);
        if (k > 0 && (previous - uIso) * (value - uIso) <= 0.0 && previous != value) {
            colour = surface(toTexture(start + r.direction * (t0 - uStep + r.offset * uStep)), previous, b, r.direction);
            ++k;
            break;
        }
        previous = value;
    }
    fragSamples = float(k);
    return colour;
}

// Bricked: the unbricked steps of the clip box's span whose sample is the brick's, each with the
// one before it (from the apron when that is the brick before's): a crossing belongs to the brick
// of its later sample, and the first brick along the ray that has one covers the rest (alpha 1).
vec4 castIsoBricked(Ray r)
{
    float lo = r.span.x - r.clip.x, hi = r.span.y - r.clip.x;
    vec3 start = r.origin + r.direction * r.clip.x;
    float rayLength = r.clip.y - r.clip.x;
    int steps = max(int(ceil(rayLength / uStep - 1e-4)), 1);
    int k = clamp(int(floor(lo / uStep)) - 1, 0, steps - 1);
    int end = clamp(int(ceil(hi / uStep)) + 1, k, steps);
    float previous = 0.0;
    int fetched = -2, taken = 0;
    vec4 colour = vec4(0.0);
    for (; k < end; ++k) {
        float t0 = float(k) * uStep;
        float t1 = min(t0 + uStep, rayLength);
        float t = t0 + r.offset * (t1 - t0);
        if (t < lo || t >= hi)
            continue;
        if (k > 0 && fetched != k - 1) {
            float p0 = float(k - 1) * uStep;
            previous = sampleScalar(toTexture(start + r.direction * (p0 + r.offset * (min(p0 + uStep, rayLength) - p0))));
            ++taken;
        }
        vec3 b = toTexture(start + r.direction * t);
        float value = sampleScalar(b);
        ++taken;
        if (k > 0 && (previous - uIso) * (value - uIso) <= 0.0 && previous != value) {
            colour = surface(toTexture(start + r.direction * (t0 - uStep + r.offset * uStep)), previous, b, r.direction);
            break;
        }
        previous = value;
        fetched = k;
    }
    fragSamples = float(taken);
    return colour;
}

void main()
{
    fragSamples = 0.0;
    fragColor = vec4(0.0);
    Ray r;
    if (pixelRay(r)) {
#if defined(BRICKED) && defined(COMPOSITE_DVR) && defined(PREINTEGRATED)
        fragColor = castPreintegratedBricked(r);
#elif defined(BRICKED) && defined(COMPOSITE_DVR)
        fragColor = castDvrBricked(r);
#elif defined(BRICKED) && defined(COMPOSITE_MIP)
        fragColor = castMipBricked(r);
#elif defined(BRICKED) && defined(COMPOSITE_ISO)
        fragColor = castIsoBricked(r);
#elif defined(COMPOSITE_DVR) && defined(PREINTEGRATED)
        fragColor = castPreintegrated(r);
#elif defined(COMPOSITE_DVR)
        fragColor = castDvr(r);
#elif defined(COMPOSITE_MIP)
        fragColor = castMip(r);
#elif defined(COMPOSITE_ISO)
        fragColor = castIso(r);
#endif
    }
#if defined(COUNT_SAMPLES) && defined(BRICKED)
    fragSampleCount = vec4(fragSamples, 0.0, 0.0, 0.0);
#endif
}
