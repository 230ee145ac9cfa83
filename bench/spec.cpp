#include "bench/spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "bench/generator_calls.hpp"
#include "bench/job_options.hpp"
#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hash.hpp"
#include "core/json_input.hpp"
#include "core/printable.hpp"
#include "model/instance.hpp"
#include "model/tsplib.hpp"

namespace duet::bench {
namespace fs = std::filesystem;

std::string_view to_string(RunKind k) {
  switch (k) {
    case RunKind::Solve:
      return "solve";
    case RunKind::Bound:
      return "bound";
    case RunKind::Layout:
      return "layout";
  }
  return "solve";
}

namespace {

using nlohmann::json;

constexpr int kFormatVersion = 1;
constexpr std::size_t kMaxJobs = 1000000;
constexpr std::size_t kMaxInstances = 100000;
constexpr long kMaxTasks = 10000000;  // over all instances: their files are generated at once

void check_keys(const json& j, const std::string& field, std::initializer_list<const char*> keys) {
  if (!j.is_object()) throw InputError(field, "expected a JSON object");
  for (const auto& [key, value] : j.items())
    if (std::find_if(keys.begin(), keys.end(), [&k = key](const char* a) { return k == a; }) ==
        keys.end())
      throw InputError(field + "." + printable(key, 60), "unknown field");
}

std::string string_field(const json& j, const std::string& field) {
  if (!j.is_string() || j.get<std::string>().empty())
    throw InputError(field, "expected a non-empty string");
  return j.get<std::string>();
}

// "t30", "t0.5", "tnone": the limit's part of a job id.
std::string limit_text(const std::optional<double>& limit) {
  if (!limit) return "none";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", *limit);
  return buf;
}

std::optional<double> limit_from_json(const json& j, const std::string& field) {
  if (j.is_null()) return std::nullopt;
  if (!j.is_number() || !(j.get<double>() > 0.0) || !std::isfinite(j.get<double>()) ||
      j.get<double>() > 1e9)
    throw InputError(field, "expected a number of seconds in (0, 1e9] or null (no limit)");
  return j.get<double>();
}

std::vector<std::optional<double>> limits_from_json(const json& j, const std::string& field,
                                                    bool allow_empty = false) {
  std::vector<std::optional<double>> out;
  if (!j.is_array()) {
    out.push_back(limit_from_json(j, field));
    return out;
  }
  if (j.empty() && !allow_empty) throw InputError(field, "is empty");
  for (std::size_t k = 0; k < j.size(); ++k)
    out.push_back(limit_from_json(j[k], field + "[" + std::to_string(k) + "]"));
  return out;
}

std::vector<std::uint64_t> seeds_from_json(const json& j, const std::string& field) {
  std::vector<std::uint64_t> out;
  auto one = [&](const json& v, const std::string& f) {
    if (v.is_string()) {
      for (std::uint64_t s : expand_range(v.get<std::string>(), f)) out.push_back(s);
    } else if (v.is_number_unsigned()) {
      out.push_back(v.get<std::uint64_t>());
    } else {
      throw InputError(f, "expected a seed (an integer >= 0) or a range \"1..5\"");
    }
  };
  if (j.is_array()) {
    if (j.empty()) throw InputError(field, "is empty");
    for (std::size_t k = 0; k < j.size(); ++k) one(j[k], field + "[" + std::to_string(k) + "]");
  } else {
    one(j, field);
  }
  return out;
}

std::string resolve(const std::string& path, const std::string& base_dir) {
  if (fs::path(path).is_absolute()) return path;
  const fs::path beside = fs::path(base_dir) / path;
  std::error_code ec;
  if (!base_dir.empty() && fs::exists(beside, ec)) return beside.string();
  return path;
}

// "random --tasks 50..52 --seed 1..2" -> the calls of the cartesian product, in order.
std::vector<std::string> expand_call(const std::string& call, const std::string& field) {
  std::vector<std::vector<std::string>> choices;
  std::istringstream words(call);
  for (std::string w; words >> w;) {
    if (w.find("..") != std::string::npos) {
      std::vector<std::string> alt;
      for (std::uint64_t v : expand_range(w, field)) alt.push_back(std::to_string(v));
      choices.push_back(alt);
    } else {
      choices.push_back({w});
    }
  }
  std::vector<std::string> calls{""};
  for (const auto& alt : choices) {
    std::vector<std::string> next;
    for (const std::string& prefix : calls)
      for (const std::string& a : alt) next.push_back(prefix.empty() ? a : prefix + " " + a);
    calls = std::move(next);
    if (calls.size() > kMaxJobs) throw InputError(field, "expands to too many instances");
  }
  return calls;
}

struct Materialized {
  SweepInstance instance;
  std::string text;  // the file to write under DIR
};

// A TSPLIB entry: one instance per fleet size ("vehicles": a number, a list or a range).
std::vector<Materialized> tsplib_instances(const json& entry, const std::string& field,
                                           const std::string& base_dir) {
  std::vector<Materialized> out;
  const std::string path = resolve(string_field(entry["tsplib"], field + ".tsplib"), base_dir);
  const std::string text = read_text_file(path);
  const TsplibInstance tsp = parse_tsplib(text, path);
  std::vector<std::uint64_t> fleet{2};
  if (entry.contains("vehicles")) {
    if (!entry["vehicles"].is_number_unsigned() && !entry["vehicles"].is_string() &&
        !entry["vehicles"].is_array())
      throw InputError(field + ".vehicles",
                       "expected a number of vehicles, a list or a range \"2..5\"");
    fleet = seeds_from_json(entry["vehicles"], field + ".vehicles");
  }
  for (std::uint64_t v : fleet) {
    if (v < 1 || v > 1000) throw InputError(field + ".vehicles", "expected 1 to 1000 vehicles");
    const int vehicles = static_cast<int>(v);
    Materialized m;
    m.text = text;
    m.instance = {tsp.name + "-m" + std::to_string(vehicles),
                  path,
                  "",
                  true,
                  vehicles,
                  tsplib_fingerprint(text, vehicles),
                  static_cast<int>(tsp.x.size()) - 1,
                  std::nullopt,
                  {}};
    out.push_back(std::move(m));
  }
  return out;
}

// The entry's "best_known": a number for one instance; for a TSPLIB fleet range, an object by
// fleet size.
void set_best_known(std::vector<Materialized>& out, const json& entry, const std::string& field) {
  // A number for one instance; for a TSPLIB fleet range, an object by fleet size.
  const json& bk = entry["best_known"];
  // A value is a number, or {"value": number, "source": "literature"} (its provenance).
  auto set = [&](SweepInstance& si, const json& v, const std::string& f) {
    const json* number = &v;
    if (v.is_object() && v.contains("value")) {
      check_keys(v, f, {"value", "source"});
      number = &v["value"];
      if (v.contains("source")) {
        if (!v["source"].is_string() || v["source"].get<std::string>().empty() ||
            v["source"].get<std::string>().size() > 40)
          throw InputError(f + ".source", "expected a text of 1 to 40 bytes");
        si.best_known_source = printable(v["source"].get<std::string>(), 40);
      }
    }
    if (!number->is_number() || !std::isfinite(number->get<double>()) || number->get<double>() < 0)
      throw InputError(number == &v ? f : f + ".value", "expected a finite makespan >= 0");
    si.best_known = number->get<double>();
  };
  if (bk.is_object() && !bk.contains("value")) {
    if (!entry.contains("tsplib"))
      throw InputError(field + ".best_known", "an object applies to TSPLIB fleets only");
    for (const auto& item : bk.items()) {
      const std::string key = item.key();
      const json& v = item.value();
      auto it = std::find_if(out.begin(), out.end(), [&](const Materialized& m) {
        return std::to_string(m.instance.vehicles) == key;
      });
      if (it == out.end())
        throw InputError(field + ".best_known." + printable(key, 20), "no such fleet size");
      set(it->instance, v, field + ".best_known." + key);
    }
  } else {
    if (out.size() != 1)
      throw InputError(field + ".best_known",
                       "a number for one instance; give an object by fleet size");
    set(out[0].instance, bk, field + ".best_known");
  }
}

std::vector<Materialized> instances_of(const json& entry, const std::string& field,
                                       const std::string& base_dir) {
  check_keys(entry, field, {"file", "generate", "tsplib", "vehicles", "name", "best_known"});
  const int given = static_cast<int>(entry.contains("file")) +
                    static_cast<int>(entry.contains("generate")) +
                    static_cast<int>(entry.contains("tsplib"));
  if (given != 1) throw InputError(field, "give exactly one of \"file\", \"generate\", \"tsplib\"");
  std::vector<Materialized> out;
  if (entry.contains("vehicles") && !entry.contains("tsplib"))
    throw InputError(field + ".vehicles", "applies to TSPLIB instances only");
  if (entry.contains("file")) {
    const std::string path = resolve(string_field(entry["file"], field + ".file"), base_dir);
    Materialized m;
    m.text = read_text_file(path);
    const Instance inst = Instance::from_json(parse_json_as<InstanceError>(m.text, path));
    m.instance = {inst.name(),      path,         "", false, 2, inst.fingerprint(),
                  inst.num_tasks(), std::nullopt, {}};
    out.push_back(std::move(m));
  } else if (entry.contains("generate")) {
    const std::string call = string_field(entry["generate"], field + ".generate");
    for (const std::string& c : expand_call(call, field + ".generate")) {
      const Instance inst = generate_call(c, field + ".generate");
      Materialized m;
      m.text = inst.to_json().dump(2) + "\n";
      // What the runs read is the written text: fingerprint that, not the generator's object.
      const Instance back = Instance::from_json(parse_json_as<InstanceError>(m.text, c));
      m.instance = {back.name(),        "generate " + c,  "",           false, 2,
                    back.fingerprint(), back.num_tasks(), std::nullopt, {}};
      out.push_back(std::move(m));
    }
  } else {
    out = tsplib_instances(entry, field, base_dir);
  }
  if (entry.contains("name")) {
    if (out.size() != 1)
      throw InputError(field + ".name", "names one instance, but the entry expands to " +
                                            std::to_string(out.size()));
    out[0].instance.name = string_field(entry["name"], field + ".name");
  }
  if (entry.contains("best_known")) set_best_known(out, entry, field);
  return out;
}

SweepMethod method_of(const json& entry, const std::string& field) {
  check_keys(entry, field, {"name", "solve", "bound", "layout", "time_limits"});
  SweepMethod m;
  m.name = string_field(entry.value("name", json()), field + ".name");
  const int kinds = static_cast<int>(entry.contains("solve")) +
                    static_cast<int>(entry.contains("bound")) +
                    static_cast<int>(entry.contains("layout"));
  if (kinds != 1)
    throw InputError(field,
                     "give exactly one of \"solve\", \"bound\" or \"layout\" (the run's options)");
  m.kind = entry.contains("solve")   ? RunKind::Solve
           : entry.contains("bound") ? RunKind::Bound
                                     : RunKind::Layout;
  m.options = entry[std::string(to_string(m.kind))];
  const std::string ofield = field + "." + std::string(to_string(m.kind));
  if (!m.options.is_object()) throw InputError(ofield, "expected a JSON object of options");
  for (const char* fixed : {"seed", "time_limit"})
    if (m.options.contains(fixed))
      throw InputError(ofield + "." + fixed, "is set by the sweep (\"seeds\", \"time_limits\")");
  m.options = check_run_options(m.kind, m.options, ofield);  // bad options fail now
  if (entry.contains("time_limits"))
    m.time_limits = limits_from_json(entry["time_limits"], field + ".time_limits");
  return m;
}

// A name as it names files and job ids: a path part (files.hpp) that cannot pass for an option.
std::string safe_name(const std::string& name) {
  std::string n = file_name_part(name);
  if (n[0] == '-') n[0] = '_';
  return n;
}

std::uint64_t definition_of(const SweepInstance& inst, const SweepMethod& m, const Job& job) {
  Hasher h;
  h.u64(inst.fingerprint).str(inst.tsplib ? "tsplib" : "cell");
  h.u64(static_cast<std::uint64_t>(inst.vehicles));
  h.str(to_string(m.kind)).str(m.options.dump()).u64(job.seed);
  h.f64(job.time_limit ? *job.time_limit : -1.0);
  return h.digest();
}

json instance_json(const SweepInstance& i) {
  return {{"name", i.name},
          {"source", i.source},
          {"file", i.file},
          {"tsplib", i.tsplib},
          {"vehicles", i.vehicles},
          {"fingerprint", to_hex(i.fingerprint)},
          {"tasks", i.tasks},
          {"best_known", i.best_known ? json(*i.best_known) : json(nullptr)},
          {"best_known_source", i.best_known_source}};
}

std::uint64_t from_hex(const std::string& s, const std::string& field) {
  if (s.empty() || s.size() > 16 || s.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw InputError(field, "expected a hexadecimal fingerprint");
  return std::stoull(s, nullptr, 16);
}

}  // namespace

std::uint64_t tsplib_fingerprint(const std::string& text, int vehicles) {
  return Hasher().str("tsplib").str(text).u64(static_cast<std::uint64_t>(vehicles)).digest();
}

std::vector<std::uint64_t> expand_range(const std::string& text, const std::string& field) {
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(
          field, "\"" + printable(text, 40) + "\": expected an integer or a range such as 1..5");
    return std::stoull(s);
  };
  const std::size_t dots = text.find("..");
  if (dots == std::string::npos) return {number(text)};
  const std::uint64_t lo = number(text.substr(0, dots)), hi = number(text.substr(dots + 2));
  if (hi < lo) throw InputError(field, "\"" + printable(text, 40) + "\": empty range");
  if (hi - lo >= kMaxJobs) throw InputError(field, "\"" + printable(text, 40) + "\": too long");
  std::vector<std::uint64_t> out;
  for (std::uint64_t v = lo; v <= hi; ++v) out.push_back(v);
  return out;
}

const Job& Sweep::job(const std::string& id) const {
  for (const Job& j : jobs)
    if (j.id == id) return j;
  throw UsageError("--job", "no job " + printable(id, 80) + " in sweep " + name);
}

const Job& Sweep::job_at(int index) const {
  if (index < 1 || index > static_cast<int>(jobs.size()))
    throw UsageError("--index",
                     std::to_string(index) + " is not in 1.." + std::to_string(jobs.size()));
  return jobs[static_cast<std::size_t>(index - 1)];
}

namespace {

// Every instance x method x seed x limit, in that order (the job list is never stored: it is
// this function of sweep.json, so a job's definition is always computed from what is there).
void expand_jobs(Sweep& s) {
  s.jobs.clear();
  s.not_applicable = 0;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    for (std::size_t m = 0; m < s.methods.size(); ++m) {
      const SweepMethod& method = s.methods[m];
      if (s.instances[i].tsplib && method.kind != RunKind::Bound) {
        ++s.not_applicable;  // a TSPLIB file is a routing problem, not a cell: bounds only
        continue;
      }
      for (std::uint64_t seed : s.seeds) {
        for (const auto& limit : method.time_limits.empty() ? s.time_limits : method.time_limits) {
          Job job;
          job.instance = static_cast<int>(i);
          job.method = static_cast<int>(m);
          job.seed = seed;
          job.time_limit = limit;
          job.id = s.instances[i].name + "." + method.name + ".s" + std::to_string(seed) + ".t" +
                   limit_text(limit);
          if (!ids.insert(job.id).second)
            throw InputError("time_limits", "job " + job.id +
                                                " appears twice (two limits or seeds that print "
                                                "alike)");
          job.definition = definition_of(s.instances[i], method, job);
          job.index = static_cast<int>(s.jobs.size()) + 1;
          s.jobs.push_back(job);
          if (s.jobs.size() > kMaxJobs) throw InputError("spec", "more than a million jobs");
        }
      }
    }
  }
}

// The expansion; `texts` (when given) receives each instance's file text, in order.
Sweep expand(const json& spec, const std::string& base_dir, std::vector<std::string>* texts) {
  check_keys(spec, "spec",
             {"name", "description", "instances", "methods", "seeds", "time_limits", "record"});
  Sweep s;
  s.spec = spec;
  s.name = safe_name(string_field(spec.value("name", json()), "name"));
  if (!spec.contains("instances") || !spec["instances"].is_array() || spec["instances"].empty())
    throw InputError("instances", "expected a non-empty array");
  if (!spec.contains("methods") || !spec["methods"].is_array() || spec["methods"].empty())
    throw InputError("methods", "expected a non-empty array");
  // Methods, seeds and limits first: a spec whose jobs could never run fails before any instance
  // is generated.
  std::set<std::string> names;
  for (std::size_t k = 0; k < spec["methods"].size(); ++k) {
    SweepMethod m = method_of(spec["methods"][k], "methods[" + std::to_string(k) + "]");
    m.name = safe_name(m.name);
    if (!names.insert(m.name).second)
      throw InputError("methods[" + std::to_string(k) + "].name", m.name + " appears twice");
    s.methods.push_back(std::move(m));
  }
  s.seeds = spec.contains("seeds") ? seeds_from_json(spec["seeds"], "seeds")
                                   : std::vector<std::uint64_t>{1};
  s.time_limits = spec.contains("time_limits")
                      ? limits_from_json(spec["time_limits"], "time_limits")
                      : std::vector<std::optional<double>>{std::nullopt};
  if (s.seeds.size() * s.methods.size() > kMaxJobs)
    throw InputError("seeds", "more than a million jobs");
  if (spec.contains("record")) {
    check_keys(spec["record"], "record", {"plan"});
    if (spec["record"].contains("plan")) {
      if (!spec["record"]["plan"].is_boolean())
        throw InputError("record.plan", "expected a boolean");
      s.record_plans = spec["record"]["plan"].get<bool>();
    }
  }
  names.clear();
  long tasks = 0;
  for (std::size_t k = 0; k < spec["instances"].size(); ++k) {
    const std::string field = "instances[" + std::to_string(k) + "]";
    for (Materialized& m : instances_of(spec["instances"][k], field, base_dir)) {
      m.instance.name = safe_name(m.instance.name);
      if (!names.insert(m.instance.name).second)
        throw InputError(field, "instance name " + m.instance.name +
                                    " appears twice (give \"name\" to tell them apart)");
      m.instance.file = "instances/" + m.instance.name + (m.instance.tsplib ? ".tsp" : ".json");
      tasks += m.instance.tasks;
      if (s.instances.size() >= kMaxInstances || tasks > kMaxTasks)
        throw InputError(field, "more than " + std::to_string(kMaxInstances) + " instances or " +
                                    std::to_string(kMaxTasks) + " tasks in all: split the sweep");
      s.instances.push_back(m.instance);
      if (texts) texts->push_back(std::move(m.text));
    }
  }
  expand_jobs(s);
  return s;
}
}  // namespace

