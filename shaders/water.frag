#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gerstner.glsl"
#include "lighting.glsl"
#include "sky_luts.glsl"

layout(constant_id = 0) const int kDebugView = PENUMBRA_DEBUG_NONE;
layout(push_constant) uniform Push { DrawPush draw; };

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec2 inRestXz;
layout(location = 0) out vec4 outColor;

void main() {
    // Per-pixel analytic normal: sharper highlights than interpolated vertex normals.
    vec3 n = gerstnerNormal(inRestXz, frame.cameraPosition.w);
    vec3 v = normalize(frame.cameraPosition.xyz - inWorldPos);
    if (dot(n, v) < 0.0) n = normalize(n - 2.0 * dot(n, v) * v * 0.5);
    vec3 l = frame.sunDirection.xyz;
    float cosTheta = clamp(dot(n, v), 0.0, 1.0);
    float f0 = water.deepColor.w;
    float fresnel = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = environmentRadiance(reflect(-v, n));

    // Depth colour: light travels further through the water at grazing angles, so the body
    // colour goes from the shallow tint toward the deep one with the optical path.
    float path = 1.0 / max(cosTheta, 0.05);
    vec3 body = mix(water.shallowColor.rgb, water.deepColor.rgb, 1.0 - exp(-0.6 * path));
    float shadow = shadowFactor(inWorldPos, vec3(0, 1, 0));
    vec3 sun = frame.sunColor.rgb * frame.sunDirection.w;
    // Light entering the water: the sky's irradiance (image-based with kIbl, as every surface is
    // lit) and the shadowed sun.
    vec3 skyIn = kIbl && kPbr ? iblDiffuse(n) : frame.ambientColor.rgb;
    vec3 lit = body * (skyIn + shadow * sun * max(dot(n, l), 0.0));

    vec3 highlight;
    if (kPbr) {
        // The sun's glint with the scene's BRDF: a dielectric lobe of the water's f0 with the
        // roughness whose GGX lobe the highlight exponent stands for (alpha^2 = 2 / (s + 2)).
        Shading glint = blinnPhongShading(vec3(0.0), 0.0, 1.0);
        glint.f0 = vec3(f0);
        glint.alpha = sqrt(2.0 / (water.shallowColor.w + 2.0));
        highlight = reflectedLight(glint, n, l, v);
    } else {
        vec3 h = normalize(l + v);
        float spec = pow(max(dot(n, h), 0.0), water.shallowColor.w) * (water.shallowColor.w + 8.0) / 25.0;
        highlight = vec3(spec * fresnel);
    }
    vec3 color = mix(lit, reflected, fresnel) + shadow * sun * highlight;

    color = withAerialPerspective(color, gl_FragCoord.xy, length(inWorldPos - frame.cameraPosition.xyz) * atmosphere.radii.z);
    if (kDebugView == PENUMBRA_DEBUG_NORMALS) color = n * 0.5 + 0.5;
    outColor = vec4(color, 1.0);
}
