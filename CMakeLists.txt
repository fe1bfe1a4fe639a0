cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADELAB_BUILD_APP "Build the GLFW + Dear ImGui explorer" ON)
option(SHADELAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SHADELAB_BUILD_BENCH "Build shadelab-bench (Google Benchmark)" ON)
option(SHADELAB_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SHADELAB_WERROR "Treat warnings as errors" OFF)
# Headless GL backends (docs/architecture.md). Each is built where its library is found; OFF leaves it
# out even then. At least one must be available.
option(SHADELAB_WITH_EGL "Build the EGL headless backend (libegl-dev) where EGL is found" ON)
option(SHADELAB_WITH_OSMESA "Build the OSMesa headless backend (libosmesa6-dev) where libOSMesa is found" ON)

# Warnings for our own targets only (the Dear ImGui backends from the Debian package are built with
# their own, quieter flags in app/).
add_library(shadelab_warnings INTERFACE)
target_compile_options(shadelab_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SHADELAB_WERROR}>:-Werror>)

include(GNUInstallDirs)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party)
if(EMSCRIPTEN)
    # The web build (cmake --preset web, docs/web.md): the core and the explorer only, on WebGL2.
    set(SHADELAB_BUILD_TESTS OFF)
    set(SHADELAB_BUILD_BENCH OFF)
    include(shadelab_web_dependencies)
else()
    include(shadelab_dependencies)
endif()

add_subdirectory(shaders)
add_subdirectory(core)
add_subdirectory(app)
if(NOT EMSCRIPTEN)
    add_subdirectory(packaging)  # cmake --install: the layout is described there
endif()

if(SHADELAB_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(SHADELAB_BUILD_FUZZ)
    # The whole fuzz build is instrumented for coverage so libFuzzer sees inside the preset loader.
    add_subdirectory(tests/fuzz)
endif()

if(NOT EMSCRIPTEN)
    include(packaging/cpack.cmake)  # cpack -G DEB
endif()
