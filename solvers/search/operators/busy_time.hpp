#pragma once
// An arm's busy time (travel and work, no waiting) and how local edits of its sequence
// change it: the moves' delta bound. Travel times are symmetric; without return_home the
// path is open (no last edge home).
#include <cstddef>
#include <vector>

#include "model/instance.hpp"

namespace duet {

// Full pass over the sequence.
[[nodiscard]] double arm_busy_time(const Instance& instance, int arm, const std::vector<int>& s);

// Travel time of the edge into position q of s (q == s.size(): the edge home, 0 on an
// open path or an empty sequence).
[[nodiscard]] double edge_time(const Instance& instance, int arm, const std::vector<int>& s,
                               std::size_t q);

// Busy time added by doing task t between positions q - 1 and q of s.
[[nodiscard]] double insertion_cost(const Instance& instance, int arm, const std::vector<int>& s,
                                    std::size_t q, int t);

// Busy time saved by removing s[i] (its work included).
[[nodiscard]] double removal_cost(const Instance& instance, int arm, const std::vector<int>& s,
                                  std::size_t i);

}  // namespace duet
