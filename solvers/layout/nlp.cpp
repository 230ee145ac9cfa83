#include "solvers/layout/nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace duet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCosMargin = 1e-6;  // keeps cos q2 off +-1, where acos' derivative blows up

// Into (-pi, pi].
double wrap_pi(double a) {
  const double two_pi = 2.0 * kPi;
  a = std::fmod(a + kPi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - kPi;
}

// The representative of q + 2 pi k at or above lo (as duet::inverse picks it).
double shift_into(double q, double lo) {
  return q + std::ceil((lo - q) / (2.0 * kPi)) * 2.0 * kPi;
}

}  // namespace

double smoothed_joint_time(const JointDynamics& joint, double dq, double eps, double* derivative) {
  const double s = std::sqrt(dq * dq + eps * eps);
  const double ds = dq / s;
  const double v = joint.max_speed;
  const double a = joint.max_accel;
  double t = 0.0, dt = 0.0;
  if (a <= 0.0) {
    t = s / v;
    dt = 1.0 / v;
  } else if (s >= v * v / a) {  // cruise phase reached (C1 at the switch)
    t = s / v + v / a;
    dt = 1.0 / v;
  } else {
    t = 2.0 * std::sqrt(s / a);
    dt = 1.0 / std::sqrt(a * s);
  }
  if (derivative) *derivative = dt * ds;
  return t;
}

FixedSequenceNlp::FixedSequenceNlp(const Instance& today, const LayoutSpace& space,
                                   const std::vector<std::vector<int>>& tours,
                                   const std::vector<double>& incumbent, double eps)
    : today_(&today), space_(&space), eps_(eps), layout_size_(space.size()) {
  if (!today.return_home())
    throw std::invalid_argument("FixedSequenceNlp: needs closed tours (return_home)");
  if (static_cast<int>(tours.size()) != today.num_arms())
    throw std::invalid_argument("FixedSequenceNlp: one tour per arm");
  for (const LayoutRange& r : space.ranges()) {
    mid_.push_back(0.5 * (r.lo + r.hi));
    half_.push_back(0.5 * (r.hi - r.lo));
  }
  incumbent_scaled_ = scaled(incumbent);
  const Placement p = space.placement(incumbent);

  build_nodes(tours, p);
  x_lo_.assign(n_, 0.0);
  x_hi_.assign(n_, kInf);
  for (int k = 0; k < layout_size_; ++k) {
    x_lo_[k] = half_[k] > 0.0 ? -1.0 : 0.0;
    x_hi_[k] = half_[k] > 0.0 ? 1.0 : 0.0;
  }

  build_rows();
}

