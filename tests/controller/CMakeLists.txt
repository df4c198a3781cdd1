tsswarm_add_test(NAME test_controller_unit LABEL unit
  SOURCES test_random_walk.cpp test_mark1_message.cpp test_mark1_protocols.cpp
  LIBS tsswarm::controller tsswarm::protocol)
target_include_directories(test_controller_unit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
