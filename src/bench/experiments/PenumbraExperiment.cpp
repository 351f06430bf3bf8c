// SPDX-License-Identifier: MIT
// penumbra: filter x sun.angularDiameter -> the 10%-90% width of three shadow edges against the
// path tracer's (PathTracer::sunVisibility, the share of the sun's disc each ground point sees)
// and the geometry's, per GPU ms. Three thin slabs over a ground plane with their far top edges
// 0.08 m (a contact shadow), 1 m and 2.5 m up, under a 45-degree sun; a straight-down camera over
// the middle of each edge's shadow sees a strip across it. Under a disc sun the width grows with
// the distance to the caster; a fixed filter's does not.
#include "bench/BenchContext.h"
#include "bench/Experiment.h"
#include "bench/SceneReference.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/Primitives.h"
#include "reference/PathTracer.h"
#include "reference/RayGeometry.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

namespace penumbra {
namespace {

constexpr float kSunElevationDeg = 45.0f;
constexpr float kSunAzimuthDeg = 110.0f;
// The slabs' edges run 20 degrees off the shadow map's texel rows (a yaw of azimuth - 90 would
// align them), so a hard edge is not a clean texel step.
constexpr float kSlabYawDeg = 40.0f;
constexpr float kSlabThickness = 0.04f;
constexpr glm::vec2 kSlabSize{1.0f, 1.6f}; // across and along the edge
constexpr size_t kEdges = 3;
constexpr std::array<float, kEdges> kEdgeHeights{0.08f, 1.0f, 2.5f}; // of the top edges
constexpr std::array<const char*, kEdges> kEdgeNames{"contact", "mid", "far"};
constexpr float kSlabSpacing = 3.0f; // along the edges: no slab shades another's strip
constexpr float kCameraHeight = 4.0f;
// Reference strips: 1024 disc rays a pixel (standard error <= 0.016), 8 rows averaged.
constexpr uint32_t kReferenceColumns = 400, kReferenceRows = 8, kReferenceSamples = 1024;
constexpr uint32_t kProfileRows = 8; // GPU rows averaged across the middle of each image

struct Edge {
    glm::dvec3 point;  // middle of the occluding (top, far from the sun) edge
    glm::dvec3 dir;    // unit, along the edge
    glm::dvec3 ground; // where the sun's centre grazes it onto the ground (visibility 1/2)
    glm::dvec3 across; // unit, horizontal, perpendicular to the edge, from lit into shadow
    double halfSpan = 0.1; // strips cover ground +- halfSpan along `across`
    double shadowEnd = 0.1; // profiles stop here, short of the ground under the slab (its lit top shows beyond)
};

// (s along `across`, visibility), s ascending.
using Profile = std::vector<std::pair<double, double>>;

// The visible share of a disc whose centre lies u radii on the open side of a straight edge.
double discShare(double u) {
    u = std::clamp(u, -1.0, 1.0);
    return 0.5 + (u * std::sqrt(1.0 - u * u) + std::asin(u)) / M_PI;
}

// Visibility of the disc of angular radius halfAngle (> 0) from ground point g + s * across past
// an infinite straight edge: the sun's centre's angle to the plane through the point and the edge.
double edgeVisibility(const Edge& e, glm::dvec3 toSun, double halfAngle, double s) {
    const glm::dvec3 p = e.ground + s * e.across;
    glm::dvec3 m = glm::normalize(glm::cross(e.dir, e.point - p));
    if (glm::dot(m, e.across) > 0.0) m = -m; // the plane's normal toward the lit side
    return discShare(std::asin(glm::dot(toSun, m)) / halfAngle);
}

// Pool-adjacent-violators: the nearest non-increasing sequence (least squares), so noise in a
// penumbra cannot put a 10 % crossing before a 90 % one.
std::vector<double> nonIncreasing(const Profile& p) {
    std::vector<double> value, weight;
    std::vector<size_t> count;
    for (const auto& [s, v] : p) {
        value.push_back(v);
        weight.push_back(1.0);
        count.push_back(1);
        while (value.size() > 1 && value[value.size() - 2] < value.back()) {
            const size_t n = value.size();
            value[n - 2] = (value[n - 2] * weight[n - 2] + value[n - 1] * weight[n - 1]) / (weight[n - 2] + weight[n - 1]);
            weight[n - 2] += weight[n - 1];
            count[n - 2] += count[n - 1];
            value.pop_back();
            weight.pop_back();
            count.pop_back();
        }
    }
    std::vector<double> out;
    for (size_t i = 0; i < value.size(); ++i) out.insert(out.end(), count[i], value[i]);
    return out;
}

// Where the non-increasing fit of the profile first falls below `level`; NaN if it never does.
double crossing(const Profile& p, const std::vector<double>& v, double level) {
    for (size_t i = 1; i < v.size(); ++i)
        if (v[i] < level) {
            const double t = v[i - 1] > v[i] ? (v[i - 1] - level) / (v[i - 1] - v[i]) : 0.0;
            return p[i - 1].first + t * (p[i].first - p[i - 1].first);
        }
    return std::nan("");
}

// Distance between the profile's 90 % and 10 % crossings; -1 if it does not cross both.
double tenNinetyWidth(const Profile& p) {
    const std::vector<double> v = nonIncreasing(p);
    const double a = crossing(p, v, 0.9), b = crossing(p, v, 0.1);
    return std::isfinite(a) && std::isfinite(b) && v.front() > 0.9 ? b - a : -1.0;
}

double halfCrossing(const Profile& p) { return crossing(p, nonIncreasing(p), 0.5); }

double geometricWidth(const Edge& e, glm::dvec3 toSun, double halfAngle) {
    if (halfAngle <= 0.0) return 0.0;
    auto solve = [&](double level) { // visibility falls with s
        double lo = -1.0, hi = e.shadowEnd; // past shadowEnd the point is under the slab
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (edgeVisibility(e, toSun, halfAngle, mid) > level ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    return solve(0.1) - solve(0.9);
}

// The visibility along the middle rows of an image seen through invViewProj.
Profile profileOf(const ImageF& image, const glm::dmat4& invViewProj, const Edge& e, uint32_t rows) {
    Profile out;
    const uint32_t y0 = image.height / 2 - std::min(rows, image.height) / 2;
    for (uint32_t x = 0; x < image.width; ++x) {
        double sum = 0.0, s = 0.0;
        bool kept = true;
        for (uint32_t y = y0; y < y0 + rows && y < image.height; ++y) {
            sum += image.at(x, y).r;
            if (y == y0) {
                const CameraRay c = cameraRay(invViewProj, (x + 0.5) / image.width * 2.0 - 1.0,
                                              (y + 0.5) / image.height * 2.0 - 1.0);
                const glm::dvec3 o(c.ray.origin), d(c.ray.direction);
                s = glm::dot(o + (-o.y / d.y) * d - e.ground, e.across);
                kept = s < e.shadowEnd;
            }
        }
        if (kept) out.push_back({s, sum / double(std::min(rows, image.height))});
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Linear interpolation of a profile at s (clamped to its ends).
double sampleProfile(const Profile& p, double s) {
    if (s <= p.front().first) return p.front().second;
    for (size_t i = 1; i < p.size(); ++i)
        if (s <= p[i].first) {
            const double t = (s - p[i - 1].first) / std::max(p[i].first - p[i - 1].first, 1e-12);
            return p[i - 1].second + t * (p[i].second - p[i - 1].second);
        }
    return p.back().second;
}

glm::mat4 stripView(const Edge& e) {
    const glm::vec3 eye = glm::vec3(e.ground) + glm::vec3(0.0f, kCameraHeight, 0.0f);
    // Straight down with image +x along `across`.
    const glm::vec3 up = glm::cross(glm::vec3(e.across), glm::vec3(0.0f, -1.0f, 0.0f));
    return glm::lookAt(eye, glm::vec3(e.ground), up);
}

float stripFovY(const Edge& e, float aspect) {
    return 2.0f * std::atan(float(e.halfSpan) / kCameraHeight / aspect);
}

struct SceneObject {
    MeshHandle mesh;
    MaterialHandle material;
    Entity entity;
    glm::mat4 world{1.0f};
    ReferenceMaterial reference;
};

class PenumbraExperiment final : public Experiment {
public:
    std::string name() const override { return "penumbra"; }
    std::string description() const override {
        return "filter x sun diameter: 10-90% penumbra width of edges 0.08 / 1 / 2.5 m above the ground vs the path tracer's";
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const override {
        const std::vector<std::string> diameters = quick ? std::vector<std::string>{"2"} : std::vector<std::string>{"0.53", "2"};
        const std::vector<std::string> filters = quick ? std::vector<std::string>{"pcf3x3", "pcss"}
                                                       : std::vector<std::string>{"hard", "pcf3x3", "pcf5x5", "pcf7x7",
                                                                                  "poisson", "pcss"};
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const auto& d : diameters) {
            for (const auto& f : filters) out.push_back({{"sun.angularDiameter", d}, {"shadow.filter", f}});
            // PCSS at half the default samples: about the fetches of PCF 5x5 (4 + 8 against 9 gathers).
            if (!quick)
                out.push_back({{"sun.angularDiameter", d}, {"shadow.filter", "pcss"}, {"shadow.pcssBlockerSamples", "4"},
                               {"shadow.pcssFilterSamples", "8"}});
        }
        return out;
    }
    Status setUp(BenchContext& c) override {
        HierarchyContext& s = c.scene();
        const float yaw = glm::radians(kSlabYawDeg);
        const glm::vec3 across(std::cos(yaw), 0.0f, -std::sin(yaw)), along(std::sin(yaw), 0.0f, std::cos(yaw));
        auto add = [&](const MeshData& mesh, const char* name, glm::vec3 albedo, const Transform& t) -> Result<SceneObject> {
            SceneObject o;
            auto m = c.render().createMesh(mesh, std::string("bench.penumbra.") + name);
            if (!m) return m.error();
            o.mesh = *m;
            MaterialDesc d;
            d.name = std::string("bench.penumbra.") + name;
            d.baseColor = glm::vec4(albedo, 1.0f);
            o.reference = referenceMaterial(d, c.settings());
            auto material = c.render().createMaterial(d);
            if (!material) return material.error();
            o.material = *material;
            o.entity = s.createEntity(name);
            s.add(o.entity, t);
            s.add(o.entity, Render{.mesh = o.mesh, .material = o.material});
            return o;
        };
        auto ground = add(makePlane(14.0f, 14.0f, 1), "ground", glm::vec3(0.7f), Transform{});
        if (!ground) return ground.error();
        mObjects.push_back(*ground);
        mGroundMesh = makePlane(14.0f, 14.0f, 1);
        mSlabMesh = makeCube(1.0f);
        for (size_t i = 0; i < kEdges; ++i) {
            const glm::vec3 centre = along * (float(i) - 1.0f) * kSlabSpacing + across * 1.0f +
                                     glm::vec3(0.0f, kEdgeHeights[i] - 0.5f * kSlabThickness, 0.0f);
            const Transform t{.position = centre,
                              .rotation = glm::angleAxis(yaw, glm::vec3(0, 1, 0)),
                              .scale = {kSlabSize.x, kSlabThickness, kSlabSize.y}};
            auto slab = add(mSlabMesh, kEdgeNames[i], glm::vec3(0.8f, 0.35f, 0.25f), t);
            if (!slab) return slab.error();
            mObjects.push_back(*slab);
            mEdges[i].point = glm::dvec3(centre - across * (0.5f * kSlabSize.x) + glm::vec3(0, 0.5f * kSlabThickness, 0));
            mEdges[i].dir = glm::dvec3(along);
        }
        mSun = s.createEntity("sun");
        s.add(mSun, Transform{});
        s.add(mSun, Light{.type = LightType::Directional});
        for (Entity& camera : mCameras) {
            camera = s.createEntity("camera");
            s.add(camera, Transform{});
            s.add(camera, Camera{.nearPlane = 0.5f, .farPlane = 20.0f});
        }
        return {};
    }
    Status run(BenchContext& c, BenchRow& row) override {
        RenderSettings& settings = c.settings();
        settings.shadow.cacheStatic = false;
        settings.sky.enabled = false;
        placeSunAndCameras(c);
        settings.debugView = int(DebugView::None);
        c.measure(mCameras[kEdges - 1], row, {}); // also brings the world matrices up to date
        if (Status s = updateReference(c); !s) return s;
        settings.debugView = int(DebugView::ShadowFactor);
        double absError = 0.0, squared = 0.0, offset = 0.0;
        size_t samples = 0;
        std::array<double, kEdges> widths{};
        for (size_t i = 0; i < kEdges; ++i) {
            const SceneView view = c.view(mCameras[i], 0.0);
            if (!c.render().renderFrame(view, settings, {.hdr = true}))
                return Error{"penumbra: the frame could not be rendered"};
            const Profile gpu = profileOf(c.render().capturedHdr(), glm::inverse(glm::dmat4(view.proj * view.view)),
                                          mEdges[i], kProfileRows);
            widths[i] = tenNinetyWidth(gpu);
            for (const auto& [s, v] : gpu) {
                const double d = v - sampleProfile(mReferenceProfiles[i], s);
                squared += d * d;
                ++samples;
            }
            absError += std::abs(widths[i] - mReferenceWidths[i]) / double(kEdges);
            offset += (halfCrossing(gpu) - halfCrossing(mReferenceProfiles[i])) / double(kEdges);
            const std::string n = kEdgeNames[i];
            row.metrics.push_back({"width_" + n + "_m", widths[i]});
            row.metrics.push_back({"ref_width_" + n + "_m", mReferenceWidths[i]});
            row.metrics.push_back({"geo_width_" + n + "_m", mGeometricWidths[i]});
        }
        settings.debugView = int(DebugView::None);
        row.metrics.push_back({"width_error_m", absError});
        // Mean shift of the 50 % crossing from the path tracer's (bias and normal offset; + into the shadow).
        row.metrics.push_back({"edge_offset_m", offset});
        row.metrics.push_back({"profile_rmse", std::sqrt(squared / double(std::max<size_t>(samples, 1)))});
        // How much wider the far edge's penumbra is than the middle one's: 2.5 for the geometry.
        row.metrics.push_back({"far_over_mid", widths[1] > 0.0 ? widths[2] / widths[1] : 0.0});
        row.metrics.push_back({"ref_far_over_mid", mReferenceWidths[1] > 0.0 ? mReferenceWidths[2] / mReferenceWidths[1] : 0.0});
        return {};
    }
    void tearDown(BenchContext& c) override {
        for (const SceneObject& o : mObjects) {
            c.scene().destroyEntity(o.entity);
            c.render().destroy(o.material);
            c.render().destroy(o.mesh);
        }
        mObjects.clear();
        c.scene().destroyEntity(mSun);
        for (Entity camera : mCameras) c.scene().destroyEntity(camera);
        mReferenceDiameter = -1.0f;
    }
    ChartSpec chart() const override {
        return {.yMetric = "width_error_m",
                .yLabel = "mean |10-90% penumbra width - path tracer's| over three edges (m)",
                .title = "Penumbra width: fixed filters against PCSS under the sun's disc (0.53 and 2 degrees)",
                .logY = true};
    }

private:
    static glm::dvec3 toSun(BenchContext& c) { return glm::dvec3(sunDirection(c.settings().sun)); }

    // Settings are reset before every case: the sun comes back here, and the strips follow the
    // sun's diameter (each spans 3x the geometric penumbra, at least 12 cm either side).
    void placeSunAndCameras(BenchContext& c) {
        SunSettings& sun = c.settings().sun;
        sun.elevationDeg = kSunElevationDeg;
        sun.azimuthDeg = kSunAzimuthDeg;
        c.scene().get<Transform>(mSun)->rotation = glm::quatLookAt(-sunDirection(sun), glm::vec3(0, 1, 0));
        Light* light = c.scene().get<Light>(mSun);
        light->color = sun.color;
        light->intensity = sun.intensity;
        const glm::dvec3 l = toSun(c);
        const double halfAngle = glm::radians(double(sun.angularDiameterDeg)) * 0.5;
        const float aspect = float(c.width()) / float(c.height());
        for (size_t i = 0; i < kEdges; ++i) {
            Edge& e = mEdges[i];
            e.ground = e.point - (e.point.y / l.y) * l;
            e.across = glm::normalize(glm::cross(e.dir, glm::dvec3(0.0, 1.0, 0.0)));
            // From lit into shadow: toward the sun's side, where the slab is.
            if (glm::dot(e.across, l) < 0.0) e.across = -e.across;
            e.shadowEnd = 0.8 * glm::dot(glm::dvec3(e.point.x, 0.0, e.point.z) - e.ground, e.across);
            mGeometricWidths[i] = geometricWidth(e, l, halfAngle);
            e.halfSpan = std::max(0.12, 1.5 * mGeometricWidths[i] / 0.69); // the full width is ~1/0.69 of 10-90
            Transform* t = c.scene().get<Transform>(mCameras[i]);
            const glm::mat4 view = stripView(e);
            const glm::mat4 world = glm::inverse(view);
            t->position = glm::vec3(world[3]);
            t->rotation = glm::quat_cast(glm::mat3(world));
            c.scene().get<Camera>(mCameras[i])->verticalFovRad = stripFovY(e, aspect);
        }
    }

    Status updateReference(BenchContext& c) {
        const float diameter = c.settings().sun.angularDiameterDeg;
        if (diameter == mReferenceDiameter) return {};
        ReferenceScene scene;
        for (const SceneObject& o : mObjects)
            scene.meshes.push_back({.mesh = o.entity == mObjects.front().entity ? mGroundMesh : mSlabMesh,
                                    .world = c.scene().get<Transform>(o.entity)->world,
                                    .material = o.reference});
        scene.sun = {.toSun = glm::vec3(toSun(c)), .color = glm::vec3(1.0f), .intensity = 1.0f,
                     .angularDiameterDeg = diameter};
        for (size_t i = 0; i < kEdges; ++i) {
            const Edge& e = mEdges[i];
            scene.view = stripView(e);
            const float aspect = float(kReferenceColumns) / float(kReferenceRows);
            scene.proj = glm::perspective(stripFovY(e, aspect), aspect, 0.5f, 20.0f);
            scene.proj[1][1] *= -1.0f;
            auto tracer = PathTracer::create(scene);
            if (!tracer) return tracer.error();
            const ImageF v = (*tracer)->sunVisibility({.width = kReferenceColumns, .height = kReferenceRows},
                                                      kReferenceSamples);
            mReferenceProfiles[i] =
                profileOf(v, glm::inverse(glm::dmat4(scene.proj * scene.view)), e, kReferenceRows);
            mReferenceWidths[i] = tenNinetyWidth(mReferenceProfiles[i]);
        }
        mReferenceDiameter = diameter;
        return {};
    }

    std::vector<SceneObject> mObjects; // the ground first
    MeshData mGroundMesh, mSlabMesh;
    std::array<Edge, kEdges> mEdges{};
    Entity mSun;
    std::array<Entity, kEdges> mCameras{};
    std::array<Profile, kEdges> mReferenceProfiles;
    std::array<double, kEdges> mReferenceWidths{}, mGeometricWidths{};
    float mReferenceDiameter = -1.0f;
};

} // namespace

std::unique_ptr<Experiment> makePenumbraExperiment() { return std::make_unique<PenumbraExperiment>(); }

} // namespace penumbra
