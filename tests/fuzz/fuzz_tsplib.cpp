// Fuzz target: the TSPLIB parser (parse_tsplib, `duet bound --tsplib`). An accepted file must
// have finite coordinates and a name that `--json` can print (valid UTF-8), and a small one
// must become a routing problem (the distances `bound` uses) without an internal error.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "model/tsplib.hpp"
#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using namespace duet;

int duet::fuzz::check_tsplib_input(const std::uint8_t* data, std::size_t size) {
  return fuzz::run([&] {
    const std::string text(reinterpret_cast<const char*>(data), size);
    fuzz::expect_input_errors([&] {
      const TsplibInstance inst = parse_tsplib(text, "fuzz.tsp");
      fuzz::expect_no_error("accepted TSPLIB file", [&] {
        if (inst.x.size() != inst.y.size() || inst.x.empty())
          fuzz::finding("accepted TSPLIB file with " + std::to_string(inst.x.size()) + " nodes");
        for (std::size_t i = 0; i < inst.x.size(); ++i)
          if (!std::isfinite(inst.x[i]) || !std::isfinite(inst.y[i]))
            fuzz::finding("accepted TSPLIB file with a non-finite coordinate");
        (void)nlohmann::json({{"name", inst.name}}).dump();
      });
      // Distances can overflow (coordinates near 1e308): an InputError naming it is fine.
      if (inst.x.size() <= 200) (void)routing_from_tsplib(inst, 2);
    });
  });
}
