// SPDX-License-Identifier: MIT
#pragma once
// Ray queries over a ReferenceScene for the path tracer. Meshes are Embree 3 triangle geometry in
// world space; spheres and infinite planes are intersected analytically (in double precision)
// beside Embree: an infinite plane has no bounding box for Embree's BVH, scenes hold a handful of
// each, and the analytic hit is exact where a user geometry callback would add only overhead.
#include "penumbra/core/Result.h"
#include "reference/Bvh.h"
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

struct RTCFilterFunctionNArguments;

namespace penumbra {

enum class SurfaceKind : uint8_t { Mesh, Sphere, Plane };

struct SurfaceHit {
    float t = 0.0f;                       // in units of the ray direction
    glm::vec3 position{0.0f};             // world space
    glm::vec3 geometricNormal{0.0f};      // unit, on the front-face side (CCW after `world`)
    glm::vec3 shadingNormal{0.0f};        // unit interpolated vertex normal (geometric if none), not flipped
    glm::vec2 uv{0.0f};                   // interpolated; 0 for spheres and planes
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // interpolated world xyz (not normalised), w handedness
    bool hasUv = false;                   // true for meshes
    SurfaceKind kind = SurfaceKind::Mesh;
    uint32_t object = 0;                  // index in scene.meshes, .spheres or .planes by kind
    uint32_t primitive = 0;               // triangle index in the mesh's index list / 3; 0 otherwise
    const ReferenceMaterial* material = nullptr; // owned by the EmbreeScene
};

// Holds the Embree device and scenes; queries are const and safe to call from many threads.
// Neither copied nor moved (create() hands it out in a unique_ptr); the scene data is copied,
// so `scene` may die after create().
class EmbreeScene {
public:
    // Fails with Embree's error message (device creation, geometry or build errors). `threads`
    // caps Embree's build threads; 0 lets Embree choose.
    static Result<std::unique_ptr<EmbreeScene>> create(const ReferenceScene& scene, uint32_t threads = 0);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Nearest surface with tMin < t < tMax. Points of masked materials below their cutoff do not
    // exist; a blended material's point exists when a uniform number hashed from (alphaKey, mesh,
    // triangle) is below its opacity, so one key gives the same answer every time.
    std::optional<SurfaceHit> intersect(const ReferenceRay& ray, float tMin, float tMax, uint64_t alphaKey = 0) const;
    // Whether a shadow caster lies at tMin < t < tMax (with the same alpha rules).
    bool occluded(const ReferenceRay& ray, float tMin, float tMax, uint64_t alphaKey = 0) const;

    // Diagonal of the finite geometry's bounds (planes count by their height), at least 1e-3.
    float sceneScale() const { return mSceneScale; }
    size_t triangleCount() const { return mTriangleCount; }

private:
    struct Handles; // Embree objects, released in order by the destructor
    struct MeshGeometry {
        std::vector<glm::vec3> positions; // world space, per vertex
        std::vector<glm::vec3> normals;   // world space, not normalised
        std::vector<glm::vec2> uvs;
        std::vector<glm::vec4> tangents;  // world xyz, w flipped under a mirroring `world`
        std::vector<uint32_t> indices;    // 3 per triangle, only non-degenerate ones
        std::vector<uint32_t> source;     // triangle index in the input mesh, per kept triangle
        ReferenceMaterial material;
    };

    EmbreeScene();
    static void alphaFilter(const RTCFilterFunctionNArguments* args);
    Status build(const ReferenceScene& scene, uint32_t threads);

    std::unique_ptr<Handles> mHandles;
    std::vector<MeshGeometry> mMeshes;
    std::vector<ReferenceSphere> mSpheres;
    std::vector<ReferencePlane> mPlanes;
    float mSceneScale = 1.0f;
    size_t mTriangleCount = 0;
};

} // namespace penumbra
