// SPDX-License-Identifier: MIT
#include "reference/PathTracer.h"

#include "reference/Brdf.h"
#include "reference/MaterialPoint.h"
#include "reference/RayGeometry.h"
#include "reference/ReferenceLighting.h"
#include "reference/Sampling.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace penumbra {

struct PathTracer::Context {
    const PathTracerOptions& options;
    SampleStream rng;
    uint64_t rays = 0;
    float offset = 0.0f;
};

namespace {

constexpr float kMaxRouletteSurvival = 0.95f;
constexpr float kInfinity = std::numeric_limits<float>::max();

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }


// Flush-to-zero and denormals-are-zero for the current thread while alive (Embree's advice);
// the previous mode comes back afterwards, since oneTBB's threads are shared.
class FlushDenormals {
public:
#if defined(__SSE2__)
    FlushDenormals() : mSaved(_mm_getcsr()) { _mm_setcsr(mSaved | 0x8040u); }
    ~FlushDenormals() { _mm_setcsr(mSaved); }

private:
    unsigned mSaved;
#endif
};

} // namespace

Result<std::unique_ptr<PathTracer>> PathTracer::create(const ReferenceScene& scene, uint32_t buildThreads) {
    Result<std::unique_ptr<EmbreeScene>> built = EmbreeScene::create(scene, buildThreads);
    if (!built) return built.error();
    std::unique_ptr<PathTracer> tracer(new PathTracer());
    tracer->mScene = std::move(built.value());
    const float sunLength = glm::length(scene.sun.toSun);
    tracer->mToSun = sunLength > 0.0f ? scene.sun.toSun / sunLength : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 sun = scene.sun.color * scene.sun.intensity;
    const double halfAngle = glm::radians(double(std::clamp(scene.sun.angularDiameterDeg, 0.0f, 180.0f))) * 0.5;
    if (halfAngle > 0.0) {
        const double s = std::sin(halfAngle * 0.5);
        tracer->mSunOneMinusCos = float(2.0 * s * s);
        tracer->mSunRadiance = glm::vec3(glm::dvec3(sun) / (std::sin(halfAngle) * std::sin(halfAngle)));
    } else {
        tracer->mSunRadiance = sun;
    }
    tracer->mAmbient = scene.ambient;
    auto lobe = [&](const ReferenceMaterial& m) -> std::optional<MetallicRoughnessLobe> {
        if (m.model != MaterialModel::MetallicRoughness) return std::nullopt;
        return MetallicRoughnessLobe(m, scene.energyCompensation);
    };
    auto& lobes = tracer->mLobes;
    for (const ReferenceMesh& m : scene.meshes) lobes[size_t(SurfaceKind::Mesh)].push_back(lobe(m.material));
    for (const ReferenceSphere& s : scene.spheres) lobes[size_t(SurfaceKind::Sphere)].push_back(lobe(s.material));
    for (const ReferencePlane& p : scene.planes) lobes[size_t(SurfaceKind::Plane)].push_back(lobe(p.material));
    auto roughnessVaries = [](const ReferenceMaterial& m) {
        return m.model == MaterialModel::MetallicRoughness && m.metallicRoughnessTexture;
    };
    if (std::any_of(scene.meshes.begin(), scene.meshes.end(), [&](const ReferenceMesh& m) { return roughnessVaries(m.material); }))
        tracer->mRoughnessTable = std::make_unique<MetallicRoughnessTable>(scene.energyCompensation);
    tracer->mPointLights = scene.pointLights;
    tracer->mSpotLights = scene.spotLights;
    tracer->mInvViewProj = glm::inverse(glm::dmat4(scene.proj) * glm::dmat4(scene.view));
    const glm::vec3 camera(glm::inverse(glm::dmat4(scene.view))[3]);
    tracer->mOffsetScale = std::max(tracer->mScene->sceneScale(), glm::length(camera));
    return tracer;
}

