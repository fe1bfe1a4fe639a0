# Teaching instruments: Dear ImGui windows the explorer opens with one call each (the
# probe, the plots, lecture mode, challenge mode, export). The numbers behind them live in the core
# (probe.h, lobe.h, code_export.h, lecture.h, challenge.h) and are unit tested there
# (shadelab_instrument_tests); this library only draws them. Headers are included as
# "instruments/<name>.h".
add_library(shadelab_instruments STATIC
    plot_canvas.cpp
    image_view.cpp
    probe_window.cpp
    plots_window.cpp
    export_window.cpp
    lecture_window.cpp
    challenge_window.cpp
)
target_include_directories(shadelab_instruments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# shadelab_gl for the Renderer (the probe and the challenge render offscreen); like shadelab_gl itself
# it links no GL provider: the executable that uses it does.
# The built-in lecture and challenges are found through shadelab_data_dir (common/data_dir.h).
target_link_libraries(shadelab_instruments PUBLIC shadelab_gl shadelab_teaching shadelab::imgui
                                           PRIVATE shadelab_data_dir shadelab_warnings)

# The instruments in a window of their own, for trying them out and for the window tests' screenshots
# before the explorer hooks them into its menus.
add_executable(shadelab-instruments-demo instruments_demo.cpp)
target_link_libraries(shadelab-instruments-demo PRIVATE shadelab_instruments shadelab_imgui_backends glfw
                                                        OpenGL::OpenGL shadelab_cli nlohmann_json::nlohmann_json
                                                        shadelab_warnings)
