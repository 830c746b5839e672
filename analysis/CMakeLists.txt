# Post-run analysis: time-averaged fields and the filling height from fix ave/chunk output, erf
# fits of the angular-velocity profile per height, Unger's law for the band centre Rc(z) and Ries'
# law for the band width W(z), the run's snapshots (LAMMPS text dumps and their HDF5 form), plus
# the `sbtool` command-line front end.

find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(splitbottom_analysis STATIC
  src/band_analysis.cpp
  src/base_height.cpp
  src/axisymmetric_fields.cpp
  src/axisymmetric_kernel.cpp
  src/band_report.cpp
  src/block_bootstrap.cpp
  src/bond_number.cpp
  src/chunk_io.cpp
  src/coarse_graining.cpp
  src/contact_law.cpp
  src/contact_region.cpp
  src/contact_sample.cpp
  src/contact_stress.cpp
  src/dump_io.cpp
  src/erf_profile_fit.cpp
  src/fields_report.cpp
  src/filling_height.cpp
  src/floor_squeeze.cpp
  src/height_response.cpp
  src/force_pdf.cpp
  src/force_report.cpp
  src/force_statistics.cpp
  src/fit_result.cpp
  src/least_squares.cpp
  src/loop_timing.cpp
  src/measure_status.cpp
  src/plane_balance.cpp
  src/profile.cpp
  src/profile_io.cpp
  src/ries_fit.cpp
  src/run_info.cpp
  src/run_parameters.cpp
  src/run_snapshots.cpp
  src/snapshot_h5.cpp
  src/packing_table.cpp
  src/paper_table.cpp
  src/stability_map.cpp
  src/speed_accuracy.cpp
  src/steady_state.cpp
  src/stress_field.cpp
  src/strain_rate_directions.cpp
  src/sweep_table.cpp
  src/thermo_log.cpp
  src/synthetic_profile.cpp
  src/unger_fit.cpp
  src/variant_comparison.cpp
)
add_library(splitbottom::analysis ALIAS splitbottom_analysis)
target_include_directories(splitbottom_analysis
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
          # the contact law's stateless kernel header (no LAMMPS includes)
          ${PROJECT_SOURCE_DIR}/lammps-plugin)
target_compile_features(splitbottom_analysis PUBLIC cxx_std_17)
# GSL, HDF5, fmt and JSON stay out of the public headers, so consumers only need them at link time.
target_link_libraries(splitbottom_analysis PRIVATE GSL::gsl fmt::fmt nlohmann_json::nlohmann_json)
if(TARGET HDF5::HDF5)
  target_link_libraries(splitbottom_analysis PRIVATE HDF5::HDF5)
else()
  target_include_directories(splitbottom_analysis SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(splitbottom_analysis PRIVATE ${HDF5_DEFINITIONS})
  target_link_libraries(splitbottom_analysis PRIVATE ${HDF5_C_LIBRARIES})
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(splitbottom_analysis PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()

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
