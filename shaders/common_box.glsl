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
