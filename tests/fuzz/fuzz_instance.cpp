// Fuzz target: the instance parser (Instance::from_text), what every command reads first.
// An accepted instance must repeat no key, keep its task ids and coordinates as given, give finite,
// non-negative travel times (the routing relaxation and the solvers rely on it) and write a
// canonical JSON (export, the cache key) that dumps as valid UTF-8 and reads back as the same
// instance.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/instance.hpp"
#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using namespace duet;

int duet::fuzz::check_instance_input(const std::uint8_t* data, std::size_t size) {
  return fuzz::run([&] {
    const std::string text(reinterpret_cast<const char*>(data), size);
    fuzz::expect_input_errors([&] {
      const Instance inst = Instance::from_text(text);
      fuzz::expect_no_error("accepted instance", [&] {
        for (int a = 0; a < inst.num_arms(); ++a)
          for (const double t : inst.nodes(a).travel)
            if (!std::isfinite(t) || t < 0.0)
              fuzz::finding("accepted instance with travel time " + std::to_string(t));
        fuzz::check_no_duplicate_keys(text);
        // Every task keeps the id and coordinates it was given (no silent wrap or rounding).
        const auto given = nlohmann::json::parse(text).at("tasks");
        for (std::size_t k = 0; k < given.size(); ++k) {
          const Task& t = inst.tasks()[k];
          if (given[k].at("id") != nlohmann::json(t.id))
            fuzz::finding("task id " + given[k].at("id").dump() + " read as " +
                          std::to_string(t.id));
          if (given[k].at("x") != nlohmann::json(t.point.x()) ||
              given[k].at("y") != nlohmann::json(t.point.y()))
            fuzz::finding("task coordinates changed on reading: " + given[k].dump());
        }
        const std::string canonical = inst.to_json().dump();
        const Instance back = Instance::from_text(canonical);
        if (back.fingerprint() != inst.fingerprint())
          fuzz::finding("canonical JSON reads back as another instance");
      });
    });
  });
}
