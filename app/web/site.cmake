# The web site (cmake --preset web, docs/web.md): the explorer linked for WebGL2, with its page and
# the files it preloads into the virtual file system, all in build/web/site/:
#   index.html      app/web/shell.html: the canvas, the Open button, the URL parameters
#   touch.js        app/web/touch.js: fingers on the canvas as the explorer's mouse input
#   shadelab.js     Emscripten's runtime and the page glue
#   shadelab.wasm   the explorer
#   shadelab.data   the preloaded files, at the paths the desktop's installed layout has:
#                   /usr/share/shadelab/examples (every example with its models and textures),
#                   /usr/share/shadelab/shaders (live shaders) and fonts-dejavu-core's DejaVuSans.ttf
#                   at /usr/share/fonts/truetype/dejavu/ (font_lookup.cpp's fixed path).
set(SHADELAB_SITE_DIR ${PROJECT_BINARY_DIR}/site)
set(SHADELAB_WEB_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
if(NOT EXISTS ${SHADELAB_WEB_FONT})
    message(FATAL_ERROR "${SHADELAB_WEB_FONT} not found: install fonts-dejavu-core")
endif()
set_target_properties(shadelab PROPERTIES
    OUTPUT_NAME shadelab
    SUFFIX .js
    RUNTIME_OUTPUT_DIRECTORY ${SHADELAB_SITE_DIR})
# Emscripten's GLFW is 3.2: glfw_compat.h gives the 3.3 calls the explorer makes.
target_compile_options(shadelab PRIVATE -include ${PROJECT_SOURCE_DIR}/app/explorer/glfw_compat.h)
target_compile_options(shadelab_instruments PRIVATE -include ${PROJECT_SOURCE_DIR}/app/explorer/glfw_compat.h)
target_compile_options(shadelab_app_logic PRIVATE -include ${PROJECT_SOURCE_DIR}/app/explorer/glfw_compat.h)
target_link_options(shadelab PRIVATE
    -sALLOW_MEMORY_GROWTH=1
    -sINITIAL_MEMORY=67108864
    -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,FS,ENV
    -sEXPORTED_FUNCTIONS=_main,_shadelab_file_chosen,_shadelab_link_opened
    -sFORCE_FILESYSTEM=1
    "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/examples@/usr/share/shadelab/examples"
    "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/shaders@/usr/share/shadelab/shaders"
    "SHELL:--preload-file ${SHADELAB_WEB_FONT}@${SHADELAB_WEB_FONT}")
# The page itself: copied next to the script (Emscripten's HTML output would go through Debian's
# htmlmin patch, which crashes).
add_custom_command(TARGET shadelab POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/app/web/shell.html ${SHADELAB_SITE_DIR}/index.html
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/app/web/touch.js ${SHADELAB_SITE_DIR}/touch.js
    VERBATIM)
set_property(TARGET shadelab APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/app/web/shell.html
                                                          ${PROJECT_SOURCE_DIR}/app/web/touch.js)
