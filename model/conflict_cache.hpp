#pragma once
// The dense conflict relation cached on disk. A cache file is trusted only when its
// magic, format version, key (a hash of everything the relation depends on), sizes and
// payload checksum all match; anything else (stale, truncated, corrupted) is rebuilt.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "model/conflict.hpp"

namespace duet {

struct CacheOptions {
  std::string directory;  // empty: no cache
};

// Default cache folder: $DUET_CACHE_DIR, else $XDG_CACHE_HOME/duet, else ~/.cache/duet, else
// (no $HOME) .duet-cache. The only place that reads the environment for the cache.
std::string default_cache_directory();

// The cache file of the relation with key `key` (ConflictRelation::cache_key) in `directory`:
// DIRECTORY/relation-KEY.bin, KEY in hex. Written through a temporary file in the same folder
// and a rename, so that readers see the old file or the whole new one.
std::string relation_cache_file(const std::string& directory, std::uint64_t key);

enum class CacheOutcome { Disabled, Hit, Miss, Rebuilt };
const char* to_string(CacheOutcome c);

struct LoadedRelation {
  std::unique_ptr<ConflictRelation> relation;
  CacheOutcome cache = CacheOutcome::Disabled;
  std::string cache_file;
  std::string cache_problem;  // why a present cache file was rejected
};

// Loads the dense relation from the cache or builds (and stores) it. On-demand relations
// (too large to precompute) are never cached.
LoadedRelation load_or_build_relation(const Instance& instance, const ConflictOptions& options,
                                      const CacheOptions& cache);

}  // namespace duet
