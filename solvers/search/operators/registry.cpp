#include "solvers/search/operators/registry.hpp"

namespace duet {

// Each defined in its own file of this folder.
std::unique_ptr<LocalMove> make_relocate(const Instance& instance);
std::unique_ptr<LocalMove> make_swap(const Instance& instance);
std::unique_ptr<LocalMove> make_reverse(const Instance& instance);
std::unique_ptr<LocalMove> make_hand_over(const Instance& instance);
std::unique_ptr<LocalMove> make_exchange(const Instance& instance);

std::vector<std::unique_ptr<LocalMove>> local_search_moves(const Instance& instance) {
  std::vector<std::unique_ptr<LocalMove>> moves;
  moves.push_back(make_relocate(instance));
  moves.push_back(make_swap(instance));
  moves.push_back(make_reverse(instance));
  moves.push_back(make_hand_over(instance));
  moves.push_back(make_exchange(instance));
  return moves;
}

}  // namespace duet
