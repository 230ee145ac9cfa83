#pragma once
// The two local solvers of the layout NLP with fixed sequences (nlp.hpp): Ipopt (interior
// point, exact first derivatives, limited-memory quasi-Newton Hessian) and NLopt's SLSQP
// (sequential quadratic programming, dense BFGS), the second as an independent check of the
// first. Both stop on `stop` (Ipopt through its intermediate callback and max_cpu_time, SLSQP
// through its time limit and a forced stop from the objective).
#include <string>
#include <vector>

#include "core/status.hpp"
#include "core/termination.hpp"
#include "solvers/layout/nlp.hpp"

namespace duet {

struct LocalNlpOptions {
  double tolerance = 1e-8;    // Ipopt's tol; SLSQP's relative x and f tolerances are 1e-2 times it
  int max_iterations = 1000;  // Ipopt iterations; SLSQP evaluations are 20 times this
};

struct LocalNlpResult {
  std::vector<double> x;  // the NLP's variables at the end (the start when nothing better)
  double objective = 0.0;
  // Optimal: the solver converged to a local optimum (no global claim); Feasible: it
  // stopped with a feasible point short of convergence; TimeLimit / Interrupted / Infeasible.
  SolveStatus status = SolveStatus::Feasible;
  int iterations = 0;
  std::string message;  // the solver's own word for how it ended
  double seconds = 0.0;
};

LocalNlpResult solve_with_ipopt(const FixedSequenceNlp& nlp, const LocalNlpOptions& options,
                                const Termination& stop);
LocalNlpResult solve_with_slsqp(const FixedSequenceNlp& nlp, const LocalNlpOptions& options,
                                const Termination& stop);

// The largest violation of the NLP's bounds and constraints at x (0 when feasible).
double nlp_violation(const FixedSequenceNlp& nlp, const std::vector<double>& x);

}  // namespace duet
