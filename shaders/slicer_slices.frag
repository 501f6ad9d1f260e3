// One fragment of one slice: sample, classify, shade, and leave compositing to the blend unit
// (front to back with the under operator for DVR, GL_MAX for MIP).
// Features:
//   SOURCE_STACKS + STACK_AXIS 0|1|2  axis2d: a stack of 2D slices, bilinear within a layer;
//     INTERMEDIATE                    blend the two nearest layers (Rezk-Salama et al. 2000)
//   SOURCE_3D                         axis3d and view: the 3D texture, trilinear
//   COMPOSITE_MIP                     the windowed value as grey for max blending (no TF)
//   PREINTEGRATED                     classify the segment to the next plane from its two ends
//                                     (common_preintegrate.glsl), lit with the gradient at its middle
//   KNOWN_LENGTH                      the polygon is far from the clip box's faces
//                                     (SlicePlan::interiorCounts): no slab test
//   PRECLASSIFIED (with KNOWN_LENGTH, ortho): every fragment stands for one distance, so the
//                                     premultiplied table for it (common_classify.glsl) classifies
//   BRICKED                           one brick's texture (core/bricks/brick_layout.h): samples keep
//                                     their whole-volume coordinates, and read the brick's texels
//                                     as the whole texture would weigh them
//   LABELS_TINT, LABELS_SURFACE (DVR, post-classified, unbricked): a label layer
//                                     (common_labels.glsl) colours the samples, or its regions'
//                                     boundaries on the stretch of the ray each plane owns before
//                                     it (back to the plane in front, or the clip box's face; the
//                                     last plane also the stretch behind it) are drawn over the sample
//   FILTER_EXACT                      the scalar's interpolation with float weights (common_box.glsl);
//                                     pre-integrated, the segment follows the field
//                                     (common_preintegrate.glsl)
//   LIGHTING, SHOW_GRADIENTS, GRADIENT_RGB8 | GRADIENT_RGB16F, OPACITY_CORRECTION, ORTHO
in vec3 vWorld;
in vec3 vTexture;
out vec4 fragColor;

uniform vec3 uEye;            // perspective: the eye in world space
uniform vec3 uForward;        // ortho: the viewing direction
uniform vec3 uPlaneNormal;        // unit normal of the slice planes
uniform float uPlaneSpacing;      // distance between planes, world units
uniform float uReferenceDistance; // ds0, world units
uniform vec3 uClipMin;            // the clip box, world units
uniform vec3 uClipMax;
uniform vec3 uBoxSize;            // the volume's box, world units (world -> texture coordinates)

// Where the ray through this fragment enters (x <= 0) and leaves (y >= 0) the clip box, and the
// distance to the next plane along it (z), in world units relative to the fragment.
vec3 rayInBox(vec3 ray)
{
    float along = uPlaneSpacing / max(abs(dot(ray, uPlaneNormal)), 1e-6);
    vec2 span = slab(vWorld, ray, uClipMin, uClipMax);  // common_box.glsl
    float enter = min(span.x, 0.0);
    float leave = max(span.y, 0.0);
    return vec3(enter, leave, along);
}

// The part of the ray this slice stands for, as a distance over ds0. Each plane owns the half
// spacing on either side of it along the ray, clipped to the box; the first and last plane a ray
// meets also own the stretch between them and the box's faces. So the planes partition every
// ray's path through the box exactly, as the ray caster's steps do, and no partial slab at a face
// is lost or counted twice.
float distanceRatio(vec3 ray)
{
#ifdef KNOWN_LENGTH
    return uPlaneSpacing / (max(abs(dot(ray, uPlaneNormal)), 1e-6) * uReferenceDistance);
#else
    vec3 r = rayInBox(ray);
    float lo = -r.z <= r.x ? r.x : max(-0.5 * r.z, r.x);
    float hi = r.z >= r.y ? r.y : min(0.5 * r.z, r.y);
    return max(hi - lo, 0.0) / uReferenceDistance;
#endif
}

#ifdef LABELS_SURFACE
// The regions' boundaries on this fragment's stretches of the ray, composited with its sample
// (premultiplied): the one in front over it, the last plane's behind under it.
vec4 withRegionBoundaries(vec4 sample, vec3 ray)
{
    vec3 along = ray / uBoxSize;
#ifdef KNOWN_LENGTH
    float before = -uPlaneSpacing / max(abs(dot(ray, uPlaneNormal)), 1e-6), after = 0.0;
#else
    vec3 r = rayInBox(ray);
    float before = max(-r.z, r.x), after = r.z >= r.y ? r.y : 0.0;
#endif
    vec3 front = vTexture + along * before;
    float inFront = labelIndicator(front), here = labelIndicator(vTexture);
    vec4 c = labelCrosses(inFront, here) ? labelSurface(labelCrossing(front, inFront, vTexture), -ray) : vec4(0.0);
    c += (1.0 - c.a) * sample;
    if (after > 0.0) {
        vec3 back = vTexture + along * after;
        if (labelCrosses(here, labelIndicator(back)))
            c += (1.0 - c.a) * labelSurface(labelCrossing(vTexture, here, back), -ray);
    }
    return c;
}
#else
vec4 withRegionBoundaries(vec4 sample, vec3 ray)
{
    return sample;
}
#endif

