# Executables, one folder each (the binaries all land in the build tree's app/):
#   render/   shadelab-render — headless renderer (EGL or OSMesa, shadelab_headless)
#   explorer/ shadelab        — the explorer (GLFW + Dear ImGui; ImGui's backend calls glvnd's libOpenGL, the core
#                               its loaded table); its instruments in explorer/instruments/
#   bench/    shadelab-bench  — run time against error (EGL or OSMesa, Google Benchmark)

add_subdirectory(cli)  # shadelab_cli: --version, exit codes

# The frames of an animation rendered and written one at a time: shadelab-render --animate and the
# explorer's "Animate this field" window (common/animation_job.h).
add_library(shadelab_animation_job STATIC common/animation_job.cpp)
target_include_directories(shadelab_animation_job PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadelab_animation_job PUBLIC shadelab_gl shadelab_teaching PRIVATE shadelab_warnings)

# Where the binaries find the examples and shaders: the source tree from the build tree, else
# PREFIX/share/shadelab next to PREFIX/bin (common/data_dir.h). shadelab-render reads the examples a
# link names from there.
add_library(shadelab_data_dir STATIC common/data_dir.cpp)
target_include_directories(shadelab_data_dir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadelab_data_dir PRIVATE shadelab_warnings)
target_compile_definitions(shadelab_data_dir PRIVATE
    SHADELAB_BUILD_DIR="${PROJECT_BINARY_DIR}"
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADELAB_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}")

if(NOT EMSCRIPTEN)
    add_executable(shadelab-render render/render_main.cpp render/render_animation.cpp render/progress_line.cpp)
    target_link_libraries(shadelab-render PRIVATE shadelab_animation_job shadelab_data_dir shadelab_gl shadelab_teaching
                                                  shadelab_headless shadelab_cli shadelab_warnings)
endif()

