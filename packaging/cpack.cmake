# The Debian package: `cpack -G DEB` in the build folder, or `cpack --preset default` from the source
# tree, writes packages/shadelab_<VERSION>_<arch>.deb there. It holds what `cmake --install` installs,
# under /usr, stripped; dpkg-shlibdeps (Debian: dpkg-dev) computes Depends from the binaries.
set(SHADELAB_PACKAGE_MAINTAINER "shadelab maintainers <shadelab@localhost>"
    CACHE STRING "The Maintainer field of the Debian package: Name <email>")

set(CPACK_PACKAGE_NAME shadelab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${SHADELAB_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "lighting explorer for the Phong and Blinn-Phong reflection models")
set(CPACK_PACKAGE_DESCRIPTION
    "shadelab is a teaching tool for the Phong and Blinn-Phong reflection models and flat, Gouraud and
Phong shading. The explorer (shadelab) draws a scene with sliders for every material and light
parameter, and instruments such as a vector probe, A/B comparison with a difference map, term views,
lobe plots, a lecture mode and challenges. shadelab-render renders a preset headlessly (OSMesa) to a
PNG; shadelab-bench measures run time against accuracy. Example presets are included.")
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${SHADELAB_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The libraries only dispatch GL (glvnd); Mesa's drivers draw the explorer's window.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, libglx-mesa0")

include(CPack)
