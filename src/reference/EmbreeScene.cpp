// SPDX-License-Identifier: MIT
#include "reference/EmbreeScene.h"

#include "reference/MaterialPoint.h"
#include "reference/RayGeometry.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace penumbra {

struct EmbreeScene::Handles {
    RTCDevice device = nullptr;
    RTCScene all = nullptr;
    RTCScene casters = nullptr; // equals `all` when every mesh casts shadows
    std::string error;          // first error Embree reported, empty if none

    ~Handles() {
        if (casters && casters != all) rtcReleaseScene(casters);
        if (all) rtcReleaseScene(all);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

constexpr float kMinSceneScale = 1e-3f;

const char* errorName(RTCError code) {
    switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    default: return "unknown error";
    }
}

void recordError(void* userPtr, RTCError code, const char* message) {
    std::string& error = *static_cast<std::string*>(userPtr);
    if (error.empty()) error = std::string(errorName(code)) + (message ? std::string(": ") + message : std::string());
}

bool finite(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Embree's context extended by the ray's alpha key (Embree hands the context to filters as is).
struct AlphaContext {
    RTCIntersectContext base;
    uint64_t key = 0;
};

uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace

// Rejects hits on points of a masked or blended mesh that are not there (MaterialPoint.h).
void EmbreeScene::alphaFilter(const RTCFilterFunctionNArguments* args) {
    const auto* mesh = static_cast<const MeshGeometry*>(args->geometryUserPtr);
    const uint64_t key = reinterpret_cast<const AlphaContext*>(args->context)->key;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const uint32_t prim = RTCHitN_primID(args->hit, args->N, i);
        const uint32_t* tri = mesh->indices.data() + size_t(prim) * 3;
        const float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
        const glm::vec2 uv = (1.0f - u - v) * mesh->uvs[tri[0]] + u * mesh->uvs[tri[1]] + v * mesh->uvs[tri[2]];
        const float opacity = opacityAt(mesh->material, uv);
        const uint64_t h = mix64(key ^ mix64((uint64_t(RTCHitN_geomID(args->hit, args->N, i)) << 32) | prim));
        const float random = float(h >> 40) * 0x1p-24f;
        if (!surfacePresent(mesh->material, opacity, random)) args->valid[i] = 0;
    }
}

EmbreeScene::EmbreeScene() : mHandles(std::make_unique<Handles>()) {}
EmbreeScene::~EmbreeScene() = default;

Result<std::unique_ptr<EmbreeScene>> EmbreeScene::create(const ReferenceScene& scene, uint32_t threads) {
    std::unique_ptr<EmbreeScene> result(new EmbreeScene());
    if (Status built = result->build(scene, threads); !built) return built.error();
    return result;
}

Status EmbreeScene::build(const ReferenceScene& scene, uint32_t threads) {
    const std::string config = threads ? "threads=" + std::to_string(threads) : std::string();
    Handles& h = *mHandles;
    h.device = rtcNewDevice(config.c_str());
    if (!h.device) return Error{std::string("Embree: rtcNewDevice failed: ") + errorName(rtcGetDeviceError(nullptr))};
    rtcSetDeviceErrorFunction(h.device, recordError, &h.error);

    const bool allCast = std::all_of(scene.meshes.begin(), scene.meshes.end(),
                                     [](const ReferenceMesh& m) { return m.castShadows; });
    auto newScene = [&] {
        RTCScene s = rtcNewScene(h.device);
        if (s) {
            rtcSetSceneFlags(s, RTC_SCENE_FLAG_ROBUST);
            rtcSetSceneBuildQuality(s, RTC_BUILD_QUALITY_HIGH);
        }
        return s;
    };
    h.all = newScene();
    h.casters = allCast ? h.all : newScene();
    if (!h.all || !h.casters) return Error{"Embree: rtcNewScene failed: " + h.error};

    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    mMeshes.resize(scene.meshes.size());
    for (uint32_t m = 0; m < scene.meshes.size(); ++m) {
        const ReferenceMesh& in = scene.meshes[m];
        MeshGeometry& out = mMeshes[m];
        out.material = in.material;
        const glm::dmat4 world(in.world);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
        const double handedness = glm::determinant(glm::dmat3(world)) < 0.0 ? -1.0 : 1.0;
        const std::vector<Vertex>& vertices = in.mesh.vertices;
        out.positions.reserve(vertices.size());
        for (const Vertex& v : vertices) {
            out.positions.push_back(glm::vec3(world * glm::dvec4(v.position, 1.0)));
            out.normals.push_back(glm::vec3(normalMatrix * glm::dvec3(v.normal)));
            out.uvs.push_back(v.uv);
            // As scene.vert: the tangent through the model's linear part, w flipped by a mirror.
            out.tangents.push_back(glm::vec4(glm::vec3(glm::dmat3(world) * glm::dvec3(v.tangent)),
                                             float(handedness * double(v.tangent.w))));
        }
        // Degenerate and non-finite triangles are dropped: Embree may report false hits on them.
        const std::vector<uint32_t>& indices = in.mesh.indices;
        for (size_t i = 0; i + 2 < indices.size(); i += 3) {
            const uint32_t a = indices[i], b = indices[i + 1], c = indices[i + 2];
            if (a >= vertices.size() || b >= vertices.size() || c >= vertices.size()) continue;
            const glm::dvec3 p0(out.positions[a]), p1(out.positions[b]), p2(out.positions[c]);
            if (!finite(p0) || !finite(p1) || !finite(p2) || !(glm::length(glm::cross(p1 - p0, p2 - p0)) > 0.0))
                continue;
            out.indices.insert(out.indices.end(), {a, b, c});
            out.source.push_back(uint32_t(i / 3));
            for (const glm::dvec3& p : {p0, p1, p2}) {
                lo = glm::min(lo, glm::vec3(p));
                hi = glm::max(hi, glm::vec3(p));
            }
        }
        const size_t triangles = out.source.size();
        mTriangleCount += triangles;
        if (triangles == 0) continue;

        auto attach = [&](RTCScene target) {
            RTCGeometry g = rtcNewGeometry(h.device, RTC_GEOMETRY_TYPE_TRIANGLE);
            if (!g) return false;
            auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                  3 * sizeof(float), out.positions.size()));
            auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                       3 * sizeof(uint32_t), triangles));
            if (v && idx) {
                for (size_t k = 0; k < out.positions.size(); ++k) {
                    v[3 * k] = out.positions[k].x;
                    v[3 * k + 1] = out.positions[k].y;
                    v[3 * k + 2] = out.positions[k].z;
                }
                std::copy(out.indices.begin(), out.indices.end(), idx);
                if (hasAlpha(out.material)) {
                    rtcSetGeometryUserData(g, &out);
                    rtcSetGeometryIntersectFilterFunction(g, &EmbreeScene::alphaFilter);
                    rtcSetGeometryOccludedFilterFunction(g, &EmbreeScene::alphaFilter);
                }
                rtcCommitGeometry(g);
                rtcAttachGeometryByID(target, g, m);
            }
            rtcReleaseGeometry(g);
            return v && idx;
        };
        if (!attach(h.all) || (!allCast && in.castShadows && !attach(h.casters)))
            return Error{"Embree: creating the geometry of mesh " + std::to_string(m) + " failed: " + h.error};
    }
    rtcCommitScene(h.all);
    if (h.casters != h.all) rtcCommitScene(h.casters);
    if (!h.error.empty()) return Error{"Embree: building the scene failed: " + h.error};

    mSpheres = scene.spheres;
    mPlanes = scene.planes;
    for (const ReferenceSphere& s : mSpheres) {
        lo = glm::min(lo, s.centre - glm::vec3(s.radius));
        hi = glm::max(hi, s.centre + glm::vec3(s.radius));
    }
    for (const ReferencePlane& p : mPlanes) {
        lo.y = std::min(lo.y, p.height);
        hi.y = std::max(hi.y, p.height);
    }
    const glm::vec3 extent = glm::max(hi - lo, glm::vec3(0.0f));
    mSceneScale = std::max(glm::length(extent), kMinSceneScale);
    if (!std::isfinite(mSceneScale)) mSceneScale = 1.0f;
    return Status::success();
}

