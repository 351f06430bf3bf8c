// SPDX-License-Identifier: MIT
#include "support/HeadlessFixture.h"

#include "app/SceneExtraction.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdlib>

namespace penumbra {

void HeadlessRenderTest::SetUp() { mLog.setEchoLevel(LogLevel::Warning); }

void HeadlessRenderTest::TearDown() {
    if (!mRender) return;
    mRender->waitIdle();
    EXPECT_EQ(mRender->validationMessageCount(), 0u) << "validation messages were reported (see the log above)";
    mRender.reset();
}

void HeadlessRenderTest::createRender(uint32_t width, uint32_t height) {
    RenderConfig config{.width = width, .height = height, .validation = true};
    auto render = RenderContext::create(config, mLog);
    ASSERT_TRUE(render.ok()) << render.error().message;
    mRender = std::move(*render);
    mWidth = width;
    mHeight = height;
}

Entity HeadlessRenderTest::addCamera(glm::vec3 eye, glm::vec3 target, float verticalFovDeg) {
    Entity e = mScene.createEntity("camera");
    mScene.add(e, Transform{.position = eye, .rotation = glm::quatLookAt(glm::normalize(target - eye), glm::vec3(0, 1, 0))});
    mScene.add(e, Camera{.verticalFovRad = glm::radians(verticalFovDeg), .nearPlane = 0.05f, .farPlane = 200.0f});
    return e;
}

Entity HeadlessRenderTest::addSun(glm::vec3 toSun, glm::vec3 color, float intensity) {
    Entity e = mScene.createEntity("sun");
    const glm::vec3 d = glm::normalize(toSun);
    const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    mScene.add(e, Transform{.rotation = glm::quatLookAt(-d, up)});
    mScene.add(e, Light{.type = LightType::Directional, .color = color, .intensity = intensity});
    return e;
}

Entity HeadlessRenderTest::addObject(MeshHandle mesh, MaterialHandle material, glm::vec3 position, glm::vec3 scale) {
    Entity e = mScene.createEntity("object");
    mScene.add(e, Transform{.position = position, .scale = scale});
    mScene.add(e, Render{.mesh = mesh, .material = material});
    return e;
}

MaterialHandle HeadlessRenderTest::material(glm::vec3 albedo, float specular, float shininess) {
    MaterialDesc d;
    d.baseColor = glm::vec4(albedo, 1.0f);
    d.specularStrength = specular;
    d.shininess = shininess;
    d.roughness = roughnessFromShininess(shininess); // the same highlight under PBR
    auto m = mRender->createMaterial(d);
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
    return m.ok() ? *m : MaterialHandle{};
}

SceneView HeadlessRenderTest::renderOnce(Entity camera, const RenderSettings& settings, CaptureRequest capture,
                                         double time) {
    mScene.updateTransforms(time, 1.0 / 60.0);
    SceneView view = extractSceneView(mScene, camera, float(mWidth) / float(mHeight), *mRender, time);
    EXPECT_TRUE(mRender->renderFrame(view, settings, capture));
    return view;
}

std::string HeadlessRenderTest::outDir() {
    const char* d = std::getenv("PENUMBRA_TEST_OUT");
    return d && *d ? d : "/tmp";
}

} // namespace penumbra
