# The studies (studies/): their manifests and the driver that reads them. Nothing is simulated:
# the driver's plan is checked on a fixture manifest, and the committed tables are made again
# from the committed analyses.

# Every committed manifest is valid and names every analysed folder of its results; bad manifests
# are refused naming the bad value; the plan of a fixture manifest runs, links and analyses what
# its rows say.
add_test(NAME studies_manifests
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/manifest-checks.sh ${CMAKE_CURRENT_BINARY_DIR}/manifest_work)

# Every committed study table (compare.md of the variant studies, each sweep's side-by-side.md and
# table.md, Table I over packings per window) is what `studies/run-study STUDY --tabulate-only`
# makes of the committed analyses with this sbtool: a change of the analysis, of the paper's
# claims or of a manifest that would leave one stale fails here.
add_test(NAME studies_tables_regenerate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tables-regenerate.sh ${CMAKE_CURRENT_BINARY_DIR}/tables_work)
set_tests_properties(studies_tables_regenerate PROPERTIES ENVIRONMENT "SBTOOL=$<TARGET_FILE:sbtool>")

# A tiny study end to end (the tiny scene, two reference packings and two variants, about two
# minutes on one core): the driver fills, runs, analyses, links and tabulates, and a second call
# runs and analyses nothing.
if(SPLITBOTTOM_BUILD_PLUGIN AND TARGET ludingplugin)
  add_test(NAME studies_tiny_study
    COMMAND ${CMAKE_COMMAND} -E env SPLITBOTTOM_BUILD_DIR=${PROJECT_BINARY_DIR}
      LMP=${LAMMPS_EXECUTABLE} SBTOOL=$<TARGET_FILE:sbtool>
      LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:ludingplugin>
      ${CMAKE_CURRENT_SOURCE_DIR}/tiny-study.sh ${CMAKE_CURRENT_BINARY_DIR}/tiny_study)
  set_tests_properties(studies_tiny_study PROPERTIES LABELS plugin TIMEOUT 900)
endif()
