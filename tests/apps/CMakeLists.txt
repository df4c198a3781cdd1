# The tsswarm tool: experiment files, overrides and outputs.
tsswarm_add_test(NAME test_app_config LABEL unit PCH_JSON
  SOURCES test_experiment_file.cpp test_experiment_errors.cpp test_overrides.cpp test_config_dump.cpp
          test_progress.cpp
  LIBS tsswarm_app)
target_compile_definitions(test_app_config PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

tsswarm_add_test(NAME test_app_run LABEL component PCH_JSON
  SOURCES test_run.cpp test_cli.cpp
  LIBS tsswarm_app opencv_imgcodecs)
target_compile_definitions(test_app_run PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                TSSWARM_EXE="$<TARGET_FILE:tsswarm>")
add_dependencies(test_app_run tsswarm)

# Batches, grids and movies (docs/batches.md): records, CSV/JSONL files and
# summaries on hand-made data; the Table 3.4 grid files.
tsswarm_add_test(NAME test_app_batch LABEL unit PCH_JSON
  SOURCES test_batch_records.cpp test_batch_summary.cpp test_grid_file.cpp
  LIBS tsswarm_app)
target_compile_definitions(test_app_batch PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# ... and on real (tiny) random-walk runs, through the library and the tool.
tsswarm_add_test(NAME test_app_batch_run LABEL component PCH_JSON
  SOURCES test_batch.cpp test_grid.cpp test_movie.cpp test_batch_cli.cpp
  LIBS tsswarm_app opencv_imgcodecs opencv_videoio)
target_compile_definitions(test_app_batch_run PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      TSSWARM_EXE="$<TARGET_FILE:tsswarm>")
add_dependencies(test_app_batch_run tsswarm)

# The TAM experiment in the tool: the [experiment] keys and controller.type =
# "mark1" (unit); the simulator binding and mark1 runs (component).
tsswarm_add_test(NAME test_app_tam_config LABEL unit PCH_JSON
  SOURCES test_experiment_keys.cpp
  LIBS tsswarm_app)
target_compile_definitions(test_app_tam_config PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

tsswarm_add_test(NAME test_app_tams LABEL component PCH_JSON
  SOURCES test_sim_tam_binding.cpp test_run_mark1.cpp
  LIBS tsswarm_app)
target_compile_definitions(test_app_tams PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole Mark I runs with the chain monitor (docs/controller-mark1.md).
tsswarm_add_test(NAME test_app_scenario LABEL scenario PCH_JSON
  SOURCES test_mark1_scenario.cpp test_mark2_scenario.cpp
  LIBS tsswarm_app)
target_compile_definitions(test_app_scenario PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
