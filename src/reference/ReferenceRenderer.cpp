// SPDX-License-Identifier: MIT
#include "reference/ReferenceRenderer.h"

#include "reference/RayGeometry.h"
#include "reference/ReferenceLighting.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

namespace penumbra {
namespace {

constexpr float kMinSceneScale = 1e-3f;


// Rows go to threads through a shared counter; each pixel depends only on its coordinates, so
// the result does not depend on which thread shades which row.
template <class ShadeRow>
void forEachRow(uint32_t height, uint32_t requestedThreads, const ShadeRow& shadeRow) {
    uint32_t threads = requestedThreads ? requestedThreads : std::thread::hardware_concurrency();
    threads = std::clamp(threads, 1u, std::max(height, 1u));
    std::atomic<uint32_t> next{0};
    auto worker = [&] {
        for (uint32_t y = next.fetch_add(1); y < height; y = next.fetch_add(1)) shadeRow(y);
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (uint32_t i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
}

} // namespace

ReferenceRenderer::ReferenceRenderer(const ReferenceScene& scene)
    : mSpheres(scene.spheres),
      mPlanes(scene.planes),
      mSun(scene.sun),
      mAmbient(scene.ambient),
      mPointLights(scene.pointLights),
      mSpotLights(scene.spotLights) {
    mViewProj = glm::dmat4(scene.proj) * glm::dmat4(scene.view);
    mInvViewProj = glm::inverse(mViewProj);
    mCameraPosition = glm::vec3(glm::inverse(glm::dmat4(scene.view))[3]);

    glm::vec3 lo = mCameraPosition, hi = mCameraPosition;
    std::vector<BvhTriangle> all, casters;
    for (uint32_t m = 0; m < scene.meshes.size(); ++m) {
        const ReferenceMesh& mesh = scene.meshes[m];
        mMeshMaterials.push_back(mesh.material);
        const glm::dmat4 world(mesh.world);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
        const double handedness = glm::determinant(glm::dmat3(world)) < 0.0 ? -1.0 : 1.0;
        const bool masked = mesh.material.alpha == ReferenceAlpha::Mask;
        mMaskedCasters = mMaskedCasters || (masked && mesh.castShadows);
        const std::vector<Vertex>& vertices = mesh.mesh.vertices;
        const std::vector<uint32_t>& indices = mesh.mesh.indices;
        for (size_t i = 0; i + 2 < indices.size(); i += 3) {
            if (indices[i] >= vertices.size() || indices[i + 1] >= vertices.size() ||
                indices[i + 2] >= vertices.size())
                continue;
            TriangleInfo info;
            info.mesh = m;
            glm::vec3* corners[3] = {&info.positions.p0, &info.positions.p1, &info.positions.p2};
            for (int k = 0; k < 3; ++k) {
                const Vertex& v = vertices[indices[i + k]];
                *corners[k] = glm::vec3(world * glm::dvec4(v.position, 1.0));
                info.normals[k] = glm::vec3(normalMatrix * glm::dvec3(v.normal));
                info.uvs[k] = v.uv;
                info.tangents[k] = glm::vec4(glm::vec3(glm::dmat3(world) * glm::dvec3(v.tangent)),
                                             float(handedness * double(v.tangent.w)));
                lo = glm::min(lo, *corners[k]);
                hi = glm::max(hi, *corners[k]);
            }
            mTriangles.push_back(info);
            all.push_back(info.positions);
            if (mesh.castShadows) {
                casters.push_back(info.positions);
                mCasterTriangles.push_back(uint32_t(mTriangles.size() - 1));
            }
        }
    }
    for (const ReferenceSphere& s : mSpheres) {
        lo = glm::min(lo, s.centre - glm::vec3(s.radius));
        hi = glm::max(hi, s.centre + glm::vec3(s.radius));
    }
    for (const ReferencePlane& p : mPlanes) {
        lo.y = std::min(lo.y, p.height);
        hi.y = std::max(hi.y, p.height);
    }
    const float maxAbs = std::max(glm::length(lo), glm::length(hi));
    mSceneScale = std::max({glm::length(hi - lo), maxAbs, kMinSceneScale});
    auto addLobe = [&](const ReferenceMaterial& m) {
        if (m.model == MaterialModel::MetallicRoughness) mLobes.try_emplace(&m, m, scene.energyCompensation);
    };
    for (const ReferenceMaterial& m : mMeshMaterials) addLobe(m);
    for (const ReferenceSphere& s : mSpheres) addLobe(s.material);
    for (const ReferencePlane& p : mPlanes) addLobe(p.material);
    if (std::any_of(mMeshMaterials.begin(), mMeshMaterials.end(), [](const ReferenceMaterial& m) {
            return m.model == MaterialModel::MetallicRoughness && m.metallicRoughnessTexture;
        }))
        mRoughnessTable = std::make_unique<MetallicRoughnessTable>(scene.energyCompensation);
    mAll = Bvh(std::move(all));
    mCasters = Bvh(std::move(casters));
}

float ReferenceRenderer::opacityAt(const TriangleInfo& tri, float u, float v) const {
    const ReferenceMaterial& m = mMeshMaterials[tri.mesh];
    if (m.alpha == ReferenceAlpha::Opaque) return 1.0f;
    const glm::vec2 uv = (1.0f - u - v) * tri.uvs[0] + u * tri.uvs[1] + v * tri.uvs[2];
    return penumbra::opacityAt(m, uv);
}

bool ReferenceRenderer::closestSurface(const ReferenceRay& ray, float tMin, float tMax, SurfaceHit& out) const {
    enum class Kind { None, Mesh, Sphere, Plane };
    Kind kind = Kind::None;
    double best = tMax;
    // A masked point below its cutoff is not there: look again past it.
    std::optional<BvhHit> meshHit = mAll.closestHit(ray, tMin, tMax);
    for (int skipped = 0; meshHit && skipped < 256; ++skipped) {
        const TriangleInfo& tri = mTriangles[meshHit->triangle];
        const ReferenceMaterial& m = mMeshMaterials[tri.mesh];
        if (m.alpha != ReferenceAlpha::Mask || !(opacityAt(tri, meshHit->u, meshHit->v) < m.alphaCutoff)) break;
        meshHit = mAll.closestHit(ray, meshHit->t, tMax);
    }
    if (meshHit) {
        kind = Kind::Mesh;
        best = meshHit->t;
    }
    size_t which = 0;
    for (size_t i = 0; i < mSpheres.size(); ++i) {
        if (std::optional<double> t = intersectSphere(ray, mSpheres[i], double(tMin), best)) {
            kind = Kind::Sphere;
            best = *t;
            which = i;
        }
    }
    for (size_t i = 0; i < mPlanes.size(); ++i) {
        if (std::optional<double> t = intersectPlane(ray, mPlanes[i], double(tMin), best)) {
            kind = Kind::Plane;
            best = *t;
            which = i;
        }
    }
    const glm::dvec3 o(ray.origin), d(ray.direction);
    out.t = float(best);
    out.point.reset();
    out.lobe.reset();
    switch (kind) {
    case Kind::None: return false;
    case Kind::Mesh: {
        const TriangleInfo& tri = mTriangles[meshHit->triangle];
        const glm::dvec3 p0(tri.positions.p0), p1(tri.positions.p1), p2(tri.positions.p2);
        const double u = meshHit->u, v = meshHit->v, w = 1.0 - u - v;
        out.position = glm::vec3(w * p0 + u * p1 + v * p2);
        out.geometricNormal = glm::vec3(glm::normalize(glm::cross(p1 - p0, p2 - p0)));
        const glm::dvec3 n = w * glm::dvec3(tri.normals[0]) + u * glm::dvec3(tri.normals[1]) +
                             v * glm::dvec3(tri.normals[2]);
        const double len = glm::length(n);
        out.normal = len > 0.0 ? glm::vec3(n / len) : out.geometricNormal;
        out.material = &mMeshMaterials[tri.mesh];
        if (hasTextures(*out.material) || out.material->emissiveColor != glm::vec3(0.0f) ||
            out.material->alpha == ReferenceAlpha::Blend) {
            const glm::vec2 uv(w * glm::dvec2(tri.uvs[0]) + u * glm::dvec2(tri.uvs[1]) + v * glm::dvec2(tri.uvs[2]));
            const glm::vec4 tangent(w * glm::dvec4(tri.tangents[0]) + u * glm::dvec4(tri.tangents[1]) +
                                    v * glm::dvec4(tri.tangents[2]));
            out.point = evaluateMaterial(*out.material, uv, out.normal, tangent);
            out.normal = out.point->normal;
            const ReferenceMaterial& c = out.point->constants;
            const auto stored = mLobes.find(out.material);
            if (stored != mLobes.end())
                out.lobe = out.material->metallicRoughnessTexture && mRoughnessTable
                               ? mRoughnessTable->lobe(c.albedo, c.metallic, c.roughness)
                               : stored->second.withBase(c.albedo, c.metallic);
        }
        break;
    }
    case Kind::Sphere: {
        const ReferenceSphere& s = mSpheres[which];
        const glm::dvec3 p = o + best * d;
        out.position = glm::vec3(p);
        out.geometricNormal = glm::vec3(glm::normalize(p - glm::dvec3(s.centre)));
        out.normal = out.geometricNormal;
        out.material = &s.material;
        break;
    }
    case Kind::Plane: {
        const ReferencePlane& p = mPlanes[which];
        out.position = glm::vec3(o + best * d);
        out.position.y = p.height;
        out.geometricNormal = out.normal = glm::vec3(0.0f, 1.0f, 0.0f);
        out.material = &p.material;
        break;
    }
    }
    // Back faces are shaded with the normal turned toward the viewer, as the GPU does with
    // gl_FrontFacing (which follows the geometric winding, not the shading normal).
    if (glm::dot(glm::dvec3(out.geometricNormal), d) > 0.0) out.normal = -out.normal;
    return true;
}

bool ReferenceRenderer::occluded(const SurfaceHit& surface, glm::vec3 toLight, float distance, float offset) const {
    // Start just off the surface on the light's side of the geometric plane, so the ray cannot
    // hit the surface it leaves.
    const float side = glm::dot(surface.geometricNormal, toLight) >= 0.0f ? offset : -offset;
    const ReferenceRay ray{surface.position + side * surface.geometricNormal, toLight};
    const float tMax = std::isinf(distance) ? std::numeric_limits<float>::max() : distance - offset;
    if (!(tMax > 0.0f)) return false;
    if (!mMaskedCasters) {
        if (mCasters.anyHit(ray, 0.0f, tMax)) return true;
    } else {
        // Masked casters cast the shadow of what their cutoff leaves (as the engine's shadow pass).
        std::optional<BvhHit> hit = mCasters.closestHit(ray, 0.0f, tMax);
        for (int skipped = 0; hit && skipped < 256; ++skipped) {
            const TriangleInfo& tri = mTriangles[mCasterTriangles[hit->triangle]];
            const ReferenceMaterial& m = mMeshMaterials[tri.mesh];
            if (m.alpha != ReferenceAlpha::Mask || !(opacityAt(tri, hit->u, hit->v) < m.alphaCutoff)) return true;
            hit = mCasters.closestHit(ray, hit->t, tMax);
        }
    }
    for (const ReferenceSphere& s : mSpheres)
        if (s.castShadows && intersectSphere(ray, s, 0.0, tMax)) return true;
    for (const ReferencePlane& p : mPlanes)
        if (p.castShadows && intersectPlane(ray, p, 0.0, tMax)) return true;
    return false;
}

glm::vec3 ReferenceRenderer::shade(const SurfaceHit& surface, glm::vec3 toViewer, bool sunLit, float offset,
                                   bool localShadows) const {
    const ReferenceMaterial& m = surface.point ? surface.point->constants : *surface.material;
    const glm::vec3 n = surface.normal;
    const auto lobe = mLobes.find(surface.material);
    const MetallicRoughnessLobe* pbr = surface.lobe ? &*surface.lobe : lobe == mLobes.end() ? nullptr : &lobe->second;
    auto reflected = [&](glm::vec3 l) {
        return pbr ? pbr->direct(n, l, toViewer) : blinnPhongDirect(n, l, toViewer, m);
    };
    const glm::vec3 emission = surface.point ? surface.point->emission : m.albedo * m.emissive;
    glm::vec3 color = mAmbient * (pbr ? pbr->ambient(n, toViewer) : m.albedo) + emission;
    if (sunLit) color += mSun.color * mSun.intensity * reflected(glm::normalize(mSun.toSun));
    auto addLocal = [&](glm::vec3 position, glm::vec3 radiance, float range, const SpotLight* spot) {
        const glm::vec3 toLight = position - surface.position;
        const float d = glm::length(toLight);
        if (!(d > 0.0f)) return;
        const glm::vec3 l = toLight / d;
        float scale = pointAttenuation(d, range);
        if (spot) scale *= spotCone(*spot, l);
        if (!(scale > 0.0f) || glm::dot(n, l) <= 0.0f || (localShadows && occluded(surface, l, d, offset))) return;
        color += radiance * scale * reflected(l);
    };
    for (const PointLight& p : mPointLights) addLocal(p.position, p.color * p.intensity, p.range, nullptr);
    for (const SpotLight& s : mSpotLights) addLocal(s.position, s.color * s.intensity, s.range, &s);
    return color;
}

ReferenceRenderer::Sample ReferenceRenderer::tracePixel(uint32_t x, uint32_t y, uint32_t width, uint32_t height,
                                                        const ReferenceOptions& options, bool wantColor) const {
    const double ndcX = (double(x) + 0.5) / double(width) * 2.0 - 1.0;
    const double ndcY = (double(y) + 0.5) / double(height) * 2.0 - 1.0;
    const CameraRay camera = cameraRay(mInvViewProj, ndcX, ndcY);
    const ReferenceRay& ray = camera.ray;

    Sample sample;
    SurfaceHit surface;
    if (!closestSurface(ray, 0.0f, float(camera.farDistance), surface)) {
        if (wantColor && options.sky) sample.color = glm::vec4(options.sky(ray.direction), 0.0f);
        return sample;
    }
    const float offset = rayOffset(options);
    const glm::vec3 toSun = glm::normalize(mSun.toSun);
    sample.hit = true;
    sample.position = surface.position;
    sample.normal = surface.normal;
    const glm::dvec4 clip = mViewProj * glm::dvec4(glm::dvec3(surface.position), 1.0);
    sample.depth = float(clip.z / clip.w);
    sample.lit = glm::dot(surface.normal, toSun) > 0.0f &&
                 !occluded(surface, toSun, std::numeric_limits<float>::infinity(), offset);
    if (wantColor) {
        const glm::vec3 toViewer = glm::normalize(mCameraPosition - surface.position);
        sample.color = glm::vec4(shade(surface, toViewer, sample.lit, offset, options.localShadows), 1.0f);
    }
    if (surface.material->alpha != ReferenceAlpha::Blend || !surface.point) return sample;

    // Blended: over-composite the layers behind, front to back, as the GPU's blend does once.
    glm::vec3 color(0.0f);
    float litShare = 0.0f, remaining = 1.0f;
    SurfaceHit layer = surface;
    for (int k = 0; k < kMaxBlendLayers; ++k) {
        const bool blended = layer.material->alpha == ReferenceAlpha::Blend && layer.point;
        const float a = blended && k + 1 < kMaxBlendLayers ? std::clamp(layer.point->opacity, 0.0f, 1.0f) : 1.0f;
        const bool lit = glm::dot(layer.normal, toSun) > 0.0f &&
                         !occluded(layer, toSun, std::numeric_limits<float>::infinity(), offset);
        if (wantColor) {
            const glm::vec3 toViewer = glm::normalize(mCameraPosition - layer.position);
            color += remaining * a * shade(layer, toViewer, lit, offset, options.localShadows);
        }
        litShare += remaining * a * (lit ? 1.0f : 0.0f);
        remaining *= 1.0f - a;
        if (!(remaining > 0.0f)) break;
        SurfaceHit next;
        if (!closestSurface(ray, layer.t, float(camera.farDistance), next)) {
            if (wantColor && options.sky) color += remaining * options.sky(ray.direction);
            break;
        }
        layer = std::move(next);
    }
    sample.lit = litShare >= 0.5f;
    if (wantColor) sample.color = glm::vec4(color, 1.0f);
    return sample;
}

ImageF ReferenceRenderer::render(uint32_t width, uint32_t height, const ReferenceOptions& options) const {
    ImageF image;
    image.width = width;
    image.height = height;
    image.rgba.assign(size_t(width) * height * 4, 0.0f);
    forEachRow(height, options.threads, [&](uint32_t y) {
        for (uint32_t x = 0; x < width; ++x) image.set(x, y, tracePixel(x, y, width, height, options, true).color);
    });
    return image;
}

ReferenceAovs ReferenceRenderer::renderAovs(uint32_t width, uint32_t height, const ReferenceOptions& options) const {
    ReferenceAovs aovs;
    aovs.width = width;
    aovs.height = height;
    const size_t count = size_t(width) * height;
    aovs.hit.assign(count, 0);
    aovs.position.assign(count, glm::vec3(0.0f));
    aovs.normal.assign(count, glm::vec3(0.0f));
    aovs.depth.assign(count, 1.0f);
    aovs.lit.assign(count, 0);
    forEachRow(height, options.threads, [&](uint32_t y) {
        for (uint32_t x = 0; x < width; ++x) {
            const Sample s = tracePixel(x, y, width, height, options, false);
            const size_t i = size_t(y) * width + x;
            aovs.hit[i] = s.hit ? 1 : 0;
            aovs.position[i] = s.position;
            aovs.normal[i] = s.normal;
            aovs.depth[i] = s.depth;
            aovs.lit[i] = s.lit ? 1 : 0;
        }
    });
    return aovs;
}

ImageF render(const ReferenceScene& scene, uint32_t width, uint32_t height, const ReferenceOptions& options) {
    return ReferenceRenderer(scene).render(width, height, options);
}

ReferenceAovs renderAovs(const ReferenceScene& scene, uint32_t width, uint32_t height,
                         const ReferenceOptions& options) {
    return ReferenceRenderer(scene).renderAovs(width, height, options);
}

} // namespace penumbra
