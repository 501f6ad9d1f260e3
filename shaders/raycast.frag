// The single-pass GLSL ray caster: one ray per pixel from the entry to the exit point, sampled at
// equal steps with the classification every renderer shares (window, transfer function, opacity
// correction, shading). Where the camera is inside the box the entry is the near plane.
// Features:
//   PRECLASSIFIED (DVR): full steps classified from the premultiplied table (common_classify.glsl)
//   COMPOSITE_DVR | COMPOSITE_MIP | COMPOSITE_ISO  front to back with early termination, the
//                                                   maximum, or the first crossing of uIso refined by bisection
//   LIGHTING, GRADIENT_RGB8 | GRADIENT_RGB16F | GRADIENT_ONTHEFLY, OPACITY_CORRECTION, JITTER, ORTHO
// Each step is an interval of the ray sampled at its middle (jittered within it with JITTER), so
// a step ds evaluates the same midpoint sum as view-aligned slices ds apart.
in vec2 vUv;
layout(location = 0) out vec4 fragColor;
layout(location = 1) out float fragSamples;

uniform sampler2D uEntry;
uniform sampler2D uExit;
uniform sampler3D uScalar;
uniform sampler3D uGradient;
uniform mat4 uInverseViewProjection;
uniform vec3 uEye;
uniform vec3 uBoxMin;
uniform vec3 uBoxSize;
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

float sampleScalar(vec3 p)
{
    return texture(uScalar, p).r;
}

vec3 sampleGradient(vec3 p)
{
#ifdef GRADIENT_ONTHEFLY
    // Central differences in the shader, in world units, to compare with the precomputed textures.
    vec3 g;
    g.x = texture(uScalar, p + vec3(uVoxel.x, 0, 0)).r - texture(uScalar, p - vec3(uVoxel.x, 0, 0)).r;
    g.y = texture(uScalar, p + vec3(0, uVoxel.y, 0)).r - texture(uScalar, p - vec3(0, uVoxel.y, 0)).r;
    g.z = texture(uScalar, p + vec3(0, 0, uVoxel.z)).r - texture(uScalar, p - vec3(0, 0, uVoxel.z)).r;
    return g * uDataScale / (2.0 * uSpacing);
#else
    return decodeGradient(texture(uGradient, p).rgb);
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

void main()
{
    fragSamples = 0.0;
    vec4 exitPoint = texture(uExit, vUv);
    if (exitPoint.a == 0.0) {
        fragColor = vec4(0.0);
        return;
    }
    vec4 entryPoint = texture(uEntry, vUv);
    vec3 start = entryPoint.xyz;
    if (entryPoint.a == 0.0) {
        // The front face was clipped by the near plane: the camera is inside the box.
        vec4 near = uInverseViewProjection * vec4(vUv * 2.0 - 1.0, -1.0, 1.0);
        start = near.xyz / near.w;
    }
    vec3 ray = exitPoint.xyz - start;
    float rayLength = length(ray);
    if (!(rayLength > 0.0)) {
        fragColor = vec4(0.0);
        return;
    }
    vec3 direction = ray / rayLength;
    int steps = max(int(ceil(rayLength / uStep - 1e-4)), 1);
    float offset = jitter();
    vec3 first = toTexture(start + direction * (offset * uStep));
    vec3 delta = direction * uStep / uBoxSize;  // one full step in texture coordinates
#if defined(COMPOSITE_DVR)
    // Every step but the last is a full uStep, so it is classified for that one distance (from the
    // premultiplied table with PRECLASSIFIED); the last, shorter step is classified for its own.
    vec4 accumulated = vec4(0.0);
    int k = 0;
    for (; k < steps - 1 && accumulated.a < uEarlyExit; ++k) {
        vec3 p = first + float(k) * delta;
        float value = sampleScalar(p);
#ifdef PRECLASSIFIED
        vec4 c = classifyPremultiplied(value);
#else
        vec4 c = premultiply(classify(value, uStep / uReferenceDistance));
#endif
#ifdef LIGHTING
        if (c.a > 0.0)
            c = shadePremultiplied(c, sampleGradient(p), -direction);
#endif
        accumulated += (1.0 - accumulated.a) * c;
    }
    if (accumulated.a < uEarlyExit) {
        float t0 = float(steps - 1) * uStep;
        float last = rayLength - t0;
        vec3 p = toTexture(start + direction * (t0 + offset * last));
        vec4 c = classify(sampleScalar(p), last / uReferenceDistance);
#ifdef LIGHTING
        if (c.a > 0.0)
            c.rgb = shade(c.rgb, sampleGradient(p), -direction);
#endif
        accumulated += (1.0 - accumulated.a) * premultiply(c);
        ++k;
    }
    fragColor = accumulated;
    fragSamples = float(k);
#elif defined(COMPOSITE_MIP)
    float maximum = 0.0;
    for (int k = 0; k < steps; ++k) {
        float t0 = float(k) * uStep;
        float t1 = min(t0 + uStep, rayLength);
        maximum = max(maximum, applyWindow(sampleScalar(toTexture(start + direction * (t0 + offset * (t1 - t0))))));
    }
    fragColor = vec4(maximum);
    fragSamples = float(steps);
#else
    // The first crossing of uIso, refined by bisection between the two samples around it.
    float previous = 0.0;
    fragColor = vec4(0.0);
    int k = 0;
    for (; k < steps; ++k) {
        float t0 = float(k) * uStep;
        float t1 = min(t0 + uStep, rayLength);
        vec3 b = toTexture(start + direction * (t0 + offset * (t1 - t0)));
        float value = sampleScalar(b);
        if (k > 0 && (previous - uIso) * (value - uIso) <= 0.0 && previous != value) {
            vec3 a = toTexture(start + direction * (t0 - uStep + offset * uStep));
            float va = previous;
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
            fragColor = c;
            ++k;
            break;
        }
        previous = value;
    }
    fragSamples = float(k);
#endif
}
