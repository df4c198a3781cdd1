# Unit tests of the sensor models (sim-hal/src/sensors), each against its
# formula on hand-built SenseContexts.
tsswarm_add_test(NAME test_sim_sensors LABEL unit NO_UNITY
  SOURCES proximity_test.cpp rab_test.cpp camera_test.cpp ground_test.cpp
  LIBS tsswarm::sim)
