#pragma once
// One run, one record (DIR/records/ID.json), written atomically after the run's plan, so that a
// record on disk is always complete. A record holds what the run was (job, instance fingerprint,
// method, options, seed, limit), what it found (status, makespan, verified flag, bounds, gap,
// history of improvements, phase times, counters, the plan file) and where and how it ran (host,
// duet version and commit, wall and CPU seconds, peak memory). A failed run's record has status
// "error" and the message, and nothing else of a result.
#include <nlohmann/json.hpp>
#include <string>

#include "bench/spec.hpp"

namespace duet::bench {

inline constexpr const char* kRecordFormat = "duet-sweep-record";
inline constexpr int kRecordVersion = 1;

std::string record_path(const std::string& dir, const Job& job);
std::string plan_path(const std::string& dir, const Job& job);
std::string plan_file_name(const Job& job);  // DIR-relative: plans/ID.json
// Layout runs: the written cell, DIR-relative plans/ID.cell.json.
std::string cell_file_name(const Job& job);
std::string cell_path(const std::string& dir, const Job& job);

// "" when `record` is a complete record of `job` as the sweep defines it now, else the reason
// (malformed, another job, the job's definition changed, fields missing or of the wrong type, a
// result without a verified plan). Never throws.
std::string check_record(const nlohmann::json& record, const Sweep& sweep, const Job& job);

// j[key] when it is a string, else "" (never throws).
std::string text_of(const nlohmann::json& j, const char* key);

// Reads and checks DIR/records/ID.json: the record, or null with `why` set (no file, unreadable,
// not JSON, or check_record's reason).
nlohmann::json read_record(const std::string& dir, const Sweep& sweep, const Job& job,
                           std::string& why);

// Where and with what the record is made: host, duet version, git commit (at configure time).
nlohmann::json build_facts();
std::string duet_version();

}  // namespace duet::bench
