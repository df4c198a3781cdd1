# The TAM coordinator (runtime/coordinator, docs/coordinator.md): unit tests
# of its parts, component tests of the core against a scripted XBee and model
# TAMs (in-memory pipe and pseudo-terminal, fake clock), and the end-to-end
# tests (the real executable on a pty; TAM firmware images in simavr when
# tests/tam/sim provides its harness).
add_library(tsswarm_coordinator_test_support STATIC
  support/fake_rig.cpp
  support/scripted_xbee.cpp
)
target_include_directories(tsswarm_coordinator_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsswarm_coordinator_test_support PUBLIC tsswarm::coordinator GTest::gtest)
tsswarm_warnings(tsswarm_coordinator_test_support)

tsswarm_add_test(NAME coordinator_unit_tests LABEL unit PCH_JSON TIMEOUT 60
  SOURCES test_xbee_client.cpp test_config_notebook.cpp test_pty.cpp
  LIBS tsswarm_coordinator_test_support)
target_compile_definitions(coordinator_unit_tests PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

tsswarm_add_test(NAME coordinator_component_tests LABEL component PCH_JSON TIMEOUT 120
  SOURCES test_coordinator.cpp test_recovery.cpp
  LIBS tsswarm_coordinator_test_support)

# The executable end to end (real time, a few seconds) and the plotting of its
# results by scripts/plot-results.py, under a python3 that has matplotlib
# (Debian's /usr/bin/python3 when the first python3 found lacks it).
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
set(_coord_plot_python ${Python3_EXECUTABLE})
foreach(_candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  if(EXISTS ${_candidate})
    execute_process(COMMAND ${_candidate} -c "import matplotlib"
                    RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_coord_plot_python ${_candidate})
      break()
    endif()
  endif()
endforeach()
tsswarm_add_test(NAME coordinator_executable_tests LABEL component PCH_JSON TIMEOUT 120
  SOURCES test_executable.cpp
  LIBS tsswarm_coordinator_test_support)
target_compile_definitions(coordinator_executable_tests PRIVATE
  TSSWARM_COORDINATOR_EXE="$<TARGET_FILE:tsswarm-coordinator>"
  TSSWARM_PLOT_PYTHON="${_coord_plot_python}"
  TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(coordinator_executable_tests tsswarm-coordinator)

# Format compatibility with the simulator's results (needs the tsswarm tool's library).
if(TARGET tsswarm_app)
  tsswarm_add_test(NAME coordinator_results_format_tests LABEL unit PCH_JSON TIMEOUT 60
    SOURCES test_results_format.cpp
    LIBS tsswarm_coordinator_test_support tsswarm_app)
endif()

# End to end with the real TAM firmware images in simavr (helper harness of
# tests/tam/sim, present when avr-gcc, simavr and libelf are).
# Registered like tsswarm_add_test does, plus the harness's environment
# (LeakSanitizer suppressions for libsimavr's own allocations).
if(TARGET tsswarm::tam_simavr)
  add_executable(coordinator_simavr_tests test_end_to_end_simavr.cpp)
  target_link_libraries(coordinator_simavr_tests PRIVATE tsswarm_coordinator_test_support tsswarm::tam_simavr
                                                         GTest::gtest GTest::gtest_main)
  tsswarm_warnings(coordinator_simavr_tests)
  tsswarm_pch_reuse(coordinator_simavr_tests JSON)
  gtest_discover_tests(coordinator_simavr_tests
    PROPERTIES LABELS scenario TIMEOUT 180 ENVIRONMENT "${TSSWARM_TAM_SIMAVR_TEST_ENV}"
    DISCOVERY_TIMEOUT 120
    DISCOVERY_MODE ${TSSWARM_GTEST_DISCOVERY_MODE}
    TEST_PREFIX "scenario.")
endif()
