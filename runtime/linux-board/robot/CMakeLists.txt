# runtime/linux-board/robot: configuration, the 100 ms step loop, device
# health, the composition root tsswarm-robot and its tools
# (docs/runtime/robot.md). Built on the host and by the overo preset.

# toml++ (src/config.cpp) through tsswarm_lb_toml (../CMakeLists.txt): Debian's
# package is a shared library for the host only (no armhf build).

add_library(tsswarm_robot_core
  src/config.cpp
  src/controller_factory.cpp
  src/log.cpp
  src/runtime.cpp
  src/shutdown_signal.cpp
  src/step_loop.cpp
)
add_library(tsswarm::robot_core ALIAS tsswarm_robot_core)
target_include_directories(tsswarm_robot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsswarm_robot_core PUBLIC tsswarm::hal tsswarm::controller Threads::Threads
                                         PRIVATE tsswarm_lb_toml)
tsswarm_warnings(tsswarm_robot_core)
# camera.source = "opencv" is accepted only when the camera's OpenCV videoio
# source is built (host builds with OpenCV; never the overo build).
if(TARGET tsswarm_lb_camera_opencv)
  target_compile_definitions(tsswarm_robot_core PRIVATE TSSWARM_CAMERA_HAVE_OPENCV=1)
endif()

# The composition root: the real drivers of i2c/, link/ and camera/.
if(TARGET tsswarm_lb_i2c AND TARGET tsswarm_lb_link AND TARGET tsswarm_lb_camera)
  add_library(tsswarm_robot_board src/board_robot.cpp)
  add_library(tsswarm::robot_board ALIAS tsswarm_robot_board)
  target_link_libraries(tsswarm_robot_board PUBLIC tsswarm_robot_core tsswarm_lb_i2c tsswarm_lb_link tsswarm_lb_camera)
  if(TARGET tsswarm_lb_camera_opencv)
    target_link_libraries(tsswarm_robot_board PUBLIC tsswarm_lb_camera_opencv)
  endif()
  tsswarm_warnings(tsswarm_robot_board)

  add_executable(tsswarm-robot app/main.cpp)
  target_link_libraries(tsswarm-robot PRIVATE tsswarm_robot_board)
  tsswarm_warnings(tsswarm-robot)
  # Static for the robot: the Overo's own root file system has an older glibc
  # and libstdc++ (toolchains/arm-linux-gnueabihf.cmake).
  if(TSSWARM_STATIC_ROBOT)
    target_link_options(tsswarm-robot PRIVATE ${TSSWARM_STATIC_LINK_OPTIONS})
  endif()
endif()
