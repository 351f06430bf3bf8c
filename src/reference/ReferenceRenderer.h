// SPDX-License-Identifier: MIT
#pragma once
// CPU ray-traced reference: one primary ray per pixel centre, Blinn-Phong with hard shadows from
// shadow rays. Ground truth for the GPU passes, so it shares no shading code with shaders/.
// Textured meshes are read as MaterialPoint.h says. Alpha as the engine draws it: a masked point
// below its cutoff is not there for camera or shadow rays; a blended surface is composited once
// over what the camera ray finds behind it (opacity x front + (1 - opacity) x behind, up to
// kMaxBlendLayers layers) and casts an opaque shadow (the engine's shadow map does the same).
#include "reference/MaterialPoint.h"
#include "reference/MetallicRoughness.h"
#include "penumbra/core/Image.h"
#include "reference/Bvh.h"
#include "reference/ReferenceScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace penumbra {

struct ReferenceOptions {
    uint32_t threads = 0; // rows are shared among this many threads; 0: hardware concurrency
    // Radiance for primary rays that hit nothing, given the unit ray direction; called from every
    // thread at once. Empty: black. Misses keep alpha 0 either way.
    std::function<glm::vec3(glm::vec3 direction)> sky;
    // Shadow-ray origins move this far off the surface along the geometric normal, in units of
    // the scene's size (the diagonal of its finite geometry and the camera).
    float rayOffsetScale = 1e-5f;
    // Shadow rays for point and spot lights (the GPU pipelines do not shadow them).
    bool localShadows = true;
};

// Per-pixel surface data, row-major with row 0 at the top, width * height entries each.
struct ReferenceAovs {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> hit;        // 1 where the primary ray hit a surface
    std::vector<glm::vec3> position; // world space; 0 on misses
    std::vector<glm::vec3> normal;   // unit shading normal, flipped on back faces; 0 on misses
    std::vector<float> depth;        // Vulkan depth 0 (near) .. 1 (far) of the hit; 1 on misses
    // 1 where the sun lights the point: N.L > 0 for the shading normal (the GPU's shadow term is
    // 0 otherwise) and the shadow ray reaches the sun. 0 on misses.
    std::vector<uint8_t> lit;
};

// Holds the scene in world space (triangles, BVHs, lights) so several renders share one build.
// Output is the same for any thread count.
class ReferenceRenderer {
public:
    explicit ReferenceRenderer(const ReferenceScene& scene);

    // Linear HDR RGBA: alpha 1 on hits, 0 on misses.
    ImageF render(uint32_t width, uint32_t height, const ReferenceOptions& options = {}) const;
    ReferenceAovs renderAovs(uint32_t width, uint32_t height, const ReferenceOptions& options = {}) const;

private:
    static constexpr int kMaxBlendLayers = 4;
    struct TriangleInfo {
        BvhTriangle positions; // world space
        glm::vec3 normals[3];  // world-space vertex normals, not normalised (as interpolated)
        glm::vec2 uvs[3];
        glm::vec4 tangents[3]; // world xyz, w handedness (flipped under a mirroring world)
        uint32_t mesh = 0;
    };
    struct SurfaceHit {
        glm::vec3 position{0.0f};
        glm::vec3 geometricNormal{0.0f}; // unit, front-face side
        glm::vec3 normal{0.0f};          // unit shading normal, toward the viewer's side
        float t = 0.0f;
        const ReferenceMaterial* material = nullptr;
        // A textured material at this point (constants, emission, its lobe); absent otherwise.
        std::optional<MaterialPoint> point;
        std::optional<MetallicRoughnessLobe> lobe;
    };
    struct Sample {
        bool hit = false;
        bool lit = false;
        float depth = 1.0f;
        glm::vec3 position{0.0f};
        glm::vec3 normal{0.0f};
        glm::vec4 color{0.0f};
    };

    Sample tracePixel(uint32_t x, uint32_t y, uint32_t width, uint32_t height, const ReferenceOptions& options,
                      bool wantColor) const;
    bool closestSurface(const ReferenceRay& ray, float tMin, float tMax, SurfaceHit& out) const;
    // The point's opacity, or 1 for analytic shapes and opaque materials.
    float opacityAt(const TriangleInfo& tri, float u, float v) const;
    bool occluded(const SurfaceHit& surface, glm::vec3 toLight, float distance, float offset) const;
    glm::vec3 shade(const SurfaceHit& surface, glm::vec3 toViewer, bool sunLit, float offset, bool localShadows) const;
    float rayOffset(const ReferenceOptions& options) const { return options.rayOffsetScale * mSceneScale; }

    std::vector<TriangleInfo> mTriangles; // indexed by Bvh triangle index
    std::vector<uint32_t> mCasterTriangles; // mCasters' triangle index -> mTriangles index
    bool mMaskedCasters = false;            // some shadow caster has a masked material
    std::unique_ptr<MetallicRoughnessTable> mRoughnessTable; // when some roughness is textured
    std::vector<ReferenceMaterial> mMeshMaterials;
    Bvh mAll;
    Bvh mCasters;
    std::vector<ReferenceSphere> mSpheres;
    std::vector<ReferencePlane> mPlanes;
    ReferenceSun mSun;
    glm::vec3 mAmbient{0.0f};
    std::vector<PointLight> mPointLights;
    std::vector<SpotLight> mSpotLights;
    std::map<const ReferenceMaterial*, MetallicRoughnessLobe> mLobes; // of every MetallicRoughness material
    glm::dmat4 mViewProj{1.0};
    glm::dmat4 mInvViewProj{1.0};
    glm::vec3 mCameraPosition{0.0f};
    float mSceneScale = 1.0f;
};

// One-shot conveniences (build, render, discard).
ImageF render(const ReferenceScene& scene, uint32_t width, uint32_t height, const ReferenceOptions& options = {});
ReferenceAovs renderAovs(const ReferenceScene& scene, uint32_t width, uint32_t height,
                         const ReferenceOptions& options = {});

} // namespace penumbra
