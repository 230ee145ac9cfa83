#pragma once
// An arm's busy time (travel and work, no waiting) and how local edits of its sequence
// change it: the moves' delta bound. Travel times are symmetric; without return_home the
// path is open (no last edge home).
//
// The edit functions take any sequence with size() and operator[] (std::vector<int>, or one of
// the views below), so that a move evaluates its delta on the sequence it would make without
// making it: the same arithmetic on the same values as on the edited vector.
#include <cstddef>
#include <vector>

#include "model/instance.hpp"

namespace duet {

// Full pass over the sequence.
[[nodiscard]] double arm_busy_time(const Instance& instance, int arm, const std::vector<int>& s);

// Views of an edited sequence, computed on access (the sequence itself is not changed).
struct Swapped {  // s with positions i and j exchanged
  const std::vector<int>& s;
  std::size_t i, j;
  [[nodiscard]] std::size_t size() const { return s.size(); }
  [[nodiscard]] bool empty() const { return s.empty(); }
  int operator[](std::size_t k) const { return s[k == i ? j : k == j ? i : k]; }
};
struct Reversed {  // s with positions i..j (inclusive) in reverse order
  const std::vector<int>& s;
  std::size_t i, j;
  [[nodiscard]] std::size_t size() const { return s.size(); }
  [[nodiscard]] bool empty() const { return s.empty(); }
  int operator[](std::size_t k) const { return s[k >= i && k <= j ? i + j - k : k]; }
};
struct Removed {  // s without position i
  const std::vector<int>& s;
  std::size_t i;
  [[nodiscard]] std::size_t size() const { return s.size() - 1; }
  [[nodiscard]] bool empty() const { return s.size() <= 1; }
  int operator[](std::size_t k) const { return s[k < i ? k : k + 1]; }
};
struct Replaced {  // s with task t at position q
  const std::vector<int>& s;
  std::size_t q;
  int t;
  [[nodiscard]] std::size_t size() const { return s.size(); }
  [[nodiscard]] bool empty() const { return s.empty(); }
  int operator[](std::size_t k) const { return k == q ? t : s[k]; }
};

namespace busy_detail {
inline int node(const ArmNodes& nodes, int task) {
  return nodes.node_of_task[static_cast<std::size_t>(task)];
}
inline double work(const Instance& instance, int task) {
  return instance.tasks()[static_cast<std::size_t>(task)].work.value();
}
}  // namespace busy_detail

// Travel time of the edge into position q of s (q == s.size(): the edge home, 0 on an
// open path or an empty sequence).
template <class Seq>
[[nodiscard]] double edge_time(const Instance& instance, int arm, const Seq& s, std::size_t q) {
  using busy_detail::node;
  if (q == s.size() && (s.empty() || !instance.return_home())) return 0.0;
  const ArmNodes& nodes = instance.nodes(arm);
  const int prev = q == 0 ? 0 : node(nodes, s[q - 1]);
  const int next = q == s.size() ? 0 : node(nodes, s[q]);
  return nodes.travel_time(prev, next).value();
}

// Busy time added by doing task t between positions q - 1 and q of s.
template <class Seq>
[[nodiscard]] double insertion_cost(const Instance& instance, int arm, const Seq& s, std::size_t q,
                                    int t) {
  using busy_detail::node;
  const ArmNodes& nodes = instance.nodes(arm);
  const int prev = q == 0 ? 0 : node(nodes, s[q - 1]);
  const int v = node(nodes, t);
  const double w = busy_detail::work(instance, t);
  if (q == s.size() && !instance.return_home()) return nodes.travel_time(prev, v).value() + w;
  const int next = q == s.size() ? 0 : node(nodes, s[q]);
  return nodes.travel_time(prev, v).value() + w + nodes.travel_time(v, next).value() -
         nodes.travel_time(prev, next).value();
}

// Busy time saved by removing s[i] (its work included).
template <class Seq>
[[nodiscard]] double removal_cost(const Instance& instance, int arm, const Seq& s, std::size_t i) {
  using busy_detail::node;
  const ArmNodes& nodes = instance.nodes(arm);
  const int prev = i == 0 ? 0 : node(nodes, s[i - 1]);
  const int v = node(nodes, s[i]);
  const double w = busy_detail::work(instance, s[i]);
  const bool last = i + 1 == s.size();
  if (last && !instance.return_home()) return nodes.travel_time(prev, v).value() + w;
  const int next = last ? 0 : node(nodes, s[i + 1]);
  return nodes.travel_time(prev, v).value() + w + nodes.travel_time(v, next).value() -
         nodes.travel_time(prev, next).value();
}

}  // namespace duet
