# Tests in tiers (docs/testing.md):
#   cpu    — pure CPU: reference, materials, presets, meshes, camera maths, images
#   gl     — OSMesa: every variant compiles, GPU against the reference, goldens
#   window — the explorer under Xvfb (tests/window/*.sh)
#   stress — numerical stability (issue 5)

add_executable(shadelab_cpu_tests
    test_scene.cpp
    # --- reference + materials + camera ---
    test_reference.cpp
    test_materials.cpp
    test_camera.cpp
    # --- presets + images ---
    test_preset.cpp
    test_image.cpp
    # --- meshes ---
    test_mesh.cpp
)
target_link_libraries(shadelab_cpu_tests PRIVATE shadelab_cpu GTest::gtest_main shadelab_warnings)
target_compile_definitions(shadelab_cpu_tests PRIVATE
    SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(shadelab_cpu_tests PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)

add_executable(shadelab_gl_tests
    test_gl_objects.cpp
    test_gl_variants.cpp
    test_gl_reference.cpp
)
target_link_libraries(shadelab_gl_tests PRIVATE shadelab_gl shadelab_osmesa shadelab_shaders
                                                GTest::gtest_main shadelab_warnings)
target_include_directories(shadelab_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(shadelab_gl_tests PRIVATE
    SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(shadelab_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
