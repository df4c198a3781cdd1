#include "mark1_perception.hpp"

#include <algorithm>

namespace tsswarm::controller::mark1 {

namespace {

// LEDs of one robot are within 3.5 cm of each other (3 LEDs on a 2 cm
// circle); blobs of the same colour closer than this are one robot.
constexpr double kClusterCm = 4.5;

hal::Colour role_colour(Sender s) {
  switch (s) {
    case Sender::guardian: return hal::Colour::cyan;
    case Sender::link: return hal::Colour::yellow;
    case Sender::tail: return hal::Colour::magenta;
    case Sender::runner: return hal::Colour::off;
  }
  return hal::Colour::off;
}

}  // namespace

void Perception::update(std::span<const hal::RabPacket> packets, std::span<const hal::Blob> blobs) {
  heard.clear();
  robots.clear();
  tams.clear();
  foreign_packets = 0;

  // Camera: cluster robot LEDs; TAM LEDs are single blobs.
  struct Acc {
    hal::Colour c;
    V2 sum;
    V2 first;
    int n;
  };
  std::vector<Acc> acc;
  for (const auto& b : blobs) {
    if (!(b.distance_cm >= 0) || !std::isfinite(b.angle_rad)) continue;
    const V2 p = V2::polar(b.distance_cm, b.angle_rad);
    if (!is_chain_colour(b.colour)) {
      if (b.colour != hal::Colour::off) tams.push_back({b.colour, p, b.distance_cm, b.angle_rad, -1});
      continue;
    }
    bool joined = false;
    for (auto& a : acc)
      if (a.c == b.colour && (a.first - p).norm() < kClusterCm) {
        a.sum = a.sum + p;
        ++a.n;
        joined = true;
        break;
      }
    if (!joined) acc.push_back({b.colour, p, p, 1});
  }
  for (const auto& a : acc) {
    const V2 c = a.sum * (1.0 / a.n);
    robots.push_back({a.c, c, c.norm(), c.angle(), -1});
  }
  const auto nearer = [](const Seen& a, const Seen& b) { return a.distance_cm < b.distance_cm; };
  std::stable_sort(robots.begin(), robots.end(), nearer);
  std::stable_sort(tams.begin(), tams.end(), nearer);

  // RAB: decode, then match each chain member's message with a camera robot
  // of its role colour by bearing, one to one, smallest bearing error first.
  for (const auto& pk : packets) {
    const auto m = decode(pk.data, layout);
    if (!m || !(pk.range_cm >= 0) || !std::isfinite(pk.bearing_rad)) {
      ++foreign_packets;
      continue;
    }
    // A sender repeats its payload several times per step: keep one copy.
    bool dup = false;
    for (const auto& h : heard)
      if (h.msg == *m) dup = true;
    if (dup) continue;
    heard.push_back({*m, sender(*m), V2::polar(pk.range_cm, pk.bearing_rad), pk.range_cm, pk.bearing_rad, false});
  }
  struct Pair {
    double err;
    std::size_t h, r;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < heard.size(); ++i) {
    const hal::Colour rc = role_colour(heard[i].from);
    if (rc == hal::Colour::off) continue;
    for (std::size_t j = 0; j < robots.size(); ++j) {
      if (robots[j].colour != rc) continue;
      const double da = std::abs(wrap_pi(robots[j].angle_rad - heard[i].bearing_rad));
      if (da <= kMatchRad) pairs.push_back({da, i, j});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.err < b.err; });
  std::vector<char> h_used(heard.size(), 0), r_used(robots.size(), 0);
  for (const auto& pr : pairs) {
    if (h_used[pr.h] || r_used[pr.r]) continue;
    h_used[pr.h] = r_used[pr.r] = 1;
    Heard& h = heard[pr.h];
    Seen& s = robots[pr.r];
    s.heard = static_cast<int>(pr.h);
    h.pos = s.pos;
    h.range_cm = s.distance_cm;
    h.bearing_rad = s.angle_rad;
    h.seen = true;
  }
}

const Seen* Perception::seen_near(V2 pos, hal::Colour colour, double tolerance_cm) const {
  const Seen* best = nullptr;
  double bd = tolerance_cm;
  for (const auto& s : robots)
    if (s.colour == colour) {
      const double d = (s.pos - pos).norm();
      if (d <= bd) {
        bd = d;
        best = &s;
      }
    }
  return best;
}

}  // namespace tsswarm::controller::mark1