glm::vec3 PathTracer::tracePath(Context& c, uint32_t x, uint32_t y, bool& cameraHit) const {
    const PathTracerOptions& options = c.options;
    const glm::vec2 jitter = options.jitter ? c.rng.next2() : glm::vec2(0.5f);
    const double ndcX = (double(x) + jitter.x) / double(options.width) * 2.0 - 1.0;
    const double ndcY = (double(y) + jitter.y) / double(options.height) * 2.0 - 1.0;
    const CameraRay camera = cameraRay(mInvViewProj, ndcX, ndcY);
    ReferenceRay ray = camera.ray;
    float tMax = float(camera.farDistance);

    const float sunPdf = mSunOneMinusCos > 0.0f ? 1.0f / (2.0f * kPi * mSunOneMinusCos) : 0.0f;
    auto offsetOrigin = [&](const SurfaceHit& hit, glm::vec3 ng, glm::vec3 dir) {
        return hit.position + (glm::dot(ng, dir) >= 0.0f ? c.offset : -c.offset) * ng;
    };
    auto visible = [&](const SurfaceHit& hit, glm::vec3 ng, glm::vec3 dir, float distance) {
        ++c.rays;
        const float limit = distance == kInfinity ? kInfinity : distance - c.offset;
        return !mScene->occluded({offsetOrigin(hit, ng, dir), dir}, 0.0f, limit, c.rng.key(c.rays));
    };

    glm::vec3 radiance(0.0f), throughput(1.0f);
    float previousPdf = 0.0f;   // solid angle pdf of the BRDF sample that made `ray`
    bool fromCamera = true;
    for (uint32_t depth = 0;; ++depth) {
        ++c.rays;
        const std::optional<SurfaceHit> hit = mScene->intersect(ray, 0.0f, tMax, c.rng.key(c.rays));
        if (!hit) {
            if (const EnvironmentMap* environment = options.environment.get()) {
                const float weight = fromCamera ? 1.0f : powerHeuristic(previousPdf, environment->pdf(ray.direction));
                radiance += throughput * weight * environment->radiance(ray.direction);
            } else {
                radiance += throughput * (options.sky ? options.sky(ray.direction) : mAmbient);
            }
            const glm::vec3 d = ray.direction - mToSun;
            if (sunPdf > 0.0f && 0.5f * glm::dot(d, d) <= mSunOneMinusCos) {
                const float weight = fromCamera ? 1.0f : powerHeuristic(previousPdf, sunPdf);
                radiance += throughput * weight * mSunRadiance;
            }
            break;
        }
        if (depth == 0) cameraHit = true;
        // A textured material is evaluated at the hit (MaterialPoint.h); constant ones as they are.
        const ReferenceMaterial& stored = *hit->material;
        const bool varies = hasTextures(stored) || stored.emissiveColor != glm::vec3(0.0f);
        MaterialPoint point;
        if (varies) point = evaluateMaterial(stored, hit->uv, hit->shadingNormal, hit->tangent);
        const ReferenceMaterial& material = varies ? point.constants : stored;
        // Emission is found only by hitting it, so it needs no MIS weight.
        if (varies) radiance += throughput * point.emission;
        else radiance += throughput * material.albedo * material.emissive;
        if (depth >= options.maxDepth) break;

        // Both normals turned toward the viewer's side, as ReferenceRenderer (and the GPU's
        // gl_FrontFacing) do; a normal map perturbs the shading normal before that.
        const glm::vec3 wo = -ray.direction;
        glm::vec3 ng = hit->geometricNormal, n = varies ? point.normal : hit->shadingNormal;
        if (glm::dot(ng, wo) < 0.0f) {
            ng = -ng;
            n = -n;
        }
        // An interpolated normal facing away from the viewer (near silhouettes of coarse
        // meshes) would make every BRDF value 0; the geometric normal stands in for it there.
        if (!(glm::dot(n, wo) > 0.0f)) n = ng;
        const auto& lobes = mLobes[size_t(hit->kind)];
        const MetallicRoughnessLobe* storedLobe =
            hit->object < lobes.size() && lobes[hit->object] ? &*lobes[hit->object] : nullptr;
        std::optional<MetallicRoughnessLobe> pointLobe;
        if (varies && storedLobe) {
            if (stored.metallicRoughnessTexture && mRoughnessTable)
                pointLobe = mRoughnessTable->lobe(material.albedo, material.metallic, material.roughness);
            else
                pointLobe = storedLobe->withBase(material.albedo, material.metallic);
        }
        const Brdf brdf(material, pointLobe ? &*pointLobe : storedLobe);

        // Next-event estimation: the sun, the environment, then every point and spot light.
        if (sunPdf > 0.0f) {
            const glm::vec3 wi = glm::normalize(Frame(mToSun).toWorld(sampleUniformCone(c.rng.next2(), mSunOneMinusCos)));
            const float cosine = glm::dot(n, wi);
            if (cosine > 0.0f && glm::dot(ng, wi) > 0.0f) {
                const glm::vec3 f = brdf.eval(n, wo, wi);
                if (f != glm::vec3(0.0f) && visible(*hit, ng, wi, kInfinity)) {
                    const float weight = powerHeuristic(sunPdf, brdf.pdf(n, wo, wi));
                    radiance += throughput * f * mSunRadiance * (cosine * weight / sunPdf);
                }
            }
        } else {
            const float cosine = glm::dot(n, mToSun);
            if (cosine > 0.0f && glm::dot(ng, mToSun) > 0.0f) {
                const glm::vec3 f = brdf.eval(n, wo, mToSun);
                if (f != glm::vec3(0.0f) && visible(*hit, ng, mToSun, kInfinity))
                    radiance += throughput * f * mSunRadiance * (kPi * cosine);
            }
        }
        if (const EnvironmentMap* environment = options.environment.get()) {
            const EnvironmentSample sky = environment->sample(c.rng.next2());
            const float cosine = glm::dot(n, sky.direction);
            if (sky.pdf > 0.0f && cosine > 0.0f && glm::dot(ng, sky.direction) > 0.0f && sky.radiance != glm::vec3(0.0f)) {
                const glm::vec3 f = brdf.eval(n, wo, sky.direction);
                if (f != glm::vec3(0.0f) && visible(*hit, ng, sky.direction, kInfinity)) {
                    const float weight = powerHeuristic(sky.pdf, brdf.pdf(n, wo, sky.direction));
                    radiance += throughput * f * sky.radiance * (cosine * weight / sky.pdf);
                }
            }
        }
        auto addLocal = [&](glm::vec3 position, glm::vec3 color, float range, const SpotLight* spot) {
            const glm::vec3 toLight = position - hit->position;
            const float distance = glm::length(toLight);
            if (!(distance > 0.0f)) return;
            const glm::vec3 l = toLight / distance;
            const float cosine = glm::dot(n, l);
            if (!(cosine > 0.0f) || !(glm::dot(ng, l) > 0.0f)) return;
            float scale = pointAttenuation(distance, range);
            if (spot) scale *= spotCone(*spot, l);
            if (!(scale > 0.0f)) return;
            const glm::vec3 f = brdf.eval(n, wo, l);
            if (f != glm::vec3(0.0f) && visible(*hit, ng, l, distance))
                radiance += throughput * f * color * (kPi * scale * cosine);
        };
        for (const PointLight& p : mPointLights) addLocal(p.position, p.color * p.intensity, p.range, nullptr);
        for (const SpotLight& s : mSpotLights) addLocal(s.position, s.color * s.intensity, s.range, &s);

        // Continue by sampling the BRDF; a direction below the geometric surface ends the path.
        const glm::vec2 u = c.rng.next2();
        const std::optional<BrdfSample> next = brdf.sample(n, wo, {u.x, u.y, c.rng.next()});
        if (!next || !(glm::dot(ng, next->wi) > 0.0f)) break;
        throughput *= next->weight;
        previousPdf = next->pdf;
        fromCamera = false;
        if (depth + 1 >= options.rouletteDepth) {
            const float survival = std::min(std::max({throughput.r, throughput.g, throughput.b}), kMaxRouletteSurvival);
            if (!(c.rng.next() < survival)) break;
            throughput /= survival;
        }
        ray = {offsetOrigin(*hit, ng, next->wi), next->wi};
        tMax = kInfinity;
    }
    return radiance;
}

