# Tests of the luding plugin against the pinned LAMMPS build.
#
# GoogleTest programs drive LAMMPS through its C library interface (liblammps of the pinned
# build) or run the pinned lmp executable on small decks, and load the plugin at run time.

add_library(splitbottom_lammps_library INTERFACE)
target_include_directories(splitbottom_lammps_library INTERFACE ${LAMMPS_ROOT}/include/lammps)
target_link_libraries(splitbottom_lammps_library INTERFACE ${LAMMPS_ROOT}/lib/liblammps.so
  MPI::MPI_CXX)

find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec REQUIRED)

# a test program against a plugin build: its name, source, plugin target and that target's -march
function(splitbottom_plugin_program name source plugin march)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE splitbottom_lammps_library GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SPLITBOTTOM_PLUGIN_PATH="$<TARGET_FILE:${plugin}>"
    SPLITBOTTOM_PLUGIN_DIR="$<TARGET_FILE_DIR:${plugin}>"
    SPLITBOTTOM_LMP="${LAMMPS_EXECUTABLE}"
    SPLITBOTTOM_MPIEXEC="${MPIEXEC_PROGRAM}"
    SPLITBOTTOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPLITBOTTOM_BUILD_DIR="${PROJECT_BINARY_DIR}"
    SPLITBOTTOM_PLUGIN_MARCH="${march}")
  if(LAMMPS_UPSTREAM_ROOT)
    target_compile_definitions(${name} PRIVATE
      SPLITBOTTOM_UPSTREAM_LMP="${LAMMPS_UPSTREAM_ROOT}/bin/lmp")
  endif()
  add_dependencies(${name} ${plugin})
endfunction()

