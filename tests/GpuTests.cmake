# GPU tests: headless on lavapipe (forced through VK_ICD_FILENAMES / VK_DRIVER_FILES), validation on.
penumbra_add_test(NAME penumbra_render_tests LIBS penumbra_engine penumbra_test_support TIMEOUT 600 SOURCES
  render/ShaderCompilerTests.cpp
  render/RenderResourceTests.cpp
  render/DefaultSceneTests.cpp
  render/GoldenImageTests.cpp
  support/HeadlessFixture.cpp
)
