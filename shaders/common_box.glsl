// The slab test shared by every GPU renderer: the span (enter, leave) of the ray origin + t
// direction in a box; enter > leave where it misses. The CPU twin is core::clipRay (core/box.h),
// which the reference clips its rays with. No uniforms, no textures: the callers pass the box.
vec2 slab(vec3 origin, vec3 direction, vec3 lo, vec3 hi)
{
    vec3 inverse = 1.0 / direction;  // +-inf for a ray parallel to a face: the test still holds
    vec3 a = (lo - origin) * inverse, b = (hi - origin) * inverse;
    vec3 near = min(a, b), far = max(a, b);
    return vec2(max(max(near.x, near.y), near.z), min(min(far.x, far.y), far.z));
}
