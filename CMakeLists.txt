cmake_minimum_required(VERSION 3.25)
project(tsswarm VERSION 0.1.0 LANGUAGES C CXX)

# The microcontroller toolchains build projects of their own, not the host
# code (docs/firmware-toolchains.md): the AVR toolchain (preset mcu-avr) the
# 16-bit checks of the firmware logic, the XC16 toolchain the dsPIC images.
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  # TSSWARM_MCU_TARGET=tam (preset tam): the TAM firmware image instead.
  set(TSSWARM_MCU_TARGET "mcu-tests" CACHE STRING "What the AVR build builds: mcu-tests or tam")
  enable_testing()
  if(TSSWARM_MCU_TARGET STREQUAL "tam")
    add_subdirectory(firmware/tam-arduino)
  else()
    add_subdirectory(firmware/mcu-tests)
  endif()
  return()
elseif(CMAKE_SYSTEM_PROCESSOR STREQUAL "dspic")
  add_subdirectory(firmware/images)
  return()
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TSSWARM_WERROR "Treat warnings in project code as errors" OFF)
option(TSSWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The ARM (overo) build only needs the portable parts: hal, controller, sim-hal
# and their unit tests. Host-only parts (the tsswarm tool with OpenCV output,
# benchmarks) are switched off there.
option(TSSWARM_BUILD_TOOLS "Build the tsswarm command-line tool" ON)
option(TSSWARM_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(TSSWARM_BUILD_TESTS "Build the GoogleTest suites" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TsswarmWarnings)
include(TsswarmPrecompiledHeaders)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(TSSWARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TSSWARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(TsswarmTesting)
endif()

# A part that is still being built lands its CMakeLists.txt last.
function(tsswarm_optional_subdirectory dir)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endfunction()

add_subdirectory(protocol)
add_subdirectory(hal)
add_subdirectory(controller)
add_subdirectory(experiment)
add_subdirectory(sim-hal)
# Firmware: only the portable logic is built here (host compiler, unit-tested
# with GoogleTest); the images are built by the firmware's own toolchains.
# The logic is built by the overo preset too: the robot runtime's tests run it
# behind fake buses and a pty (runtime/linux-board).
add_subdirectory(firmware/pic)
add_subdirectory(firmware/rab)
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(tools/epuck-flash)
  # The TAM (issue 7): portable firmware logic, the image run in simavr, and
  # the XBee coordinator host program.
  tsswarm_optional_subdirectory(firmware/tam-arduino)
  tsswarm_optional_subdirectory(runtime/coordinator)
endif()
# The robot runtime on the Overo (issue 6): built on the host (tests against
# fake buses) and by the overo preset (tsswarm-robot, tests under qemu-arm).
tsswarm_optional_subdirectory(runtime/linux-board)
if(TSSWARM_BUILD_TOOLS)
  add_subdirectory(apps/tsswarm)
endif()
if(TSSWARM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TSSWARM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
