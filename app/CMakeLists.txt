# Executables.
#   shadelab-render — headless renderer (EGL or OSMesa, shadelab_headless)
#   shadelab        — the explorer (GLFW + Dear ImGui; ImGui's backend calls glvnd's libOpenGL, the core
#                     its loaded table)
#   shadelab-bench  — run time against error (EGL or OSMesa, Google Benchmark)

add_subdirectory(cli)  # shadelab_cli: --version, exit codes

add_executable(shadelab-render render_main.cpp render_animation.cpp progress_line.cpp)
target_link_libraries(shadelab-render PRIVATE shadelab_gl shadelab_teaching shadelab_headless shadelab_cli shadelab_warnings)

if(SHADELAB_BUILD_APP)
    # Dear ImGui's GLFW and OpenGL3 backends are compiled from the sources that libimgui-dev ships.
    add_library(shadelab_imgui_backends STATIC
        ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
        ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
    # The backend headers are installed in /usr/include/imgui/backends.
    target_include_directories(shadelab_imgui_backends PUBLIC /usr/include/imgui/backends)
    target_link_libraries(shadelab_imgui_backends PUBLIC shadelab::imgui glfw OpenGL::OpenGL)
    # GL through libOpenGL's exported prototypes, not the backend's embedded loader, which overflows
    # its function table in 1.86 (imgui_backend_gl.h). The core's own calls go through its loaded
    # table (glad's glad_gl* pointers), so the two never share a symbol.
    target_compile_definitions(shadelab_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
    target_compile_options(shadelab_imgui_backends PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/imgui_backend_gl.h)

    # Where the binaries find the examples and shaders: the source tree from the build tree, else
    # PREFIX/share/shadelab next to PREFIX/bin (common/data_dir.h).
    add_library(shadelab_data_dir STATIC common/data_dir.cpp)
    target_include_directories(shadelab_data_dir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(shadelab_data_dir PRIVATE shadelab_warnings)
    target_compile_definitions(shadelab_data_dir PRIVATE
        SHADELAB_BUILD_DIR="${PROJECT_BINARY_DIR}"
        SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SHADELAB_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}")

    add_subdirectory(instruments)  # teaching instruments: library shadelab_instruments

    # --- explorer ---
    # The explorer's logic without a UI: slider mappings, documents and recent files, camera gestures,
    # shortcuts, edit checks, example discovery. Unit tested by shadelab_app_tests (tests/test_app_*).
    add_library(shadelab_app_logic STATIC
        slider_mappings.cpp
        document.cpp
        camera_control.cpp
        shortcuts.cpp
        edit_checks.cpp
        example_files.cpp
        edit_history.cpp
        # teaching instruments in the explorer: comparison scenes and panes, |A-B| heat
        # maps, term views, the shader folder watch, overlay projection and wireframes
        compare_scenes.cpp
        difference_map.cpp
        term_views.cpp
        shader_watch.cpp
        overlay_geometry.cpp
    )
    target_include_directories(shadelab_app_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    # glfw only for its key codes (shortcuts.cpp); nothing in this library opens a window.
    target_link_libraries(shadelab_app_logic PUBLIC shadelab_model shadelab_teaching shadelab_data_dir glfw
                                             PRIVATE nlohmann_json::nlohmann_json shadelab_warnings)

    # The platform layer (GLFW window, ImGui backends) and the UI that edits a Scene.
    add_executable(shadelab
        explorer_main.cpp
        explorer_app.cpp
        document_actions.cpp
        panel.cpp
        dialogs.cpp
        glfw_window.cpp
        headless_fallback.cpp
        explorer_instruments.cpp
        probe_overlay.cpp
        imgui_texture.cpp
    )
    target_link_libraries(shadelab PRIVATE shadelab_app_logic shadelab_instruments shadelab_gl shadelab_backend_names
                                           shadelab_imgui_backends
                                           glfw OpenGL::OpenGL shadelab_cli shadelab_warnings)
    # The headless fallback runs the sibling shadelab-render, so build it with the explorer.
    add_dependencies(shadelab shadelab-render)
    # --- end explorer ---
endif()

if(SHADELAB_BUILD_BENCH)
    # --- bench ---
    add_executable(shadelab-bench
        bench/bench_main.cpp
        bench/bench_grid.cpp
        bench/frame_timing.cpp
        bench/grid_run.cpp
        bench/targets.cpp
        bench/texture_target.cpp
        bench/reference_bench.cpp
        bench/truth_image.cpp
        bench/image_metrics.cpp)
    target_include_directories(shadelab-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(shadelab-bench PRIVATE shadelab_gl shadelab_headless shadelab_cli benchmark::benchmark
                                                 shadelab_warnings)
    # --- end bench ---
endif()
