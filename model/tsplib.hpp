#pragma once
// TSPLIB reader (NODE_COORD_SECTION, EDGE_WEIGHT_TYPE EUC_2D) and the mTSPLib reading of a
// TSPLIB file as a routing relaxation: node 1 is the shared depot of every vehicle, every
// other node a task any vehicle may serve with work 0, distances exact Euclidean (no
// TSPLIB rounding, as the mTSPLib benchmark computes them).
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "model/routing.hpp"

namespace duet {

struct TsplibInstance {
  std::string name;
  std::vector<double> x, y;  // node i (TSPLIB number i+1)
};

// Parses TSPLIB text; `source` names the input in errors. Throws TsplibError with a
// one-line message ("SOURCE:LINE: ...") on a control byte in a line (tabs and CR LF are
// fine), a missing or bad DIMENSION (at most limits::kMaxTsplibDimension), an unsupported
// EDGE_WEIGHT_TYPE, a missing NODE_COORD_SECTION, a malformed, duplicate or out-of-range
// node line (|x|, |y| <= limits::kMaxTsplibCoordinate), or a truncated coordinate section.
// Bytes of NAME that are not UTF-8 are kept as the text \xNN (the name is printed as JSON).
TsplibInstance parse_tsplib(const std::string& text, const std::string& source);
// Reads and parses a file ("cannot read PATH" if it cannot be opened).
TsplibInstance read_tsplib(const std::string& path);

// K >= 1 identical vehicles sharing node 1 as depot (throws UsageError otherwise).
RoutingProblem routing_from_tsplib(const TsplibInstance& inst, int vehicles);

}  // namespace duet
