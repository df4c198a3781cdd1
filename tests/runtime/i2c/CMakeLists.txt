# Tests of runtime/linux-board/i2c (docs/runtime/i2c.md): host and, under
# qemu-arm, the overo preset.
tsswarm_add_test(NAME test_lb_i2c_bus LABEL unit
  SOURCES test_i2c_bus.cpp test_device_models.cpp test_calibration_file.cpp
  LIBS tsswarm_lb_i2c TIMEOUT 60)
tsswarm_add_test(NAME test_lb_i2c_drivers LABEL component
  SOURCES test_rab_driver.cpp test_rab_faults.cpp test_rab_air.cpp test_ground_leds.cpp test_calibration_tools.cpp
  LIBS tsswarm_lb_i2c TIMEOUT 120)
tsswarm_add_test(NAME test_lb_i2c_socket LABEL component
  SOURCES test_socket_bus.cpp
  LIBS tsswarm_lb_i2c TIMEOUT 60)
