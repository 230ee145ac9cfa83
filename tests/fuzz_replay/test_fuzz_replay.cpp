// The committed fuzz corpora (tests/fuzz/corpus/TARGET/: seeds and fixed findings, finding_*)
// replayed through the fuzz targets' own checks (tests/fuzz/fuzz_checks.hpp), so that every
// test run, the sanitizer build's included, checks each fixed finding again: any finding
// (fuzz_common.hpp: an exception other than an InputError, a long or control-byte message, a
// wrong optimum...) fails, a crash or a sanitizer report aborts. A corpus directory that is
// missing, holds fewer files than it did, or that no check replays fails too.
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/support.hpp"

namespace {

struct Target {
  const char* name;
  int (*check)(const std::uint8_t*, std::size_t);
  std::size_t min_files;  // at least the seeds and findings committed so far
};

const Target kTargets[] = {
    {"instance", duet::fuzz::check_instance_input, 14},
    {"plan", duet::fuzz::check_plan_input, 11},
    {"timed_event", duet::fuzz::check_timed_event_input, 11},
    {"multi_chain", duet::fuzz::check_multi_chain_input, 21},
    {"tsplib", duet::fuzz::check_tsplib_input, 7},
    {"cache", duet::fuzz::check_cache_input, 7},
};

std::string corpus_dir() {
  return duet::test::source_path("tests/fuzz/corpus");
}

}  // namespace

TEST_CASE("fuzz corpora: every committed input passes its target's check", "[model][fuzz][fast]") {
  // DUET_FUZZ_MESSAGES=0 or DUET_FUZZ_KNOWN would let findings pass: the replay runs every check.
  REQUIRE(duet::fuzz::check_messages());
  REQUIRE_FALSE(duet::fuzz::is_known(""));
  for (const Target& t : kTargets) {
    const std::filesystem::path dir = corpus_dir() + "/" + t.name;
    INFO("corpus " << dir.string());
    REQUIRE(std::filesystem::is_directory(dir));
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
    CHECK(files.size() >= t.min_files);
    for (const auto& f : files) {
      INFO("input " << f.string());
      const std::string text = duet::test::read_text(f.string());
      std::string found;
      try {
        t.check(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
      } catch (const duet::fuzz::Finding& e) {
        found = e.what;
      }
      CHECK(found == "");
    }
  }
}

TEST_CASE("fuzz corpora: every corpus directory is replayed", "[model][fuzz][fast]") {
  std::set<std::string> replayed, present;
  for (const Target& t : kTargets) replayed.insert(t.name);
  for (const auto& e : std::filesystem::directory_iterator(corpus_dir()))
    if (e.is_directory()) present.insert(e.path().filename().string());
  CHECK(present == replayed);
}