std::optional<SurfaceHit> EmbreeScene::intersect(const ReferenceRay& ray, float tMin, float tMax,
                                                 uint64_t alphaKey) const {
    AlphaContext context;
    rtcInitIntersectContext(&context.base);
    context.key = alphaKey;
    RTCRayHit rh;
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.direction.x;
    rh.ray.dir_y = ray.direction.y;
    rh.ray.dir_z = ray.direction.z;
    rh.ray.tnear = tMin;
    rh.ray.tfar = tMax;
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(mHandles->all, &context.base, &rh);

    SurfaceKind kind = SurfaceKind::Mesh;
    bool found = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    double best = found ? double(rh.ray.tfar) : double(tMax);
    uint32_t which = 0;
    for (uint32_t i = 0; i < mSpheres.size(); ++i)
        if (std::optional<double> t = intersectSphere(ray, mSpheres[i], tMin, best)) {
            found = true;
            kind = SurfaceKind::Sphere;
            best = *t;
            which = i;
        }
    for (uint32_t i = 0; i < mPlanes.size(); ++i)
        if (std::optional<double> t = intersectPlane(ray, mPlanes[i], tMin, best)) {
            found = true;
            kind = SurfaceKind::Plane;
            best = *t;
            which = i;
        }
    if (!found) return std::nullopt;

    SurfaceHit hit;
    hit.t = float(best);
    hit.kind = kind;
    const glm::dvec3 o(ray.origin), d(ray.direction);
    switch (kind) {
    case SurfaceKind::Mesh: {
        const MeshGeometry& mesh = mMeshes[rh.hit.geomID];
        const uint32_t* tri = mesh.indices.data() + size_t(rh.hit.primID) * 3;
        const glm::dvec3 p0(mesh.positions[tri[0]]), p1(mesh.positions[tri[1]]), p2(mesh.positions[tri[2]]);
        const double u = rh.hit.u, v = rh.hit.v, w = 1.0 - u - v;
        hit.position = glm::vec3(w * p0 + u * p1 + v * p2);
        hit.geometricNormal = glm::vec3(glm::normalize(glm::cross(p1 - p0, p2 - p0)));
        const glm::dvec3 n = w * glm::dvec3(mesh.normals[tri[0]]) + u * glm::dvec3(mesh.normals[tri[1]]) +
                             v * glm::dvec3(mesh.normals[tri[2]]);
        const double len = glm::length(n);
        hit.shadingNormal = len > 0.0 && std::isfinite(len) ? glm::vec3(n / len) : hit.geometricNormal;
        hit.uv = glm::vec2(w * glm::dvec2(mesh.uvs[tri[0]]) + u * glm::dvec2(mesh.uvs[tri[1]]) +
                           v * glm::dvec2(mesh.uvs[tri[2]]));
        hit.tangent = glm::vec4(w * glm::dvec4(mesh.tangents[tri[0]]) + u * glm::dvec4(mesh.tangents[tri[1]]) +
                                v * glm::dvec4(mesh.tangents[tri[2]]));
        hit.hasUv = true;
        hit.object = rh.hit.geomID;
        hit.primitive = mesh.source[rh.hit.primID];
        hit.material = &mesh.material;
        break;
    }
    case SurfaceKind::Sphere: {
        const ReferenceSphere& s = mSpheres[which];
        const glm::dvec3 n = glm::normalize(o + best * d - glm::dvec3(s.centre));
        hit.position = glm::vec3(glm::dvec3(s.centre) + double(s.radius) * n); // on the surface
        hit.geometricNormal = hit.shadingNormal = glm::vec3(n);
        hit.object = which;
        hit.material = &s.material;
        break;
    }
    case SurfaceKind::Plane: {
        const ReferencePlane& p = mPlanes[which];
        hit.position = glm::vec3(o + best * d);
        hit.position.y = p.height;
        hit.geometricNormal = hit.shadingNormal = glm::vec3(0.0f, 1.0f, 0.0f);
        hit.object = which;
        hit.material = &p.material;
        break;
    }
    }
    return hit;
}

bool EmbreeScene::occluded(const ReferenceRay& ray, float tMin, float tMax, uint64_t alphaKey) const {
    if (!(tMax > tMin)) return false;
    for (const ReferenceSphere& s : mSpheres)
        if (s.castShadows && intersectSphere(ray, s, tMin, tMax)) return true;
    for (const ReferencePlane& p : mPlanes)
        if (p.castShadows && intersectPlane(ray, p, tMin, tMax)) return true;
    AlphaContext context;
    rtcInitIntersectContext(&context.base);
    context.key = alphaKey;
    RTCRay r;
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x;
    r.dir_y = ray.direction.y;
    r.dir_z = ray.direction.z;
    r.tnear = tMin;
    r.tfar = tMax;
    r.time = 0.0f;
    r.mask = ~0u;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(mHandles->casters, &context.base, &r);
    return r.tfar < 0.0f; // Embree sets tfar to -inf on a hit
}

} // namespace penumbra
