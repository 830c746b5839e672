# The decks of examples/ run with the pinned lmp and the plugin (through LAMMPS_PLUGIN_PATH, as a
# user runs them) and their output is checked; each takes seconds.

add_test(NAME examples_pull_off
  COMMAND ${CMAKE_COMMAND} -E env LMP=${LAMMPS_EXECUTABLE}
    LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
    ${CMAKE_CURRENT_SOURCE_DIR}/pull-off.sh ${PROJECT_SOURCE_DIR}/examples/pull-off)
set_tests_properties(examples_pull_off PROPERTIES LABELS "plugin;examples" TIMEOUT 120)

add_test(NAME examples_cohesive_column
  COMMAND ${CMAKE_COMMAND} -E env LMP=${LAMMPS_EXECUTABLE}
    LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
    ${CMAKE_CURRENT_SOURCE_DIR}/cohesive-column.sh ${PROJECT_SOURCE_DIR}/examples/cohesive-column)
set_tests_properties(examples_cohesive_column PROPERTIES LABELS "plugin;examples" TIMEOUT 300)
