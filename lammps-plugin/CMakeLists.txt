# The luding plugin: a shared object that a stock lmp of the pinned build loads with
# `plugin load` or from LAMMPS_PLUGIN_PATH (which needs a file name ending in plugin.so).
# Symbols of LAMMPS resolve from the running lmp, so no link to liblammps is needed.

set(LUDING_PLUGIN_SOURCES
  luding_plugin.cpp
  gran_sub_mod_normal_luding.cpp
  granular_model_plugin.cpp
  pair_granular_plugin.cpp
  fix_wall_gran_plugin.cpp
  fix_sector_periodic.cpp
  luding_collision_time.cpp)

# The plugin built for one CPU (-march=native, x86-64-v3, ...): the compiler then fuses
# multiply-adds in the kernel, about 15 % less pair time for the default set on the bench packing
# (bench/results/contact-models-march-np1.txt). Its forces then differ from pair granular's
# generic path (in liblammps, built without) in the last bits, so the identity tests compare them
# to rounding, not bit for bit. Empty (the default): the compiler's generic target, LAMMPS's bits.
set(LUDING_PLUGIN_MARCH "" CACHE STRING "-march for the luding plugin (empty: generic)")

function(luding_plugin target dir march)
  add_library(${target} MODULE ${LUDING_PLUGIN_SOURCES})
  target_link_libraries(${target} PRIVATE splitbottom::lammps_headers)
  # LAMMPS_PLUGIN_PATH loads files ending in plugin.so: each build in a folder of its own
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so" OUTPUT_NAME ludingplugin
    CXX_VISIBILITY_PRESET default
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${dir})
  # sqrt and friends inline, without the branch and call that only set errno: the same results
  target_compile_options(${target} PRIVATE -fno-math-errno)
  if(march)
    target_compile_options(${target} PRIVATE -march=${march})
  endif()
endfunction()

include(CheckCXXCompilerFlag)
if(LUDING_PLUGIN_MARCH)
  # one cached answer per value, so that a changed value is checked again
  string(MAKE_C_IDENTIFIER "LUDING_MARCH_${LUDING_PLUGIN_MARCH}_ACCEPTED" _accepted)
  check_cxx_compiler_flag(-march=${LUDING_PLUGIN_MARCH} ${_accepted})
  if(NOT ${_accepted})
    message(FATAL_ERROR "LUDING_PLUGIN_MARCH = '${LUDING_PLUGIN_MARCH}': the compiler does not "
                        "accept -march=${LUDING_PLUGIN_MARCH}")
  endif()
endif()
luding_plugin(ludingplugin plugins "${LUDING_PLUGIN_MARCH}")
# for the tests: a second build for this machine's CPU, when the main one is generic, so that the
# fused kernel's identity test runs as well
check_cxx_compiler_flag(-march=native LUDING_HAS_MARCH_NATIVE)
if(SPLITBOTTOM_BUILD_TESTS AND NOT LUDING_PLUGIN_MARCH AND LUDING_HAS_MARCH_NATIVE)
  luding_plugin(ludingplugin_native plugins-native native)
endif()
install(TARGETS ludingplugin LIBRARY DESTINATION lib/lammps/plugins)

# The files that could be dropped into LAMMPS's src/GRANULAR unchanged.
set(LUDING_UPSTREAM_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/gran_sub_mod_normal_luding.h
  ${CMAKE_CURRENT_SOURCE_DIR}/gran_sub_mod_normal_luding.cpp
  CACHE INTERNAL "")
