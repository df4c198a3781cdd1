# The omnidirectional camera on the robot: V4L2 and file frame sources, the
# blob detector, its calibration file, hal::OmniCamera (docs/runtime/camera.md).
# Built on the host and by the overo preset; no OpenCV (see the doc).

# toml++ is used header-only (TOML_HEADER_ONLY in calibration.cpp): the armhf
# tree has its headers (architecture-independent, /usr/include) but no armhf
# build of its library or CMake package.
find_path(TSSWARM_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)

add_library(tsswarm_lb_camera STATIC
  src/yuyv.cpp
  src/calibration.cpp
  src/blob_detector.cpp
  src/file_source.cpp
  src/v4l2_source.cpp
  src/board_camera.cpp
  src/calibrate.cpp)
add_library(tsswarm::lb_camera ALIAS tsswarm_lb_camera)
target_include_directories(tsswarm_lb_camera PUBLIC include)
target_include_directories(tsswarm_lb_camera SYSTEM PRIVATE ${TSSWARM_TOMLPP_INCLUDE_DIR})
target_link_libraries(tsswarm_lb_camera PUBLIC tsswarm::hal)
tsswarm_warnings(tsswarm_lb_camera)

# The lab tool: colour thresholds from captured frames (runs on the robot too).
add_executable(tsswarm-calibrate-camera tools/calibrate_camera_main.cpp)
target_link_libraries(tsswarm-calibrate-camera PRIVATE tsswarm::lb_camera)
tsswarm_warnings(tsswarm-calibrate-camera)
if(TSSWARM_STATIC_ROBOT)
  target_link_options(tsswarm-calibrate-camera PRIVATE ${TSSWARM_STATIC_LINK_OPTIONS})
endif()

if(TSSWARM_BUILD_BENCHMARKS AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(bench)
endif()
