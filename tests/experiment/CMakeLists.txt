# The TAM experiment layer (experiment/): booths (with and without the Mark II
# count byte), draws, Mark I and Mark II, driven by scripted events through a
# fake TamPort; and the count-byte helpers of protocol/tam_robot.h.
tsswarm_add_test(NAME test_experiment LABEL unit
  SOURCES test_tam_booth.cpp test_tam_booth_count.cpp test_task_draw.cpp test_robot_ledger.cpp
          test_mark1_experiment.cpp test_mark2_experiment.cpp test_tam_robot_count.cpp
  LIBS tsswarm::experiment)
