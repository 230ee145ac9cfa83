#pragma once
// The dense conflict relation cached on disk. A cache file is trusted only when its
// magic, format version, key (a hash of everything the relation depends on), sizes and
// payload checksum all match; anything else (stale, truncated, corrupted) is rebuilt.
#include <cstdint>
#include <istream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "core/options.hpp"
#include "model/cell_conflicts.hpp"
#include "model/conflict.hpp"

namespace duet {

struct CacheOptions {
  std::string directory;  // empty: no cache
  // Seconds a command can give to building dense relations that are not in the cache (+inf: any
  // time). A pair whose dense build is estimated (ConflictRelation::estimate_dense_seconds) to
  // take longer than what is left of it is made on demand instead, which starts at once and
  // answers the same (each pair computed at first use, then memoized), and is not cached.
  double dense_build_budget = std::numeric_limits<double>::infinity();
};

// Default cache folder: $DUET_CACHE_DIR, else $XDG_CACHE_HOME/duet, else ~/.cache/duet, else
// (no $HOME) .duet-cache. The only place that reads the environment for the cache.
std::string default_cache_directory();

// The cache file of the relation with key `key` (ConflictRelation::cache_key) in `directory`:
// DIRECTORY/relation-KEY.bin, KEY in hex. Written through a temporary file in the same folder
// and a rename, so that readers see the old file or the whole new one.
std::string relation_cache_file(const std::string& directory, std::uint64_t key);

// The check behind a cache read, on the file's bytes: magic, key, sizes, length and checksum
// against what the relation needs. Fills `out` and returns "" when the file is intact and
// current, else the reason it is rejected (never throws on bad bytes). Public for the fuzz
// target (tests/fuzz/fuzz_cache.cpp).
std::string read_relation_cache(std::istream& in, const ConflictRelation::Layout& layout,
                                std::uint64_t key, std::vector<std::uint64_t>& out);

enum class CacheOutcome { Disabled, Hit, Miss, Rebuilt };
const char* to_string(CacheOutcome c);

struct LoadedRelation {
  std::unique_ptr<ConflictRelation> relation;
  CacheOutcome cache = CacheOutcome::Disabled;
  std::string cache_file;
  std::string cache_problem;  // why a present cache file was rejected
  // Why a relation that could be dense is on demand (the estimate against the budget), or "".
  std::string on_demand_reason;
};

// Loads the dense relation of a pair from the cache or builds (and stores) it. On-demand
// relations (too large to precompute) are never cached.
LoadedRelation load_or_build_relation(const Instance& instance, ArmPair pair,
                                      const ConflictOptions& options, const CacheOptions& cache);
inline LoadedRelation load_or_build_relation(const Instance& instance,
                                             const ConflictOptions& options,
                                             const CacheOptions& cache) {
  return load_or_build_relation(instance, ArmPair{0, 1}, options, cache);
}

// Every pair's relation of a cell: each pair whose arms can meet from its own cache file (keyed
// by that pair alone), the others disjoint.
struct PairLoad {
  ArmPair arms;
  bool can_meet = true;
  CacheOutcome cache = CacheOutcome::Disabled;
  std::string cache_file;
  std::string cache_problem;
  std::string on_demand_reason;
};
struct LoadedCell {
  std::unique_ptr<CellConflicts> conflicts;
  std::vector<PairLoad> pairs;  // in pair_index order
  // One word for a log line: "hit" when every cached pair hit, "miss"/"rebuilt" when any
  // missed or was rebuilt, "disabled" without a cache.
  [[nodiscard]] CacheOutcome cache() const;
};
LoadedCell load_or_build_cell(const Instance& instance, const ConflictOptions& options,
                              const CacheOptions& cache);

// How a command obtains its relation: the conflict options and where the cache lives.
struct RelationOptions {
  ConflictOptions conflict;
  std::string cache_dir = default_cache_directory();
  bool no_cache = false;
  // Not an option: the command's own time limit (+inf: none). Relations missing from the cache
  // are built dense within kDenseBuildShare of it (CacheOptions::dense_build_budget).
  double time_limit = std::numeric_limits<double>::infinity();
  static constexpr double kDenseBuildShare = 0.2;
  OptionTable table() {
    return OptionTable("relation")
        .number("tolerance", conflict.tolerance_mm,
                "conflict tolerance in mm: shadows closer than this may count as conflicting", 0.0,
                1e6, true, false, "mm")
        .text("cache_dir", cache_dir, "folder of the conflict-relation cache")
        .flag("no_cache", no_cache, "neither read nor write the relation cache")
        .integer("threads", conflict.threads, "threads for building the relation (0: all cores)", 0,
                 4096)
        .integer("dense_limit", conflict.dense_limit,
                 "largest number of state pairs precomputed; above it conflicts are computed on "
                 "demand");
  }
};

// load_or_build_relation (A and B) with the cache folder unless `no_cache`.
LoadedRelation load_relation(const Instance& instance, const RelationOptions& options);
// load_or_build_cell with the cache folder unless `no_cache`.
LoadedCell load_cell(const Instance& instance, const RelationOptions& options);

}  // namespace duet
