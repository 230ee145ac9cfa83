// duet layout INSTANCE --out NEW_INSTANCE: where to mount the arms (or put the work board) for
// the shortest cycle. The search is one library call (solvers/layout/design.hpp); this file
// parses, calls and writes: the chosen cell (an ordinary instance file), optionally its plan
// and the figure of both cells.
#include <algorithm>
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "core/json_input.hpp"
#include "model/plan_file.hpp"
#include "solvers/layout/design.hpp"
#include "viz/figures.hpp"

namespace duet::app {
namespace {

struct LayoutFlags {
  std::string instance;
  std::string out;
  std::string spec;
  std::string vary;
  std::string plan;
  std::string figure;
  bool json = false;
  bool quiet = false;
  LayoutOptions options;
  LayoutRegionDefaults region;
  ConflictOptions conflict;
};

void run(const LayoutFlags& f) {
  SolveControl control;
  check_writable(f.out);
  if (!f.plan.empty()) check_writable(f.plan);
  if (!f.figure.empty()) check_writable(f.figure);
  f.options.validate();
  std::optional<LayoutVary> vary;
  if (!f.vary.empty()) vary = layout_vary_from_string(f.vary);
  if (!f.quiet) {
    control.progress = &std::cerr;
    std::vector<std::string> changed = f.options.non_defaults();
    ConflictOptions copy = f.conflict, defaults;
    for (const auto& s : non_defaults(layout_conflict_table(copy), layout_conflict_table(defaults)))
      changed.push_back(s);
    log_settings(changed);
  }
  const Instance today = Instance::load(f.instance);
  nlohmann::json spec = nlohmann::json::object();
  if (!f.spec.empty()) {
    const std::string text = read_text_file(f.spec);  // its errors name the path
    try {
      spec = parse_json(text, "");
    } catch (const InputError& e) {
      throw InputError(f.spec + ": " + e.what());
    }
  }
  const LayoutSpace space = [&] {
    try {
      return LayoutSpace::from_spec(today, spec, vary ? &*vary : nullptr, f.region);
    } catch (const InputError& e) {
      throw InputError((f.spec.empty() ? std::string("layout") : f.spec) + ": " + e.what());
    }
  }();
  const LayoutResult r = design_layout(today, space, f.options, f.conflict, control);

  // The chosen cell, written and read back: the file is an ordinary, valid instance.
  const std::string text = r.chosen->to_json().dump(2) + "\n";
  if (Instance::from_text(text).fingerprint() != r.chosen->fingerprint())
    throw std::logic_error("duet layout: the written cell does not read back as itself");
  write_file_atomic(f.out, text);
  const CellReport& chosen = r.chosen_report();
  if (!f.plan.empty()) {
    if (chosen.solve)
      write_plan_file(*r.chosen, *chosen.solve->file, f.plan);
    else
      std::cerr << "duet layout: no verified plan of the written cell: --plan not written\n";
  }
  if (!f.figure.empty()) {
    std::vector<viz::Series> series;
    for (const auto& p : r.history) {
      auto it = std::find_if(series.begin(), series.end(),
                             [&](const viz::Series& s) { return s.name == p.series; });
      if (it == series.end()) it = series.insert(series.end(), viz::Series{p.series, {}});
      it->points.emplace_back(p.seconds, p.value);
    }
    write_file_atomic(
        f.figure,
        viz::layout_figure(today, r.today.solve ? &r.today.solve->file->plan : nullptr, *r.chosen,
                           chosen.solve ? &chosen.solve->file->plan : nullptr, series));
  }
  if (f.json) {
    nlohmann::json j = layout_json(space, r);
    j["out"] = f.out;
    print_json(j);
    return;
  }
  auto line = [](const char* what, const CellReport& c) {
    std::cout << what << ": ";
    if (!c.solve) {
      std::cout << "no verified plan\n";
      return;
    }
    std::cout << "makespan " << c.solve->makespan() << " s";
    if (c.solve->lower_bound)
      std::cout << ", lower bound " << *c.solve->lower_bound << " s, gap " << *c.solve->gap() * 100
                << " %";
    std::cout << " (proxy " << c.proxy << " s)\n";
  };
  line("today's cell", r.today);
  line("new cell", r.candidate);
  const CellReport& shown = r.wrote_candidate ? r.candidate : r.today;
  std::cout << (r.wrote_candidate ? "new layout:" : "layout (today's):");
  for (int k = 0; k < space.size(); ++k)
    std::cout << " " << space.names()[k] << "=" << shown.layout[k];
  std::cout << "\n"
            << (r.wrote_candidate ? (r.improved ? "the new cell" : "the region's best cell")
                                  : "today's cell (no verified improvement)")
            << " written to " << f.out << " (" << to_string(r.status) << ")\n";
}

const CommandRegistrar reg{
    47, [](CLI::App& app) {
      auto f = std::make_shared<LayoutFlags>();
      auto* sub = app.add_subcommand(
          "layout", "place the arms (or the work board) for the shortest verified cycle");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--out", f->out, "the chosen cell, as an instance file")->required();
      sub->add_option("--spec", f->spec, "layout spec JSON: vary and region");
      sub->add_option("--vary", f->vary, "bases (default) or board; overrides the spec");
      sub->add_option("--plan", f->plan, "also write the chosen cell's verified plan");
      sub->add_option("--figure", f->figure, "SVG: both cells side by side and the convergence");
      sub->add_flag("--json", f->json, "machine-readable report on stdout");
      sub->add_flag("--quiet", f->quiet, "no progress on stderr");
      add_options(sub, f->options.table());
      add_options(sub, layout_region_table(f->region));
      add_options(sub, layout_conflict_table(f->conflict));
      interruptible(sub, [f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