function(splitbottom_plugin_test name)
  splitbottom_plugin_program(${name} ${name}.cpp ludingplugin "${LUDING_PLUGIN_MARCH}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugin)
endfunction()

splitbottom_plugin_test(test_luding_law)
splitbottom_plugin_test(test_friction_limit)

splitbottom_plugin_test(test_plugin_loading)
splitbottom_plugin_test(test_coefficients)
splitbottom_plugin_test(test_restart_mpi)
splitbottom_plugin_test(test_cohesion)
splitbottom_plugin_test(test_floor_backstop)

# the kernel of a plugin built for this CPU (fused multiply-adds) against pair granular's generic
# path, to rounding (lammps-plugin/CMakeLists.txt builds it when the main build is generic)
if(TARGET ludingplugin_native)
  splitbottom_plugin_program(test_restart_mpi_native test_restart_mpi.cpp ludingplugin_native native)
  add_test(NAME native_kernel_matches_generic_path
    COMMAND test_restart_mpi_native --gtest_filter=History.*FastKernelMatchesTheGenericPath)
  set_tests_properties(native_kernel_matches_generic_path PROPERTIES LABELS plugin)
endif()

# run-scene refuses a --var that is no knob of the decks and kc given twice, before anything runs
# or is written (seconds: only its cheap modes, which run lmp on parameters.lmp at most)
add_test(NAME run_scene_refusals
  COMMAND ${CMAKE_COMMAND} -E env SPLITBOTTOM_BUILD_DIR=${PROJECT_BINARY_DIR}
    LMP=${LAMMPS_EXECUTABLE} LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
    ${PROJECT_SOURCE_DIR}/tests/inputs/run-scene-refusals.sh ${PROJECT_SOURCE_DIR}/inputs/run-scene
    ${CMAKE_CURRENT_BINARY_DIR}/run-scene-refusals)
set_tests_properties(run_scene_refusals PROPERTIES LABELS plugin TIMEOUT 120)

# fix sector/periodic, the angular periodic faces: a pair across a face against the same pair away
# from them, a contact turned through a face, a gas's Lz and energy, a restart, 1 and 2 ranks,
# bad input (seconds)
add_test(NAME sector_periodic
  COMMAND ${CMAKE_COMMAND} -E env SPLITBOTTOM_BUILD_DIR=${PROJECT_BINARY_DIR}
    LMP=${LAMMPS_EXECUTABLE} LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
    ${CMAKE_CURRENT_SOURCE_DIR}/sector/sector-checks.sh ${CMAKE_CURRENT_BINARY_DIR}/sector-checks)
set_tests_properties(sector_periodic PROPERTIES LABELS plugin TIMEOUT 300)

# the decks' sector cell (--var sectors=4) at half scale: refusals, the fill and shear, the
# analysis reading it (about a minute on one rank)
if(SPLITBOTTOM_BUILD_ANALYSIS)
  add_test(NAME sector_scene
    COMMAND ${CMAKE_COMMAND} -E env SPLITBOTTOM_BUILD_DIR=${PROJECT_BINARY_DIR}
      LMP=${LAMMPS_EXECUTABLE} SBTOOL=$<TARGET_FILE:sbtool> LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
      ${PROJECT_SOURCE_DIR}/tests/inputs/sector-scene.sh ${PROJECT_SOURCE_DIR}/inputs/run-scene
      ${CMAKE_CURRENT_BINARY_DIR}/sector-scene)
  set_tests_properties(sector_scene PROPERTIES LABELS plugin TIMEOUT 600)
endif()

# the tiny split-bottom scene end to end: one run (a ctest fixture, about a minute on 2 ranks),
# then checks of its output with the analysis library
if(SPLITBOTTOM_BUILD_ANALYSIS)
  set(TINY_SCENE_DIR ${CMAKE_CURRENT_BINARY_DIR}/tiny-scene)
  add_test(NAME tiny_scene_run
    COMMAND ${CMAKE_COMMAND} -E env SPLITBOTTOM_BUILD_DIR=${PROJECT_BINARY_DIR}
      LMP=${LAMMPS_EXECUTABLE} LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
      ${CMAKE_CURRENT_SOURCE_DIR}/run-tiny-scene.sh ${PROJECT_SOURCE_DIR}/inputs/run-scene
      ${TINY_SCENE_DIR})
  set_tests_properties(tiny_scene_run PROPERTIES FIXTURES_SETUP tiny_scene LABELS plugin
    TIMEOUT 900)
  # an interrupted shear continues from its restart file (two segments against one go), and a
  # finished one is extended (against one go to the longer angle)
  add_test(NAME tiny_scene_resume
    COMMAND ${CMAKE_COMMAND} -E env SPLITBOTTOM_BUILD_DIR=${PROJECT_BINARY_DIR}
      LMP=${LAMMPS_EXECUTABLE} SBTOOL=$<TARGET_FILE:sbtool> LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
      ${PROJECT_SOURCE_DIR}/tests/inputs/resume-tiny-scene.sh ${PROJECT_SOURCE_DIR}/inputs/run-scene
      ${TINY_SCENE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tiny-resume)
  set_tests_properties(tiny_scene_resume PROPERTIES FIXTURES_REQUIRED tiny_scene LABELS plugin
    TIMEOUT 600)
  add_executable(test_tiny_scene test_tiny_scene.cpp)
  target_link_libraries(test_tiny_scene PRIVATE splitbottom_lammps_library splitbottom_analysis
    GTest::gtest_main)
  target_compile_definitions(test_tiny_scene PRIVATE
    SPLITBOTTOM_PLUGIN_DIR="$<TARGET_FILE_DIR:ludingplugin>"
    SPLITBOTTOM_LMP="${LAMMPS_EXECUTABLE}"
    SPLITBOTTOM_MPIEXEC="${MPIEXEC_PROGRAM}"
    SPLITBOTTOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPLITBOTTOM_TINY_SCENE_DIR="${TINY_SCENE_DIR}")
  gtest_discover_tests(test_tiny_scene DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS plugin FIXTURES_REQUIRED tiny_scene)
endif()
