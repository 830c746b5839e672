find_package(nlohmann_json 3 CONFIG REQUIRED)

add_executable(splitbottom_analysis_tests
  axisymmetric_fields_test.cpp
  band_analysis_test.cpp
  chunk_io_test.cpp
  erf_profile_fit_test.cpp
  filling_height_test.cpp
  profile_io_test.cpp
  ries_fit_test.cpp
  unger_fit_test.cpp
)
target_link_libraries(splitbottom_analysis_tests
  PRIVATE splitbottom_analysis GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(splitbottom_analysis_tests)

# Drives the built binary as a user would; the path comes from the build system, not from PATH.
add_executable(sbtool_cli_tests sbtool_cli_test.cpp)
target_link_libraries(sbtool_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(sbtool_cli_tests PRIVATE
  SBTOOL_PATH="$<TARGET_FILE:sbtool>"
  SBTOOL_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/sbtool_cli_work")
add_dependencies(sbtool_cli_tests sbtool)
gtest_discover_tests(sbtool_cli_tests)
