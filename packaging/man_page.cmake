# Writes a gzip-compressed man page for one program from its --help (cmake -P).
#   -DHELP2MAN=path -DPROGRAM=/path/to/binary -DVERSION=x.y.z -DDESCRIPTION="one line" -DOUTPUT=X.1.gz
# help2man runs the program by its bare name through PATH, so the page says "shadelab-render", not
# the build folder it was generated in.
cmake_minimum_required(VERSION 3.25)
get_filename_component(_dir "${PROGRAM}" DIRECTORY)
get_filename_component(_name "${PROGRAM}" NAME)
string(REGEX REPLACE "\\.gz$" "" _page "${OUTPUT}")
set(ENV{PATH} "${_dir}:$ENV{PATH}")
execute_process(
    COMMAND "${HELP2MAN}" --no-info --section=1 "--version-string=${VERSION}" "--name=${DESCRIPTION}"
            "--output=${_page}" "${_name}"
    RESULT_VARIABLE _result)
if(NOT _result EQUAL 0)
    message(FATAL_ERROR "help2man failed for ${_name} (${_result})")
endif()
file(READ "${_page}" _text)
string(FIND "${_text}" "${_dir}" _leak)
if(NOT _leak EQUAL -1)
    message(FATAL_ERROR "the man page of ${_name} names the build folder ${_dir}")
endif()
# -n: no name or time stamp in the gzip header, so the page depends on its text only.
execute_process(COMMAND gzip -9 -n -f "${_page}" RESULT_VARIABLE _result)
if(NOT _result EQUAL 0)
    message(FATAL_ERROR "gzip failed for ${_page}")
endif()
