#include "viz/figures.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace duet::viz {
namespace {

using Pt = std::pair<double, double>;

// Arm colours (A blue, B orange, as in two-arm figures; more arms cycle through eight).
constexpr int kPalette = 8;
constexpr const char* kArmColours[kPalette] = {"#1f5fbf", "#d9480f", "#2b8a3e", "#862e9c",
                                               "#e67700", "#0b7285", "#c2255c", "#5c940d"};
constexpr const char* kArmLights[kPalette] = {"#9dbcec", "#f5b38c", "#9fd4a9", "#d3a6e0",
                                              "#ffd08a", "#8fd3df", "#f0a3bf", "#c0e08a"};
constexpr const char* kArmPales[kPalette] = {"#dde8f8", "#fce3d3", "#dcf1df", "#f1e1f6",
                                             "#fff0d6", "#d8f1f5", "#fbe0ea", "#eaf5d6"};
const char* arm_colour(int a) {
  return kArmColours[a % kPalette];
}
const char* arm_light(int a) {
  return kArmLights[a % kPalette];
}
const char* arm_pale(int a) {
  return kArmPales[a % kPalette];
}
constexpr const char* kBothPale = "#e4dcef";
constexpr const char* kGrid = "#d9d9d9";
constexpr const char* kInk = "#222222";
constexpr const char* kObstacle = "#c92a2a";

std::string arm_str(const Instance& instance, int a) {
  return instance.arm_name(a);
}

// Rough width in px of a text in a sans-serif font of size `size`.
double text_width(std::string_view s, double size) {
  std::size_t glyphs = 0;
  for (const char c : s)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++glyphs;  // UTF-8 lead bytes
  return 0.6 * size * static_cast<double>(glyphs);
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Tick values k * step within [lo, hi]. Counted first: whatever the span (1.8e308 once made
// `hi + 1e-9 * step` infinite, so the loop never ended), never more than kMaxTicks.
std::vector<double> ticks(double lo, double hi, double step) {
  constexpr double kMaxTicks = 1000;
  std::vector<double> out;
  if (!(step > 0.0) || !(hi >= lo) || !std::isfinite(lo) || !std::isfinite(hi) ||
      !std::isfinite(step))
    return out;
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (!(last - first < kMaxTicks)) return out;
  for (double k = first; k <= last; k += 1.0) out.push_back(k * step);
  return out;
}

// Legend swatches in one row from (x, y); returns the x after the last entry.
struct LegendEntry {
  std::string label;
  Attrs swatch;  // attributes of a 14 x 10 rect
  bool as_line = false;
};
double legend(Svg& svg, double x, double y, const std::vector<LegendEntry>& entries) {
  svg.open_group({{"class", "legend"}, {"font-size", "11"}, {"fill", kInk}});
  for (const auto& e : entries) {
    if (e.as_line)
      svg.line(x, y + 5, x + 18, y + 5, e.swatch);
    else
      svg.rect(x, y, 18, 10, e.swatch);
    svg.text(x + 22, y + 9.5, e.label);
    x += 22 + text_width(e.label, 11) + 14;
  }
  svg.close_group();
  return x;
}

}  // namespace

int reach_mask(const Instance& instance, const Vec2& point) {
  int mask = 0;
  for (int a = 0; a < instance.num_arms(); ++a)
    if (inverse(instance.arm(a), point)) mask |= 1 << a;
  return mask;
}

// ---------------------------------------------------------------------------------------
// Cell and paths

namespace {

// The cell figure's drawing area: the world box (every arm's full reach disc and every task
// point) mapped to pixels, y up.
struct CellFrame {
  Box world;
  double ww = 1.0, wh = 1.0, scale = 1.0;  // world width and height (mm), px per mm
  double left = 64, top = 58, right = 20, bottom = 46;
  double pw = 0.0, ph = 0.0;  // plot width and height (px)
  explicit CellFrame(const Instance& instance) {
    for (int a = 0; a < instance.num_arms(); ++a) {
      const ArmModel& arm = instance.arm(a);
      const double reach = arm.link1.value() + arm.link2.value() + arm.link2_radius.value();
      world.add(arm.base, std::max(reach, arm.base_radius.value()));
    }
    for (const auto& t : instance.tasks()) world.add(t.point, 20.0);
    ww = std::max(world.xmax - world.xmin, 1.0);
    wh = std::max(world.ymax - world.ymin, 1.0);
    scale = std::min(860.0 / ww, 620.0 / wh);
    pw = ww * scale, ph = wh * scale;
  }
  [[nodiscard]] double X(double x) const { return left + (x - world.xmin) * scale; }
  [[nodiscard]] double Y(double y) const { return top + (world.ymax - y) * scale; }
  [[nodiscard]] Pt P(const Vec2& p) const { return Pt{X(p.x()), Y(p.y())}; }
};

void draw_reach(Svg& svg, const Instance& instance, const CellFrame& f) {
  const Box& world = f.world;
  const double ww = f.ww, wh = f.wh;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  // Reach regions on a grid of cells (10 mm, coarser for huge cells), merged into row runs.
  const double cell = std::max(10.0, std::max(ww, wh) / 240.0);
  const int cols = static_cast<int>(std::ceil(ww / cell));
  const int rows = static_cast<int>(std::ceil(wh / cell));
  svg.open_group({{"class", "reach"}, {"shape-rendering", "crispEdges"}, {"stroke", "none"}});
  // One arm's reach in its pale colour, that of two or more arms in one shared colour.
  auto fill_of = [&](int mask) {
    return (mask & (mask - 1)) != 0 ? kBothPale : arm_pale(std::countr_zero(unsigned(mask)));
  };
  for (int r = 0; r < rows; ++r) {
    const double y0 = world.ymin + r * cell;
    const double y1 = std::min(y0 + cell, world.ymax);
    int run_mask = 0, run_start = 0;
    auto flush = [&](int end) {
      if (run_mask == 0 || end <= run_start) return;
      const double x0 = world.xmin + run_start * cell;
      const double x1 = std::min(world.xmin + end * cell, world.xmax);
      svg.rect(X(x0), Y(y1), X(x1) - X(x0), Y(y0) - Y(y1), {{"fill", fill_of(run_mask)}});
    };
    for (int c = 0; c <= cols; ++c) {
      const int mask =
          c == cols ? 0
                    : reach_mask(instance, Vec2(world.xmin + (c + 0.5) * cell, y0 + 0.5 * cell));
      if (c == cols || mask != run_mask) {
        flush(c);
        run_mask = mask;
        run_start = c;
      }
    }
  }
  svg.close_group();
}

void draw_axes(Svg& svg, const CellFrame& f) {
  const double ww = f.ww, wh = f.wh, left = f.left, top = f.top, pw = f.pw, ph = f.ph;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  const Box& world = f.world;
  // Axes: frame, grid and ticks in mm.
  const double step = nice_step(std::max(ww, wh), 8);
  svg.open_group({{"class", "axes"}, {"font-size", "10"}, {"fill", kInk}});
  for (const double x : ticks(world.xmin, world.xmax, step)) {
    svg.line(X(x), top, X(x), top + ph, {{"stroke", kGrid}, {"stroke-width", "0.6"}});
    svg.line(X(x), top + ph, X(x), top + ph + 4, {{"stroke", kInk}});
    svg.text(X(x), top + ph + 15, num(x, 0), {{"text-anchor", "middle"}});
  }
  for (const double y : ticks(world.ymin, world.ymax, step)) {
    svg.line(left, Y(y), left + pw, Y(y), {{"stroke", kGrid}, {"stroke-width", "0.6"}});
    svg.line(left - 4, Y(y), left, Y(y), {{"stroke", kInk}});
    svg.text(left - 6, Y(y) + 3.5, num(y, 0), {{"text-anchor", "end"}});
  }
  svg.rect(left, top, pw, ph, {{"fill", "none"}, {"stroke", kInk}});
  svg.text(left + pw / 2, top + ph + 32, "x (mm)", {{"text-anchor", "middle"}});
  svg.text(14, top + ph / 2, "y (mm)",
           {{"text-anchor", "middle"}, {"transform", "rotate(-90 14 " + num(top + ph / 2) + ")"}});
  svg.close_group();
}

void draw_arms_at_home(Svg& svg, const Instance& instance, const CellFrame& f) {
  const double scale = f.scale;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  // Arms at home: base disc r0, link capsules r1 and r2 (round-capped strokes), outlined.
  for (int a = 0; a < instance.num_arms(); ++a) {
    const ArmModel& arm = instance.arm(a);
    const auto caps = shapes(arm, arm.home, 0.0);
    svg.open_group({{"class", "arm-home"}, {"data-arm", arm_str(instance, a)}, {"opacity", "0.6"}});
    svg.title("arm " + arm_str(instance, a) + " at home");
    for (int pass = 0; pass < 2; ++pass) {
      const char* colour = pass == 0 ? arm_colour(a) : arm_light(a);
      const double extra = pass == 0 ? 2.0 : 0.0;
      for (const Capsule& cap : caps) {
        const double w = 2.0 * cap.radius * scale + extra;
        if ((cap.p - cap.q).norm() < 1e-9)
          svg.circle(X(cap.p.x()), Y(cap.p.y()), w / 2, {{"fill", colour}});
        else
          svg.line(X(cap.p.x()), Y(cap.p.y()), X(cap.q.x()), Y(cap.q.y()),
                   {{"stroke", colour}, {"stroke-width", num(w)}, {"stroke-linecap", "round"}});
      }
    }
    svg.close_group();
    const ArmPose pose = forward(arm, arm.home);
    svg.circle(X(arm.base.x()), Y(arm.base.y()), 2.5, {{"fill", kInk}});
    svg.text(X(arm.base.x()), Y(arm.base.y()) + 4 + arm.base_radius.value() * scale + 10,
             "base " + arm_str(instance, a),
             {{"font-size", "11"},
              {"font-weight", "bold"},
              {"text-anchor", "middle"},
              {"fill", arm_colour(a)}});
    svg.circle(X(pose.tool.x()), Y(pose.tool.y()), 3, {{"fill", "white"}, {"stroke", kInk}});
    svg.text(X(pose.tool.x()), Y(pose.tool.y()) - 7, "home " + arm_str(instance, a),
             {{"font-size", "9"}, {"text-anchor", "middle"}, {"fill", kInk}});
  }
}

void draw_tool_paths(Svg& svg, const Instance& instance, const Plan* plan, const CellFrame& f) {
  auto P = [&](const Vec2& p) { return f.P(p); };
  // Tool paths: each joint-interpolated move sampled through forward(); an arrowhead at
  // the middle of each move.
  if (plan) {
    constexpr int kSamples = 16;
    for (int a = 0; a < std::min(plan->arms(), instance.num_arms()); ++a) {
      const ArmModel& arm = instance.arm(a);
      const ArmNodes& nodes = instance.nodes(a);
      std::vector<int> seq{0};
      for (const int t : plan->tasks[a])
        if (t >= 0 && t < instance.num_tasks() && instance.serves(a, t))
          seq.push_back(nodes.node_of_task[t]);
      if (instance.return_home() && seq.size() > 1) seq.push_back(0);
      std::vector<Pt> pts;
      std::vector<std::array<Pt, 3>> arrows;
      for (std::size_t k = 0; k + 1 < seq.size(); ++k) {
        const Config q0 = nodes.config[seq[k]], q1 = nodes.config[seq[k + 1]];
        auto at = [&](double s) {
          const Config q{q0.q1 + s * (q1.q1 - q0.q1), q0.q2 + s * (q1.q2 - q0.q2)};
          return forward(arm, q).tool;
        };
        for (int i = (k == 0 ? 0 : 1); i <= kSamples; ++i)
          pts.push_back(P(at(i / double(kSamples))));
        // At s = 0.6, so that a move and its reverse show two arrows.
        const Pt m0 = P(at(0.55)), m1 = P(at(0.65)), mid = P(at(0.6));
        const double dx = m1.first - m0.first, dy = m1.second - m0.second;
        const double len = std::hypot(dx, dy);
        if (len > 1e-6) {
          const double ux = dx / len, uy = dy / len, L = 8.0, W = 3.5;
          arrows.push_back({Pt{mid.first + ux * L / 2, mid.second + uy * L / 2},
                            Pt{mid.first - ux * L / 2 - uy * W, mid.second - uy * L / 2 + ux * W},
                            Pt{mid.first - ux * L / 2 + uy * W, mid.second - uy * L / 2 - ux * W}});
        }
      }
      if (pts.empty()) pts.push_back(P(forward(arm, nodes.config[0]).tool));
      svg.path(path_data(pts), {{"fill", "none"},
                                {"stroke", arm_colour(a)},
                                {"stroke-width", "1.8"},
                                {"stroke-linejoin", "round"},
                                {"class", "toolpath"},
                                {"data-arm", arm_str(instance, a)}});
      svg.open_group({{"class", "arrows"}, {"fill", arm_colour(a)}});
      for (const auto& tri : arrows) svg.polygon({tri[0], tri[1], tri[2]});
      svg.close_group();
    }
  }
}

// `served[t]`: the arm serving task t in the plan (-1: none), `step_of[t]`: its step number.
void draw_tasks(Svg& svg, const Instance& instance, const std::vector<int>& served,
                const std::vector<int>& step_of, const CellFrame& f) {
  auto P = [&](const Vec2& p) { return f.P(p); };
  // Tasks: a dot (in the serving arm's colour), the id above right, the step number below.
  svg.open_group({{"class", "tasks"}});
  for (std::size_t t = 0; t < served.size(); ++t) {
    const Task& task = instance.tasks()[t];
    const Pt p = P(task.point);
    const int a = served[t];
    svg.circle(p.first, p.second, 3,
               {{"fill", a < 0 ? "#777777" : arm_colour(a)},
                {"stroke", "white"},
                {"stroke-width", "0.8"}});
    svg.text(p.first + 4, p.second - 4, std::to_string(task.id),
             {{"font-size", "9"}, {"fill", kInk}, {"class", "task-id"}});
    if (a >= 0)
      svg.text(p.first - 4, p.second + 11, std::to_string(step_of[t]),
               {{"font-size", "9"},
                {"font-weight", "bold"},
                {"text-anchor", "end"},
                {"fill", arm_colour(a)},
                {"class", "step"}});
  }
  svg.close_group();
}

}  // namespace

Svg cell_svg(const Instance& instance, const Plan* plan) {
  const CellFrame f(instance);
  const double left = f.left;
  Svg svg(f.left + f.pw + f.right, f.top + f.ph + f.bottom);
  svg.rect(0, 0, svg.width(), svg.height(), {{"fill", "white"}});
  svg.text(
      left, 20,
      "cell " + instance.name() + ": reach regions, arms at home" + (plan ? ", tool paths" : ""),
      {{"font-size", "14"}, {"font-weight", "bold"}, {"fill", kInk}});
  draw_reach(svg, instance, f);
  draw_axes(svg, f);
  draw_arms_at_home(svg, instance, f);
  // Which arm serves each task in the plan, and its step number.
  std::vector<int> served(static_cast<std::size_t>(instance.num_tasks()), -1);
  std::vector<int> step_of(served.size(), 0);
  if (plan)
    for (int a = 0; a < std::min(plan->arms(), instance.num_arms()); ++a)
      for (std::size_t k = 0; k < plan->tasks[a].size(); ++k) {
        const int t = plan->tasks[a][k];
        if (t < 0 || t >= instance.num_tasks()) continue;
        served[static_cast<std::size_t>(t)] = a;
        step_of[static_cast<std::size_t>(t)] = static_cast<int>(k) + 1;
      }

  draw_tool_paths(svg, instance, plan, f);
  draw_tasks(svg, instance, served, step_of, f);
  std::vector<LegendEntry> entries;
  for (int a = 0; a < instance.num_arms(); ++a)
    entries.push_back(
        {"reach " + arm_str(instance, a), {{"fill", arm_pale(a)}, {"stroke", "#999999"}}});
  entries.push_back({instance.num_arms() == 2 ? "reach both" : "reach 2+ arms",
                     {{"fill", kBothPale}, {"stroke", "#999999"}}});
  // Two arms: the tool paths' legend as it always was; more: the colours above name the arms.
  if (plan && instance.num_arms() == 2)
    for (int a = 0; a < 2; ++a)
      entries.push_back({"tool path " + arm_str(instance, a) + " (step no.)",
                         {{"stroke", arm_colour(a)}, {"stroke-width", "2"}},
                         true});
  legend(svg, left, 34, entries);
  return svg;
}

// ---------------------------------------------------------------------------------------
// Gantt chart

Svg gantt_svg(const Instance& instance, const Schedule& schedule) {
  double horizon = std::max(schedule.makespan, 0.0);
  const int lanes = static_cast<int>(schedule.ops.size());
  for (int a = 0; a < lanes; ++a)
    for (const auto& op : schedule.ops[a]) horizon = std::max(horizon, op.end);
  if (!(horizon > 0.0)) horizon = 1.0;
  const double left = 40, right = 30, top = 56, lane_h = 34, lane_gap = 16, plot_w = 860;
  const double lanes_h = lanes * lane_h + std::max(lanes - 1, 0) * lane_gap;
  Svg svg(left + plot_w + right, top + lanes_h + 76);
  const double scale = plot_w / horizon;
  auto X = [&](double t) { return left + t * scale; };
  auto lane_y = [&](int a) { return top + a * (lane_h + lane_gap); };

  svg.rect(0, 0, svg.width(), svg.height(), {{"fill", "white"}});
  svg.text(left, 20,
           "schedule of " + instance.name() + ": makespan " + fixed(schedule.makespan, 3) + " s",
           {{"font-size", "14"}, {"font-weight", "bold"}, {"fill", kInk}});

  // Time axis with grid.
  const double bottom = top + lanes_h;
  svg.open_group({{"class", "axes"}, {"font-size", "10"}, {"fill", kInk}});
  for (const double t : ticks(0.0, horizon, nice_step(horizon, 12))) {
    svg.line(X(t), top - 4, X(t), bottom + 4, {{"stroke", kGrid}, {"stroke-width", "0.6"}});
    svg.text(X(t), bottom + 16, num(t, 2), {{"text-anchor", "middle"}});
  }
  svg.line(left, bottom + 4, left + plot_w, bottom + 4, {{"stroke", kInk}});
  svg.text(left + plot_w / 2, bottom + 32, "time (s)", {{"text-anchor", "middle"}});
  svg.close_group();

  for (int a = 0; a < lanes; ++a) {
    const double y = lane_y(a);
    svg.text(left - 10, y + lane_h / 2 + 5, arm_str(instance, a),
             {{"font-size", "14"},
              {"font-weight", "bold"},
              {"text-anchor", "end"},
              {"fill", arm_colour(a)}});
    svg.open_group({{"class", "lane"}, {"data-arm", arm_str(instance, a)}, {"font-size", "10"}});
    // Waits: before the first operation, between operations, after the last one.
    std::vector<std::pair<double, double>> waits;
    double t = 0.0;
    for (const auto& op : schedule.ops[a]) {
      if (op.start > t + 1e-9) waits.emplace_back(t, op.start);
      t = std::max(t, op.end);
    }
    if (horizon > t + 1e-9 && schedule.makespan > t + 1e-9)
      waits.emplace_back(t, schedule.makespan);
    for (const auto& [w0, w1] : waits) {
      const double w = X(w1) - X(w0);
      svg.rect(X(w0), y + lane_h * 0.3, w, lane_h * 0.4,
               {{"fill", "#eeeeee"},
                {"stroke", "#aaaaaa"},
                {"stroke-dasharray", "3 2"},
                {"class", "wait"}});
      if (w > text_width("wait", 9) + 4)
        svg.text(X(w0) + w / 2, y + lane_h / 2 + 3, "wait",
                 {{"font-size", "9"}, {"text-anchor", "middle"}, {"fill", "#777777"}});
    }
    for (const auto& op : schedule.ops[a]) {
      const bool move = op.kind == OpKind::Move;
      const double x0 = X(op.start), w = X(op.end) - X(op.start);
      const std::string label =
          move ? instance.node_label(a, op.from) + "\u2192" + instance.node_label(a, op.to)
               : instance.node_label(a, op.to);
      svg.open_group({{"class", move ? "op move" : "op work"}});
      svg.title(std::string(move ? "move " : "work at ") + label + ": " + fixed(op.start, 3) +
                " - " + fixed(op.end, 3) + " s");
      svg.rect(x0, y, w, lane_h,
               {{"fill", move ? arm_light(a) : arm_colour(a)},
                {"stroke", arm_colour(a)},
                {"stroke-width", "0.8"}});
      if (w > text_width(label, 10) + 4)
        svg.text(x0 + w / 2, y + lane_h / 2 + 3.5, label,
                 {{"text-anchor", "middle"}, {"fill", move ? kInk : "white"}});
      svg.close_group();
    }
    svg.close_group();
  }

  // Makespan.
  const double xm = X(schedule.makespan);
  svg.open_group({{"class", "makespan"}});
  svg.line(xm, top - 10, xm, bottom + 4,
           {{"stroke", kObstacle}, {"stroke-width", "1.5"}, {"stroke-dasharray", "5 3"}});
  svg.text(xm, top - 13, "makespan " + fixed(schedule.makespan, 3) + " s",
           {{"font-size", "11"},
            {"text-anchor", xm > left + plot_w - 60 ? "end" : "middle"},
            {"fill", kObstacle}});
  svg.close_group();

  legend(svg, left, bottom + 44,
         {{"move (from\u2192to)", {{"fill", arm_light(0)}, {"stroke", arm_colour(0)}}},
          {"work", {{"fill", arm_colour(0)}}},
          {"wait", {{"fill", "#eeeeee"}, {"stroke", "#aaaaaa"}, {"stroke-dasharray", "3 2"}}}});
  return svg;
}

// ---------------------------------------------------------------------------------------
// Coordination diagram

std::vector<Pt> coordination_path(const TimedEventProblem& problem,
                                  const TimedEventSchedule& schedule) {
  if (schedule.start_a.size() != problem.a().size() ||
      schedule.start_b.size() != problem.b().size())
    throw std::invalid_argument(
        "coordination path: the schedule has " + std::to_string(schedule.start_a.size()) + " + " +
        std::to_string(schedule.start_b.size()) + " start times, the problem " +
        std::to_string(problem.n()) + " + " + std::to_string(problem.m()) + " operations");
  std::vector<double> times{0.0};
  for (std::size_t i = 0; i < problem.a().size(); ++i) {
    times.push_back(schedule.start_a[i]);
    times.push_back(schedule.start_a[i] + problem.a()[i]);
  }
  for (std::size_t j = 0; j < problem.b().size(); ++j) {
    times.push_back(schedule.start_b[j]);
    times.push_back(schedule.start_b[j] + problem.b()[j]);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  auto elapsed = [](const std::vector<double>& dur, const std::vector<double>& start, double t) {
    double sum = 0.0;
    for (std::size_t k = 0; k < dur.size(); ++k) sum += std::clamp(t - start[k], 0.0, dur[k]);
    return sum;
  };
  std::vector<Pt> out;
  for (const double t : times) {
    if (t < 0.0) continue;
    const Pt p{elapsed(problem.a(), schedule.start_a, t),
               elapsed(problem.b(), schedule.start_b, t)};
    if (out.empty() || std::abs(out.back().first - p.first) > 1e-12 ||
        std::abs(out.back().second - p.second) > 1e-12)
      out.push_back(p);
  }
  if (out.empty()) out.push_back({0.0, 0.0});
  return out;
}

namespace {

// The coordination diagram's drawing area: the grid coordinates x_i = a_1 + ... + a_i (y_j
// likewise) mapped to pixels, y up.
struct DiagramFrame {
  std::vector<double> xs{0.0}, ys{0.0};
  double left = 66, top = 84, right = 40, bottom = 52;
  double pw = 0.0, ph = 0.0, sx = 1.0, sy = 1.0;
  [[nodiscard]] double X(double x) const { return left + x * sx; }
  [[nodiscard]] double Y(double y) const { return top + ph - y * sy; }
};

// Grid lines of the points, with point indices on the top and right edges.
void draw_diagram_grid(Svg& svg, const TimedEventProblem& problem, const DiagramFrame& f,
                       const CoordinationArms& arms) {
  const std::vector<double>& xs = f.xs;
  const std::vector<double>& ys = f.ys;
  const double left = f.left, top = f.top, pw = f.pw, ph = f.ph;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  svg.open_group({{"class", "grid"}, {"font-size", "8"}, {"fill", "#888888"}});
  const double gap_x = problem.n() > 0 ? pw / problem.n() : pw;
  const double gap_y = problem.m() > 0 ? ph / problem.m() : ph;
  const int every_x = std::max(1, static_cast<int>(std::ceil(14.0 / gap_x)));
  const int every_y = std::max(1, static_cast<int>(std::ceil(12.0 / gap_y)));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    svg.line(X(xs[i]), top, X(xs[i]), top + ph, {{"stroke", kGrid}, {"stroke-width", "0.7"}});
    if (static_cast<int>(i) % every_x == 0)
      svg.text(X(xs[i]), top - 4, std::to_string(i), {{"text-anchor", "middle"}});
  }
  for (std::size_t j = 0; j < ys.size(); ++j) {
    svg.line(left, Y(ys[j]), left + pw, Y(ys[j]), {{"stroke", kGrid}, {"stroke-width", "0.7"}});
    if (static_cast<int>(j) % every_y == 0)
      svg.text(left + pw + 4, Y(ys[j]) + 3, std::to_string(j));
  }
  svg.text(left + pw / 2, top - 16, arms.name_a + "'s points",
           {{"text-anchor", "middle"}, {"font-size", "9"}});
  const double bx = left + pw + 26, by = top + ph / 2;
  svg.text(bx, by, arms.name_b + "'s points",
           {{"text-anchor", "middle"},
            {"font-size", "9"},
            {"transform", "rotate(90 " + num(bx) + " " + num(by) + ")"}});
  svg.close_group();
}

// Obstacles, one element per listed conflict.
void draw_obstacles(Svg& svg, const TimedEventProblem& problem, const DiagramFrame& f) {
  const std::vector<double>& xs = f.xs;
  const std::vector<double>& ys = f.ys;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  const auto& c = problem.conflicts();
  svg.open_group({{"class", "obstacles"}, {"fill", kObstacle}, {"stroke", kObstacle}});
  for (const auto& [i, j] : c.op_op) {
    const double x0 = X(xs[i - 1]), x1 = X(xs[i]), y0 = Y(ys[j]), y1 = Y(ys[j - 1]);
    svg.rect(x0, y0, x1 - x0, y1 - y0,
             {{"fill-opacity", "0.45"}, {"stroke-width", "0.6"}, {"class", "obstacle op_op"}});
  }
  for (const auto& [i, j] : c.point_op)
    svg.line(X(xs[i]), Y(ys[j - 1]), X(xs[i]), Y(ys[j]),
             {{"stroke-width", "3"}, {"class", "obstacle point_op"}});
  for (const auto& [i, j] : c.op_point)
    svg.line(X(xs[i - 1]), Y(ys[j]), X(xs[i]), Y(ys[j]),
             {{"stroke-width", "3"}, {"class", "obstacle op_point"}});
  for (const auto& [i, j] : c.point_point)
    svg.circle(X(xs[i]), Y(ys[j]), 3.2,
               {{"stroke", "white"}, {"stroke-width", "1"}, {"class", "obstacle point_point"}});
  svg.close_group();
}

}  // namespace

Svg coordination_svg(const TimedEventProblem& problem, const TimedEventSchedule* schedule,
                     const CoordinationArms& arms) {
  DiagramFrame f;
  std::vector<double>& xs = f.xs;
  std::vector<double>& ys = f.ys;
  for (const double v : problem.a()) xs.push_back(xs.back() + v);
  for (const double v : problem.b()) ys.push_back(ys.back() + v);
  const double tx = xs.back(), ty = ys.back();
  const double span = std::max({tx, ty, 1e-9});
  // One scale for both axes (a diagonal is simultaneous progress), at least 60 px a side.
  const double scale = 600.0 / span;
  f.pw = std::max(tx * scale, 60.0), f.ph = std::max(ty * scale, 60.0);
  f.sx = tx > 0 ? f.pw / tx : scale, f.sy = ty > 0 ? f.ph / ty : scale;
  const double pw = f.pw, ph = f.ph, left = f.left, top = f.top, right = f.right, bottom = f.bottom;
  std::string title = "coordination diagram: " + std::to_string(problem.n()) + " + " +
                      std::to_string(problem.m()) + " operations, " +
                      std::to_string(problem.conflicts().size()) + " conflicts";
  if (schedule && schedule->has_schedule())
    title += ", makespan " + fixed(schedule->makespan, 3) + " s";
  Svg svg(std::max({left + pw + right, left + text_width(title, 14) + 30, 520.0}),
          top + ph + bottom);
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };  // y up

  svg.rect(0, 0, svg.width(), svg.height(), {{"fill", "white"}});
  svg.text(left, 20, title, {{"font-size", "14"}, {"font-weight", "bold"}, {"fill", kInk}});

  draw_diagram_grid(svg, problem, f, arms);
  draw_obstacles(svg, problem, f);
  // Axes in seconds.
  const double step = nice_step(span, 8);
  svg.open_group({{"class", "axes"}, {"font-size", "10"}, {"fill", kInk}});
  for (const double x : ticks(0.0, tx, step)) {
    svg.line(X(x), top + ph, X(x), top + ph + 4, {{"stroke", kInk}});
    svg.text(X(x), top + ph + 15, num(x, 2), {{"text-anchor", "middle"}});
  }
  for (const double y : ticks(0.0, ty, step)) {
    svg.line(left - 4, Y(y), left, Y(y), {{"stroke", kInk}});
    svg.text(left - 6, Y(y) + 3.5, num(y, 2), {{"text-anchor", "end"}});
  }
  svg.rect(left, top, pw, ph, {{"fill", "none"}, {"stroke", kInk}});
  svg.text(left + pw / 2, top + ph + 32, arms.name_a + "'s elapsed busy time (s)",
           {{"text-anchor", "middle"}, {"fill", arm_colour(arms.index_a)}});
  svg.text(16, top + ph / 2, arms.name_b + "'s elapsed busy time (s)",
           {{"text-anchor", "middle"},
            {"fill", arm_colour(arms.index_b)},
            {"transform", "rotate(-90 16 " + num(top + ph / 2) + ")"}});
  svg.close_group();

  if (schedule && schedule->has_schedule()) {
    std::vector<Pt> pts;
    for (const auto& [x, y] : coordination_path(problem, *schedule)) pts.push_back({X(x), Y(y)});
    svg.polyline(pts, {{"fill", "none"},
                       {"stroke", kInk},
                       {"stroke-width", "2"},
                       {"stroke-linejoin", "round"},
                       {"class", "schedule-path"}});
    svg.circle(pts.front().first, pts.front().second, 3.5, {{"fill", kInk}});
    svg.circle(pts.back().first, pts.back().second, 3.5, {{"fill", "white"}, {"stroke", kInk}});
  }

  std::vector<LegendEntry> entries{
      {"op-op", {{"fill", kObstacle}, {"fill-opacity", "0.45"}, {"stroke", kObstacle}}},
      {"point-op / op-point", {{"stroke", kObstacle}, {"stroke-width", "3"}}, true}};
  if (schedule && schedule->has_schedule())
    entries.push_back({"schedule", {{"stroke", kInk}, {"stroke-width", "2"}}, true});
  const double x = legend(svg, left, 36, entries);
  svg.circle(x + 4, 41, 3.2, {{"fill", kObstacle}});
  svg.text(x + 12, 45.5, "point-point", {{"font-size", "11"}, {"fill", kInk}});
  return svg;
}

// ---------------------------------------------------------------------------------------

std::string cell_figure(const Instance& instance, const Plan* plan) {
  return cell_svg(instance, plan).str();
}
std::string gantt_figure(const Instance& instance, const Schedule& schedule) {
  return gantt_svg(instance, schedule).str();
}
std::string coordination_figure(const TimedEventProblem& problem,
                                const TimedEventSchedule* schedule, const CoordinationArms& arms) {
  return coordination_svg(problem, schedule, arms).str();
}

std::string stack_figures(const std::vector<Svg>& figures) {
  double w = 0.0, h = 0.0;
  for (const auto& f : figures) {
    w = std::max(w, f.width());
    h += f.height();
  }
  Svg out(w, h);
  out.rect(0, 0, w, h, {{"fill", "white"}});
  double y = 0.0;
  for (const auto& f : figures) {
    out.embed(f, 0.0, y);
    y += f.height();
  }
  return out.str();
}

Svg convergence_svg(const std::string& title, const std::vector<Series>& series) {
  return step_chart(title, "seconds since the start", "", series);
}

Svg step_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
               const std::vector<Series>& series, double x_min) {
  const double left = 70, top = 40, pw = 760, ph = 260, bottom = 50, right = 190;
  Svg svg(left + pw + right, top + ph + bottom);
  svg.rect(0, 0, svg.width(), svg.height(), {{"fill", "white"}});
  svg.text(left, 22, title, {{"font-size", "14"}, {"font-weight", "bold"}, {"fill", kInk}});
  double tmax = x_min, vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (const Series& s : series)
    for (const auto& [t, v] : s.points) {
      if (!std::isfinite(t) || !std::isfinite(v)) continue;
      tmax = std::max(tmax, t);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
  if (!(vmin <= vmax)) return svg;  // nothing to draw
  tmax = std::max(tmax, x_min + 1e-3);
  const double pad = std::max((vmax - vmin) * 0.05, 1e-3);
  vmin -= pad;
  vmax += pad;
  auto X = [&](double t) { return left + (t - x_min) / (tmax - x_min) * pw; };
  auto Y = [&](double v) { return top + (vmax - v) / (vmax - vmin) * ph; };
  svg.open_group({{"class", "axes"}, {"font-size", "11"}, {"fill", kInk}});
  for (const double t : ticks(x_min, tmax, nice_step(tmax - x_min, 10))) {
    svg.line(X(t), top, X(t), top + ph, {{"stroke", kGrid}});
    svg.text(X(t), top + ph + 16, num(t), {{"text-anchor", "middle"}});
  }
  for (const double v : ticks(vmin, vmax, nice_step(vmax - vmin, 6))) {
    svg.line(left, Y(v), left + pw, Y(v), {{"stroke", kGrid}});
    svg.text(left - 6, Y(v) + 4, num(v, 3), {{"text-anchor", "end"}});
  }
  svg.text(left + pw / 2, top + ph + 36, x_label, {{"text-anchor", "middle"}});
  if (!y_label.empty())
    svg.text(
        14, top + ph / 2, y_label,
        {{"text-anchor", "middle"}, {"transform", "rotate(-90 14 " + num(top + ph / 2) + ")"}});
  svg.close_group();
  const char* colours[] = {"#1f5fbf", "#d9480f", "#2b8a3e", "#862e9c", "#495057"};
  double ly = top + 10;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = colours[k % 5];
    std::vector<std::pair<double, double>> pts;
    double last = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [t, v] : series[k].points) {
      if (!std::isfinite(t) || !std::isfinite(v)) continue;
      if (!pts.empty()) pts.emplace_back(X(t), Y(last));  // a step: best-so-far curves
      pts.emplace_back(X(t), Y(v));
      last = v;
    }
    if (pts.empty()) continue;
    const std::size_t improvements = pts.size();
    pts.emplace_back(X(tmax), Y(last));  // best so far until the end of the run
    svg.polyline(pts,
                 {{"class", "series"}, {"fill", "none"}, {"stroke", c}, {"stroke-width", "2"}});
    for (std::size_t p = 0; p < improvements; p += 2)  // the improvements (corners between)
      svg.circle(pts[p].first, pts[p].second, 3, {{"fill", c}});
    svg.line(left + pw + 14, ly, left + pw + 34, ly, {{"stroke", c}, {"stroke-width", "2"}});
    svg.text(left + pw + 40, ly + 4, series[k].name, {{"font-size", "11"}, {"fill", kInk}});
    ly += 18;
  }
  return svg;
}

std::string layout_figure(const Instance& before, const Plan* before_plan, const Instance& after,
                          const Plan* after_plan, const std::vector<Series>& convergence) {
  const Svg a = cell_svg(before, before_plan);
  const Svg b = cell_svg(after, after_plan);
  Svg row(a.width() + b.width(), std::max(a.height(), b.height()));
  row.embed(a, 0.0, 0.0);
  row.embed(b, a.width(), 0.0);
  return stack_figures(
      {row, convergence_svg("convergence: proxy (relaxation heuristic) and verified makespan, s",
                            convergence)});
}

}  // namespace duet::viz
