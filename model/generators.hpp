#pragma once
// Instance generators: the default paper102 cell (model.md section 6), random cells of the
// same arms for scaling studies, cells whose tool assignment forces the arms to cross
// (`cross`), and cells of K arms of the same geometry: in a row along a board (`line`) or around
// a square table (`table`).
#include <cstdint>
#include <string_view>
#include <vector>

#include "model/instance.hpp"

namespace duet {

// The two arms of paper102 (bases, links, radii, limits, dynamics, homes).
std::vector<ArmModel> paper102_arms();

// model.md section 6, exactly.
Instance paper102();

// `tasks` points drawn uniformly (duet::Rng, `seed`) from the work table y >= 150 mm,
// |x| <= 1050 mm, y <= 750 mm, kept only where at least one arm reaches the point and
// every reaching arm's pose there clears the other arm's base disc (a task pose that
// hits the other base could never be served). Then `restricted` (a fraction in [0, 1])
// of the tasks, chosen at random, are given to one arm only, chosen at random among the
// arms that reach it.
Instance random_cell(int tasks, std::uint64_t seed, double restricted);

// Cells where collisions decide the makespan: `tasks` points drawn uniformly (duet::Rng, `seed`)
// from the band between paper102's arms, |x| <= band / 2 mm, 300 <= y <= 650 mm, kept where both
// arms reach them (each with a pose that clears the other's base, as in random_cell). Then a
// fraction `cross` (in [0, 1]) of the tasks, at random, go to the arm on the far side, the one
// whose base is farther (x > 0 to A, x < 0 to B), as a cell with one tool per arm often is: the
// arms must reach past each other. The other tasks stay open to both.
Instance cross_cell(int tasks, std::uint64_t seed, double cross, double band);

// `arms` (2..kMaxArms) arms of paper102's geometry in a row, bases 600 mm apart on y = 0 (as
// paper102's), named A, B, ...: the first is paper102's A and the last paper102's B (moved
// along x); the arms between are A's kind (elbow negative, q1 in [-60, 240] deg) with their
// home straight ahead beyond the board (tool at base + (0, 700) mm: a move from a home behind
// the base swings the tool through the neighbour's base). `tasks` points are drawn uniformly from
// the board in front, 250 <= y <= 650 mm and from 340 mm left of the first base to 340 mm
// right of the last. A task may be served by each arm within 450 mm in x of it that reaches
// it (and whose pose clears the other bases): next to a base only that arm, between two
// neighbours both (their shared middle region, 300 mm wide); never two arms apart. Then
// `restricted` (a fraction in [0, 1]) of the shared tasks, at random, go to one of the two, and
// a further fraction `cross` of them to the far one of the two (the neighbour whose base is
// farther: it must reach past the nearer arm); restricted + cross <= 1.
Instance line_cell(int arms, int tasks, std::uint64_t seed, double restricted, double cross = 0.0);

// Four arms of paper102's geometry around a square table of side 900 mm centred at the
// origin, each base 650 mm from the centre facing it, in the middle of a side (A at the
// bottom, then counterclockwise); each arm is paper102's A turned about its base (home at its
// left, elbow negative). Tasks drawn uniformly from the table; an arm may serve a task it
// reaches (clearing the other bases) no more than 150 mm farther from its base than the
// nearest base is: each arm has its own side, neighbours share the bands between, and all
// four the middle. Then `restricted` of the shared tasks go to one of their arms at random.
Instance table_cell(int arms, int tasks, std::uint64_t seed, double restricted);

// The generators as one table, which `duet generate NAME` and a sweep spec's "generate" call
// (bench/generator_calls.hpp) both read: a new generator is one row here.
struct GeneratorArgs {
  int arms = 0;  // the generator's default_arms unless given
  int tasks = 100;
  std::uint64_t seed = 1;
  double restricted = 0.0;
  double cross = 0.0;   // the generator's default_cross unless given
  double band = 500.0;  // mm
};
struct Generator {
  std::string_view name = {};
  std::string_view help = {};
  bool random = false;   // takes --tasks and --seed
  int default_arms = 0;  // takes --arms when > 0
  std::string_view arms_help = {};
  std::string_view restricted_help = {};  // takes --restricted unless empty
  std::string_view cross_help = {};       // takes --cross unless empty
  double default_cross = 0.0;
  bool band = false;  // takes --band
  Instance (*make)(const GeneratorArgs& args) = nullptr;
};
const std::vector<Generator>& generators();

}  // namespace duet
