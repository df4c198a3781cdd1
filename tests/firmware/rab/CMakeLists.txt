# Range-and-bearing board firmware logic (host build of firmware/rab/logic).
tsswarm_add_test(NAME test_rab_air LABEL unit SOURCES test_rab_air.cpp LIBS tsswarm_rab_logic)
tsswarm_add_test(NAME test_rab_codec LABEL unit SOURCES test_rab_codec.cpp test_rab_digital.cpp LIBS tsswarm_rab_logic)
tsswarm_add_test(NAME test_rab_geom LABEL unit SOURCES test_rab_geom.cpp LIBS tsswarm_rab_logic)
tsswarm_add_test(NAME test_rab_slave LABEL unit SOURCES test_rab_slave.cpp LIBS tsswarm_rab_logic)
