# The LAMMPS headers Debian's liblammps-dev does not ship: pointers.h and
# utils.h include fmt/format.h (the library exports the bundled fmt 7), and
# the contact history lives in fix_neigh_history.h. tools/install-deps.sh
# takes both from the Debian source package of the installed version and puts
# them in /usr/local/share/friction-lammps-headers (or $FRICTION_LAMMPS_HEADERS).
# This finds that directory and checks that it belongs to the installed LAMMPS.
#
# In:  LAMMPS_VERSION (from find_package(LAMMPS), e.g. 20210929)
# Out: LAMMPS_EXTRA_INCLUDE_DIR, LAMMPS_EXTRA_HEADERS_OK (TRUE when usable),
#      LAMMPS_EXTRA_HEADERS_WHY (why not, for the message), LAMMPS_VERSION_STRING
#      ("29 Sep 2021"), LAMMPS_PLUGIN_HEADER_DIR (plugin/lammpsplugin.h's, if there)
set(LAMMPS_EXTRA_HEADERS_OK FALSE)
# NO_DEFAULT_PATH: never Debian's libfmt-dev in /usr/include (another fmt major version)
find_path(LAMMPS_EXTRA_INCLUDE_DIR NAMES fix_neigh_history.h
          PATHS ENV FRICTION_LAMMPS_HEADERS /usr/local/share/friction-lammps-headers NO_DEFAULT_PATH
          DOC "directory with fmt/*.h and fix_neigh_history.h of the installed LAMMPS (tools/install-deps.sh)")
if(NOT LAMMPS_EXTRA_INCLUDE_DIR OR NOT EXISTS "${LAMMPS_EXTRA_INCLUDE_DIR}/fmt/format.h")
  set(LAMMPS_EXTRA_HEADERS_WHY "the headers liblammps-dev lacks (fmt/*.h, fix_neigh_history.h) are not installed: run tools/install-deps.sh")
  return()
endif()
# the granular styles' headers (settings read by compute dissipation), added later: an older copy lacks them
foreach(_h pair_gran_hooke_history.h pair_granular.h fix_wall_gran.h pair_hybrid.h)
  if(NOT EXISTS "${LAMMPS_EXTRA_INCLUDE_DIR}/${_h}")
    set(LAMMPS_EXTRA_HEADERS_WHY "${LAMMPS_EXTRA_INCLUDE_DIR} has no ${_h} (an older copy): run tools/install-deps.sh")
    return()
  endif()
endforeach()
# version of the headers' source (src/version.h: LAMMPS_VERSION "29 Sep 2021") against the library's
file(STRINGS "${LAMMPS_EXTRA_INCLUDE_DIR}/check/version.h" _line REGEX "define LAMMPS_VERSION")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _m "${_line}")
set(LAMMPS_VERSION_STRING "${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3}")  # LAMMPS_VERSION, e.g. "29 Sep 2021"
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months "${CMAKE_MATCH_2}" _mi)
math(EXPR _mi "${_mi} + 1")
if(_mi LESS 10)
  set(_mi "0${_mi}")
endif()
set(_day "${CMAKE_MATCH_1}")
if(_day LESS 10)
  set(_day "0${_day}")
endif()
set(_headers_version "${CMAKE_MATCH_3}${_mi}${_day}")
if(NOT _headers_version STREQUAL "${LAMMPS_VERSION}")
  set(LAMMPS_EXTRA_HEADERS_WHY "the headers in ${LAMMPS_EXTRA_INCLUDE_DIR} are of LAMMPS ${_headers_version}, the installed library is ${LAMMPS_VERSION}: run tools/install-deps.sh")
  return()
endif()
# and the Debian source version, where dpkg can tell
find_program(DPKG_QUERY dpkg-query)
if(DPKG_QUERY)
  execute_process(COMMAND ${DPKG_QUERY} -W "-f=\${source:Version}" liblammps0
                  OUTPUT_VARIABLE _installed RESULT_VARIABLE _rc ERROR_QUIET)
  file(READ "${LAMMPS_EXTRA_INCLUDE_DIR}/VERSION" _fetched)
  string(STRIP "${_fetched}" _fetched)
  if(_rc EQUAL 0 AND NOT _installed STREQUAL _fetched)
    set(LAMMPS_EXTRA_HEADERS_WHY "the headers in ${LAMMPS_EXTRA_INCLUDE_DIR} come from the source of lammps ${_fetched}, the installed liblammps0 is ${_installed}: run tools/install-deps.sh")
    return()
  endif()
endif()
set(LAMMPS_PLUGIN_HEADER_DIR "")
if(EXISTS "${LAMMPS_EXTRA_INCLUDE_DIR}/plugin/lammpsplugin.h")
  set(LAMMPS_PLUGIN_HEADER_DIR "${LAMMPS_EXTRA_INCLUDE_DIR}/plugin")
endif()
set(LAMMPS_EXTRA_HEADERS_OK TRUE)
