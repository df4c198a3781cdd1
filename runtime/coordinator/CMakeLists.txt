# The TAM coordinator (issue 7): drives real TAMs over an XBee with the
# experiment code of the simulator. The library holds everything but main()
# so that the tests drive it (tests/coordinator). docs/coordinator.md.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(tsswarm_coordinator
  src/config.cpp
  src/coordinator.cpp
  src/memory_pipe.cpp
  src/notebook.cpp
  src/recovery.cpp
  src/results.cpp
  src/serial_port.cpp
  src/tam_messages.cpp
  src/tam_registry.cpp
  src/xbee_client.cpp
  src/xbee_frames.cpp
)
add_library(tsswarm::coordinator ALIAS tsswarm_coordinator)
target_include_directories(tsswarm_coordinator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsswarm_coordinator
  PUBLIC tsswarm::experiment tsswarm::protocol nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(tsswarm_coordinator PRIVATE TSSWARM_VERSION="${PROJECT_VERSION}")
tsswarm_warnings(tsswarm_coordinator)
tsswarm_pch(tsswarm_coordinator JSON)  # nlohmann/json is in its public headers

add_executable(tsswarm-coordinator src/main.cpp)
target_link_libraries(tsswarm-coordinator PRIVATE tsswarm_coordinator CLI11::CLI11)
target_compile_definitions(tsswarm-coordinator PRIVATE TSSWARM_VERSION="${PROJECT_VERSION}")
tsswarm_warnings(tsswarm-coordinator)
