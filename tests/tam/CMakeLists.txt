# tests/tam: the TAM (issue 7). Host builds only (tests/CMakeLists.txt).
#  - unit: the XBee API and TAM <-> coordinator headers (protocol/), the
#    firmware's portable logic (firmware/tam-arduino/logic), scripts/flash-tam.sh;
#  - component: the real AVR image under simavr (sim/: the harness library
#    tsswarm_tam_simavr, which the coordinator's end-to-end tests reuse).

# The protocol headers as strict C99 and C11, -Wconversion.
add_library(tsswarm_tam_c99_check OBJECT protocol_c_check.c)
target_link_libraries(tsswarm_tam_c99_check PRIVATE tsswarm::protocol)
set_target_properties(tsswarm_tam_c99_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_tam_c99_check CONVERSION)
add_library(tsswarm_tam_c11_check OBJECT protocol_c_check.c)
target_link_libraries(tsswarm_tam_c11_check PRIVATE tsswarm::protocol)
target_compile_definitions(tsswarm_tam_c11_check PRIVATE TAM_C_CHECK_FN=tam_protocol_c11_check)
set_target_properties(tsswarm_tam_c11_check PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_tam_c11_check CONVERSION)

tsswarm_add_test(NAME test_tam_protocol LABEL unit
  SOURCES test_xbee_api.cpp test_tam_coord.cpp test_protocol_c.cpp
          $<TARGET_OBJECTS:tsswarm_tam_c99_check> $<TARGET_OBJECTS:tsswarm_tam_c11_check>
  LIBS tsswarm::protocol TIMEOUT 30)

if(TARGET tsswarm_tam_logic)
  tsswarm_add_test(NAME test_tam_logic LABEL unit
    SOURCES test_presence.cpp test_tlc59116.cpp test_ir_sampler.cpp test_tam_app_link.cpp test_tam_app_robot.cpp
    LIBS tsswarm::tam_logic tsswarm::pic_logic TIMEOUT 30)
  target_include_directories(test_tam_logic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()

# scripts/flash-tam.sh: dry run, oversize and malformed images, missing port
# (a stub avrdude, no hardware).
add_test(NAME unit.tam.flash_tam_script
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_flash_tam.sh ${PROJECT_SOURCE_DIR}/scripts/flash-tam.sh)
set_tests_properties(unit.tam.flash_tam_script PROPERTIES LABELS unit TIMEOUT 60)
