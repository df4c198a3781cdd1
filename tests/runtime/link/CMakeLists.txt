# Tests of runtime/linux-board/link: transports (pty, CAN over a socketpair),
# the dsPIC link client against the REAL firmware logic (PicPeer), faults,
# the hal adapters and the proximity calibration. docs/runtime/link.md.

# The firmware peer: firmware/pic/logic behind a pty or a CAN socketpair.
add_library(tsswarm_test_pic_peer STATIC pic_peer.cpp)
target_include_directories(tsswarm_test_pic_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsswarm_test_pic_peer PUBLIC tsswarm::pic_logic tsswarm::protocol Threads::Threads)
tsswarm_warnings(tsswarm_test_pic_peer)

# It serves the peer on a pty and prints the path (end-to-end tests, helper D2).
add_executable(tsswarm-pic-peer pic_peer_main.cpp)
target_link_libraries(tsswarm-pic-peer PRIVATE tsswarm_test_pic_peer)
tsswarm_warnings(tsswarm-pic-peer)

tsswarm_add_test(NAME test_lb_link_transport LABEL unit TIMEOUT 60
  SOURCES test_serial_port.cpp test_can_transport.cpp
  LIBS tsswarm::lb_link tsswarm_test_pic_peer)
tsswarm_add_test(NAME test_lb_link_client LABEL component TIMEOUT 120
  SOURCES test_link_client.cpp test_link_faults.cpp test_link_can_client.cpp
  LIBS tsswarm::lb_link tsswarm_test_pic_peer)
tsswarm_add_test(NAME test_lb_link_hal LABEL component TIMEOUT 120
  SOURCES test_link_hal.cpp test_proximity_calibration.cpp
  LIBS tsswarm::lb_link tsswarm_test_pic_peer)

# The executables as processes (host only: under qemu-arm a test cannot
# exec another armhf binary without binfmt_misc).
if(NOT CMAKE_CROSSCOMPILING)
  tsswarm_add_test(NAME test_lb_link_tools LABEL component TIMEOUT 120
    SOURCES test_link_tools.cpp
    LIBS tsswarm::lb_link tsswarm_test_pic_peer)
  target_compile_definitions(test_lb_link_tools PRIVATE
    TSSWARM_PIC_PEER_EXE="$<TARGET_FILE:tsswarm-pic-peer>"
    TSSWARM_CALIBRATE_PROXIMITY_EXE="$<TARGET_FILE:tsswarm-calibrate-proximity>")
  add_dependencies(test_lb_link_tools tsswarm-pic-peer tsswarm-calibrate-proximity)
endif()