Sweep expand_spec(const json& spec, const std::string& base_dir) {
  return expand(spec, base_dir, nullptr);
}

json Sweep::to_json() const {
  json inst = json::array(), meth = json::array(), limits = json::array();
  for (const SweepInstance& i : instances) inst.push_back(instance_json(i));
  for (const SweepMethod& m : methods) {
    json ml = json::array();
    for (const auto& l : m.time_limits) ml.push_back(l ? json(*l) : json(nullptr));
    meth.push_back({{"name", m.name},
                    {"kind", std::string(to_string(m.kind))},
                    {"options", m.options},
                    {"time_limits", ml}});
  }
  for (const auto& l : time_limits) limits.push_back(l ? json(*l) : json(nullptr));
  return {{"format", "duet-sweep"}, {"version", kFormatVersion},
          {"name", name},           {"record_plans", record_plans},
          {"spec", spec},           {"instances", inst},
          {"methods", meth},        {"seeds", seeds},
          {"time_limits", limits},  {"jobs", jobs.size()}};
}

Sweep Sweep::from_json(const json& j) {
  // Everything is checked again as if planned (names, options, limits), and the jobs and their
  // definitions are expanded anew: an edited sweep.json changes the jobs it defines.
  try {
    if (j.at("format") != "duet-sweep" || j.at("version") != kFormatVersion)
      throw InputError("format", "not a duet sweep of version " + std::to_string(kFormatVersion));
    Sweep s;
    s.name = safe_name(j.at("name").get<std::string>());
    s.spec = j.at("spec");
    s.record_plans = j.at("record_plans").get<bool>();
    std::set<std::string> names;
    for (const json& i : j.at("instances")) {
      SweepInstance si{i.at("name").get<std::string>(),
                       i.at("source").get<std::string>(),
                       i.at("file").get<std::string>(),
                       i.at("tsplib").get<bool>(),
                       i.at("vehicles").get<int>(),
                       from_hex(i.at("fingerprint").get<std::string>(), "fingerprint"),
                       i.at("tasks").get<int>(),
                       std::nullopt,
                       {}};
      if (i.contains("best_known") && !i["best_known"].is_null()) {
        const json& bk = i["best_known"];
        if (!bk.is_number() || !std::isfinite(bk.get<double>()) || bk.get<double>() < 0)
          throw InputError("instances", "entry " + printable(si.name, 60) +
                                            ": best_known is not a finite makespan >= 0");
        si.best_known = bk.get<double>();
      }
      if (i.contains("best_known_source")) {
        if (!i["best_known_source"].is_string())
          throw InputError("instances",
                           "entry " + printable(si.name, 60) + ": best_known_source is not a text");
        si.best_known_source = printable(i["best_known_source"].get<std::string>(), 40);
      }
      if (si.name != safe_name(si.name) || !names.insert(si.name).second ||
          si.file != "instances/" + si.name + (si.tsplib ? ".tsp" : ".json") || si.vehicles < 1)
        throw InputError("instances", "entry " + printable(si.name, 60) + " is inconsistent");
      s.instances.push_back(si);
    }
    names.clear();
    for (const json& m : j.at("methods")) {
      SweepMethod sm;
      sm.name = m.at("name").get<std::string>();
      const std::string kind = m.at("kind").get<std::string>();
      if (kind != "solve" && kind != "bound" && kind != "layout")
        throw InputError("methods", "unknown kind " + printable(kind, 40));
      sm.kind = kind == "solve"   ? RunKind::Solve
                : kind == "bound" ? RunKind::Bound
                                  : RunKind::Layout;
      sm.options = check_run_options(sm.kind, m.at("options"), "methods." + sm.name);
      sm.time_limits =
          limits_from_json(m.at("time_limits"), "methods." + sm.name + ".time_limits", true);
      if (sm.name != safe_name(sm.name) || !names.insert(sm.name).second)
        throw InputError("methods", "entry " + printable(sm.name, 60) + " is inconsistent");
      s.methods.push_back(std::move(sm));
    }
    s.seeds = seeds_from_json(j.at("seeds"), "seeds");
    s.time_limits = limits_from_json(j.at("time_limits"), "time_limits");
    expand_jobs(s);
    return s;
  } catch (const json::exception& e) {
    throw InputError("sweep", std::string("malformed: ") + printable(e.what(), 120));
  }
}

