# tsswarm: the command-line tool. The library holds everything but main() so
# that the tests can drive it.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

add_library(tsswarm_app
  src/batch.cpp
  src/batch_summary.cpp
  src/chain_monitor.cpp
  src/chain_monitor_mark2.cpp
  src/config_dump.cpp
  src/config_keys.cpp
  src/experiment.cpp
  src/experiment_file.cpp
  src/grid_file.cpp
  src/movie.cpp
  src/overrides.cpp
  src/progress.cpp
  src/results.cpp
  src/runner.cpp
  src/sim_tam_binding.cpp
  src/snapshot.cpp
  src/tam_experiment_run.cpp
  src/toml_value.cpp
)
target_include_directories(tsswarm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(tsswarm_app SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tsswarm_app
  PUBLIC tsswarm::sim tsswarm::controller tsswarm::experiment nlohmann_json::nlohmann_json opencv_core
  PRIVATE tomlplusplus::tomlplusplus opencv_imgproc opencv_imgcodecs opencv_videoio Threads::Threads)
target_compile_definitions(tsswarm_app PRIVATE TSSWARM_VERSION="${PROJECT_VERSION}")
tsswarm_warnings(tsswarm_app)
tsswarm_pch(tsswarm_app JSON)  # nlohmann/json is in its public headers

add_executable(tsswarm src/main.cpp)
target_link_libraries(tsswarm PRIVATE tsswarm_app CLI11::CLI11)
target_compile_definitions(tsswarm PRIVATE TSSWARM_VERSION="${PROJECT_VERSION}")
tsswarm_warnings(tsswarm)
