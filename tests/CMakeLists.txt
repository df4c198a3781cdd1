# GoogleTest suites, one folder per area. Every executable is labelled with its
# tier: unit (fast, no world), component (one subsystem with real parts),
# scenario (whole worlds run for many steps).
add_subdirectory(architecture)
add_subdirectory(hal)
add_subdirectory(sim)
add_subdirectory(controller)
add_subdirectory(experiment)
if(TSSWARM_BUILD_TOOLS)
  add_subdirectory(apps)
  add_subdirectory(scripts)  # scripts/plot-results.py, which plots the tool's batch results
endif()
# Firmware logic, host tools and the msp430 syntax check of the dsPIC
# firmware (docs/firmware-toolchains.md): host builds only.
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(firmware)
  add_subdirectory(tools)
  tsswarm_optional_subdirectory(tam)          # TAM firmware logic + simavr image tests
  tsswarm_optional_subdirectory(coordinator)  # the XBee coordinator
  include(TsswarmFirmwareSyntax)
  tsswarm_firmware_syntax_tests(REQUIRED)
endif()
# The robot runtime (host and overo): one folder per area.
tsswarm_optional_subdirectory(runtime)
