# tests/tam/sim: the simavr harness of the TAM firmware (tam_simavr.h) and the
# component tests that run the real image. The image is built by the
# ExternalProject tsswarm_tam_image (firmware/tam-arduino/CMakeLists.txt); its
# path reaches the harness as TSSWARM_TAM_ELF_PATH (tam_sim_default_elf()).
#
# Other tests (the coordinator's end to end) link tsswarm::tam_simavr and
# include "tam_simavr.h"; add_dependencies on tsswarm_tam_image comes with it.
if(NOT TSSWARM_TAM_ELF OR NOT TARGET tsswarm_tam_image)
  return()
endif()

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TSSWARM_SIMAVR QUIET IMPORTED_TARGET simavr)
endif()
find_library(TSSWARM_ELF_LIB elf)
if(TARGET PkgConfig::TSSWARM_SIMAVR)
  set(_simavr PkgConfig::TSSWARM_SIMAVR)
else()
  find_path(TSSWARM_SIMAVR_INCLUDE sim_avr.h PATH_SUFFIXES simavr)
  find_library(TSSWARM_SIMAVR_LIB simavr)
  if(NOT TSSWARM_SIMAVR_INCLUDE OR NOT TSSWARM_SIMAVR_LIB)
    message(WARNING "tests/tam/sim: libsimavr not found (Debian: libsimavr-dev); the TAM component tests are not built")
    return()
  endif()
  add_library(tsswarm_simavr_lib INTERFACE)
  target_include_directories(tsswarm_simavr_lib SYSTEM INTERFACE ${TSSWARM_SIMAVR_INCLUDE})
  target_link_libraries(tsswarm_simavr_lib INTERFACE ${TSSWARM_SIMAVR_LIB})
  set(_simavr tsswarm_simavr_lib)
endif()
if(NOT TSSWARM_ELF_LIB)
  message(WARNING "tests/tam/sim: libelf not found (Debian: libelf-dev); the TAM component tests are not built")
  return()
endif()

add_library(tsswarm_tam_simavr STATIC tam_simavr.c)
add_library(tsswarm::tam_simavr ALIAS tsswarm_tam_simavr)
target_include_directories(tsswarm_tam_simavr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsswarm_tam_simavr PUBLIC ${_simavr} ${TSSWARM_ELF_LIB} tsswarm::pic_logic tsswarm::protocol)
target_compile_definitions(tsswarm_tam_simavr PRIVATE TSSWARM_TAM_ELF_PATH="${TSSWARM_TAM_ELF}")
# simavr's headers need GNU C (anonymous unions, bit-fields of long)
set_target_properties(tsswarm_tam_simavr PROPERTIES C_STANDARD 99 C_EXTENSIONS ON)
tsswarm_warnings(tsswarm_tam_simavr)
add_dependencies(tsswarm_tam_simavr tsswarm_tam_image)

# libsimavr leaks a little per instance (its own IRQ tables); tests that link
# the harness set this environment so that LeakSanitizer (asan preset) ignores
# those: set_tests_properties / gtest_discover_tests PROPERTIES ENVIRONMENT.
set(TSSWARM_TAM_SIMAVR_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-simavr.supp"
    CACHE INTERNAL "Environment for tests that run the TAM image in simavr")

add_executable(test_tam_component test_tam_component.cpp)
target_link_libraries(test_tam_component PRIVATE tsswarm::tam_simavr tsswarm::protocol GTest::gtest
                                                 GTest::gtest_main)
tsswarm_warnings(test_tam_component)
tsswarm_pch_reuse(test_tam_component)
gtest_discover_tests(test_tam_component
  PROPERTIES LABELS component TIMEOUT 60 ENVIRONMENT "${TSSWARM_TAM_SIMAVR_TEST_ENV}"
  DISCOVERY_TIMEOUT 120
  DISCOVERY_MODE ${TSSWARM_GTEST_DISCOVERY_MODE}
  TEST_PREFIX "component.")
