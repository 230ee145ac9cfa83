#include "model/conflict_cache.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hash.hpp"

namespace duet {
namespace {

constexpr char kMagic[8] = {'D', 'U', 'E', 'T', 'R', 'E', 'L', '1'};

struct Header {
  char magic[8];
  std::uint64_t key;
  std::uint64_t states_a;
  std::uint64_t states_b;
  std::uint64_t words;
  std::uint64_t checksum;  // FNV-1a of the payload
};

std::uint64_t checksum(const std::vector<std::uint64_t>& words) {
  return Hasher().bytes(words.data(), words.size() * sizeof(std::uint64_t)).digest();
}

// Reads and checks a cache file; returns the reason on rejection.
std::string read_cache(const std::string& path, const ConflictRelation::Layout& layout,
                       std::uint64_t key, std::vector<std::uint64_t>& out) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return "missing";
  // A FIFO would block the read and a folder cannot be one; both are rebuilt around.
  if (!std::filesystem::is_regular_file(status)) return "not a regular file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return "unreadable";
  return read_relation_cache(in, layout, key, out);
}

void write_cache(const std::string& path, const ConflictRelation& rel, std::uint64_t key) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.key = key;
  h.states_a = rel.states(0);
  h.states_b = rel.states(1);
  h.words = rel.bits().size();
  h.checksum = checksum(rel.bits());
  std::string bytes(sizeof h + rel.bits().size() * sizeof(std::uint64_t), '\0');
  std::memcpy(bytes.data(), &h, sizeof h);
  std::memcpy(bytes.data() + sizeof h, rel.bits().data(),
              rel.bits().size() * sizeof(std::uint64_t));
  try {
    write_file_atomic(path, bytes);  // readers see the old file or the whole new one
  } catch (const InputError&) {
    // A cache that cannot be written (a read-only or full disk, a folder in the way) is only a
    // lost speed-up; the writer has removed its temporary file.
  }
}

}  // namespace

std::string read_relation_cache(std::istream& in, const ConflictRelation::Layout& layout,
                                std::uint64_t key, std::vector<std::uint64_t>& out) {
  Header h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return "truncated header";
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return "not a duet relation cache";
  if (h.key != key) return "stale (key mismatch)";
  const std::uint64_t words = layout.words();
  if (h.states_a != layout.states[0] || h.states_b != layout.states[1] || h.words != words)
    return "size mismatch";
  out.resize(words);
  if (!in.read(reinterpret_cast<char*>(out.data()),
               static_cast<std::streamsize>(words * sizeof(std::uint64_t))))
    return "truncated payload";
  if (in.peek() != std::char_traits<char>::eof()) return "trailing bytes";
  if (checksum(out) != h.checksum) return "checksum mismatch";
  return {};
}

