# runtime/linux-board: hal/ on the e-puck's Gumstix Overo (README.md).
# One folder per area, each its own library:
#   i2c/     the I2C bus (i2c-dev) and the drivers on it: range and bearing,
#            ground sensor, RGB LEDs
#   link/    the serial (termios) and CAN (SocketCAN) transports and the dsPIC
#            link client: proximity, wheels, ring LEDs, the IR link to TAMs
#   camera/  V4L2/OpenCV capture and the omnidirectional blob detector
#   robot/   configuration, the 100 ms loop, the composition root
#            (tsswarm-robot), the lab tools
tsswarm_optional_subdirectory(i2c)
tsswarm_optional_subdirectory(link)
tsswarm_optional_subdirectory(camera)
tsswarm_optional_subdirectory(robot)
