# The robot runtime's own tests: configuration, the step loop, device health,
# shutdown (host and overo under qemu-arm).
tsswarm_add_test(NAME test_robot_runtime_unit LABEL unit
  SOURCES test_robot_config.cpp test_step_loop.cpp test_robot_runtime.cpp test_shutdown_signal.cpp
  LIBS tsswarm::robot_core)
target_include_directories(test_robot_runtime_unit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../support)

# HAL conformance: one typed suite over sim-hal and the linux-board drivers
# on their fake buses (it borrows the other areas' test rigs: the RAB rig,
# the firmware peer, the frame renderer).
if(TARGET tsswarm_robot_board AND TARGET tsswarm_test_pic_peer)
  tsswarm_add_test(NAME test_robot_hal_conformance LABEL component TIMEOUT 120 NO_UNITY
    SOURCES test_hal_conformance.cpp conformance_sim.cpp conformance_board.cpp
    LIBS tsswarm::sim tsswarm_robot_board tsswarm_test_pic_peer)
  target_include_directories(test_robot_hal_conformance PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/../i2c ${CMAKE_CURRENT_SOURCE_DIR}/../link ${CMAKE_CURRENT_SOURCE_DIR}/../camera)
endif()

# The composition root in-process against the peers, with faults.
if(TARGET tsswarm_robot_board AND TARGET tsswarm_test_pic_peer)
  tsswarm_add_test(NAME test_robot_board LABEL component TIMEOUT 120
    SOURCES test_board_robot.cpp
    LIBS tsswarm_robot_board tsswarm_test_pic_peer)
  target_include_directories(test_robot_board PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../link ${CMAKE_CURRENT_SOURCE_DIR}/../camera)
endif()

# End to end: tsswarm-robot as its own process (under qemu-arm in the overo
# tree) against the firmware peer on a pty, the I2C model server on a UNIX
# socket and a folder of camera frames; SIGTERM; the peers' final state.
if(TARGET tsswarm-robot AND TARGET tsswarm-pic-peer AND TARGET tsswarm-i2c-model-server)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _robot_emulator)
  add_test(NAME scenario.RobotEndToEnd.sigterm
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_end_to_end.py
                   --robot $<TARGET_FILE:tsswarm-robot> --peer $<TARGET_FILE:tsswarm-pic-peer>
                   --server $<TARGET_FILE:tsswarm-i2c-model-server>
                   "--emulator=${_robot_emulator}")
  set_tests_properties(scenario.RobotEndToEnd.sigterm PROPERTIES LABELS scenario TIMEOUT 300)
endif()

# scripts/deploy-robots.sh --dry-run (host only: it is a host tool).
if(NOT CMAKE_CROSSCOMPILING)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
  add_test(NAME unit.RobotDeploy.dry_run
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_deploy_dry_run.py
                   ${PROJECT_SOURCE_DIR}/scripts/deploy-robots.sh)
  set_tests_properties(unit.RobotDeploy.dry_run PROPERTIES LABELS unit TIMEOUT 120)
endif()

# The control step's instruction count (docs/performance.md): host only, it
# records its inputs from a simulated Mark I run. A benchmark (no test runs
# it): built with the others (TSSWARM_BUILD_BENCHMARKS, off in the asan preset).
if(TARGET tsswarm_app AND TSSWARM_BUILD_BENCHMARKS)
  add_executable(tsswarm-robot-step-bench step_bench.cpp)
  target_link_libraries(tsswarm-robot-step-bench PRIVATE tsswarm_app tsswarm_robot_core)
  target_include_directories(tsswarm-robot-step-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../support)
  target_compile_definitions(tsswarm-robot-step-bench PRIVATE TSSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tsswarm_warnings(tsswarm-robot-step-bench)
endif()
