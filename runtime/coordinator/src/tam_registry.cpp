#include "tsswarm/coordinator/tam_registry.hpp"

namespace tsswarm::coordinator {

TamRegistry::TamRegistry(const std::vector<std::string>& nis) {
  for (std::size_t i = 0; i < nis.size(); ++i) {
    TamRecord r;
    r.index = static_cast<int>(i);
    r.ni = nis[i];
    tams_.push_back(std::move(r));
  }
}

int TamRegistry::by_ni(const std::string& ni) const {
  for (const auto& t : tams_)
    if (t.ni == ni) return t.index;
  return -1;
}

int TamRegistry::by_address(std::uint64_t a) const {
  for (const auto& t : tams_)
    if (t.address && *t.address == a) return t.index;
  return -1;
}

bool TamRegistry::all_discovered() const {
  for (const auto& t : tams_)
    if (!t.address) return false;
  return true;
}

bool TamRegistry::all_reported() const {
  for (const auto& t : tams_)
    if (!t.last_report) return false;
  return true;
}

}  // namespace tsswarm::coordinator
