# tsswarm-epuck-flash: the e-puck bootloader uploader (tools/epuck-flash).
# Unit: HEX parsing, image building, packets, the protocol over an in-memory
# transport. Component: the real serial transport and the executable against
# the tests' own bootloader model on the far side of a pseudo-terminal.
# The tests' bootloader model, compiled once for both executables (and without
# the tests' precompiled header: with it GCC 12 reports a -Warray-bounds false
# positive in libstdc++'s string copy at -O3).
add_library(tsswarm_test_bootloader_model STATIC bootloader_model.cpp)
target_include_directories(tsswarm_test_bootloader_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsswarm_test_bootloader_model PUBLIC Threads::Threads)
tsswarm_warnings(tsswarm_test_bootloader_model)

tsswarm_add_test(NAME test_epuck_flash LABEL unit TIMEOUT 60
  SOURCES test_intel_hex.cpp test_image.cpp test_packet.cpp test_uploader.cpp
  LIBS tsswarm_epuck_flash tsswarm_test_bootloader_model Threads::Threads)

tsswarm_add_test(NAME test_epuck_flash_pty LABEL component TIMEOUT 60
  SOURCES test_flash_pty.cpp test_flash_cli.cpp
  LIBS tsswarm_epuck_flash tsswarm_test_bootloader_model Threads::Threads)
target_compile_definitions(test_epuck_flash_pty PRIVATE
                           TSSWARM_EPUCK_FLASH_EXE="$<TARGET_FILE:tsswarm-epuck-flash>")
add_dependencies(test_epuck_flash_pty tsswarm-epuck-flash)
