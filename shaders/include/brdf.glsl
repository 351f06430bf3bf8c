// SPDX-License-Identifier: MIT
#ifndef PENUMBRA_BRDF_GLSL
#define PENUMBRA_BRDF_GLSL
// The reflection model every light pipeline and the water shade with (specialization constant 7):
// - PENUMBRA_MODEL_PBR: glTF 2.0 metallic-roughness: specular F D V with Filament's terms (GGX D,
//   height-correlated Smith V, Schlick F with f0 0.04 for dielectrics and the base colour for
//   metals; alpha = roughness^2, roughness >= 0.045). The single-scattering lobe loses energy as
//   it roughens; it is scaled by 1 + f0 (1 / E - 1), E its directional albedo with F = 1
//   (Fdez-Aguera 2019, as Filament), so a white metal reflects everything it receives
//   (kEnergyCompensation, constant 8). Diffuse: c_diff (1 - E_spec(V)) / pi, what the specular
//   layer does not reflect toward the viewer, so no material reflects more than it receives
//   (glTF's c_diff (1 - F(V.H)) does, up to 1.7 times at grazing views of smooth dielectrics).
// - PENUMBRA_MODEL_BLINN_PHONG: the seed's model, albedo N.L + specular (N.H)^shininess.
// Units follow the sun's convention: a light's radiance is what a white Lambertian surface facing
// it reflects, so every BRDF here is pi f.
// Needs common.glsl.

layout(constant_id = 7) const int kMaterialModel = PENUMBRA_MODEL_PBR;
layout(constant_id = 8) const bool kEnergyCompensation = true;
const bool kPbr = kMaterialModel == PENUMBRA_MODEL_PBR;

// x = A, y = B of the split-sum: E_spec = f0 A + B with Schlick's Fresnel, over (N.V, roughness)
// with both ends at texel centres (DfgLut.h).
layout(set = 0, binding = 2) uniform sampler2D dfgLut;

// What the lights need of a surface point, computed once per pixel.
struct Shading {
    vec3 diffuse;       // PBR: (1 - metallic) base colour (1 - E_spec); Blinn-Phong: the albedo
    vec3 f0;            // PBR
    float alpha;        // PBR: roughness^2
    vec3 energy;        // PBR: the multiple-scattering compensation of the specular lobe
    vec3 ambient;       // reflected toward the viewer from a uniform environment of radiance 1, occlusion included
    vec3 ambientDiffuse;  // PBR: its diffuse part (times the environment's irradiance / pi)
    vec3 ambientSpecular; // PBR: its specular part (times the prefiltered environment)
    float specStrength; // Blinn-Phong
    float shininess;    // Blinn-Phong
};

float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}

// The split-sum pair (A, B) for a view at cosine nv and a perceptual roughness.
vec2 dfgTerms(float nv, float roughness) {
    float size = float(textureSize(dfgLut, 0).x);
    return textureLod(dfgLut, vec2(nv, roughness) * ((size - 1.0) / size) + 0.5 / size, 0.0).rg;
}

Shading blinnPhongShading(vec3 albedo, float specStrength, float shininess) {
    Shading s;
    s.diffuse = albedo;
    s.f0 = vec3(0.0);
    s.alpha = 1.0;
    s.energy = vec3(1.0);
    s.ambient = albedo;
    s.ambientDiffuse = albedo;
    s.ambientSpecular = vec3(0.0);
    s.specStrength = specStrength;
    s.shininess = shininess;
    return s;
}

// nv: cosine between the shading normal and the view direction.
Shading pbrShading(vec3 base, float metallic, float roughness, float occlusion, float nv) {
    Shading s;
    float r = clamp(roughness, 0.045, 1.0);
    s.alpha = r * r;
    s.f0 = mix(vec3(0.04), base, clamp(metallic, 0.0, 1.0));
    vec2 dfg = dfgTerms(clamp(nv, 0.0, 1.0), r);
    s.energy = kEnergyCompensation ? 1.0 + s.f0 * (1.0 / max(dfg.x + dfg.y, 1e-3) - 1.0) : vec3(1.0);
    vec3 specularAlbedo = (s.f0 * dfg.x + dfg.y) * s.energy;
    s.diffuse = (1.0 - clamp(metallic, 0.0, 1.0)) * base * (1.0 - specularAlbedo);
    float ao = clamp(occlusion, 0.0, 1.0);
    s.ambientDiffuse = ao * s.diffuse;
    s.ambientSpecular = ao * specularAlbedo;
    s.ambient = s.ambientDiffuse + s.ambientSpecular;
    s.specStrength = 0.0;
    s.shininess = 1.0;
    return s;
}

// Radiance reflected toward v per unit radiance arriving from l, the cosine included. n, l, v unit.
vec3 reflectedLight(Shading s, vec3 n, vec3 l, vec3 v) {
    float nl = dot(n, l);
    if (!(nl > 0.0)) return vec3(0.0);
    vec3 h = normalize(l + v);
    float nh = max(dot(n, h), 0.0);
    if (!kPbr) return s.diffuse * nl + vec3(s.specStrength * pow(nh, s.shininess));
    float nv = max(dot(n, v), 1e-4);
    float a2 = s.alpha * s.alpha;
    float k = nh * nh * (a2 - 1.0) + 1.0;
    float d = a2 / (k * k); // pi D
    float gv = nl * sqrt(nv * nv * (1.0 - a2) + a2);
    float gl = nv * sqrt(nl * nl * (1.0 - a2) + a2);
    float vis = 0.5 / (gv + gl);
    vec3 f = s.f0 + (1.0 - s.f0) * pow5(1.0 - clamp(dot(v, h), 0.0, 1.0));
    return nl * (s.diffuse + (d * vis) * f * s.energy);
}
// Debug views of the sun's reflection toward v (PENUMBRA_DEBUG_BRDF_*): the diffuse and specular
// radiance per unit sun radiance (cosine included), Fresnel's F, GGX's D as D / (1 + D) (so that
// its peak stays visible) and Smith's G2 = 4 V N.L N.V. Zero below the horizon of l.
vec3 brdfTermDebug(int view, Shading s, vec3 n, vec3 l, vec3 v) {
    float nl = dot(n, l);
    if (!(nl > 0.0) || !kPbr) return vec3(0.0);
    vec3 h = normalize(l + v);
    float nh = max(dot(n, h), 0.0), nv = max(dot(n, v), 1e-4);
    float a2 = s.alpha * s.alpha;
    float k = nh * nh * (a2 - 1.0) + 1.0;
    float d = a2 / (3.14159265 * k * k);
    float vis = 0.5 / (nl * sqrt(nv * nv * (1.0 - a2) + a2) + nv * sqrt(nl * nl * (1.0 - a2) + a2));
    vec3 f = s.f0 + (1.0 - s.f0) * pow5(1.0 - clamp(dot(v, h), 0.0, 1.0));
    if (view == PENUMBRA_DEBUG_BRDF_DIFFUSE) return s.diffuse * nl;
    if (view == PENUMBRA_DEBUG_BRDF_SPECULAR) return 3.14159265 * d * vis * f * s.energy * nl;
    if (view == PENUMBRA_DEBUG_BRDF_FRESNEL) return f;
    if (view == PENUMBRA_DEBUG_BRDF_DISTRIBUTION) return vec3(d / (1.0 + d));
    return vec3(4.0 * vis * nl * nv);
}
#endif