if(SHADELAB_BUILD_APP)
    # Dear ImGui's GLFW and OpenGL3 backends are compiled from the sources that libimgui-dev ships.
    add_library(shadelab_imgui_backends STATIC
        ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
        ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
    target_include_directories(shadelab_imgui_backends PUBLIC ${SHADELAB_IMGUI_BACKENDS_INCLUDE_DIR})
    target_link_libraries(shadelab_imgui_backends PUBLIC shadelab::imgui glfw OpenGL::OpenGL)
    if(EMSCRIPTEN)
        # WebGL2: the backend's ES 3.0 flavour ("#version 300 es", gl_profile.h), linked directly.
        target_compile_definitions(shadelab_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_ES3)
        target_compile_options(shadelab_imgui_backends PRIVATE -w)
    else()
        # GL through libOpenGL's exported prototypes, not the backend's embedded loader, which overflows
        # its function table in 1.86 (imgui_backend_gl.h). The core's own calls go through its loaded
        # table (glad's glad_gl* pointers), so the two never share a symbol.
        target_compile_definitions(shadelab_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
        target_compile_options(shadelab_imgui_backends PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/explorer/imgui_backend_gl.h)
    endif()

    # --- explorer ---
    # The explorer's logic without a UI: slider mappings, documents and recent files, camera gestures,
    # shortcuts, edit checks, example discovery, and the instruments' numbers (comparison scenes and
    # panes, |A-B| heat maps, term views, the shader folder watch, overlay projection and wireframes).
    # Unit tested by shadelab_app_tests (tests/app/).
    add_library(shadelab_app_logic STATIC
        explorer/slider_mappings.cpp
        explorer/document.cpp
        explorer/display_settings.cpp
        explorer/camera_control.cpp
        explorer/shortcuts.cpp
        explorer/example_files.cpp
        explorer/edit_history.cpp
        explorer/scene_objects.cpp
        explorer/texture_slot_edits.cpp
        explorer/copy_link.cpp
        explorer/instruments/compare_scenes.cpp
        explorer/instruments/difference_map.cpp
        explorer/instruments/term_views.cpp
        explorer/instruments/shader_watch.cpp
        explorer/instruments/overlay_geometry.cpp
        explorer/instruments/object_pick.cpp
    )
    target_include_directories(shadelab_app_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/explorer
                                                         ${CMAKE_CURRENT_SOURCE_DIR}/explorer/instruments)
    # glfw only for its key codes (shortcuts.cpp); nothing in this library opens a window.
    target_link_libraries(shadelab_app_logic PUBLIC shadelab_model shadelab_teaching shadelab_data_dir glfw
                                                    nlohmann_json::nlohmann_json  # display_settings.h keeps unknown fields
                                             PRIVATE shadelab_warnings)

    # The teaching instruments' Dear ImGui windows and overlays (explorer/instruments/): the probe,
    # the plots, lecture and challenge mode, export, and the explorer's Instrument objects that host
    # them. The numbers behind them live in the core (shadelab_teaching) and in shadelab_app_logic.
    # shadelab_gl for the Renderer (the probe and the challenge render offscreen) and the move-only
    # texture behind ImGuiTexture; like shadelab_gl itself it links no GL provider: the executable
    # that uses it does.
    add_library(shadelab_instruments STATIC
        explorer/instruments/plot_canvas.cpp
        explorer/instruments/image_view.cpp
        explorer/instruments/imgui_texture.cpp
        explorer/instruments/probe_window.cpp
        explorer/instruments/probe_overlay.cpp
        explorer/instruments/plots_window.cpp
        explorer/instruments/export_window.cpp
        explorer/instruments/lecture_window.cpp
        explorer/instruments/challenge_window.cpp
        explorer/instruments/pane_split.cpp
        explorer/instruments/instrument_host.cpp
        explorer/instruments/compare_instrument.cpp
        explorer/instruments/probe_instrument.cpp
        explorer/instruments/false_color_instrument.cpp
        explorer/instruments/mesh_overlays.cpp
        explorer/instruments/selection_outline.cpp
        explorer/instruments/live_shaders.cpp
        explorer/widgets.cpp
    )
    target_link_libraries(shadelab_instruments PUBLIC shadelab_app_logic shadelab_gl shadelab_teaching shadelab::imgui
                                               PRIVATE shadelab_data_dir shadelab_warnings)

    if(NOT EMSCRIPTEN)
        # The instruments in a window of their own, for trying them out and for the window tests' screenshots.
        # glfw_window.cpp for readBackBuffer, the whole-window screenshot the explorer takes too.
        add_executable(shadelab-instruments-demo explorer/instruments/instruments_demo.cpp explorer/glfw_window.cpp)
        target_link_libraries(shadelab-instruments-demo PRIVATE shadelab_instruments shadelab_imgui_backends glfw
                                                                OpenGL::OpenGL shadelab_cli nlohmann_json::nlohmann_json
                                                                shadelab_warnings)
    endif()

    # The explorer: the platform glue (GLFW window, ImGui backends), the main loop, the documents, the
    # screenshots and the panel that edits a Scene. What differs between the desktop and the page
    # (platform_files.h; the headless fallback is the desktop's only):
    if(EMSCRIPTEN)
        set(SHADELAB_PLATFORM_SOURCES explorer/web_platform.cpp)
    else()
        set(SHADELAB_PLATFORM_SOURCES explorer/platform_files_desktop.cpp explorer/headless_fallback.cpp)
    endif()
    add_executable(shadelab
        explorer/explorer_main.cpp
        explorer/explorer_app.cpp
        explorer/menu_bar.cpp
        explorer/viewport_click.cpp
        explorer/viewport_menu.cpp
        explorer/main_loop.cpp
        explorer/platform_glue.cpp
        explorer/screenshots.cpp
        explorer/document_actions.cpp
        explorer/panel.cpp
        explorer/objects_section.cpp
        explorer/texture_slots.cpp
        explorer/dialogs.cpp
        explorer/glfw_window.cpp
        explorer/animate_window.cpp
        ${SHADELAB_PLATFORM_SOURCES}
    )
    target_link_libraries(shadelab PRIVATE shadelab_app_logic shadelab_instruments shadelab_animation_job shadelab_gl
                                           shadelab_backend_names
                                           shadelab_imgui_backends
                                           glfw OpenGL::OpenGL shadelab_cli shadelab_warnings)
    if(EMSCRIPTEN)
        include(${PROJECT_SOURCE_DIR}/app/web/site.cmake)  # build/web/site/: the page and what it preloads
    else()
        # The headless fallback runs the sibling shadelab-render, so build it with the explorer.
        add_dependencies(shadelab shadelab-render)
    endif()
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
