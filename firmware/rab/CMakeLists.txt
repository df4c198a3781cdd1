# firmware/rab: the range-and-bearing board (dsPIC33FJ256GP710). Only the
# portable logic is built here, with the host compiler, for the unit tests and
# the slot-cost benchmark. hw/ is built by the XC16 toolchain (not here).
add_library(tsswarm_rab_logic STATIC
  logic/rab_board.c
  logic/rab_geom.c
  logic/rab_rx.c
  logic/rab_slave.c
  logic/rab_tx.c)
target_include_directories(tsswarm_rab_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logic)
target_link_libraries(tsswarm_rab_logic PUBLIC tsswarm::protocol)
set_target_properties(tsswarm_rab_logic PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_rab_logic CONVERSION)

# Instruction count of the 100 us slot handler (run under callgrind by
# bench/slot_cost.sh, see docs/performance.md). Not a test. It compiles its own
# copy of the logic without auto-vectorisation: the dsPIC33 has no SIMD, so
# SSE code would make the x86 proxy meaningless.
add_executable(tsswarm_rab_slot_cost bench/slot_cost.c
  logic/rab_board.c logic/rab_geom.c logic/rab_rx.c logic/rab_slave.c logic/rab_tx.c)
target_include_directories(tsswarm_rab_slot_cost PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/logic)
target_link_libraries(tsswarm_rab_slot_cost PRIVATE tsswarm::protocol)
target_compile_options(tsswarm_rab_slot_cost PRIVATE -fno-tree-vectorize)
set_target_properties(tsswarm_rab_slot_cost PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
tsswarm_warnings(tsswarm_rab_slot_cost CONVERSION)
