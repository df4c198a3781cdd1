# Precompiled headers, for build time only: GoogleTest, nlohmann/json and the
# common standard headers are parsed once per tree instead of once per
# translation unit. Nothing else changes: every source still includes what it
# uses, the flags are the target's own, and GCC takes a precompiled header only
# when it was made with compatible flags (otherwise it reads the text headers).
# -DTSSWARM_PCH=OFF builds without them.
#
#   tsswarm_pch(<target> [JSON])        <target> precompiles the standard set
#                                       (+ nlohmann/json) for its own sources
#   tsswarm_pch_reuse(<target> [JSON])  a GoogleTest executable: reuses the
#                                       tree's one precompiled GoogleTest set
#                                       (tsswarm_test_pch, or
#                                       tsswarm_test_pch_json with JSON)
option(TSSWARM_PCH "Precompiled headers for the standard library, GoogleTest and nlohmann/json (build time only)" ON)

set(TSSWARM_PCH_STD_HEADERS
  <algorithm> <array> <chrono> <cmath> <cstdint> <cstdio> <cstring> <filesystem> <fstream> <functional>
  <map> <memory> <optional> <set> <sstream> <stdexcept> <string> <string_view> <utility> <vector>)

# The headers of a set, for C++ sources only (C sources of a target get none).
function(_tsswarm_pch_headers out)
  cmake_parse_arguments(P "JSON;GTEST" "" "" ${ARGN})
  set(_h ${TSSWARM_PCH_STD_HEADERS})
  if(P_GTEST)
    list(APPEND _h <gtest/gtest.h>)
  endif()
  if(P_JSON)
    list(APPEND _h <nlohmann/json.hpp>)
  endif()
  set(_r)
  foreach(h ${_h})
    list(APPEND _r "$<$<COMPILE_LANGUAGE:CXX>:${h}>")
  endforeach()
  set(${out} ${_r} PARENT_SCOPE)
endfunction()

function(tsswarm_pch target)
  if(NOT TSSWARM_PCH)
    return()
  endif()
  cmake_parse_arguments(P "JSON" "" "" ${ARGN})
  set(_args)
  if(P_JSON)
    set(_args JSON)
  endif()
  _tsswarm_pch_headers(_h ${_args})
  target_precompile_headers(${target} PRIVATE ${_h})
endfunction()

# The donor of a shared test set: an object library of one empty source whose
# only job is to build the precompiled header with the test executables' flags
# (the project warnings, GoogleTest's definitions).
function(_tsswarm_test_pch_donor name)
  cmake_parse_arguments(P "JSON" "" "" ${ARGN})
  if(TARGET ${name})
    return()
  endif()
  set(_src ${CMAKE_BINARY_DIR}/tsswarm-pch/${name}.cpp)
  file(CONFIGURE OUTPUT ${_src}
       CONTENT "// Donor of the precompiled header ${name} (cmake/TsswarmPrecompiledHeaders.cmake).\n")
  add_library(${name} OBJECT ${_src})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gmock)
  set(_args GTEST)
  if(P_JSON)
    find_package(nlohmann_json REQUIRED)
    target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
    list(APPEND _args JSON)
  endif()
  tsswarm_warnings(${name})
  _tsswarm_pch_headers(_h ${_args})
  target_precompile_headers(${name} PRIVATE ${_h})
endfunction()

function(tsswarm_pch_reuse target)
  if(NOT TSSWARM_PCH)
    return()
  endif()
  cmake_parse_arguments(P "JSON" "" "" ${ARGN})
  if(P_JSON)
    _tsswarm_test_pch_donor(tsswarm_test_pch_json JSON)
    target_precompile_headers(${target} REUSE_FROM tsswarm_test_pch_json)
  else()
    _tsswarm_test_pch_donor(tsswarm_test_pch)
    target_precompile_headers(${target} REUSE_FROM tsswarm_test_pch)
  endif()
endfunction()
