# Post-run analysis: time-averaged fields and the filling height from fix ave/chunk output, erf
# fits of the angular-velocity profile per height, Unger's law for the band centre Rc(z) and Ries'
# law for the band width W(z), the run's snapshots (LAMMPS text dumps and their HDF5 form), plus
# the `sbtool` command-line front end.

find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

# One static library per layer, splitbottom_<layer>, in the order of layers.txt (lowest first):
# its sources are src/<layer>/*.cpp, its public headers include/splitbottom/<layer>/, and it links
# the layer before it, so that each sees its own and the lower layers only. Headers private to the
# library live beside the sources (src/<layer>/*.hpp) and are included as "<layer>/name.hpp".
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt SPLITBOTTOM_ANALYSIS_LAYERS REGEX "^[a-z_]+$")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt)
file(GLOB _folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/src
  CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
foreach(folder IN LISTS _folders)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}
     AND NOT folder IN_LIST SPLITBOTTOM_ANALYSIS_LAYERS)
    message(FATAL_ERROR "analysis/src/${folder}: not a layer of analysis/layers.txt")
  endif()
endforeach()
set(_below "")
foreach(layer IN LISTS SPLITBOTTOM_ANALYSIS_LAYERS)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  add_library(splitbottom_${layer} STATIC ${_sources})
  add_library(splitbottom::${layer} ALIAS splitbottom_${layer})
  target_include_directories(splitbottom_${layer}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(splitbottom_${layer} PUBLIC cxx_std_17)
  target_link_libraries(splitbottom_${layer} PUBLIC ${_below})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(splitbottom_${layer} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  endif()
  set(_below splitbottom_${layer})
endforeach()

# Third-party libraries per layer. GSL, HDF5, fmt and JSON stay out of the public headers, so
# consumers only need them at link time.
# core: least squares and the t quantile (GSL); the contact law through the plugin's stateless
# kernel header (no LAMMPS includes)
target_link_libraries(splitbottom_core PRIVATE GSL::gsl fmt::fmt)
target_include_directories(splitbottom_core PRIVATE ${PROJECT_SOURCE_DIR}/lammps-plugin)
# io: the snapshots' HDF5 file
target_link_libraries(splitbottom_io PRIVATE fmt::fmt)
if(TARGET HDF5::HDF5)
  target_link_libraries(splitbottom_io PRIVATE HDF5::HDF5)
else()
  target_include_directories(splitbottom_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(splitbottom_io PRIVATE ${HDF5_DEFINITIONS})
  target_link_libraries(splitbottom_io PRIVATE ${HDF5_C_LIBRARIES})
endif()
target_link_libraries(splitbottom_fields PRIVATE fmt::fmt)
target_link_libraries(splitbottom_band PRIVATE GSL::gsl fmt::fmt)
# contacts, reports, study: JSON written and read back (io/json_input.hpp)
foreach(layer contacts reports study)
  target_link_libraries(splitbottom_${layer} PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
endforeach()

# The whole library, as sbtool and the tests link it: every layer.
set(_layers ${SPLITBOTTOM_ANALYSIS_LAYERS})
list(REVERSE _layers)
list(TRANSFORM _layers PREPEND splitbottom_)
add_library(splitbottom_analysis INTERFACE)
add_library(splitbottom::analysis ALIAS splitbottom_analysis)
target_link_libraries(splitbottom_analysis INTERFACE ${_layers})

# Each tool/*_command.cpp registers its subcommand with a static object (tool/command_registry.hpp),
# so a new command is one new file. They are compiled into the executable itself: from a static
# library the linker would leave out the object files nothing refers to, registrars and all.
file(GLOB SBTOOL_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tool/*_command.cpp)
add_executable(sbtool
  tool/main.cpp
  tool/command_registry.cpp
  tool/gnuplot.cpp
  tool/window_series.cpp
  ${SBTOOL_COMMAND_SOURCES}
)
target_link_libraries(sbtool PRIVATE splitbottom_analysis CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# `sbtool --version`
target_compile_definitions(sbtool PRIVATE SBTOOL_VERSION="${PROJECT_VERSION}")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sbtool PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()
install(TARGETS sbtool RUNTIME DESTINATION bin)
