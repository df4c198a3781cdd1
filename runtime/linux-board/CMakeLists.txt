# runtime/linux-board: hal/ on the e-puck's Gumstix Overo (README.md).
# One folder per area, each its own library:
#   i2c/     the I2C bus (i2c-dev) and the drivers on it: range and bearing,
#            ground sensor, RGB LEDs
#   link/    the serial (termios) and CAN (SocketCAN) transports and the dsPIC
#            link client: proximity, wheels, ring LEDs, the IR link to TAMs
#   camera/  V4L2/OpenCV capture and the omnidirectional blob detector
#   robot/   configuration, the 100 ms loop, the composition root
#            (tsswarm-robot), the lab tools

# toml++ (camera calibration, robot configuration): Debian's package is a
# shared library for the host only (no armhf build), so the runtime compiles
# the parser itself, once: tsswarm_lb_toml (toml/toml_parser.cpp with
# TOML_IMPLEMENTATION); its users see the declarations only
# (TOML_HEADER_ONLY=0). The headers are reached through a link in the build
# tree, never -isystem /usr/include, which would shadow the cross compiler's
# libc. Link it PRIVATE: the definitions must match in every user.
find_path(TSSWARM_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
set(_tsswarm_tomlpp_dir ${CMAKE_CURRENT_BINARY_DIR}/tomlpp-include)
if(NOT EXISTS ${_tsswarm_tomlpp_dir}/toml++)
  file(MAKE_DIRECTORY ${_tsswarm_tomlpp_dir})
  file(CREATE_LINK ${TSSWARM_TOMLPP_INCLUDE_DIR}/toml++ ${_tsswarm_tomlpp_dir}/toml++ SYMBOLIC)
endif()
add_library(tsswarm_lb_toml STATIC toml/toml_parser.cpp)
target_include_directories(tsswarm_lb_toml SYSTEM PUBLIC ${_tsswarm_tomlpp_dir})
target_compile_definitions(tsswarm_lb_toml PUBLIC TOML_HEADER_ONLY=0 TOML_EXCEPTIONS=1 TOML_ENABLE_FORMATTERS=0)
set_source_files_properties(toml/toml_parser.cpp PROPERTIES COMPILE_DEFINITIONS TOML_IMPLEMENTATION)
tsswarm_warnings(tsswarm_lb_toml)

tsswarm_optional_subdirectory(i2c)
tsswarm_optional_subdirectory(link)
tsswarm_optional_subdirectory(camera)
tsswarm_optional_subdirectory(robot)