void FixedSequenceNlp::build_nodes(const std::vector<std::vector<int>>& tours, const Placement& p) {
  nodes_.assign(tours.size(), {});
  work_.assign(tours.size(), 0.0);
  int t_index = layout_size_ + 1;  // after the layout and z
  for (int a = 0; a < num_arms(); ++a) {
    const ArmModel& arm = today_->arm(a);
    nodes_[a].push_back(Node{});  // home: q1 = given home q1 + mount, q2 as given
    for (int task : tours[a]) {
      Node node;
      node.task = task;
      const Vec2 d = p.task_point(today_->tasks()[task].point) - p.base[a];
      const double l1 = arm.link1.value(), l2 = arm.link2.value();
      const double c2 =
          std::clamp((d.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
      const double q2raw = arm.elbow_sign * std::acos(c2);
      node.raw1_ref =
          std::atan2(d.y(), d.x()) - std::atan2(l2 * std::sin(q2raw), l1 + l2 * std::cos(q2raw));
      node.q1_ref = shift_into(node.raw1_ref, arm.limits[0].lo.value() + p.mount[a].value());
      node.q2_shift = shift_into(q2raw, arm.limits[1].lo.value()) - q2raw;
      nodes_[a].push_back(node);
      work_[a] += today_->tasks()[task].work.value();
    }
    const int count = static_cast<int>(nodes_[a].size());
    if (count > 1)
      for (int v = 0; v < count; ++v) moves_.push_back(Move{a, v, (v + 1) % count, t_index++});
  }
  n_ = t_index;
}

void FixedSequenceNlp::build_rows() {
  auto layout_entries = [&](int row) {
    for (int k = 0; k < layout_size_; ++k) {
      jac_row_.push_back(row);
      jac_col_.push_back(k);
    }
  };
  int row = 0;
  for (const Move& m : moves_)
    for (int j = 0; j < 2; ++j) {
      g_lo_.push_back(0.0);
      g_hi_.push_back(kInf);
      layout_entries(row);
      jac_row_.push_back(row);
      jac_col_.push_back(m.t_index);
      ++row;
    }
  rows_busy_ = row;
  for (int a = 0; a < num_arms(); ++a) {
    g_lo_.push_back(work_[a]);
    g_hi_.push_back(kInf);
    jac_row_.push_back(row);
    jac_col_.push_back(z_index());
    for (const Move& m : moves_)
      if (m.arm == a) {
        jac_row_.push_back(row);
        jac_col_.push_back(m.t_index);
      }
    ++row;
  }
  rows_limits_ = row;
  for (int a = 0; a < num_arms(); ++a) {
    const ArmModel& arm = today_->arm(a);
    for (std::size_t v = 1; v < nodes_[a].size(); ++v) {
      g_lo_.push_back(arm.limits[0].lo.value());  // q1 in the arm's own frame
      g_hi_.push_back(arm.limits[0].hi.value());
      layout_entries(row++);
      // q2 = elbow * acos(c2) + shift within [lo2, hi2], as a range of c2.
      const double A = arm.limits[1].lo.value() - nodes_[a][v].q2_shift;
      const double B = arm.limits[1].hi.value() - nodes_[a][v].q2_shift;
      const double lo_acos = arm.elbow_sign > 0 ? std::max(0.0, A) : std::max(0.0, -B);
      const double hi_acos = arm.elbow_sign > 0 ? std::min(kPi, B) : std::min(kPi, -A);
      g_lo_.push_back(std::max(std::cos(hi_acos), -1.0 + kCosMargin));
      g_hi_.push_back(std::min(std::cos(lo_acos), 1.0 - kCosMargin));
      layout_entries(row++);
    }
  }
  if (space_->vary() == LayoutVary::Bases) {
    row_separation_ = row;
    // |b_a - b_b|^2 / separation^2 >= 1 + 1e-6: the discs must not touch (the instance's
    // check is strict).
    for (int a = 0; a < num_arms(); ++a)
      for (int b = a + 1; b < num_arms(); ++b) {
        g_lo_.push_back(1.0 + 1e-6);
        g_hi_.push_back(kInf);
        layout_entries(row++);
      }
  }
}

std::vector<double> FixedSequenceNlp::user_layout(const std::vector<double>& x) const {
  std::vector<double> u(layout_size_);
  for (int k = 0; k < layout_size_; ++k) u[k] = mid_[k] + half_[k] * x[k];
  return u;
}

std::vector<double> FixedSequenceNlp::layout_of(const std::vector<double>& x) const {
  std::vector<double> u = user_layout(x);
  // Exactly the range ends where the solver sits on a bound.
  const auto& r = space_->ranges();
  for (int k = 0; k < layout_size_; ++k) u[k] = std::clamp(u[k], r[k].lo, r[k].hi);
  return u;
}

std::vector<double> FixedSequenceNlp::scaled(const std::vector<double>& layout) const {
  std::vector<double> y(layout_size_);
  for (int k = 0; k < layout_size_; ++k)
    y[k] = half_[k] > 0.0 ? std::clamp((layout[k] - mid_[k]) / half_[k], -1.0, 1.0) : 0.0;
  return y;
}

void FixedSequenceNlp::angles(const std::vector<double>& x, int a, int v, double q[2],
                              std::vector<double> dq[2], double& c2_out,
                              std::vector<double>& dc2_out) const {
  const std::vector<double> u = user_layout(x);
  const Placement p = space_->placement(u);
  const ArmModel& arm = today_->arm(a);
  const Node& node = nodes_[a][static_cast<std::size_t>(v)];
  dq[0].assign(layout_size_, 0.0);
  dq[1].assign(layout_size_, 0.0);
  dc2_out.assign(layout_size_, 0.0);
  c2_out = std::cos(arm.home.q2);
  if (node.task < 0) {  // home: fixed in the arm's frame
    q[0] = arm.home.q1 + p.mount[a].value();
    q[1] = arm.home.q2;
    std::vector<double> dm;
    space_->mount_gradient(a, dm);
    for (int k = 0; k < layout_size_; ++k) dq[0][k] = dm[k] * half_[k];
    return;
  }
  const Vec2 given = today_->tasks()[node.task].point;
  const Vec2 d = p.task_point(given) - p.base[a];
  std::vector<double> px, py, bx, by;
  space_->task_gradient(u, given, px, py);
  space_->base_gradient(a, bx, by);
  const double l1 = arm.link1.value(), l2 = arm.link2.value();
  const double r2 = d.squaredNorm();
  const double c2_true = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  const double c2 = std::clamp(c2_true, -1.0 + 1e-12, 1.0 - 1e-12);
  const double s = arm.elbow_sign;
  const double q2raw = s * std::acos(c2);
  // Out of reach, q2 is held at the clamped value: its derivative is 0 there (the c2 row,
  // with its own exact derivative, pulls the point back into reach).
  const double dq2_dc2 = c2 == c2_true ? -s / std::sqrt(1.0 - c2 * c2) : 0.0;
  const double beta = std::atan2(l2 * std::sin(q2raw), l1 + l2 * std::cos(q2raw));
  const double raw1 = std::atan2(d.y(), d.x()) - beta;
  const double dbeta_dq2 =
      l2 * (l2 + l1 * std::cos(q2raw)) / (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * std::cos(q2raw));
  q[0] = node.q1_ref + wrap_pi(raw1 - node.raw1_ref);
  q[1] = q2raw + node.q2_shift;
  c2_out = c2_true;
  for (int k = 0; k < layout_size_; ++k) {
    const double ddx = (px[k] - bx[k]) * half_[k];
    const double ddy = (py[k] - by[k]) * half_[k];
    const double dc2 = (d.x() * ddx + d.y() * ddy) / (l1 * l2);
    const double dalpha = (d.x() * ddy - d.y() * ddx) / r2;
    dc2_out[k] = dc2;
    dq[1][k] = dq2_dc2 * dc2;
    dq[0][k] = dalpha - dbeta_dq2 * dq[1][k];
  }
}

std::vector<double> FixedSequenceNlp::start() const {
  std::vector<double> x(n_, 0.0);
  for (int k = 0; k < layout_size_; ++k) x[k] = incumbent_scaled_[k];
  return start_from(x);
}

std::vector<double> FixedSequenceNlp::start_from(const std::vector<double>& layout_part) const {
  std::vector<double> x(n_, 0.0);
  for (int k = 0; k < layout_size_; ++k) x[k] = layout_part[k];
  std::vector<double> busy = work_;
  const NodeAngles q = node_angles(x);
  for (const Move& m : moves_) {
    double t = 0.0;
    for (int j = 0; j < 2; ++j)
      t = std::max(t,
                   smoothed_joint_time(today_->arm(m.arm).joints[j],
                                       q.q[m.arm][m.to][j] - q.q[m.arm][m.from][j], eps_, nullptr));
    x[m.t_index] = t;
    busy[m.arm] += t;
  }
  x[z_index()] = *std::max_element(busy.begin(), busy.end());
  return x;
}

double FixedSequenceNlp::smoothed_busy(const std::vector<double>& x) const {
  return start_from(x)[z_index()];
}

FixedSequenceNlp::NodeAngles FixedSequenceNlp::node_angles(const std::vector<double>& x) const {
  NodeAngles out;
  const auto arms = static_cast<std::size_t>(num_arms());
  out.q.resize(arms);
  out.dq.resize(arms);
  out.c2.resize(arms);
  out.dc2.resize(arms);
  for (int a = 0; a < num_arms(); ++a)
    for (std::size_t v = 0; v < nodes_[a].size(); ++v) {
      double q[2], c2 = 0.0;
      std::vector<double> dq[2], dc2;
      angles(x, a, static_cast<int>(v), q, dq, c2, dc2);
      out.q[a].push_back({q[0], q[1]});
      out.c2[a].push_back(c2);
      out.dc2[a].push_back(std::move(dc2));
      out.dq[a].push_back({std::move(dq[0]), std::move(dq[1])});
    }
  return out;
}

void FixedSequenceNlp::objective_gradient(std::vector<double>& grad) const {
  grad.assign(n_, 0.0);
  grad[z_index()] = 1.0;
}

void FixedSequenceNlp::constraints(const std::vector<double>& x, std::vector<double>& g) const {
  g.assign(g_lo_.size(), 0.0);
  evaluate(x, &g, nullptr);
}

void FixedSequenceNlp::jacobian(const std::vector<double>& x, std::vector<double>& values) const {
  values.assign(jac_row_.size(), 0.0);
  evaluate(x, nullptr, &values);
}

// Rows and Jacobian entries in the order the constructor laid them out.
void FixedSequenceNlp::evaluate(const std::vector<double>& x, std::vector<double>* g,
                                std::vector<double>* jac) const {
  const NodeAngles q = node_angles(x);
  std::size_t e = 0;  // next Jacobian entry
  int row = 0;
  for (const Move& m : moves_)
    for (int j = 0; j < 2; ++j) {
      double dt = 0.0;
      const double t = smoothed_joint_time(today_->arm(m.arm).joints[j],
                                           q.q[m.arm][m.to][j] - q.q[m.arm][m.from][j], eps_, &dt);
      if (g) (*g)[row] = x[m.t_index] - t;
      if (jac) {
        for (int k = 0; k < layout_size_; ++k)
          (*jac)[e + k] = -dt * (q.dq[m.arm][m.to][j][k] - q.dq[m.arm][m.from][j][k]);
        (*jac)[e + layout_size_] = 1.0;
      }
      e += layout_size_ + 1;
      ++row;
    }
  for (int a = 0; a < num_arms(); ++a) {
    double sum = 0.0;
    if (jac) (*jac)[e] = 1.0;
    ++e;
    for (const Move& m : moves_)
      if (m.arm == a) {
        sum += x[m.t_index];
        if (jac) (*jac)[e] = -1.0;
        ++e;
      }
    if (g) (*g)[row] = x[z_index()] - sum;
    ++row;
  }
  std::vector<double> dm;
  for (int a = 0; a < num_arms(); ++a) {
    space_->mount_gradient(a, dm);
    for (int k = 0; k < layout_size_; ++k) dm[k] *= half_[k];
    const double mount = space_->placement(user_layout(x)).mount[a].value();
    for (std::size_t v = 1; v < nodes_[a].size(); ++v) {
      if (g) (*g)[row] = q.q[a][v][0] - mount;
      if (jac)
        for (int k = 0; k < layout_size_; ++k) (*jac)[e + k] = q.dq[a][v][0][k] - dm[k];
      e += layout_size_;
      ++row;
      // cos q2 from the law of cosines: smooth everywhere, also out of reach (|c2| > 1).
      if (g) (*g)[row] = q.c2[a][v];
      if (jac)
        for (int k = 0; k < layout_size_; ++k) (*jac)[e + k] = q.dc2[a][v][k];
      e += layout_size_;
      ++row;
    }
  }
  if (row_separation_ >= 0) {
    const Placement p = space_->placement(user_layout(x));
    std::vector<double> ax, ay, bx, by, grad(layout_size_);
    for (int a = 0; a < num_arms(); ++a)
      for (int b = a + 1; b < num_arms(); ++b) {
        const double sep = today_->arm(a).base_radius.value() + today_->arm(b).base_radius.value() +
                           2.0 * today_->safety_margin().value();
        const Vec2 d = p.base[a] - p.base[b];
        if (g) (*g)[row] = d.squaredNorm() / (sep * sep);
        space_->base_gradient(a, ax, ay);
        space_->base_gradient(b, bx, by);
        for (int k = 0; k < layout_size_; ++k)
          grad[k] =
              2.0 * (d.x() * (ax[k] - bx[k]) + d.y() * (ay[k] - by[k])) * half_[k] / (sep * sep);
        for (int k = 0; k < layout_size_; ++k, ++e)
          if (jac) (*jac)[e] = grad[k];
        ++row;
      }
  }
}

}  // namespace duet
