tsswarm_add_test(NAME test_controller_unit LABEL unit
  SOURCES test_random_walk.cpp test_mark1_message.cpp test_mark1_protocols.cpp test_mark1_tail_search.cpp
  LIBS tsswarm::controller tsswarm::protocol)
target_include_directories(test_controller_unit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
tsswarm_add_test(NAME test_controller_mark2_unit LABEL unit
  SOURCES test_mark2_search.cpp test_mark2_message.cpp
  LIBS tsswarm::controller)
tsswarm_add_test(NAME test_controller_mark2_protocols LABEL unit
  SOURCES test_mark2_protocols.cpp
  LIBS tsswarm::controller tsswarm::protocol)
target_include_directories(test_controller_mark2_protocols PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
