# What every shadelab executable shares on its command line: --version, the exit codes (0 success,
# 1 runtime failure, 2 usage error, whatever CLI11 raises included) and the help epilog stating them.
set(SHADELAB_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(shadelab_version_info
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SHADELAB_VERSION_CPP}
            -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
    BYPRODUCTS ${SHADELAB_VERSION_CPP}
    COMMENT "shadelab version from git describe")
add_library(shadelab_cli STATIC cli.cpp ${SHADELAB_VERSION_CPP})
add_dependencies(shadelab_cli shadelab_version_info)
target_include_directories(shadelab_cli PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(shadelab_cli PUBLIC CLI11::CLI11 PRIVATE shadelab_warnings)
