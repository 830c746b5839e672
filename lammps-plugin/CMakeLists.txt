# The luding plugin: a shared object that a stock lmp of the pinned build loads with
# `plugin load` or from LAMMPS_PLUGIN_PATH (which needs a file name ending in plugin.so).
# Symbols of LAMMPS resolve from the running lmp, so no link to liblammps is needed.

add_library(ludingplugin MODULE
  luding_plugin.cpp
  gran_sub_mod_normal_luding.cpp
  granular_model_plugin.cpp
  pair_granular_plugin.cpp
  fix_wall_gran_plugin.cpp
  luding_collision_time.cpp)
target_link_libraries(ludingplugin PRIVATE splitbottom::lammps_headers)
set_target_properties(ludingplugin PROPERTIES PREFIX "" SUFFIX ".so"
  CXX_VISIBILITY_PRESET default
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
# The plugin alone built for one CPU (-march=native, x86-64-v3, ...): the compiler then fuses
# multiply-adds in the kernel, about a tenth less pair time on this project's bench packing
# (bench/contact-models.sh --ab). Its forces then differ from pair granular's generic path (in
# liblammps, built without) in the last bits, so the identity tests compare them to rounding, not
# bit for bit. Empty (the default): the compiler's generic target, the same bits as LAMMPS.
set(LUDING_PLUGIN_MARCH "" CACHE STRING "-march for the luding plugin (empty: generic)")
if(LUDING_PLUGIN_MARCH)
  target_compile_options(ludingplugin PRIVATE -march=${LUDING_PLUGIN_MARCH})
endif()
install(TARGETS ludingplugin LIBRARY DESTINATION lib/lammps/plugins)

# The files that could be dropped into LAMMPS's src/GRANULAR unchanged.
set(LUDING_UPSTREAM_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/gran_sub_mod_normal_luding.h
  ${CMAKE_CURRENT_SOURCE_DIR}/gran_sub_mod_normal_luding.cpp
  CACHE INTERNAL "")
