# Installation: `cmake --install BUILD --prefix P` lays out
#   P/bin/                              shadelab, shadelab-render, shadelab-bench (those that are built)
#   P/share/shadelab/examples/          the example presets with their models and textures
#   P/share/shadelab/shaders/           the GLSL sources, the default folder for live shader editing
#   P/share/doc/shadelab/               README.md and docs/ (with docs/screenshots), links intact
#   P/share/man/man1/                   one man page per binary, generated from its --help
#   P/share/applications/shadelab.desktop, P/share/icons/hicolor/scalable/apps/shadelab.svg
# The binaries find P/share/shadelab from their own location (app/common/data_dir.h), so the tree
# can be copied to any other prefix. Nothing of the tests is installed.

set(_shadelab_programs shadelab-render)
if(SHADELAB_BUILD_APP)
    list(APPEND _shadelab_programs shadelab)
endif()
if(SHADELAB_BUILD_BENCH)
    list(APPEND _shadelab_programs shadelab-bench)
endif()
install(TARGETS ${_shadelab_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadelab/examples
        FILES_MATCHING PATTERN "*.json" PATTERN "*.obj" PATTERN "*.mtl" PATTERN "*.png")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadelab/shaders
        FILES_MATCHING PATTERN "*.glsl" PATTERN "*.vert" PATTERN "*.frag" PATTERN "include" EXCLUDE)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

install(FILES shadelab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES shadelab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# --- man pages ---
# Generated at build time by running each binary's --help through help2man (Debian: help2man). Not in
# sanitizer or cross builds, which are never packaged and whose binaries may not run here.
set(_man_default ON)
if(CMAKE_CROSSCOMPILING OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set(_man_default OFF)
endif()
option(SHADELAB_MAN_PAGES "Generate and install man pages from each binary's --help (needs help2man)" ${_man_default})
if(SHADELAB_MAN_PAGES)
    find_program(HELP2MAN_EXECUTABLE help2man)
    if(NOT HELP2MAN_EXECUTABLE)
        message(WARNING "help2man not found (Debian: apt-get install help2man): no man pages are built or installed")
    endif()
endif()
if(SHADELAB_MAN_PAGES AND HELP2MAN_EXECUTABLE)
    set(_description_shadelab "explore Phong and Blinn-Phong lighting with flat, Gouraud and Phong shading")
    set(_description_shadelab-render "render a shadelab preset headlessly to a PNG")
    set(_description_shadelab-bench "measure shadelab's run time against its error, headlessly")
    set(_man_pages)
    foreach(program IN LISTS _shadelab_programs)
        set(_page ${CMAKE_CURRENT_BINARY_DIR}/${program}.1.gz)
        add_custom_command(
            OUTPUT ${_page}
            COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN_EXECUTABLE} -DPROGRAM=$<TARGET_FILE:${program}>
                    -DVERSION=${PROJECT_VERSION} "-DDESCRIPTION=${_description_${program}}" -DOUTPUT=${_page}
                    -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
            DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
            COMMENT "Generating the man page of ${program}"
            VERBATIM)
        list(APPEND _man_pages ${_page})
    endforeach()
    add_custom_target(shadelab_man_pages ALL DEPENDS ${_man_pages})
    install(FILES ${_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
