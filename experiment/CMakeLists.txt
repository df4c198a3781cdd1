# experiment: the TAM experiment layer (docs/protocols/tam-robot.md). What the
# thesis's coordinator ran: one controller per TAM (the byte dialogue with the
# robot inside) and an experiment that ties the TAMs together (Mark I and
# Mark II, on a common SequencingExperiment).
# Nothing here knows the simulator: the experiment sees TAM events and issues
# TAM commands through TamPort, which the simulator binding implements now
# and the XBee coordinator later. Includes only hal/ and protocol/.
add_library(tsswarm_experiment
  src/mark1_experiment.cpp
  src/mark2_experiment.cpp
  src/robot_ledger.cpp
  src/sequencing_experiment.cpp
  src/tam_booth.cpp
  src/task_draw.cpp
)
add_library(tsswarm::experiment ALIAS tsswarm_experiment)
target_include_directories(tsswarm_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsswarm_experiment PUBLIC tsswarm::hal tsswarm::protocol)
tsswarm_warnings(tsswarm_experiment)
