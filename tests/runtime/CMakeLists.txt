# The robot runtime's tests (host and, through qemu-arm, the overo preset),
# one folder per area of runtime/linux-board.
tsswarm_optional_subdirectory(i2c)
tsswarm_optional_subdirectory(link)
tsswarm_optional_subdirectory(camera)
tsswarm_optional_subdirectory(robot)
