# SPDX-License-Identifier: MIT
# Everything of the engine except the window system; one of the two window implementations
# below completes it (penumbra: GLFW; penumbra-headless: none, so no GLFW/X11 at run time).
set(PENUMBRA_ENGINE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/app/CommandLine.cpp
  ${CMAKE_CURRENT_LIST_DIR}/core/Paths.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/RenderContext.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/FrameResources.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/PipelineCache.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/ResourceManager.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/ShadowPass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/ScenePass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/GeometryPass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/LightCullPass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/DeferredLightingPass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/MaterialDrawer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/LightBuffers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/LightPlan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/LightingProfile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/SceneTargets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/PostPass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/passes/ImGuiOverlay.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/shader/ShaderCompiler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/shader/CompilerProcess.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/shader/SpirvValidator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/shader/ShaderLibrary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/VkCheck.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/VulkanDevice.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/MemoryAllocator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/GpuResources.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/Swapchain.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/FrameLoop.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/Pipelines.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/RenderPasses.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/Readback.cpp
)
list(APPEND PENUMBRA_ENGINE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/app/App.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/CameraController.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/DemoScenes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/LightField.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorActions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorCommands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorComponentCommands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorConsole.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorHierarchy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorInspector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorOptions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorSceneMenu.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorScript.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorStats.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/EditorUi.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/ModelInstantiator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/RecoveryStore.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/ShutdownSignal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/SceneExtraction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/SceneLoader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/app/SettingsBinding.cpp
)
list(APPEND PENUMBRA_ENGINE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/scene/JsonDocument.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/JsonObjectReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/PrimitiveMesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SafeFileIo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneCapture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneComponents.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneEntityParser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneFileIo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneInstantiator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneParser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneSerializer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene/SceneSettings.cpp
)
list(APPEND PENUMBRA_ENGINE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/bench/BenchContext.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/BenchReport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/BenchRunner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/Experiments.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/AnalyticScene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/GerstnerExperiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/ShadowBiasExperiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/ShadowExperiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/TonemapExperiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/LightsExperiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/LightsSceneRig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench/experiments/RasterComputeExperiment.cpp
)

# The only files that include GLFW (and ImGui's GLFW backend).
set(PENUMBRA_WINDOW_GLFW_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/window/Window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/Surface.cpp
)
# Stubs: Window::create fails, no surface; for penumbra-headless.
set(PENUMBRA_WINDOW_NONE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/window/WindowHeadless.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/vulkan/SurfaceHeadless.cpp
)