Sweep plan_sweep(const std::string& spec_path, const std::string& dir) {
  const json spec = parse_json(read_text_file(spec_path), spec_path);
  Sweep s;
  std::vector<std::string> texts;
  try {
    s = expand(spec, fs::path(spec_path).parent_path().string(), &texts);
  } catch (const InputError& e) {
    throw InputError(spec_path + ": " + e.what());
  }
  // Instances first, the job list last: a sweep folder with a jobs.txt is complete.
  for (std::size_t i = 0; i < s.instances.size(); ++i)
    write_file_atomic(dir + "/" + s.instances[i].file, texts[i]);
  write_file_atomic(dir + "/sweep.json", s.to_json().dump(2) + "\n");
  std::string lines;
  for (const Job& j : s.jobs) {
    const SweepMethod& m = s.methods[static_cast<std::size_t>(j.method)];
    lines += j.id + "\t" + s.instances[static_cast<std::size_t>(j.instance)].name + "\t" + m.name +
             "\t" + std::to_string(j.seed) + "\t" + limit_text(j.time_limit) + "\n";
  }
  write_file_atomic(dir + "/jobs.txt", lines);
  return s;
}

Sweep load_sweep(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  try {
    return Sweep::from_json(parse_json(read_text_file(path), path));
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw InputError(path + ": " + what);
  }
}

}  // namespace duet::bench
