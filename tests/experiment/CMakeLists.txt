# The TAM experiment layer (experiment/): booths, draws, Mark I, driven by
# scripted events through a fake TamPort.
tsswarm_add_test(NAME test_experiment LABEL unit
  SOURCES test_tam_booth.cpp test_task_draw.cpp test_robot_ledger.cpp test_mark1_experiment.cpp
  LIBS tsswarm::experiment)
