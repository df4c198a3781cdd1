# runtime/linux-board/link: the serial (termios) and CAN (SocketCAN)
# transports, the dsPIC link client, the hal adapters on top of it
# (proximity, wheels, ring LEDs, TAM ircom link) and the proximity
# calibration tool. docs/runtime/link.md.
add_library(tsswarm_lb_link STATIC
  src/link_error.cpp
  src/serial_port.cpp
  src/can_socket.cpp
  src/epuck_link_client.cpp
  src/link_hal.cpp
  src/proximity_calibration.cpp
  src/calibrate_proximity.cpp)
add_library(tsswarm::lb_link ALIAS tsswarm_lb_link)
target_include_directories(tsswarm_lb_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsswarm_lb_link PUBLIC tsswarm::hal tsswarm::protocol tsswarm::pic_logic)
tsswarm_warnings(tsswarm_lb_link)

add_executable(tsswarm-calibrate-proximity tools/calibrate_proximity_main.cpp)
target_link_libraries(tsswarm-calibrate-proximity PRIVATE tsswarm::lb_link)
tsswarm_warnings(tsswarm-calibrate-proximity)
if(CMAKE_CROSSCOMPILING AND TSSWARM_STATIC_ROBOT)
  # It runs on the robot, like tsswarm-robot: no dependence on the Overo's glibc.
  target_link_options(tsswarm-calibrate-proximity PRIVATE ${TSSWARM_STATIC_LINK_OPTIONS})
endif()
