cmake_minimum_required(VERSION 3.16)
project(splitbottom VERSION 0.1.0 LANGUAGES C CXX)

# Luding's adhesive elasto-plastic contact for LAMMPS pair_style granular, the split-bottom ring cell
# decks, and the post-run analysis. See README.md.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(SPLITBOTTOM_BUILD_PLUGIN "Build the LAMMPS plugin (needs the pinned LAMMPS build)" ON)
option(SPLITBOTTOM_BUILD_ANALYSIS "Build the analysis library and tool" ON)
option(SPLITBOTTOM_BUILD_TESTS "Build the tests" ON)

enable_testing()

if(SPLITBOTTOM_BUILD_PLUGIN)
  include(PinnedLammps)
  add_subdirectory(lammps-plugin)
endif()
if(SPLITBOTTOM_BUILD_ANALYSIS)
  add_subdirectory(analysis)
endif()
if(SPLITBOTTOM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

find_program(CLANG_FORMAT_PROGRAM clang-format)
if(CLANG_FORMAT_PROGRAM)
  add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check-format.sh)
endif()
