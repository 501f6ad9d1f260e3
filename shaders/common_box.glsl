// The slab test shared by every GPU renderer: the span (enter, leave) of the ray origin + t
// direction in a box; enter > leave where it misses. The CPU twin is core::clipRay (core/box.h),
// which the reference clips its rays with. And bricks' texture coordinates. No uniforms, no
// textures: the callers pass the box and the brick.
vec2 slab(vec3 origin, vec3 direction, vec3 lo, vec3 hi)
{
    vec3 inverse = 1.0 / direction;  // +-inf for a ray parallel to a face: the test still holds
    vec3 a = (lo - origin) * inverse, b = (hi - origin) * inverse;
    vec3 near = min(a, b), far = max(a, b);
    return vec2(max(max(near.x, near.y), near.z), min(min(far.x, far.y), far.z));
}

// Whole-volume texture coordinates p -> those of a brick's texture (core/bricks/brick_layout.h) holding
// `dims` voxels from voxel `origin` of a volume of `volumeDims`. The texture unit filters at
// u = q dims, to a fraction of a texel (8 bits for 8-bit textures on llvmpipe): q is chosen so
// that u is the whole texture's p volumeDims less the origin exactly (the subtraction of a whole
// number is exact; one float step of q either way mends the division's rounding), so a brick's
// sample weighs its voxels as the whole texture's does.
vec3 brickTexel(vec3 p, vec3 volumeDims, vec3 origin, vec3 dims)
{
    vec3 u = p * volumeDims - origin;
    vec3 q = u / dims;
    // For q > 0 one step up is bits + 1; q <= 0 (outside the texture's start) is left as it is.
    uvec3 use = uvec3(greaterThan(q, vec3(0.0)));
    for (int i = 0; i < 2; ++i) {
        vec3 back = q * dims;
        q = uintBitsToFloat(floatBitsToUint(q) + uvec3(lessThan(back, u)) * use - uvec3(greaterThan(back, u)) * use);
    }
    // Where dims is not a power of two some u have no q (q dims skips them). What must then
    // agree is the unit's fixed-point coordinate, u in 1/256 texels rounded to nearest, ties to
    // even (llvmpipe; u * 256 is exact): if it does not, q steps to u's other side.
    vec3 back = q * dims;
    uvec3 across = uvec3(notEqual(roundEven(back * 256.0), roundEven(u * 256.0))) * use;
    return uintBitsToFloat(floatBitsToUint(q) + across * uvec3(lessThan(back, u)) - across * uvec3(greaterThan(back, u)));
}

// The trilinear field with float weights (FILTER_EXACT, core/scene/sample_filter.h): the eight
// texels around p, whole-volume texture coordinates of a volume of volumeDims voxels, read from a
// texture that holds the voxels from `origin` on (a brick's; 0 for the whole volume), clamped to
// the volume's edge as the texture unit clamps. What the unit computes, without its fixed-point
// weights and (llvmpipe, 8-bit textures) its 8-bit result.
float exactTrilinear(sampler3D s, vec3 p, vec3 volumeDims, vec3 origin)
{
    vec3 x = p * volumeDims - 0.5;
    vec3 base = floor(x);
    vec3 f = x - base;
    ivec3 last = ivec3(volumeDims) - 1;
    ivec3 lo = clamp(ivec3(base), ivec3(0), last) - ivec3(origin);
    ivec3 hi = clamp(ivec3(base) + 1, ivec3(0), last) - ivec3(origin);
    float c00 = mix(texelFetch(s, lo, 0).r, texelFetch(s, ivec3(hi.x, lo.y, lo.z), 0).r, f.x);
    float c10 = mix(texelFetch(s, ivec3(lo.x, hi.y, lo.z), 0).r, texelFetch(s, ivec3(hi.x, hi.y, lo.z), 0).r, f.x);
    float c01 = mix(texelFetch(s, ivec3(lo.x, lo.y, hi.z), 0).r, texelFetch(s, ivec3(hi.x, lo.y, hi.z), 0).r, f.x);
    float c11 = mix(texelFetch(s, ivec3(lo.x, hi.y, hi.z), 0).r, texelFetch(s, hi, 0).r, f.x);
    return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
}

// The same within one layer of a stack of 2D textures (axis2d): uv over a layer of layerDims
// texels, the layer's index in the array.
float exactBilinear(sampler2DArray s, vec2 uv, vec2 layerDims, vec2 origin, float layer)
{
    vec2 x = uv * layerDims - 0.5;
    vec2 base = floor(x);
    vec2 f = x - base;
    ivec2 last = ivec2(layerDims) - 1;
    ivec2 lo = clamp(ivec2(base), ivec2(0), last) - ivec2(origin);
    ivec2 hi = clamp(ivec2(base) + 1, ivec2(0), last) - ivec2(origin);
    int l = int(layer);
    float c0 = mix(texelFetch(s, ivec3(lo, l), 0).r, texelFetch(s, ivec3(hi.x, lo.y, l), 0).r, f.x);
    float c1 = mix(texelFetch(s, ivec3(lo.x, hi.y, l), 0).r, texelFetch(s, ivec3(hi, l), 0).r, f.x);
    return mix(c0, c1, f.y);
}
