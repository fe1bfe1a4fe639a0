# Executables.
#   shadelab-render — headless renderer (OSMesa)
#   shadelab        — the explorer (GLFW + Dear ImGui, glvnd libOpenGL)
#   shadelab-bench  — run time against error (OSMesa, Google Benchmark)

add_executable(shadelab-render render_main.cpp)
target_link_libraries(shadelab-render PRIVATE shadelab_gl shadelab_osmesa CLI11::CLI11 shadelab_warnings)

if(SHADELAB_BUILD_APP)
    # Dear ImGui's GLFW and OpenGL3 backends are compiled from the sources that libimgui-dev ships.
    add_library(shadelab_imgui_backends STATIC
        ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
        ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
    # The backend headers are installed in /usr/include/imgui/backends.
    target_include_directories(shadelab_imgui_backends PUBLIC /usr/include/imgui/backends)
    target_link_libraries(shadelab_imgui_backends PUBLIC shadelab::imgui glfw OpenGL::OpenGL)

    add_executable(shadelab
        explorer_main.cpp
    )
    target_link_libraries(shadelab PRIVATE shadelab_gl shadelab_imgui_backends glfw OpenGL::OpenGL
                                           CLI11::CLI11 shadelab_warnings)
endif()