PathTracedImage PathTracer::render(const PathTracerOptions& options) const {
    PathTracedImage out;
    const uint32_t w = options.width, h = options.height;
    for (ImageF* image : {&out.mean, &out.standardError}) {
        image->width = w;
        image->height = h;
        image->rgba.assign(size_t(w) * h * 4, 0.0f);
    }
    const uint32_t spp = std::max(options.samplesPerPixel, 1u);
    const uint32_t tile = std::max(options.tileSize, 1u);
    const uint32_t tilesX = (w + tile - 1) / tile, tilesY = (h + tile - 1) / tile;
    const float offset = options.rayOffsetScale * mOffsetScale;
    std::atomic<uint64_t> rays{0}, invalid{0};

    auto renderTile = [&](uint32_t index) {
        const FlushDenormals flush;
        const uint32_t x0 = (index % tilesX) * tile, y0 = (index / tilesX) * tile;
        uint64_t tileRays = 0, tileInvalid = 0;
        for (uint32_t y = y0; y < std::min(y0 + tile, h); ++y)
            for (uint32_t x = x0; x < std::min(x0 + tile, w); ++x) {
                double sum[4] = {}, sumSq[4] = {};
                uint32_t hits = 0;
                for (uint32_t s = 0; s < spp; ++s) {
                    Context context{options, SampleStream(options.seed, uint64_t(y) * w + x, s), 0, offset};
                    bool cameraHit = false;
                    glm::vec3 value = tracePath(context, x, y, cameraHit);
                    tileRays += context.rays;
                    if (!finite(value)) {
                        value = glm::vec3(0.0f);
                        ++tileInvalid;
                    }
                    hits += cameraHit ? 1 : 0;
                    const double channels[4] = {value.r, value.g, value.b, luminance(value)};
                    for (int k = 0; k < 4; ++k) {
                        sum[k] += channels[k];
                        sumSq[k] += channels[k] * channels[k];
                    }
                }
                glm::vec4 mean, error;
                for (int k = 0; k < 4; ++k) {
                    const double m = sum[k] / spp;
                    const double variance = spp > 1 ? std::max(0.0, (sumSq[k] - sum[k] * m) / (spp - 1)) : 0.0;
                    mean[k] = float(m);
                    error[k] = float(std::sqrt(variance / spp));
                }
                mean.a = float(hits) / float(spp);
                out.mean.set(x, y, mean);
                out.standardError.set(x, y, error);
            }
        rays += tileRays;
        invalid += tileInvalid;
    };

    tbb::task_arena arena(options.threads ? int(options.threads) : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<uint32_t>(0, tilesX * tilesY, 1), [&](const tbb::blocked_range<uint32_t>& r) {
            for (uint32_t i = r.begin(); i != r.end(); ++i) renderTile(i);
        });
    });
    out.rays = rays.load();
    out.invalidSamples = invalid.load();
    return out;
}

