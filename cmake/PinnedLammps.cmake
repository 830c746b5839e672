# The pinned LAMMPS build (4Feb2025) that the plugin compiles against and the tests run.
#
#   LAMMPS_ROOT    install prefix of a LAMMPS 4Feb2025 build made by tools/build-lammps.sh
#                  (bin/lmp, lib/liblammps.so, share/lammps-src/src/*.h). If unset, the script is run
#                  at configure time: it reuses its cache, or downloads, verifies and builds LAMMPS.
#   LAMMPS_SOURCE  an existing LAMMPS 4Feb2025 source tree or tarball for that script to build from.
#
# Defines the interface target splitbottom::lammps_headers and LAMMPS_EXECUTABLE.

set(LAMMPS_ROOT "" CACHE PATH "Install prefix of the pinned LAMMPS build (empty: build or reuse cache)")
set(LAMMPS_SOURCE "" CACHE PATH "LAMMPS 4Feb2025 source tree or tarball to build from (empty: download)")

if(NOT LAMMPS_ROOT)
  set(_env)
  if(LAMMPS_SOURCE)
    set(_env ${CMAKE_COMMAND} -E env LAMMPS_SOURCE=${LAMMPS_SOURCE})
  endif()
  message(STATUS "Locating the pinned LAMMPS build (builds it once, about 5 minutes on 2 cores)")
  execute_process(COMMAND ${_env} ${CMAKE_CURRENT_LIST_DIR}/../tools/build-lammps.sh
                  OUTPUT_VARIABLE _out RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "tools/build-lammps.sh failed (${_rc})")
  endif()
  string(REGEX REPLACE ".*\n" "" _prefix "${_out}")
  set(LAMMPS_ROOT "${_prefix}" CACHE PATH "Install prefix of the pinned LAMMPS build" FORCE)
endif()

set(LAMMPS_HEADER_DIR "${LAMMPS_ROOT}/share/lammps-src/src")
set(LAMMPS_EXECUTABLE "${LAMMPS_ROOT}/bin/lmp")
if(NOT EXISTS "${LAMMPS_HEADER_DIR}/version.h" OR NOT EXISTS "${LAMMPS_EXECUTABLE}")
  message(FATAL_ERROR "LAMMPS_ROOT=${LAMMPS_ROOT} is not a build made by tools/build-lammps.sh")
endif()
file(STRINGS "${LAMMPS_HEADER_DIR}/version.h" _version REGEX "LAMMPS_VERSION")
if(NOT _version MATCHES "4 Feb 2025")
  message(FATAL_ERROR "LAMMPS at ${LAMMPS_ROOT} is not 4Feb2025: ${_version}")
endif()
message(STATUS "Pinned LAMMPS: ${LAMMPS_ROOT}")

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(splitbottom_lammps_headers INTERFACE)
add_library(splitbottom::lammps_headers ALIAS splitbottom_lammps_headers)
target_include_directories(splitbottom_lammps_headers SYSTEM
  INTERFACE ${LAMMPS_HEADER_DIR} ${LAMMPS_HEADER_DIR}/GRANULAR ${LAMMPS_HEADER_DIR}/PLUGIN)
# the class layouts must match the lmp that loads the plugin: same integer sizes as that build
target_compile_definitions(splitbottom_lammps_headers INTERFACE LAMMPS_SMALLBIG
  OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_link_libraries(splitbottom_lammps_headers INTERFACE MPI::MPI_CXX)

# Optional: a second LAMMPS build with the plugin's sub model dropped into src/GRANULAR, which
# proves that the same files compile into LAMMPS itself (the path upstream). Cached by content.
option(SPLITBOTTOM_UPSTREAM_CHECK "Build LAMMPS with the luding sub model built in, and test it" OFF)
if(SPLITBOTTOM_UPSTREAM_CHECK)
  set(_files ${CMAKE_CURRENT_LIST_DIR}/../lammps-plugin/gran_sub_mod_normal_luding.h
             ${CMAKE_CURRENT_LIST_DIR}/../lammps-plugin/gran_sub_mod_normal_luding_kernel.h
             ${CMAKE_CURRENT_LIST_DIR}/../lammps-plugin/gran_sub_mod_normal_luding.cpp)
  string(REPLACE ";" " " _files "${_files}")
  set(_env LAMMPS_EXTRA_SRC=${_files})
  if(LAMMPS_SOURCE)
    list(APPEND _env LAMMPS_SOURCE=${LAMMPS_SOURCE})
  endif()
  message(STATUS "Locating LAMMPS with luding built in (builds it once per version of the files)")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${_env} ${CMAKE_CURRENT_LIST_DIR}/../tools/build-lammps.sh
                  OUTPUT_VARIABLE _out RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "tools/build-lammps.sh (upstream check) failed (${_rc})")
  endif()
  string(REGEX REPLACE ".*\n" "" LAMMPS_UPSTREAM_ROOT "${_out}")
  message(STATUS "LAMMPS with luding built in: ${LAMMPS_UPSTREAM_ROOT}")
  # re-run the check when the dropped-in files change
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_LIST_DIR}/../lammps-plugin/gran_sub_mod_normal_luding.h
    ${CMAKE_CURRENT_LIST_DIR}/../lammps-plugin/gran_sub_mod_normal_luding_kernel.h
    ${CMAKE_CURRENT_LIST_DIR}/../lammps-plugin/gran_sub_mod_normal_luding.cpp)
endif()
