// link_error.cpp: see link_error.hpp.
#include "tsswarm/lb/link/link_error.hpp"

#include <cerrno>
#include <cstring>

namespace tsswarm::lb {

void throw_errno(const std::string& what) {
  const int e = errno;
  throw LinkError(what + ": " + std::strerror(e));
}

}  // namespace tsswarm::lb
