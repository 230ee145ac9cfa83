#include "model/tsplib.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// The first control byte of a line (tabs and a final CR of CRLF files are fine), or -1.
int control_byte(const std::string& raw) {
  const std::size_t n = !raw.empty() && raw.back() == '\r' ? raw.size() - 1 : raw.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto b = static_cast<unsigned char>(raw[k]);
    if ((b < 0x20 && b != '\t') || b == 0x7F) return b;
  }
  return -1;
}

[[noreturn]] void fail_at(const std::string& source, const std::string& what, int line) {
  throw TsplibError(source + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

}  // namespace

TsplibInstance parse_tsplib(const std::string& text, const std::string& source) {
  TsplibInstance inst;
  long dimension = -1;
  std::string weight_type;
  bool in_coords = false, saw_coords = false;
  std::vector<bool> have;
  long count = 0;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    // istream would read \x0b as a blank and keep \x1c in NAME: reject them all.
    if (const int b = control_byte(raw); b >= 0)
      fail_at(source,
              "control byte " + escape_bytes(std::string(1, static_cast<char>(b))) +
                  " in the line (only tabs and line ends are allowed)",
              line_no);
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line == "EOF") break;
    if (in_coords) {
      if (count == dimension) {
        in_coords = false;  // another section may follow; we only need the coordinates
      } else {
        std::istringstream ls(line);
        long id;
        double cx, cy;
        std::string extra;
        if (!(ls >> id >> cx >> cy) || (ls >> extra))
          fail_at(source, "malformed node line '" + printable(line) + "' (expected: id x y)",
                  line_no);
        if (id < 1 || id > dimension)
          fail_at(source,
                  "node id " + std::to_string(id) + " outside 1.." + std::to_string(dimension),
                  line_no);
        if (!(std::abs(cx) <= limits::kMaxTsplibCoordinate &&
              std::abs(cy) <= limits::kMaxTsplibCoordinate))
          fail_at(source,
                  "coordinate out of range (|x|, |y| <= " +
                      limits::text(limits::kMaxTsplibCoordinate) + ")",
                  line_no);
        const auto i = static_cast<std::size_t>(id - 1);
        if (have[i]) fail_at(source, "node " + std::to_string(id) + " listed twice", line_no);
        have[i] = true;
        inst.x[i] = cx;
        inst.y[i] = cy;
        ++count;
        continue;
      }
    }
    if (line.rfind("NODE_COORD_SECTION", 0) == 0) {
      if (dimension < 0) fail_at(source, "NODE_COORD_SECTION before DIMENSION", line_no);
      in_coords = saw_coords = true;
      continue;
    }
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      if (saw_coords) continue;  // e.g. DISPLAY_DATA_SECTION lines after the coordinates
      fail_at(source, "unexpected line '" + printable(line) + "'", line_no);
    }
    const std::string key = trim(line.substr(0, colon));
    const std::string value = trim(line.substr(colon + 1));
    if (key == "NAME") {
      // A label: kept, with bytes that are not UTF-8 written as \xNN so that it prints.
      inst.name = escape_bytes(value);
    } else if (key == "DIMENSION") {
      std::istringstream vs(value);
      std::string extra;
      if (!(vs >> dimension) || (vs >> extra) || dimension < 1)
        fail_at(source, "bad DIMENSION '" + printable(value) + "'", line_no);
      if (dimension > limits::kMaxTsplibDimension)
        fail_at(source,
                "DIMENSION " + std::to_string(dimension) + " above the limit of " +
                    std::to_string(limits::kMaxTsplibDimension) + " nodes",
                line_no);
      inst.x.assign(static_cast<std::size_t>(dimension), 0.0);
      inst.y.assign(static_cast<std::size_t>(dimension), 0.0);
      have.assign(static_cast<std::size_t>(dimension), false);
    } else if (key == "EDGE_WEIGHT_TYPE") {
      weight_type = value;
      if (weight_type != "EUC_2D")
        fail_at(source, "unsupported EDGE_WEIGHT_TYPE '" + printable(value) + "' (only EUC_2D)",
                line_no);
    }
  }
  if (dimension < 0) fail_at(source, "missing DIMENSION", 0);
  if (weight_type.empty()) fail_at(source, "missing EDGE_WEIGHT_TYPE", 0);
  if (!saw_coords) fail_at(source, "missing NODE_COORD_SECTION", 0);
  if (count < dimension)
    fail_at(source,
            "truncated NODE_COORD_SECTION: " + std::to_string(count) + " of " +
                std::to_string(dimension) + " nodes",
            0);
  if (inst.name.empty()) inst.name = escape_bytes(source);
  return inst;
}

TsplibInstance read_tsplib(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_tsplib(ss.str(), path);
}

RoutingProblem routing_from_tsplib(const TsplibInstance& inst, int vehicles) {
  if (vehicles < 1) throw UsageError("--vehicles", "must be >= 1");
  const std::size_t m = inst.x.size();
  VehicleData v;
  v.travel.assign(m, std::vector<double>(m, 0.0));
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b)
      v.travel[a][b] = std::hypot(inst.x[a] - inst.x[b], inst.y[a] - inst.y[b]);
  std::vector<VehicleData> all(static_cast<std::size_t>(vehicles), v);
  return RoutingProblem(std::move(all), std::vector<double>(m - 1, 0.0), true);
}

}  // namespace duet
