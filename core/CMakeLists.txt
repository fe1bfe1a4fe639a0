# The core: no window, no widgets.
#   shadelab_cpu    — scene, CPU reference, materials, presets, meshes, camera maths, images (no GL)
#   shadelab_gl     — GL objects, shader variants, program cache, renderer. It calls GL functions
#                     directly and links NO GL provider: each executable links one (libOSMesa for the
#                     headless tools and tests, glvnd's libOpenGL for the explorer). See
#                     docs/architecture.md.
#   shadelab_osmesa — the OSMesa GlContext (links libOSMesa, which provides the GL symbols)

add_library(shadelab_cpu STATIC
    # --- scene, truth image, metrics (lead) ---
    src/scene.cpp
    src/truth_image.cpp
    src/image_metrics.cpp
    # --- reference + materials + camera ---
    src/reference.cpp
    src/materials.cpp
    src/camera.cpp
    # --- presets + images ---
    src/preset.cpp
    src/image.cpp
    src/file_writer.cpp
    src/gif_writer.cpp
    # --- meshes ---
    src/mesh.cpp
    src/obj_loader.cpp
    # --- contact sheets (sheet) ---
    src/contact_sheet.cpp
    src/animation.cpp
    src/text_raster.cpp
    # --- instruments (instr) ---
    src/probe.cpp
    src/lobe.cpp
    src/code_export.cpp
    src/lecture.cpp
    src/challenge.cpp
    # --- false-colour term views (falsecolor) ---
    src/false_color.cpp
)
target_include_directories(shadelab_cpu PUBLIC include)
target_link_libraries(shadelab_cpu
    PUBLIC glm::glm
    PRIVATE shadelab_warnings nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader shadelab::stb GIF::GIF)
target_compile_definitions(shadelab_cpu PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

add_library(shadelab_gl STATIC
    # --- GL pipelines ---
    src/gl/gl_objects.cpp
    src/gl/shader_variant.cpp
    src/gl/program_cache.cpp
    src/gl/uniform_blocks.cpp
    src/gl/light_culling.cpp
    src/gl/face_culling.cpp
    src/gl/renderer.cpp
)
target_include_directories(shadelab_gl PUBLIC include PRIVATE src)
target_compile_definitions(shadelab_gl PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(shadelab_gl PUBLIC shadelab_cpu PRIVATE shadelab_warnings shadelab_shaders)

add_library(shadelab_osmesa STATIC src/gl/osmesa_context.cpp)
target_include_directories(shadelab_osmesa PUBLIC include)
target_link_libraries(shadelab_osmesa PUBLIC shadelab::osmesa PRIVATE shadelab_warnings)
