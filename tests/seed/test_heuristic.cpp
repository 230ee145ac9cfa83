// The partially asynchronous heuristic against the seed paper's worked numbers.
#include <catch2/catch.hpp>

#include "solvers/seed/paper_heuristic.hpp"

using namespace duet;

namespace {
auto always = [](int, int) { return true; };
}

TEST_CASE("Fig. 2(a): the early start saves 1.2 s over two steps", "[seed][fast]") {
  // t_A(k) = 2.0, t_B(k) = 3.5, t_A(k+1) = 4.0, t_B(k+1) = 2.8.
  const PaperTiming r = partially_asynchronous({{{2.0, 4.0}, {3.5, 2.8}}}, always);
  // After the shift: st_A(k+1) + t_A(k+1) = 6.0, st_B(k+1) + t_B(k+1) = 6.3.
  CHECK(r.st[0][1] == Approx(2.0));
  CHECK(r.st[1][1] == Approx(3.5));
  CHECK(r.d[0][0] == 0.0);
  CHECK(r.d[1][0] == 0.0);
  CHECK(r.d[0][1] == Approx(0.3));
  CHECK(r.d[1][1] == Approx(0.0).margin(1e-12));
  CHECK(r.end == Approx(6.3));  // instead of 3.5 + 4.0 = 7.5 synchronized
  CHECK(r.desynchronized() == 1);
  CHECK(r.exceptional == 0);
}

TEST_CASE("Tables 1 and 2: the value of Eq. (3) in the four cases", "[seed][fast]") {
  // (d_A(k), d_B(k), d_A(k+1), d_B(k+1)) -> Eq. (3)
  CHECK(saving_condition(1.5, 0, 0, 1.2) == Approx(1.8));  // I
  CHECK(saving_condition(1.5, 0, 0, 0) == 0.0);            // II
  CHECK(saving_condition(0, 0, 1.5, 1.2) == 0.0);          // III
  CHECK(saving_condition(0, 1.2, 1.5, 0) == Approx(1.8));  // IV
}

TEST_CASE("Case I and its mirror IV shift the waiting arm; II does not shift", "[seed][fast]") {
  // IV: B waits at k (1.2 s), A at k+1 (1.5 s): B starts its k+1 move early.
  const PaperTiming iv = partially_asynchronous({{{3.5, 2.5}, {2.3, 4.0}}}, always);
  CHECK(iv.st[1][1] == Approx(2.3));
  CHECK(iv.end == Approx(6.3));
  CHECK(iv.d[0][1] == Approx(0.3));
  // II: nobody waits at k+1, nothing to gain.
  const PaperTiming ii = partially_asynchronous({{{2.0, 3.0}, {3.5, 3.0}}}, always);
  CHECK(ii.desynchronized() == 0);
  CHECK(ii.end == Approx(6.5));
}

TEST_CASE("the collision check refuses the early start", "[seed][fast]") {
  int asked_k = -1, asked_pi = -1;
  const PaperTiming r = partially_asynchronous({{{2.0, 4.0}, {3.5, 2.8}}}, [&](int k, int pi) {
    asked_k = k;
    asked_pi = pi;
    return false;
  });
  CHECK(asked_k == 0);
  CHECK(asked_pi == 0);  // A waited at k: it is A's move k+1 that would start early
  CHECK(r.rejected == 1);
  CHECK(r.end == Approx(7.5));
  CHECK(r.desynchronized() == 0);
}

TEST_CASE("the exceptional case, Eq. (8)-(11), built by hand", "[seed][fast]") {
  // A waits 3.0 s at k, longer than its move k+1 (1.5 s): Eq. (8) holds.
  const PaperTiming r = partially_asynchronous({{{1.0, 1.5, 1.0}, {4.0, 0.5, 1.0}}}, always);
  CHECK(r.exceptional == 1);
  // Eq. (9): d_A(k) = st_B(k+1) - st_A(k) - t_A(k) - t_A(k+1) = 4 - 0 - 1 - 1.5.
  CHECK(r.d[0][0] == Approx(1.5));
  // Eq. (10): d_A(k+1) = t_B(k+1); Eq. (11): B does not wait at k or k+1.
  CHECK(r.d[0][1] == Approx(0.5));
  CHECK(r.d[1][0] == 0.0);
  CHECK(r.d[1][1] == 0.0);
  // A's move k+1 ends exactly when B's move k ends; both meet again at the end of k+1.
  CHECK(r.st[0][1] + 1.5 == Approx(4.0));
  CHECK(r.st[0][2] == Approx(4.5));
  CHECK(r.st[1][2] == Approx(4.5));
  CHECK(r.end == Approx(5.5));  // synchronized: 4.0 + 1.5 + 1.0 = 6.5
}

TEST_CASE("the heuristic never lengthens a synchronized timing", "[seed]") {
  // Random step times with random refusals: END <= the synchronized sum, always.
  std::uint64_t x = 12345;
  auto next = [&] {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(x >> 11) * 0x1.0p-53;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const int m = 1 + static_cast<int>(next() * 12);
    std::array<std::vector<double>, kPaperArms> t;
    double sync = 0.0;
    for (int k = 0; k < m; ++k) {
      t[0].push_back(next() < 0.15 ? 0.0 : next() * 3);
      t[1].push_back(next() < 0.15 ? 0.0 : next() * 3);
      sync += std::max(t[0].back(), t[1].back());
    }
    const PaperTiming r = partially_asynchronous(t, [&](int, int) { return next() < 0.7; });
    CHECK(r.end <= sync + 1e-9);
    for (int a = 0; a < kPaperArms; ++a)
      for (int k = 0; k < m; ++k)
        CHECK(r.d[a][k] >= -1e-12);  // nobody starts before its last move ends
  }
}