#ifdef PREINTEGRATED
uniform float uEntryFaces;  // 1 while the box's entry faces are drawn, 0 for the planes
uniform float uFirstPlane;  // offset of the first plane along uPlaneNormal, world units
uniform float uPlaneCount;

// Pre-integrated: the length of the segment this fragment stands for, in world units along the
// ray. A plane's runs to the next plane, or to where the ray leaves the box; an entry face's, from
// where the ray enters the box to the first plane it meets. So the segments partition every ray's
// path through the box, as the ray caster's do.
float segmentOf(vec3 ray)
{
    vec3 r = rayInBox(ray);
    float cosine = max(abs(dot(ray, uPlaneNormal)), 1e-6);
    float next = ceil((dot(vWorld, uPlaneNormal) - uFirstPlane) / uPlaneSpacing - 1e-4);
    float toFirst = next < uPlaneCount ? (uFirstPlane + max(next, 0.0) * uPlaneSpacing - dot(vWorld, uPlaneNormal)) / cosine
                                       : r.y;
    return min(mix(r.z, toFirst, uEntryFaces), r.y);
}
#endif

#ifdef BRICKED
uniform vec3 uVolumeDims;   // voxels of the whole volume
uniform vec3 uBrickOrigin;  // the voxel the brick's texture starts at
uniform vec3 uBrickDims;    // the brick texture's voxels
uniform vec3 uPartMin;      // the part of the clip box the brick owns, half-open, world units
uniform vec3 uPartMax;      // (+-FLT_MAX where it meets the clip box's faces)
#define TEXEL(p) brickTexel(p, uVolumeDims, uBrickOrigin, uBrickDims)
#else
#define TEXEL(p) (p)
#endif

#ifdef SOURCE_STACKS
uniform sampler2DArray uScalar;
uniform sampler2DArray uGradient;
uniform float uLayers;  // voxel layers along STACK_AXIS
#if STACK_AXIS == 0
#define LAYER_UV(p) p.yz
#define LAYER_COORD(p) p.x
#elif STACK_AXIS == 1
#define LAYER_UV(p) p.xz
#define LAYER_COORD(p) p.y
#else
#define LAYER_UV(p) p.xy
#define LAYER_COORD(p) p.z
#endif

// Two layers and the weight between them; without INTERMEDIATE the nearest layer alone. Layers
// are counted in the whole volume (a brick's stack starts at its texture's first).
vec4 sampleStack(sampler2DArray stack, vec3 p)
{
    float layer = LAYER_COORD(p) * uLayers - 0.5;
    vec2 uv = LAYER_UV(TEXEL(p));
#ifdef BRICKED
    float first = LAYER_COORD(uBrickOrigin);
#else
    float first = 0.0;
#endif
#ifdef INTERMEDIATE
    float below = floor(layer);
    vec4 a = texture(stack, vec3(uv, clamp(below, 0.0, uLayers - 1.0) - first));
    vec4 b = texture(stack, vec3(uv, clamp(below + 1.0, 0.0, uLayers - 1.0) - first));
    return mix(a, b, layer - below);
#else
    return texture(stack, vec3(uv, clamp(floor(layer + 0.5), 0.0, uLayers - 1.0) - first));
#endif
}
// The volume's voxels: a layer's (the whole volume's when bricked) and the layers.
vec3 volumeGrid()
{
#ifdef BRICKED
    return uVolumeDims;
#else
    vec2 layer = vec2(textureSize(uScalar, 0).xy);
#if STACK_AXIS == 0
    return vec3(uLayers, layer);
#elif STACK_AXIS == 1
    return vec3(layer.x, uLayers, layer.y);
#else
    return vec3(layer, uLayers);
#endif
#endif
}
#ifdef FILTER_EXACT
// As sampleStack, each layer's bilinear weights in float (common_box.glsl).
float exactScalar(vec3 p)
{
    float layer = LAYER_COORD(p) * uLayers - 0.5;
    vec3 grid = volumeGrid();
#ifdef BRICKED
    vec3 origin = uBrickOrigin;
#else
    vec3 origin = vec3(0.0);
#endif
    float first = LAYER_COORD(origin);
#ifdef INTERMEDIATE
    float below = floor(layer);
    float a = exactBilinear(uScalar, LAYER_UV(p), LAYER_UV(grid), LAYER_UV(origin), clamp(below, 0.0, uLayers - 1.0) - first);
    float b = exactBilinear(uScalar, LAYER_UV(p), LAYER_UV(grid), LAYER_UV(origin), clamp(below + 1.0, 0.0, uLayers - 1.0) - first);
    return mix(a, b, layer - below);
#else
    return exactBilinear(uScalar, LAYER_UV(p), LAYER_UV(grid), LAYER_UV(origin), clamp(floor(layer + 0.5), 0.0, uLayers - 1.0) - first);
#endif
}
#endif
float filteredScalar(vec3 p) { return sampleStack(uScalar, p).r; }
vec3 sampleGradient(vec3 p) { return decodeGradient(sampleStack(uGradient, p).rgb); }
#elif defined(SOURCE_3D)
uniform sampler3D uScalar;
uniform sampler3D uGradient;
vec3 volumeGrid()
{
#ifdef BRICKED
    return uVolumeDims;
#else
    return vec3(textureSize(uScalar, 0));
#endif
}
#if defined(FILTER_EXACT) && defined(BRICKED)
float exactScalar(vec3 p) { return exactTrilinear(uScalar, p, uVolumeDims, uBrickOrigin); }  // common_box.glsl
#elif defined(FILTER_EXACT)
float exactScalar(vec3 p) { return exactTrilinear(uScalar, p, volumeGrid(), vec3(0.0)); }
#endif
float filteredScalar(vec3 p) { return texture(uScalar, TEXEL(p)).r; }
vec3 sampleGradient(vec3 p) { return decodeGradient(texture(uGradient, TEXEL(p)).rgb); }
#endif

