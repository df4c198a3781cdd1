# firmware/tam-arduino: the TAM's ATmega1284P (docs/tam-firmware.md).
#
# Three ways in:
#  - host build (top-level, preset host/asan): the portable logic as
#    tsswarm_tam_logic (unit-tested in tests/tam) and the AVR image built by an
#    ExternalProject (this same directory with toolchains/avr.cmake), whose ELF
#    the simavr component tests load: build/<preset>/firmware/tam-arduino/avr/tam-firmware.elf
#  - AVR build through the top-level (preset tam: -DTSSWARM_MCU_TARGET=tam):
#    build/tam/firmware/tam-arduino/tam-firmware.{elf,hex}
#  - standalone: cmake -S firmware/tam-arduino -B build/x --toolchain $PWD/toolchains/avr.cmake
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(tsswarm_tam C)
endif()

get_filename_component(_tam_root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(_tam_logic_srcs
  ${CMAKE_CURRENT_LIST_DIR}/logic/ir_sampler.c
  ${CMAKE_CURRENT_LIST_DIR}/logic/presence.c
  ${CMAKE_CURRENT_LIST_DIR}/logic/tam_app.c
  ${CMAKE_CURRENT_LIST_DIR}/logic/tam_xbee.c
  ${CMAKE_CURRENT_LIST_DIR}/logic/tlc59116.c)
set(_tam_incs ${CMAKE_CURRENT_LIST_DIR}/logic/include ${_tam_root}/firmware/pic/logic/include
              ${_tam_root}/protocol/include)

if(CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  # ---- the image ----
  # The ircom word encoder/decoder of the e-puck firmware are compiled in
  # unchanged (one implementation of the word format for both ends).
  add_library(tam_logic_avr STATIC ${_tam_logic_srcs}
              ${_tam_root}/firmware/pic/logic/ircom_encoder.c
              ${_tam_root}/firmware/pic/logic/ircom_decoder.c)
  target_include_directories(tam_logic_avr PUBLIC ${_tam_incs})
  set_target_properties(tam_logic_avr PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(tam_logic_avr PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wsign-conversion -Werror)
  add_executable(tam-firmware hw/main.c hw/uart.c hw/timers.c hw/adc.c hw/twi.c)
  target_link_libraries(tam-firmware PRIVATE tam_logic_avr)
  # gnu99: avr-libc's ISR() and attributes
  set_target_properties(tam-firmware PROPERTIES C_STANDARD 99 C_EXTENSIONS ON)
  target_compile_options(tam-firmware PRIVATE -Wall -Wextra -Wshadow -Werror)
  target_link_options(tam-firmware PRIVATE -Wl,-Map=$<TARGET_FILE_DIR:tam-firmware>/tam-firmware.map)
  if(COMMAND tsswarm_avr_firmware)
    tsswarm_avr_firmware(tam-firmware HEX SIZE)
  else()
    message(FATAL_ERROR "firmware/tam-arduino: configure the AVR build with toolchains/avr.cmake")
  endif()
  return()
endif()

# ---- host: the portable logic ----
add_library(tsswarm_tam_logic STATIC ${_tam_logic_srcs})
add_library(tsswarm::tam_logic ALIAS tsswarm_tam_logic)
target_include_directories(tsswarm_tam_logic PUBLIC ${CMAKE_CURRENT_LIST_DIR}/logic/include)
target_link_libraries(tsswarm_tam_logic PUBLIC tsswarm::pic_logic tsswarm::protocol)
set_target_properties(tsswarm_tam_logic PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_tam_logic CONVERSION)

# ---- host: the AVR image for the simavr tests ----
find_program(TSSWARM_TAM_AVR_GCC avr-gcc)
if(TSSWARM_TAM_AVR_GCC)
  include(ExternalProject)
  set(TSSWARM_TAM_ELF "${CMAKE_CURRENT_BINARY_DIR}/avr/tam-firmware.elf" CACHE INTERNAL
      "The TAM firmware image (AVR ELF) built for the simavr tests")
  ExternalProject_Add(tsswarm_tam_image
    SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}"
    BINARY_DIR "${CMAKE_CURRENT_BINARY_DIR}/avr"
    CMAKE_ARGS --toolchain "${_tam_root}/toolchains/avr.cmake" -DCMAKE_BUILD_TYPE=MinSizeRel
    CMAKE_GENERATOR Ninja
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS "${TSSWARM_TAM_ELF}"
    USES_TERMINAL_BUILD OFF)
else()
  message(WARNING "firmware/tam-arduino: avr-gcc not found; the TAM image and its simavr tests are not built "
                  "(scripts/install-deps.sh installs gcc-avr)")
endif()
