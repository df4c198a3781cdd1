// toml++'s implementation for the robot runtime, compiled once here: the
// camera calibration and the robot configuration include toml++ with
// TOML_HEADER_ONLY=0 (declarations only) and link this library
// (runtime/linux-board/CMakeLists.txt). Debian ships no armhf toml++ library,
// and the static robot binary needs none.
#include <toml++/toml.h>
