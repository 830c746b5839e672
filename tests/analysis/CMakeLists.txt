find_package(nlohmann_json 3 CONFIG REQUIRED)

add_executable(splitbottom_analysis_tests
  axisymmetric_fields_test.cpp
  band_analysis_test.cpp
  base_height_test.cpp
  block_bootstrap_test.cpp
  bond_number_test.cpp
  chunk_io_test.cpp
  coarse_graining_test.cpp
  dump_io_test.cpp
  erf_profile_fit_test.cpp
  filling_height_test.cpp
  floor_squeeze_test.cpp
  force_statistics_test.cpp
  loop_timing_test.cpp
  packing_table_test.cpp
  plane_balance_test.cpp
  profile_io_test.cpp
  ries_fit_test.cpp
  paper_table_test.cpp
  run_info_test.cpp
  snapshot_h5_test.cpp
  speed_accuracy_test.cpp
  stability_map_test.cpp
  steady_state_test.cpp
  stress_field_test.cpp
  sweep_table_test.cpp
  unger_fit_test.cpp
)
target_link_libraries(splitbottom_analysis_tests
  PRIVATE splitbottom_analysis GTest::gtest_main nlohmann_json::nlohmann_json)
# run_info_test checks the cell constants against the deck's parameters.lmp, paper_table_test
# reads studies/paper/table1.csv
target_compile_definitions(splitbottom_analysis_tests PRIVATE
  SPLITBOTTOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(splitbottom_analysis_tests)

# Drives the built binary as a user would; the path comes from the build system, not from PATH.
# The library only reads back what the binary wrote.
add_executable(sbtool_cli_tests sbtool_cli_test.cpp sbtool_convert_test.cpp sbtool_forces_test.cpp
  sbtool_commands_test.cpp)
target_link_libraries(sbtool_cli_tests
  PRIVATE splitbottom_analysis GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(sbtool_cli_tests PRIVATE
  SBTOOL_PATH="$<TARGET_FILE:sbtool>"
  SPLITBOTTOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SBTOOL_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/sbtool_cli_work")
add_dependencies(sbtool_cli_tests sbtool)
gtest_discover_tests(sbtool_cli_tests)

# The library's layers (analysis/layers.txt): no file of a layer includes a header of a higher one;
# and the check itself refuses made-up trees that break the rule.
add_test(NAME analysis_layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers-check.sh
  ${PROJECT_SOURCE_DIR}/analysis)
add_test(NAME analysis_layers_self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers-check.sh
  --self-test ${CMAKE_CURRENT_BINARY_DIR}/layers_check_work)
