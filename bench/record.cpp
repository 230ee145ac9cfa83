#include "bench/record.hpp"

#include <unistd.h>

#include <filesystem>

#include "core/files.hpp"
#include "core/hash.hpp"
#include "core/json_input.hpp"

#ifndef DUET_GIT_COMMIT
#define DUET_GIT_COMMIT "unknown"
#endif
#ifndef DUET_VERSION
#define DUET_VERSION "unknown"
#endif

namespace duet::bench {

using nlohmann::json;

std::string record_path(const std::string& dir, const Job& job) {
  return dir + "/records/" + job.id + ".json";
}
std::string plan_file_name(const Job& job) {
  return "plans/" + job.id + ".json";
}
std::string cell_file_name(const Job& job) {
  return "plans/" + job.id + ".cell.json";
}
std::string cell_path(const std::string& dir, const Job& job) {
  return dir + "/" + cell_file_name(job);
}
std::string plan_path(const std::string& dir, const Job& job) {
  return dir + "/" + plan_file_name(job);
}

std::string duet_version() {
  return DUET_VERSION;
}

json build_facts() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return {
      {"host", std::string(host)}, {"duet_version", DUET_VERSION}, {"git_commit", DUET_GIT_COMMIT}};
}

namespace {
bool number_or_null(const json& r, const char* key) {
  return r.contains(key) && (r[key].is_null() || r[key].is_number());
}
bool string_or_null(const json& r, const char* key) {
  return !r.contains(key) || r[key].is_null() || r[key].is_string();
}
}  // namespace

std::string text_of(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string()) return "";
  return j[key].get<std::string>();
}

std::string check_record(const json& r, const Sweep& sweep, const Job& job) {
  if (!r.is_object()) return "not a JSON object";
  // Every field a reader uses is type-checked here, so that no reader meets a wrong type.
  if (text_of(r, "format") != kRecordFormat || !r.contains("version") ||
      r["version"] != kRecordVersion)
    return "not a duet sweep record of version " + std::to_string(kRecordVersion);
  if (text_of(r, "job") != job.id) return "the record of another job";
  if (text_of(r, "definition") != to_hex(job.definition))
    return "the job's definition changed since this record was made";
  if (!r.contains("status") || !r["status"].is_string()) return "no status";
  for (const char* key : {"makespan", "lower_bound", "upper_bound", "gap", "wall_seconds",
                          "cpu_seconds", "peak_memory_mb"})
    if (!number_or_null(r, key)) return std::string("field ") + key + " missing or not a number";
  for (const char* key : {"host", "git_commit", "error", "plan"})
    if (!string_or_null(r, key)) return std::string("field ") + key + " is not a string";
  if (r.contains("verified") && !r["verified"].is_boolean()) return "verified is not a boolean";
  for (const char* key : {"history", "phases", "counters", "instance", "method"})
    if (!r.contains(key)) return std::string("field ") + key + " missing";
  if (!r["history"].is_array()) return "history is not an array";
  for (const json& p : r["history"])
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      return "history holds a point that is not [seconds, value]";
  const std::string status = r["status"];
  if (status == "error") {
    if (!r.contains("error") || !r["error"].is_string()) return "an error record without a message";
    return "";
  }
  const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
  if (m.kind == RunKind::Solve) {
    if (!r["makespan"].is_number()) return "a solve record without a makespan";
    if (!r.contains("verified") || r["verified"] != true) return "its plan is not verified";
    if (sweep.record_plans && (!r.contains("plan") || r["plan"] != plan_file_name(job)))
      return "its plan file is not named";
  } else if (m.kind == RunKind::Layout) {
    if (!r["makespan"].is_number()) return "a layout record without a makespan";
    if (!r.contains("verified") || r["verified"] != true) return "its plan is not verified";
    if (!r.contains("plan") || r["plan"] != plan_file_name(job))
      return "its plan file is not named";
    if (!r.contains("cell") || !r["cell"].is_object() ||
        text_of(r["cell"], "file") != cell_file_name(job) ||
        text_of(r["cell"], "fingerprint").size() != 16 ||
        text_of(r["cell"], "fingerprint").find_first_not_of("0123456789abcdef") !=
            std::string::npos)
      return "its cell file is not named";
    if (!r.contains("layout") || !r["layout"].is_object() || !r["layout"].contains("today") ||
        !r["layout"]["today"].is_object())
      return "its layout report is missing";
  } else {
    if (!r["lower_bound"].is_number() || !r["upper_bound"].is_number())
      return "a bound record without bounds";
    if (!r.contains("verified") || r["verified"] != true) return "its tours are not verified";
  }
  return "";
}

json read_record(const std::string& dir, const Sweep& sweep, const Job& job, std::string& why) {
  const std::string path = record_path(dir, job);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    why = "no record";
    return nullptr;
  }
  json r;
  try {
    r = parse_json(read_text_file(path), path);
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
  why = check_record(r, sweep, job);
  if (!why.empty()) return nullptr;
  if (r.contains("plan") && r["plan"].is_string() &&
      !std::filesystem::exists(dir + "/" + r["plan"].get<std::string>(), ec)) {
    why = "its plan file is missing";
    return nullptr;
  }
  return r;
}

}  // namespace duet::bench
