#include "tsswarm/controller/mark2_search.hpp"

#include <stdexcept>
#include <string>

namespace tsswarm::controller::mark2 {

int factorial(int m) {
  if (m < 1 || m > kMaxTasks)
    throw std::invalid_argument("Mark II search: m = " + std::to_string(m) + " (1.." + std::to_string(kMaxTasks) + ")");
  int f = 1;
  for (int i = 2; i <= m; ++i) f *= i;
  return f;
}

std::array<int, kMaxTasks> candidate(int m, int upi) {
  const int n = factorial(m);
  if (upi < 0 || upi >= n)
    throw std::invalid_argument("Mark II search: UPI " + std::to_string(upi) + " outside 0.." + std::to_string(n - 1));
  // Lexicographic unranking (factorial number system): the first position
  // takes the (upi / (m-1)!)-th smallest label left, and so on.
  std::array<int, kMaxTasks> left{};
  for (int i = 0; i < m; ++i) left[static_cast<std::size_t>(i)] = i;
  std::array<int, kMaxTasks> out{};
  int rest = upi, remaining = m;
  for (int pos = 0; pos < m; ++pos) {
    const int block = factorial(remaining) / remaining;  // (remaining - 1)!
    const int k = rest / block;
    rest %= block;
    out[static_cast<std::size_t>(pos)] = left[static_cast<std::size_t>(k)];
    for (int j = k; j + 1 < remaining; ++j) left[static_cast<std::size_t>(j)] = left[static_cast<std::size_t>(j + 1)];
    --remaining;
  }
  for (int pos = m; pos < kMaxTasks; ++pos) out[static_cast<std::size_t>(pos)] = -1;
  return out;
}

int position(int m, int upi, int label) {
  if (label < 0 || label >= m)
    throw std::invalid_argument("Mark II search: label " + std::to_string(label) + " outside 0.." +
                                std::to_string(m - 1));
  const auto c = candidate(m, upi);
  for (int pos = 0; pos < m; ++pos)
    if (c[static_cast<std::size_t>(pos)] == label) return pos;
  return -1;  // unreachable: c is a permutation of 0..m-1
}

int m4pi_delta(int a, int b) {
  const int d = ((b - a) % 4 + 4) % 4;
  return d == 3 ? -1 : d;
}

GuardianSearch::GuardianSearch(int m, int label) : m_(m), label_(label) {
  if (m < 3 || m > kMaxTasks)
    throw std::invalid_argument("Mark II search: m = " + std::to_string(m) + " (3.." + std::to_string(kMaxTasks) + ")");
  if (label < 0 || label >= m)
    throw std::invalid_argument("Mark II search: label " + std::to_string(label) + " outside 0.." +
                                std::to_string(m - 1));
}

int GuardianSearch::upi() const { return static_cast<int>(switches_ % factorial(m_)); }

bool GuardianSearch::on_ring(int m4pi, bool solved) {
  const int d = m4pi_delta(this->m4pi(), m4pi);
  if (d == 0) {
    if (solved) solved_ = true;
    return false;
  }
  if (d != 1 || solved_) return false;
  ++switches_;
  solved_ = solved;
  return true;
}

GuardianSearch::Outcome GuardianSearch::on_report(int m4pi, bool right) {
  if (solved_ || m4pi != this->m4pi()) return Outcome::ignored;
  if (right) {
    solved_ = true;
    return Outcome::solved;
  }
  ++switches_;
  return Outcome::switched;
}

RunnerSearch::Visit RunnerSearch::at_guardian(int g_m4pi, int g_cnd) {
  if (m4pi < 0 || m4pi_delta(m4pi, g_m4pi) > 0) {
    m4pi = g_m4pi;
    cnt = 0;
  } else if (m4pi_delta(m4pi, g_m4pi) < 0) {
    return Visit::pass;
  }
  return g_cnd == cnt ? Visit::perform : Visit::pass;
}

}  // namespace tsswarm::controller::mark2
