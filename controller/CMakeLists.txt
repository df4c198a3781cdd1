# controller: robot behaviours written only against hal/. The same sources link
# into the simulator and into the robot executable.
add_library(tsswarm_controller
  src/mark1_chain.cpp
  src/mark1_controller.cpp
  src/mark1_perception.cpp
  src/mark1_runner.cpp
  src/mark1_tail_sweep.cpp
  src/mark2_guardian.cpp
  src/mark1_message.cpp
  src/mark2_search.cpp
  src/random_walk.cpp
)
add_library(tsswarm::controller ALIAS tsswarm_controller)
target_include_directories(tsswarm_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsswarm_controller PUBLIC tsswarm::hal PRIVATE tsswarm::protocol)
tsswarm_warnings(tsswarm_controller)
