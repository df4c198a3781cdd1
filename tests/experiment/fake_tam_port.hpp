#pragma once
// A TamPort that remembers what each TAM was told, for the experiment tests.
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "tsswarm/experiment/tam_port.hpp"

namespace tsswarm::experiment::testing {

class FakeTamPort final : public TamPort {
 public:
  void set_colour(int tam, hal::Colour c) override { colour[tam] = c; }
  void set_robot_byte(int tam, std::optional<std::uint8_t> b) override {
    byte[tam] = b;
    history[tam].push_back(b);
  }
  // The byte TAM `tam` repeats now (nullopt if silent or never set).
  std::optional<std::uint8_t> now(int tam) const {
    const auto it = byte.find(tam);
    return it == byte.end() ? std::nullopt : it->second;
  }

  std::map<int, hal::Colour> colour;
  std::map<int, std::optional<std::uint8_t>> byte;
  std::map<int, std::vector<std::optional<std::uint8_t>>> history;
};

}  // namespace tsswarm::experiment::testing