ImageF PathTracer::sunVisibility(const PathTracerOptions& options, uint32_t samples) const {
    const uint32_t w = options.width, h = options.height;
    ImageF out{w, h, std::vector<float>(size_t(w) * h * 4, 0.0f)};
    const uint32_t n = mSunOneMinusCos > 0.0f ? std::max(samples, 1u) : 1u;
    const float offset = options.rayOffsetScale * mOffsetScale;
    auto pixel = [&](uint32_t x, uint32_t y) {
        const double ndcX = (double(x) + 0.5) / double(w) * 2.0 - 1.0;
        const double ndcY = (double(y) + 0.5) / double(h) * 2.0 - 1.0;
        const CameraRay camera = cameraRay(mInvViewProj, ndcX, ndcY);
        const ReferenceRay& ray = camera.ray;
        SampleStream rng(options.seed, uint64_t(y) * w + x, 0);
        const std::optional<SurfaceHit> hit = mScene->intersect(ray, 0.0f, float(camera.farDistance), rng.key(0));
        if (!hit) return;
        const ReferenceMaterial& stored = *hit->material;
        glm::vec3 ng = hit->geometricNormal, nrm = hit->shadingNormal;
        if (stored.normalTexture) nrm = evaluateMaterial(stored, hit->uv, hit->shadingNormal, hit->tangent).normal;
        if (glm::dot(ng, ray.direction) > 0.0f) {
            ng = -ng;
            nrm = -nrm;
        }
        float visible = 0.0f;
        if (glm::dot(nrm, mToSun) > 0.0f) {
            const Frame frame(mToSun);
            for (uint32_t s = 0; s < n; ++s) {
                const glm::vec3 wi = n == 1 && mSunOneMinusCos == 0.0f
                                         ? mToSun
                                         : glm::normalize(frame.toWorld(sampleUniformCone(rng.next2(), mSunOneMinusCos)));
                const glm::vec3 origin = hit->position + (glm::dot(ng, wi) >= 0.0f ? offset : -offset) * ng;
                visible += mScene->occluded({origin, wi}, 0.0f, kInfinity, rng.key(s + 1)) ? 0.0f : 1.0f;
            }
        }
        out.set(x, y, glm::vec4(glm::vec3(visible / float(n)), 1.0f));
    };
    tbb::task_arena arena(options.threads ? int(options.threads) : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<uint32_t>(0, h, 1), [&](const tbb::blocked_range<uint32_t>& r) {
            const FlushDenormals flush;
            for (uint32_t y = r.begin(); y != r.end(); ++y)
                for (uint32_t x = 0; x < w; ++x) pixel(x, y);
        });
    });
    return out;
}

} // namespace penumbra
