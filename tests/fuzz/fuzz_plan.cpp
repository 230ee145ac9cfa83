// Fuzz target: the plan-file parser (read_plan_file, as `verify` and `plot` call it) against
// the fixed tests/data/tiny.json, then the verifier on every plan that parses (a plan file is
// user input to `duet verify`: it must answer, valid or not, within the per-input timeout). An
// accepted file must repeat no key and read back as written (ids, nodes, times).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "model/conflict.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "model/verify.hpp"
#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using namespace duet;

namespace {

struct Fixture {
  Instance instance = Instance::load(std::string(DUET_SOURCE_DIR) + "/tests/data/tiny.json");
  std::unique_ptr<ConflictRelation> relation;
  // read_plan_file reads a path: one scratch file per process, rewritten for every input.
  std::string path = "/tmp/duet-fuzz-plan-" + std::to_string(::getpid()) + ".json";
  Fixture() {
    ConflictOptions o;
    o.threads = 1;
    relation = std::make_unique<ConflictRelation>(instance, o);
  }
  ~Fixture() { std::remove(path.c_str()); }
  Fixture(const Fixture&) = delete;
  Fixture& operator=(const Fixture&) = delete;
};

// A node may be given as its id's text ("3", as on a command line); it reads back as a number.
bool is_id_text(const nlohmann::json& j) {
  return j.is_string() && j != "home";
}

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

int duet::fuzz::check_plan_input(const std::uint8_t* data, std::size_t size) {
  return fuzz::run([&] {
    Fixture& f = fixture();
    {
      std::ofstream out(f.path, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    const std::string text(reinterpret_cast<const char*>(data), size);
    fuzz::expect_input_errors([&] {
      const PlanFile file = read_plan_file(f.instance, f.path);
      fuzz::expect_no_error("verifying a parsed plan", [&] {
        (void)verify_schedule(f.instance, *f.relation, file.plan, file.schedule);
        fuzz::check_no_duplicate_keys(text);
        // What was read is what was written: ids, nodes and times (no silent wrap of an id).
        const auto given = nlohmann::json::parse(text);
        const auto back = plan_to_json(f.instance, file);
        (void)back.dump();
        for (const char* arm : {"A", "B"}) {
          const auto& ids = given.at("sequences").at(arm);
          for (std::size_t k = 0; k < ids.size(); ++k)
            if (ids[k] != back.at("sequences").at(arm)[k] && !is_id_text(ids[k]))
              fuzz::finding(std::string("sequences.") + arm + "[" + std::to_string(k) + "] " +
                            ids[k].dump() + " read as " + back.at("sequences").at(arm)[k].dump());
        }
        for (const char* arm : {"A", "B"}) {
          const auto& in = given.at("schedule").at(arm);
          const auto& out = back.at("schedule").at(arm);
          for (std::size_t k = 0; k < in.size(); ++k)
            for (const char* key : {"kind", "from", "to", "start", "end"})
              if (in[k].at(key) != out[k].at(key) && !is_id_text(in[k].at(key)))
                fuzz::finding(std::string("schedule.") + arm + "[" + std::to_string(k) + "]." +
                              key + " " + in[k].at(key).dump() + " read as " +
                              out[k].at(key).dump());
        }
      });
    });
  });
}
