# Embeds every GLSL file of this folder into the library shadelab_shaders at build time, so the binaries
# run from any folder. The renderer can still read this folder at run time as a development feature
# (Renderer(shader_dir), hot reload); SHADELAB_SHADER_SOURCE_DIR names it.
# The lighting models' files (model_*.glsl, one per entry of lighting_models.h) are found by name, so
# that adding a model adds a file and touches no list.
file(GLOB _model_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/model_*.glsl)
list(SORT _model_files)
set(SHADELAB_SHADER_FILES
    interface.glsl
    lighting.glsl
    ${_model_files}
    lights.glsl
    surface.vert
    surface.frag
    marker.vert
    marker.frag
    wireframe.vert
    wireframe.frag
)
list(TRANSFORM SHADELAB_SHADER_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE _shader_paths)
string(REPLACE ";" "|" _shader_paths_arg "${_shader_paths}")  # a list cannot cross COMMAND intact
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
    OUTPUT ${_generated}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_generated} "-DINPUTS=${_shader_paths_arg}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${_shader_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding GLSL sources"
    VERBATIM)
add_library(shadelab_shaders STATIC ${_generated})
target_include_directories(shadelab_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(shadelab_shaders PUBLIC SHADELAB_SHADER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(shadelab_shaders PROPERTIES POSITION_INDEPENDENT_CODE ON)
