# The omnidirectional camera on the robot: V4L2 and file frame sources, the
# blob detector, its calibration file, hal::OmniCamera (docs/runtime/camera.md).
# Built on the host and by the overo preset; tsswarm_lb_camera needs no OpenCV
# (see the doc). The OpenCV videoio source is a separate library, host only.

# toml++ (calibration.cpp) through tsswarm_lb_toml (../CMakeLists.txt): the
# armhf tree has its headers (architecture-independent, /usr/include) but no
# armhf build of its library or CMake package.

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
target_link_libraries(tsswarm_lb_camera PUBLIC tsswarm::hal PRIVATE tsswarm_lb_toml)
tsswarm_warnings(tsswarm_lb_camera)

# The lab tool: colour thresholds from captured frames (runs on the robot too).
add_executable(tsswarm-calibrate-camera tools/calibrate_camera_main.cpp)
target_link_libraries(tsswarm-calibrate-camera PRIVATE tsswarm::lb_camera)
tsswarm_warnings(tsswarm-calibrate-camera)
if(TSSWARM_STATIC_ROBOT)
  target_link_options(tsswarm-calibrate-camera PRIVATE ${TSSWARM_STATIC_LINK_OPTIONS})
endif()

# Capture through OpenCV videoio (OpenCvFrameSource): only when OpenCV with
# videoio is found, i.e. on the host. The armhf tree has OpenCV core and
# imgproc only (and no OpenCV CMake package), so the overo build never looks
# and stays exactly as it was. Users test `if(TARGET tsswarm_lb_camera_opencv)`;
# the target defines TSSWARM_CAMERA_HAVE_OPENCV=1 for them.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(OpenCV QUIET COMPONENTS core imgproc videoio)
endif()
if(OpenCV_FOUND)
  add_library(tsswarm_lb_camera_opencv STATIC src/opencv_source.cpp)
  add_library(tsswarm::lb_camera_opencv ALIAS tsswarm_lb_camera_opencv)
  target_include_directories(tsswarm_lb_camera_opencv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(tsswarm_lb_camera_opencv PUBLIC tsswarm::lb_camera PRIVATE opencv_core opencv_imgproc opencv_videoio)
  target_compile_definitions(tsswarm_lb_camera_opencv PUBLIC TSSWARM_CAMERA_HAVE_OPENCV=1)
  tsswarm_warnings(tsswarm_lb_camera_opencv)
  message(STATUS "camera: OpenCV ${OpenCV_VERSION} with videoio found; building OpenCvFrameSource")
else()
  message(STATUS "camera: no OpenCV videoio (or a cross build); OpenCvFrameSource not built")
endif()

if(TSSWARM_BUILD_BENCHMARKS AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(bench)
endif()
