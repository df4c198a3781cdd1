#pragma once
// LinkError: every failure of the dsPIC link and its transports. The text
// always names the device (e.g. "serial /dev/ttyS0: open: No such file or
// directory", "dsPIC on /dev/ttyS0: speaks link version 2, this host 1").
#include <stdexcept>
#include <string>

namespace tsswarm::lb {

class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "<what>: <strerror(errno)>" as a LinkError.
[[noreturn]] void throw_errno(const std::string& what);

}  // namespace tsswarm::lb
