# firmware/pic: the e-puck base's dsPIC30F6014A.
#
# Here (host and overo builds, see the top-level CMakeLists.txt) only the portable
# logic is built, with the host compiler, for the unit tests in
# tests/firmware/pic/ and for the Linux side, which may link the same frame
# parser. The hardware layer hw/ is compiled by the XC16 toolchain
# (toolchains/xc16.cmake), never here.
add_library(tsswarm_pic_logic STATIC
  logic/control_sensor.c
  logic/control_step.c
  logic/ircom_decoder.c
  logic/ircom_encoder.c
  logic/link_parser.c
  logic/link_writer.c
  logic/proximity.c
  logic/si3000.c
  logic/stepper.c
  logic/tone.c
  logic/tone_pcm.c
  logic/watchdog.c)
add_library(tsswarm::pic_logic ALIAS tsswarm_pic_logic)
target_include_directories(tsswarm_pic_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logic/include)
target_link_libraries(tsswarm_pic_logic PUBLIC tsswarm::protocol)
# Strict C99 (-std=c99, not gnu99) and -pedantic via tsswarm_warnings: the
# same sources must build with XC16 for a 16-bit target.
set_target_properties(tsswarm_pic_logic PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                   C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_pic_logic CONVERSION)
