#pragma once
// The unpruned exact algorithm (every grid state processed), the tests' reference.
#include "model/timed_event.hpp"

namespace duet {

double reference_makespan(const TimedEventProblem& problem);

}  // namespace duet
