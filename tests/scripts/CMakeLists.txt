# scripts/plot-results.py (docs/batches.md) on synthetic batch and grid files.
# It needs matplotlib (Debian: python3-matplotlib, scripts/install-deps.sh):
# the test runs under the first of the found python3 and Debian's
# /usr/bin/python3 that can import it (a pyenv python first in PATH usually
# cannot); if neither can, it runs under the found one and fails, saying so.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)

set(_plot_python ${Python3_EXECUTABLE})
foreach(_candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  if(EXISTS ${_candidate})
    execute_process(COMMAND ${_candidate} -c "import matplotlib"
                    RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_plot_python ${_candidate})
      break()
    endif()
  endif()
endforeach()

# Three ctest entries (unittest -k patterns), each a few seconds.
set(_plot_test ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_results.py ${PROJECT_SOURCE_DIR}/scripts/plot-results.py)
add_test(NAME component.scripts.plot_results.rtd COMMAND ${_plot_python} ${_plot_test} -k rtd)
add_test(NAME component.scripts.plot_results.grid
         COMMAND ${_plot_python} ${_plot_test} -k success -k members -k grid_errors -k mark2)
add_test(NAME component.scripts.plot_results.command_line COMMAND ${_plot_python} ${_plot_test} -k command_line)
set_tests_properties(component.scripts.plot_results.rtd component.scripts.plot_results.grid
                     component.scripts.plot_results.command_line
                     PROPERTIES LABELS component TIMEOUT 120)
