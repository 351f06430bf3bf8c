// SPDX-License-Identifier: MIT
// Times the path tracer on a copy of the engine's `default` scene (src/app/DemoScenes.cpp:
// ground, crates, pillar, slab, two spheres; default sun, ambient and orbit camera) and writes
// the result as OpenEXR.
// Usage: penumbra_pathtracer_bench [width height spp threads [out.exr]]  (1280 720 64 2)
#include "reference/ExrWriter.h"
#include "reference/PathTracer.h"

#include "penumbra/hierarchy/Primitives.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace penumbra;

ReferenceMaterial blinnPhong(glm::vec3 albedo, float specular, float shininess) {
    ReferenceMaterial m;
    m.albedo = albedo;
    m.specular = specular;
    m.shininess = shininess;
    return m;
}

glm::mat4 placement(glm::vec3 position, glm::vec3 scale = glm::vec3(1.0f), float yawDeg = 0.0f) {
    return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), position), glm::radians(yawDeg),
                                  glm::vec3(0.0f, 1.0f, 0.0f)),
                      scale);
}

ReferenceScene defaultScene(float aspect) {
    ReferenceScene s;
    const MeshData plane = makePlane(24.0f, 24.0f, 1), cube = makeCube(1.0f), sphere = makeUvSphere(1.0f, 48, 24);
    const ReferenceMaterial ground = blinnPhong({0.4f, 0.4f, 0.36f}, 0.1f, 16.0f);
    const ReferenceMaterial red = blinnPhong({0.75f, 0.18f, 0.12f}, 0.4f, 32.0f);
    const ReferenceMaterial blue = blinnPhong({0.15f, 0.3f, 0.8f}, 0.8f, 96.0f);
    const ReferenceMaterial ivory = blinnPhong({0.85f, 0.8f, 0.7f}, 0.3f, 24.0f);
    const ReferenceMaterial gold = blinnPhong({0.85f, 0.62f, 0.2f}, 0.9f, 128.0f);
    s.meshes.push_back({plane, placement({0, 0, 0}), ground, true});
    s.meshes.push_back({cube, placement({-3.0f, 1.0f, 0.5f}, glm::vec3(2.0f)), red, true});
    s.meshes.push_back({cube, placement({-3.0f, 2.5f, 0.5f}, glm::vec3(1.0f), 30.0f), ivory, true});
    s.meshes.push_back({sphere, placement({1.0f, 1.0f, 1.5f}), blue, true});
    s.meshes.push_back({cube, placement({3.5f, 2.0f, -3.0f}, {0.8f, 4.0f, 0.8f}), ivory, true});
    s.meshes.push_back({sphere, placement({-0.5f, 0.5f, -3.0f}, glm::vec3(0.5f)), gold, true});
    s.meshes.push_back({cube, placement({4.0f, 0.25f, 3.0f}, {3.0f, 0.5f, 1.5f}, -20.0f), ivory, true});
    // RenderSettings' SunSettings defaults: azimuth 120 (0 = +Z, 90 = +X), elevation 40.
    const float az = glm::radians(120.0f), el = glm::radians(40.0f);
    s.sun.toSun = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    s.sun.color = {1.0f, 0.95f, 0.88f};
    s.sun.intensity = 1.6f;
    s.ambient = glm::vec3(0.55f, 0.65f, 0.85f) * 0.3f;
    // CameraController's orbit: focus (0, 1, 0), distance 15, yaw 35, pitch -28; 60 degree fov.
    const float yaw = glm::radians(35.0f), pitch = glm::radians(-28.0f);
    const glm::vec3 forward(-std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
    const glm::vec3 focus(0.0f, 1.0f, 0.0f);
    s.view = glm::lookAt(focus - 15.0f * forward, focus, glm::vec3(0.0f, 1.0f, 0.0f));
    s.proj = glm::perspective(glm::radians(60.0f), aspect, 0.1f, 200.0f);
    s.proj[1][1] *= -1.0f;
    return s;
}

Image8 toSrgb8(const ImageF& image) {
    Image8 out;
    out.width = image.width;
    out.height = image.height;
    out.rgba.resize(image.rgba.size());
    for (size_t i = 0; i < image.rgba.size(); ++i) {
        const float v = std::clamp(image.rgba[i], 0.0f, 1.0f);
        const float e = i % 4 == 3 ? 1.0f : (v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f);
        out.rgba[i] = uint8_t(std::lround(e * 255.0f));
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    PathTracerOptions o;
    o.width = argc > 1 ? uint32_t(std::atoi(argv[1])) : 1280;
    o.height = argc > 2 ? uint32_t(std::atoi(argv[2])) : 720;
    o.samplesPerPixel = argc > 3 ? uint32_t(std::atoi(argv[3])) : 64;
    o.threads = argc > 4 ? uint32_t(std::atoi(argv[4])) : 2;
    const std::string out = argc > 5 ? argv[5] : "";
    if (o.width == 0 || o.height == 0) return 2;

    const auto t0 = std::chrono::steady_clock::now();
    Result<std::unique_ptr<PathTracer>> tracer = PathTracer::create(defaultScene(float(o.width) / o.height), o.threads);
    if (!tracer) {
        std::fprintf(stderr, "%s\n", tracer.error().message.c_str());
        return 1;
    }
    const auto t1 = std::chrono::steady_clock::now();
    const PathTracedImage image = (*tracer)->render(o);
    const auto t2 = std::chrono::steady_clock::now();
    const double build = std::chrono::duration<double>(t1 - t0).count();
    const double trace = std::chrono::duration<double>(t2 - t1).count();
    double meanError = 0.0, meanY = 0.0;
    const size_t pixels = size_t(o.width) * o.height;
    for (size_t i = 0; i < pixels; ++i) {
        meanError += image.standardError.rgba[4 * i + 3] / pixels;
        meanY += (0.2126 * image.mean.rgba[4 * i] + 0.7152 * image.mean.rgba[4 * i + 1] +
                  0.0722 * image.mean.rgba[4 * i + 2]) / pixels;
    }
    std::printf("%ux%u, %u spp, %u threads: build %.3f s, trace %.2f s, %.1f M rays (%.2f M rays/s, %.2f M paths/s); "
                "mean Y %.4f, mean standard error of Y %.5f; %llu invalid samples\n",
                o.width, o.height, o.samplesPerPixel, o.threads, build, trace, image.rays * 1e-6,
                image.rays * 1e-6 / trace, pixels * o.samplesPerPixel * 1e-6 / trace, meanY, meanError,
                static_cast<unsigned long long>(image.invalidSamples));
    if (!out.empty()) {
        // A .png gets the mean clamped to 0..1 and sRGB encoded, for a quick look.
        const bool png = out.size() > 4 && out.compare(out.size() - 4, 4, ".png") == 0;
        if (Status s = png ? writePng(out, toSrgb8(image.mean)) : writeExr(out, image.mean, &image.standardError); !s) {
            std::fprintf(stderr, "%s\n", s.error().message.c_str());
            return 1;
        }
    }
    return 0;
}
