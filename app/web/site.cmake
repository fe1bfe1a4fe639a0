# The web site (cmake --preset web, docs/web.md): the explorer linked for WebGL2, with its page and
# the files it preloads into the virtual file system, all in build/web/site/:
#   index.html      app/web/shell.html: the canvas, the Open button, the URL parameters
#   touch.js        app/web/touch.js: fingers on the canvas as the explorer's mouse input
#   start_page.js, start_page.css, start.json, thumbnails/   the start page (below)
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
    -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,FS,ENV,callMain
    -sEXPORTED_FUNCTIONS=_main,_shadelab_file_chosen,_shadelab_link_opened,_shadelab_page_parameters
    -sFORCE_FILESYSTEM=1
    "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/examples@/usr/share/shadelab/examples"
    "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/shaders@/usr/share/shadelab/shaders"
    "SHELL:--preload-file ${SHADELAB_WEB_FONT}@${SHADELAB_WEB_FONT}")
# The page itself: copied next to the script (Emscripten's HTML output would go through Debian's
# htmlmin patch, which crashes).
add_custom_command(TARGET shadelab POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/app/web/shell.html ${SHADELAB_SITE_DIR}/index.html
    VERBATIM)
set_property(TARGET shadelab APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/app/web/shell.html)

# The start page (app/web/start_page.js, .css; docs/web.md): the lecture's steps, the challenges and the
# examples, each with a thumbnail rendered at build time by the desktop shadelab-render (the web build
# is cross-compiled, so it is a host tool: SHADELAB_HOST_RENDER). app/web/start_list.py is the list's
# one home: it names the thumbnails and writes site/start.json.
set(SHADELAB_HOST_RENDER "" CACHE FILEPATH "The desktop shadelab-render, which renders the start page's thumbnails")
if(NOT SHADELAB_HOST_RENDER OR NOT EXISTS "${SHADELAB_HOST_RENDER}")
    message(FATAL_ERROR "SHADELAB_HOST_RENDER (\"${SHADELAB_HOST_RENDER}\") is not a desktop shadelab-render: the "
            "web site's thumbnails are rendered with one. Build it first (cmake --preset default && cmake --build "
            "--preset default --target shadelab-render, as .ci/web.sh does), or pass -DSHADELAB_HOST_RENDER=PATH.")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_start_list ${PROJECT_SOURCE_DIR}/app/web/start_list.py)
set(_examples ${PROJECT_SOURCE_DIR}/examples)
# Configure again when the lists or the set of examples change (the thumbnails' list comes from them).
file(GLOB _example_presets CONFIGURE_DEPENDS ${_examples}/*.json ${_examples}/lecture/*.json ${_examples}/challenges/*.json)
file(GLOB _example_files CONFIGURE_DEPENDS ${_examples}/models/* ${_examples}/textures/*)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_start_list})
execute_process(COMMAND ${Python3_EXECUTABLE} ${_start_list} ${_examples} --thumbnails
                OUTPUT_VARIABLE _thumbnails ERROR_VARIABLE _start_list_error RESULT_VARIABLE _start_list_status)
if(NOT _start_list_status EQUAL 0)
    message(FATAL_ERROR "app/web/start_list.py: ${_start_list_error}")
endif()
string(REPLACE "\n" ";" _thumbnails "${_thumbnails}")
set(_site_start_files)
foreach(_line IN LISTS _thumbnails)
    if(_line STREQUAL "")
        continue()
    endif()
    string(REGEX REPLACE " .*" "" _preset "${_line}")
    string(REGEX REPLACE ".* " "" _thumbnail "${_line}")
    set(_out ${SHADELAB_SITE_DIR}/${_thumbnail})
    get_filename_component(_out_dir ${_out} DIRECTORY)
    add_custom_command(OUTPUT ${_out}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${_out_dir}
        COMMAND ${SHADELAB_HOST_RENDER} --size 160x120 ${_examples}/${_preset} -o ${_out} > /dev/null
        DEPENDS ${_examples}/${_preset} ${_example_files} ${SHADELAB_HOST_RENDER}
        COMMENT "Thumbnail ${_thumbnail}"
        VERBATIM)
    list(APPEND _site_start_files ${_out})
endforeach()
add_custom_command(OUTPUT ${SHADELAB_SITE_DIR}/start.json
    COMMAND ${Python3_EXECUTABLE} ${_start_list} ${_examples} --json ${SHADELAB_SITE_DIR}/start.json
    DEPENDS ${_start_list} ${_example_presets}
    COMMENT "The start page's list, site/start.json"
    VERBATIM)
list(APPEND _site_start_files ${SHADELAB_SITE_DIR}/start.json)
# The page's scripts beside index.html: touch input, and the start page's.
foreach(_file touch.js start_page.js start_page.css)
    add_custom_command(OUTPUT ${SHADELAB_SITE_DIR}/${_file}
        COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/app/web/${_file} ${SHADELAB_SITE_DIR}/${_file}
        DEPENDS ${PROJECT_SOURCE_DIR}/app/web/${_file}
        VERBATIM)
    list(APPEND _site_start_files ${SHADELAB_SITE_DIR}/${_file})
endforeach()
add_custom_target(shadelab_start_page ALL DEPENDS ${_site_start_files})
