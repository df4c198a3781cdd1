# tsswarm_add_test(NAME name LABEL unit|component|scenario SOURCES ... LIBS ...
#                  [PCH_JSON])
# One GoogleTest executable per call; every test case it holds is registered
# with ctest (gtest_discover_tests) and carries the tier label, so
# `ctest -L unit` runs the fast tier only. Under a cross build the tests run
# through CMAKE_CROSSCOMPILING_EMULATOR (qemu-arm for the overo preset).
#
# Test discovery: on the host the test list is read right after each link
# (POST_BUILD), so a binary that cannot even list its tests fails the build.
# In a cross build the list is read when ctest starts (PRE_TEST): building then
# never runs target code, so the overo tree builds without qemu (e.g. only to
# copy binaries to the robot), and qemu runs only under ctest.
#
# Build time: every executable reuses the tree's one precompiled header of
# GoogleTest and the common standard headers (PCH_JSON: the one that adds
# nlohmann/json, for tests whose libraries' headers include it), see
# TsswarmPrecompiledHeaders.cmake. With TSSWARM_UNITY_TESTS (on in the
# presets) each executable's sources compile as one unity file: a third less
# compile time for the tests (host, measured: 383 against 577 CPU-s). NO_UNITY
# keeps a target out: one whose files share names in their anonymous
# namespaces, or whose fixtures live there (GCC's -Wsubobject-linkage fires
# once the .cpp files are included into one).
include(TsswarmPrecompiledHeaders)  # (the top level includes it too)
if(CMAKE_CROSSCOMPILING)
  set(_tsswarm_discovery_default PRE_TEST)
else()
  set(_tsswarm_discovery_default POST_BUILD)
endif()
set(TSSWARM_GTEST_DISCOVERY_MODE ${_tsswarm_discovery_default} CACHE STRING
    "When gtest_discover_tests lists the test cases: POST_BUILD or PRE_TEST")
set_property(CACHE TSSWARM_GTEST_DISCOVERY_MODE PROPERTY STRINGS POST_BUILD PRE_TEST)
option(TSSWARM_UNITY_TESTS "Compile each test executable's sources as unity batches (build time only)" OFF)

function(tsswarm_add_test)
  cmake_parse_arguments(T "PCH_JSON;NO_UNITY" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL MATCHES "^(unit|component|scenario)$")
    message(FATAL_ERROR "tsswarm_add_test(${T_NAME}): LABEL must be unit, component or scenario")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  tsswarm_warnings(${T_NAME})
  if(TSSWARM_UNITY_TESTS AND NOT T_NO_UNITY)
    set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  if(T_PCH_JSON)
    tsswarm_pch_reuse(${T_NAME} JSON)
  else()
    tsswarm_pch_reuse(${T_NAME})
  endif()
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 120
    DISCOVERY_MODE ${TSSWARM_GTEST_DISCOVERY_MODE}
    TEST_PREFIX "${T_LABEL}.")
endfunction()
