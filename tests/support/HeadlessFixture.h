// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Log.h"
#include "penumbra/hierarchy/Components.h"
#include "penumbra/hierarchy/HierarchyContext.h"
#include "penumbra/render/RenderContext.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace penumbra {

// A headless RenderContext on lavapipe with the validation layer on. Any validation message
// fails the test in TearDown().
class HeadlessRenderTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    void createRender(uint32_t width, uint32_t height);

    // A camera entity at `eye` looking at `target`.
    Entity addCamera(glm::vec3 eye, glm::vec3 target, float verticalFovDeg = 50.0f);
    // A directional light shining from `toSun`.
    Entity addSun(glm::vec3 toSun, glm::vec3 color, float intensity);
    Entity addObject(MeshHandle mesh, MaterialHandle material, glm::vec3 position, glm::vec3 scale = glm::vec3(1.0f));
    MaterialHandle material(glm::vec3 albedo, float specular, float shininess);
    // Updates transforms, extracts the view and renders one frame with the given captures.
    SceneView renderOnce(Entity camera, const RenderSettings& settings, CaptureRequest capture, double time = 0.0);

    static std::string outDir(); // PENUMBRA_TEST_OUT or /tmp

    Log mLog;
    HierarchyContext mScene;
    std::unique_ptr<RenderContext> mRender;
    uint32_t mWidth = 0, mHeight = 0;
};

} // namespace penumbra
