# GPU tests: headless on lavapipe (forced through VK_ICD_FILENAMES / VK_DRIVER_FILES), validation on.
penumbra_add_test(NAME penumbra_render_tests LIBS penumbra_engine penumbra_test_support TIMEOUT 600 SOURCES
  render/ShaderCompilerTests.cpp
  render/RenderResourceTests.cpp
  render/DefaultSceneTests.cpp
  render/GoldenImageTests.cpp
  render/ToneMappingTests.cpp
  render/WaterTests.cpp
  render/StabilityTests.cpp
  render/DemoSceneTests.cpp
  render/MaterialMapTests.cpp
  render/FloorProbeTests.cpp
  render/FrustumCullingTests.cpp
  render/InstancingTests.cpp
  render/CasterCullingTests.cpp
  render/ShadowCascadeTests.cpp
  render/PbrTests.cpp
  render/AtmosphereTests.cpp
  render/IblTests.cpp
  render/FrameGraphTests.cpp
  render/ExposureTests.cpp
  support/HeadlessFixture.cpp
)
penumbra_add_test(NAME penumbra_window_tests LIBS penumbra_engine penumbra_test_support TIMEOUT 300 SOURCES
  window/WindowedSmokeTests.cpp
  support/XvfbServer.cpp
)
penumbra_add_test(NAME penumbra_cli_tests LIBS penumbra_engine TIMEOUT 300 SOURCES
  app/CliBinaryTests.cpp
)
add_dependencies(penumbra_cli_tests penumbra)
penumbra_add_test(NAME penumbra_scene_tests LIBS penumbra_engine penumbra_test_support SOURCES
  scene/SceneFileTests.cpp
  scene/SceneSaveTests.cpp
  scene/SceneInstantiatorTests.cpp
  support/HeadlessFixture.cpp
)
penumbra_add_test(NAME penumbra_bench_tests LIBS penumbra_engine SOURCES
  bench/AdaptiveTruthTests.cpp
  bench/ShadowExperimentTests.cpp
  bench/PenumbraExperimentTests.cpp
  bench/QualityAutoTests.cpp
  bench/ReferenceBenchTests.cpp
)
penumbra_add_test(NAME penumbra_model_tests LIBS penumbra_engine penumbra_test_support SOURCES app/ModelSceneTests.cpp support/HeadlessFixture.cpp)
penumbra_add_test(NAME penumbra_editor_tests LIBS penumbra_engine penumbra_test_support TIMEOUT 600 SOURCES
  app/EditorTests.cpp app/EditorRoundTripTests.cpp app/EditorReferenceTests.cpp app/EditorPropertyTests.cpp
  support/HeadlessFixture.cpp
  support/XvfbServer.cpp)
penumbra_add_test(NAME penumbra_lights_tests LIBS penumbra_engine penumbra_test_support TIMEOUT 600 SOURCES
  render/LightPipelineTests.cpp
  support/HeadlessFixture.cpp
)
