# tests/firmware/pic: the dsPIC30F6014A firmware's portable logic
# (firmware/pic/logic) and the link protocol headers (protocol/), on the host.
#
# The protocol headers are also compiled as plain C in C99 and in C11 mode
# (pedantic, conversion warnings as errors), so each static-assert branch and
# the C view of the codec are exercised, not only the C++ one; the C99 object
# also checks the golden frames from C (c_golden_selfcheck).
add_library(tsswarm_epl_c99_check OBJECT protocol_c_check.c)
target_link_libraries(tsswarm_epl_c99_check PRIVATE tsswarm::protocol)
set_target_properties(tsswarm_epl_c99_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                       C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_epl_c99_check CONVERSION)

add_library(tsswarm_epl_c11_check OBJECT protocol_c_check.c)
target_link_libraries(tsswarm_epl_c11_check PRIVATE tsswarm::protocol)
target_compile_definitions(tsswarm_epl_c11_check PRIVATE EPL_C_CHECK_SUFFIX=_c11)
set_target_properties(tsswarm_epl_c11_check PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                                                       C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_epl_c11_check CONVERSION)

tsswarm_add_test(NAME test_firmware_pic LABEL unit NO_UNITY
  SOURCES test_epl_codec.cpp test_epl_can.cpp test_link_parser.cpp test_watchdog.cpp
          test_stepper.cpp test_ircom.cpp test_sensors_tone.cpp test_control_step.cpp test_tone_pcm.cpp
          test_si3000.cpp
          $<TARGET_OBJECTS:tsswarm_epl_c99_check> $<TARGET_OBJECTS:tsswarm_epl_c11_check>
  LIBS tsswarm::pic_logic tsswarm::protocol)
