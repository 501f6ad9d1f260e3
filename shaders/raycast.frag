// The single-pass GLSL ray caster: one ray per pixel from the entry to the exit point, sampled at
// equal steps with the classification every renderer shares (window, transfer function, opacity
// correction, shading). Where the camera is inside the box the entry is the near plane.
// Features:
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

float sampleScalar(vec3 world)
{
    return texture(uScalar, (world - uBoxMin) / uBoxSize).r;
}

vec3 sampleGradient(vec3 world)
{
    vec3 p = (world - uBoxMin) / uBoxSize;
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
    int steps = int(ceil(rayLength / uStep - 1e-4));
    float offset = jitter();
    vec4 accumulated = vec4(0.0);
    float maximum = 0.0;
    float previous = 0.0;
    float taken = 0.0;
    for (int k = 0; k < steps; ++k) {
        float t0 = float(k) * uStep;
        float t1 = min(t0 + uStep, rayLength);
        vec3 position = start + direction * (t0 + offset * (t1 - t0));
        float value = sampleScalar(position);
        taken += 1.0;
#if defined(COMPOSITE_MIP)
        maximum = max(maximum, applyWindow(value));
#elif defined(COMPOSITE_ISO)
        if (k > 0 && (previous - uIso) * (value - uIso) <= 0.0 && previous != value) {
            // Bisection between the last two samples.
            vec3 a = start + direction * (t0 - uStep + offset * uStep);
            vec3 b = position;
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
            accumulated = c;
            break;
        }
        previous = value;
#else
        vec4 c = classify(value, (t1 - t0) / uReferenceDistance);
#ifdef LIGHTING
        if (c.a > 0.0)
            c.rgb = shade(c.rgb, sampleGradient(position), -direction);
#endif
        accumulated += (1.0 - accumulated.a) * premultiply(c);
        if (accumulated.a >= uEarlyExit)
            break;
#endif
    }
#ifdef COMPOSITE_MIP
    accumulated = vec4(maximum);
#endif
    fragColor = accumulated;
    fragSamples = taken;
}
