# runtime/linux-board/i2c: the I2C bus layer (i2c-dev, socket bench bus, fake
# bus with register models), the drivers on it (range and bearing, ground
# sensor, RGB LEDs), the calibration tools and the model server
# (docs/runtime/i2c.md). Built on the host and by the overo preset.
add_library(tsswarm_lb_i2c STATIC
  src/i2c_bus.cpp
  src/linux_i2c_bus.cpp
  src/socket_i2c_bus.cpp
  src/open_bus.cpp
  src/fake_i2c_bus.cpp
  src/device_models.cpp
  src/ticker.cpp
  src/rab_driver.cpp
  src/ground_sensor_driver.cpp
  src/rgb_led_driver.cpp
  src/calibration_file.cpp
  src/calibration.cpp
  src/model_bench.cpp)
target_include_directories(tsswarm_lb_i2c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tsswarm_lb_i2c PUBLIC tsswarm::hal tsswarm::protocol tsswarm_rab_logic Threads::Threads)
tsswarm_warnings(tsswarm_lb_i2c)

foreach(tool IN ITEMS tsswarm-i2c-model-server tsswarm-calibrate-rab tsswarm-calibrate-ground)
  string(REPLACE "tsswarm-" "" src ${tool})
  string(REPLACE "-" "_" src ${src})
  add_executable(${tool} tools/${src}.cpp)
  target_link_libraries(${tool} PRIVATE tsswarm_lb_i2c)
  tsswarm_warnings(${tool})
  if(TSSWARM_STATIC_ROBOT AND DEFINED TSSWARM_STATIC_LINK_OPTIONS)
    target_link_options(${tool} PRIVATE ${TSSWARM_STATIC_LINK_OPTIONS})
  endif()
endforeach()
