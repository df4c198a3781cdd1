#pragma once
// A golden vector of the RAB message codec (Mark I and Mark II layouts): a
// message, the four bytes written out by hand from the thesis's figure, and
// the sender type the message must decode as. make() builds a message with a
// lambda that sets its fields.
#include "tsswarm/controller/mark1_message.hpp"

namespace tsswarm::controller::mark1::testing {

struct Golden {
  const char* what;
  Message msg;
  hal::RabPayload bytes;
  Sender sender;
};

inline Message make(auto&& f) {
  Message m;
  f(m);
  return m;
}

}  // namespace tsswarm::controller::mark1::testing