std::string default_cache_directory() {
  if (const char* d = std::getenv("DUET_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/duet";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/duet";
  return ".duet-cache";
}

std::string relation_cache_file(const std::string& directory, std::uint64_t key) {
  return directory + "/relation-" + to_hex(key) + ".bin";
}

const char* to_string(CacheOutcome c) {
  switch (c) {
    case CacheOutcome::Disabled:
      return "disabled";
    case CacheOutcome::Hit:
      return "hit";
    case CacheOutcome::Miss:
      return "miss";
    case CacheOutcome::Rebuilt:
      return "rebuilt";
  }
  return "disabled";
}

LoadedRelation load_or_build_relation(const Instance& instance, ArmPair pair,
                                      const ConflictOptions& options, const CacheOptions& cache) {
  LoadedRelation out;
  const auto start = std::chrono::steady_clock::now();
  const ConflictRelation::Layout layout = ConflictRelation::layout(instance, pair, options);
  // A dense build that does not fit the budget: on demand (the same answers, nothing cached).
  auto fits_budget = [&] {
    if (!(cache.dense_build_budget < std::numeric_limits<double>::infinity())) return true;
    const double estimate = ConflictRelation::estimate_dense_seconds(instance, pair, options);
    if (estimate <= cache.dense_build_budget) return true;
    char why[160];
    std::snprintf(why, sizeof why,
                  "on demand: a dense build would take about %.1f s of the %.1f s it may have",
                  estimate, cache.dense_build_budget);
    out.on_demand_reason = why;
    return false;
  };
  auto on_demand = [&] {
    ConflictOptions lazy = options;
    lazy.dense_limit = 0;
    return std::make_unique<ConflictRelation>(instance, pair, lazy);
  };
  if (!layout.dense || cache.directory.empty()) {
    out.relation = layout.dense && !fits_budget()
                       ? on_demand()
                       : std::make_unique<ConflictRelation>(instance, pair, options);
    return out;
  }
  const std::uint64_t key = ConflictRelation::cache_key(instance, pair, options);
  out.cache_file = relation_cache_file(cache.directory, key);
  std::vector<std::uint64_t> bits;
  const std::string problem = read_cache(out.cache_file, layout, key, bits);
  if (problem.empty()) {
    out.relation = ConflictRelation::from_cached_bits(
        instance, pair, options, std::move(bits),
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    out.cache = CacheOutcome::Hit;
    return out;
  }
  out.cache = problem == "missing" ? CacheOutcome::Miss : CacheOutcome::Rebuilt;
  if (problem != "missing") out.cache_problem = problem;
  if (!fits_budget()) {
    out.relation = on_demand();
    return out;
  }
  out.relation = std::make_unique<ConflictRelation>(instance, pair, options);
  write_cache(out.cache_file, *out.relation, key);
  return out;
}

CacheOutcome LoadedCell::cache() const {
  CacheOutcome c = CacheOutcome::Disabled;
  for (const PairLoad& p : pairs) {
    if (p.cache == CacheOutcome::Rebuilt || p.cache == CacheOutcome::Miss)
      c = c == CacheOutcome::Rebuilt ? c : p.cache;
    else if (p.cache == CacheOutcome::Hit && c == CacheOutcome::Disabled)
      c = CacheOutcome::Hit;
  }
  return c;
}

LoadedCell load_or_build_cell(const Instance& instance, const ConflictOptions& options,
                              const CacheOptions& cache) {
  LoadedCell out;
  std::vector<std::unique_ptr<ConflictRelation>> relations;
  CacheOptions left = cache;  // the dense-build budget shrinks with every pair built
  for (const ArmPair pair : pairs_of(instance.num_arms())) {
    PairLoad load;
    load.arms = pair;
    // A two-arm cell always has its one relation built (as before K arms); in a larger cell
    // a pair that cannot meet costs nothing.
    load.can_meet = instance.num_arms() == 2 || shadows_can_meet(instance, pair, options);
    if (load.can_meet) {
      LoadedRelation r = load_or_build_relation(instance, pair, options, left);
      load.cache = r.cache;
      load.cache_file = r.cache_file;
      load.cache_problem = r.cache_problem;
      load.on_demand_reason = r.on_demand_reason;
      if (r.cache != CacheOutcome::Hit)
        left.dense_build_budget =
            std::max(0.0, left.dense_build_budget - r.relation->build_seconds());
      relations.push_back(std::move(r.relation));
    } else {
      relations.push_back(ConflictRelation::disjoint(instance, pair, options));
    }
    out.pairs.push_back(std::move(load));
  }
  out.conflicts = std::make_unique<CellConflicts>(instance, std::move(relations));
  return out;
}

namespace {
// The cache a command's relation options ask for, validated.
CacheOptions cache_of(const RelationOptions& options) {
  validate_options(options);
  CacheOptions cache;
  if (!options.no_cache) cache.directory = options.cache_dir;
  cache.dense_build_budget = RelationOptions::kDenseBuildShare * options.time_limit;
  return cache;
}
}  // namespace

LoadedCell load_cell(const Instance& instance, const RelationOptions& options) {
  return load_or_build_cell(instance, options.conflict, cache_of(options));
}

LoadedRelation load_relation(const Instance& instance, const RelationOptions& options) {
  return load_or_build_relation(instance, options.conflict, cache_of(options));
}

}  // namespace duet
