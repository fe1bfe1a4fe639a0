# The core: no window, no widgets. Four rooms, each a folder with its own include/shadelab/ and src/,
# and each a target that sees only its own headers and those of the rooms below it:
#
#   instruments/  shadelab_teaching   the teaching instruments' logic: probe, lobe, false colour,
#                                     challenge, lecture, code export, contact sheets, animation, text
#   gl/           shadelab_gl         GL objects, shader variants, program cache, renderer
#                 shadelab_gl_loader  the GL 4.1 core function table (glad, generated at build time)
#   backends/     shadelab_headless   createHeadlessContext(): EglContext (shadelab_egl) or
#                                     OsMesaContext (shadelab_osmesa), behind GlContext
#   model/        shadelab_model      scene, CPU reference, materials, camera, meshes, OBJ, presets,
#                                     images and the one file writer (no GL)
#
# Dependencies run one way: instruments -> model, gl -> model, backends -> gl_loader. The model's
# include path holds only model/include, so a model source cannot include a GL, backend or instrument
# header: the compiler does not find it. Every GL call goes through the loader's table, so shadelab_gl
# links no GL provider. See docs/architecture.md.

add_library(shadelab_model STATIC
    model/src/scene.cpp
    model/src/lighting_models.cpp
    model/src/reference.cpp
    model/src/materials.cpp
    model/src/camera.cpp
    model/src/mesh.cpp
    model/src/obj_loader.cpp
    model/src/mesh_fit.cpp
    model/src/framing.cpp
    model/src/preset_fields.cpp
    model/src/preset_read.cpp
    model/src/preset_write.cpp
    model/src/preset_maps.cpp
    model/src/link_payload.cpp
    model/src/scene_link.cpp
    model/src/link_loader.cpp
    model/src/field_edit.cpp
    model/src/image.cpp
    model/src/file_writer.cpp
    model/src/image_size.cpp
    model/src/validity.cpp
    model/src/gif_writer.cpp
    model/src/texture.cpp
    model/src/texture_map.cpp
    model/src/file_reader.cpp
    model/src/texture_reference.cpp
    model/src/texture_sampler.cpp
)
target_include_directories(shadelab_model PUBLIC model/include)
target_link_libraries(shadelab_model
    PUBLIC glm::glm
    PRIVATE shadelab_warnings nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader shadelab::stb GIF::GIF)
target_compile_definitions(shadelab_model PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

add_library(shadelab_teaching STATIC
    instruments/src/probe.cpp
    instruments/src/lobe.cpp
    instruments/src/false_color.cpp
    instruments/src/false_color_maps.cpp
    instruments/src/challenge.cpp
    instruments/src/lecture.cpp
    instruments/src/code_export.cpp
    instruments/src/contact_sheet.cpp
    instruments/src/animation.cpp
    instruments/src/text_raster.cpp
    instruments/src/font_lookup.cpp
)
target_include_directories(shadelab_teaching PUBLIC instruments/include)
target_link_libraries(shadelab_teaching PUBLIC shadelab_model PRIVATE shadelab_warnings shadelab::stb shadelab::fontconfig)

if(EMSCRIPTEN)
    # The ES 3.0 profile (gl_profile.h): the functions are linked directly, nothing is generated.
    add_library(shadelab_gl_loader STATIC gl/src/gl_loader.cpp)
    target_include_directories(shadelab_gl_loader PUBLIC gl/include)
    target_link_libraries(shadelab_gl_loader PRIVATE shadelab_warnings)
else()
    # glad 2 writes include/glad/gl.h, include/KHR/khrplatform.h and src/gl.c: GL 4.1 core, no
    # extensions (the core uses none), from the specification bundled with python3-glad (--reproducible:
    # nothing is fetched). Generated, never committed.
    set(SHADELAB_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
    set(SHADELAB_GLAD_OUTPUTS ${SHADELAB_GLAD_DIR}/src/gl.c ${SHADELAB_GLAD_DIR}/include/glad/gl.h
                              ${SHADELAB_GLAD_DIR}/include/KHR/khrplatform.h)
    add_custom_command(
        OUTPUT ${SHADELAB_GLAD_OUTPUTS}
        COMMAND ${SHADELAB_GLAD_EXECUTABLE} --api gl:core=4.1 --extensions= --reproducible --quiet
                --out-path ${SHADELAB_GLAD_DIR} c
        COMMENT "Generating the GL 4.1 core loader with glad"
        VERBATIM)
    add_library(shadelab_gl_loader STATIC ${SHADELAB_GLAD_OUTPUTS} gl/src/gl_loader.cpp)
    target_include_directories(shadelab_gl_loader PUBLIC gl/include ${SHADELAB_GLAD_DIR}/include)
    target_link_libraries(shadelab_gl_loader PRIVATE shadelab_warnings)
    # The generated C is not ours: no -Werror for it.
    set_source_files_properties(${SHADELAB_GLAD_DIR}/src/gl.c PROPERTIES COMPILE_OPTIONS "-w")
endif()

add_library(shadelab_gl STATIC
    # --- GL pipelines ---
    gl/src/gl_objects.cpp
    gl/src/shader_variant.cpp
    gl/src/program_cache.cpp
    gl/src/uniform_blocks.cpp
    gl/src/light_culling.cpp
    gl/src/face_culling.cpp
    gl/src/renderer.cpp
    gl/src/renderer_draw.cpp
    gl/src/render_support.cpp
    gl/src/mesh_cache.cpp
    gl/src/texture_cache.cpp
    gl/src/read_back.cpp
)
target_include_directories(shadelab_gl PUBLIC gl/include PRIVATE gl/src)
target_link_libraries(shadelab_gl PUBLIC shadelab_model shadelab_gl_loader PRIVATE shadelab_warnings shadelab_shaders)

# GlBackend's names and the environment variable (headless_context.h), for programs that parse a
# --backend option but link no backend (the explorer hands headless work to shadelab-render).
add_library(shadelab_backend_names STATIC backends/src/gl_backend_names.cpp)
target_include_directories(shadelab_backend_names PUBLIC backends/include)
target_link_libraries(shadelab_backend_names PUBLIC shadelab_gl_loader PRIVATE shadelab_warnings)

if(NOT EMSCRIPTEN)  # headless contexts: the page has its canvas
add_library(shadelab_headless STATIC backends/src/headless_context.cpp)
target_link_libraries(shadelab_headless PUBLIC shadelab_backend_names shadelab_gl_loader PRIVATE shadelab_warnings)
if(SHADELAB_HAVE_OSMESA)
    add_library(shadelab_osmesa STATIC backends/src/osmesa_context.cpp)
    target_include_directories(shadelab_osmesa PUBLIC backends/include)
    target_link_libraries(shadelab_osmesa PUBLIC shadelab::osmesa shadelab_gl_loader PRIVATE shadelab_warnings)
    target_link_libraries(shadelab_headless PUBLIC shadelab_osmesa)
    target_compile_definitions(shadelab_headless PRIVATE SHADELAB_HAVE_OSMESA=1)
endif()
if(SHADELAB_HAVE_EGL)
    add_library(shadelab_egl STATIC backends/src/egl_context.cpp)
    target_include_directories(shadelab_egl PUBLIC backends/include PRIVATE gl/src)
    target_link_libraries(shadelab_egl PUBLIC shadelab::egl shadelab_gl_loader PRIVATE shadelab_warnings)
    target_link_libraries(shadelab_headless PUBLIC shadelab_egl)
    target_compile_definitions(shadelab_headless PRIVATE SHADELAB_HAVE_EGL=1)
endif()
endif()