// The texture unit's value; with FILTER_EXACT the exact one where that may classify otherwise.
float sampleScalar(vec3 p)
{
    float v = filteredScalar(p);
#ifdef FILTER_EXACT
    if (nearSteep(v, v))  // common_classify.glsl
        v = exactScalar(p);
#endif
    return v;
}

void main()
{
#ifdef BRICKED
    // The unbricked frame's fragments, each the brick's whose part holds it.
    if (any(lessThan(vWorld, uPartMin)) || any(greaterThanEqual(vWorld, uPartMax)))
        discard;
#endif
#ifdef ORTHO
    vec3 ray = uForward;
#else
    vec3 ray = normalize(vWorld - uEye);
#endif
#if defined(COMPOSITE_MIP)
    fragColor = vec4(applyWindow(sampleScalar(vTexture)));
#elif defined(PREINTEGRATED)
    float segment = segmentOf(ray);
    vec3 along = ray / uBoxSize;  // texture coordinates per world unit along the ray
#ifdef FILTER_EXACT
    vec3 back = vTexture + along * segment;
    vec4 c = preintegrateField(vTexture, exactScalar(vTexture), back, exactScalar(back), segment / uReferenceDistance, volumeGrid());
#else
    vec4 c = preintegrate(sampleScalar(vTexture), sampleScalar(vTexture + along * segment), segment / uReferenceDistance);
#endif
#if defined(LIGHTING) || defined(SHOW_GRADIENTS)
    if (c.a > 0.0) {
        vec3 gradient = sampleGradient(vTexture + along * (0.5 * segment));
#ifdef SHOW_GRADIENTS
        c.rgb = gradientColour(gradient) * c.a;
#endif
#ifdef LIGHTING
        c = shadePremultiplied(c, gradient, -ray);
#endif
    }
#endif
    fragColor = c;
#elif defined(PRECLASSIFIED)
    // Interior, ortho: the ray caster's table for this one distance, premultiplied.
    vec4 c = classifyPremultiplied(sampleScalar(vTexture));
#if defined(LIGHTING) || defined(SHOW_GRADIENTS)
    if (c.a > 0.0) {
        vec3 gradient = sampleGradient(vTexture);
#ifdef SHOW_GRADIENTS
        c.rgb = gradientColour(gradient) * c.a;
#endif
#ifdef LIGHTING
        c = shadePremultiplied(c, gradient, -ray);
#endif
    }
#endif
    fragColor = withRegionBoundaries(c, ray);
#else
    vec4 c = classifySample(vTexture, sampleScalar(vTexture), distanceRatio(ray));
#if defined(LIGHTING) || defined(SHOW_GRADIENTS)
    // A transparent sample adds nothing: no gradient fetch, no shading (as in the ray caster).
    if (c.a > 0.0) {
        vec3 gradient = sampleGradient(vTexture);
#ifdef SHOW_GRADIENTS
        c.rgb = gradientColour(gradient);
#endif
#ifdef LIGHTING
        c.rgb = shade(c.rgb, gradient, -ray);
#endif
    }
#endif
    fragColor = withRegionBoundaries(premultiply(c), ray);
#endif
}
