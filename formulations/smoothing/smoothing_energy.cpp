#include "formulations/smoothing/smoothing_energy.hpp"

#include <cassert>

namespace omtscan {

namespace {

// One segment term e = 2 q / s, q = |p_i - p_{i+1}|^2, s = eta_i + eta_{i+1}, and its
// derivatives de/dq = 2/s, de/ds = -2q/s^2, d2e/dqds = -2/s^2, d2e/ds2 = 4q/s^3.
struct SegmentTerm {
  Point2 d;  // p_i - p_{i+1}
  double q, s;
  double e, de_dq, de_ds, d2e_dqds, d2e_ds2;
  SegmentTerm(Point2 a, Point2 b, double eta_a, double eta_b) {
    d = a - b;
    q = d.squared_norm();
    s = eta_a + eta_b;
    e = 2.0 * q / s;
    de_dq = 2.0 / s;
    de_ds = -2.0 * q / (s * s);
    d2e_dqds = -2.0 / (s * s);
    d2e_ds2 = 4.0 * q / (s * s * s);
  }
};

void add(Mat2& m, double xx, double xy, double yx, double yy) {
  m.m[0][0] += xx;
  m.m[0][1] += xy;
  m.m[1][0] += yx;
  m.m[1][1] += yy;
}

// m += a u v^T
void add_outer(Mat2& m, double a, Point2 u, Point2 v) {
  add(m, a * u.x * v.x, a * u.x * v.y, a * u.y * v.x, a * u.y * v.y);
}

}  // namespace

SmoothingEnergy::SmoothingEnergy(const SmoothingProblem& problem)
    : field_(*problem.eta),
      tasks_(problem.tasks),
      lambda_(problem.lambda),
      floor_(problem.eta_floor) {}

FieldSample SmoothingEnergy::eta(Point2 p) const {
  FieldSample s = field_.sample(p);
  if (s.value < floor_) return FieldSample{floor_, {}, 0.0};
  return s;
}

double SmoothingEnergy::value(std::span<const Point2> path) const {
  double e = 0.0;
  if (path.empty()) return e;
  double prev = eta(path[0]).value;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double next = eta(path[i + 1]).value;
    e += 2.0 * squared_distance(path[i], path[i + 1]) / (prev + next);
    prev = next;
  }
  for (const SmoothingTask& t : tasks_) e += lambda_ * squared_distance(path[t.sample], t.anchor);
  return e;
}

double SmoothingEnergy::value(std::span<const Point2> path, std::span<const double> eta) const {
  assert(eta.size() == path.size());
  double e = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    e += 2.0 * squared_distance(path[i], path[i + 1]) / (eta[i] + eta[i + 1]);
  }
  for (const SmoothingTask& t : tasks_) e += lambda_ * squared_distance(path[t.sample], t.anchor);
  return e;
}

double SmoothingEnergy::gradient(std::span<const Point2> path, std::span<Point2> grad,
                                 std::vector<double>* eta_out) const {
  assert(grad.size() == path.size());
  if (eta_out) eta_out->resize(path.size());
  std::fill(grad.begin(), grad.end(), Point2{});
  double e = 0.0;
  if (path.empty()) return e;
  FieldSample a = eta(path[0]);
  if (eta_out) (*eta_out)[0] = a.value;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const FieldSample b = eta(path[i + 1]);
    if (eta_out) (*eta_out)[i + 1] = b.value;
    const SegmentTerm t(path[i], path[i + 1], a.value, b.value);
    e += t.e;
    // dq/dp_i = 2d, dq/dp_{i+1} = -2d, ds/dp = grad eta.
    grad[i] += t.d * (2.0 * t.de_dq) + a.gradient * t.de_ds;
    grad[i + 1] += t.d * (-2.0 * t.de_dq) + b.gradient * t.de_ds;
    a = b;
  }
  for (const SmoothingTask& t : tasks_) {
    const Point2 r = path[t.sample] - t.anchor;
    e += lambda_ * r.squared_norm();
    grad[t.sample] += r * (2.0 * lambda_);
  }
  return e;
}

void SmoothingEnergy::hessian(std::span<const Point2> path, PathHessian& h) const {
  const std::size_t n = path.size();
  h.diagonal.assign(n, Mat2{});
  h.upper.assign(n > 0 ? n - 1 : 0, Mat2{});
  if (n == 0) return;
  FieldSample a = eta(path[0]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const FieldSample b = eta(path[i + 1]);
    const SegmentTerm t(path[i], path[i + 1], a.value, b.value);
    const Point2 dqa = t.d * 2.0, dqb = t.d * -2.0;  // dq/dp_i, dq/dp_{i+1}
    const Point2 ga = a.gradient, gb = b.gradient;   // ds/dp_i, ds/dp_{i+1}
    // H = de_dq d2q + d2e_dqds (dq ds^T + ds dq^T) + d2e_ds2 ds ds^T + de_ds d2s, blockwise;
    // d2q = [2I -2I; -2I 2I], d2s = diag([0 c; c 0]) with c = d2 eta / dx dy.
    Mat2& hii = h.diagonal[i];
    add(hii, 2.0 * t.de_dq, 0.0, 0.0, 2.0 * t.de_dq);
    add_outer(hii, t.d2e_dqds, dqa, ga);
    add_outer(hii, t.d2e_dqds, ga, dqa);
    add_outer(hii, t.d2e_ds2, ga, ga);
    add(hii, 0.0, t.de_ds * a.d2_dxdy, t.de_ds * a.d2_dxdy, 0.0);
    Mat2& hjj = h.diagonal[i + 1];
    add(hjj, 2.0 * t.de_dq, 0.0, 0.0, 2.0 * t.de_dq);
    add_outer(hjj, t.d2e_dqds, dqb, gb);
    add_outer(hjj, t.d2e_dqds, gb, dqb);
    add_outer(hjj, t.d2e_ds2, gb, gb);
    add(hjj, 0.0, t.de_ds * b.d2_dxdy, t.de_ds * b.d2_dxdy, 0.0);
    Mat2& hij = h.upper[i];
    add(hij, -2.0 * t.de_dq, 0.0, 0.0, -2.0 * t.de_dq);
    add_outer(hij, t.d2e_dqds, dqa, gb);
    add_outer(hij, t.d2e_dqds, ga, dqb);
    add_outer(hij, t.d2e_ds2, ga, gb);
    a = b;
  }
  for (const SmoothingTask& t : tasks_)
    add(h.diagonal[t.sample], 2.0 * lambda_, 0.0, 0.0, 2.0 * lambda_);
}

void SmoothingEnergy::segment_weights(std::span<const Point2> path, std::vector<double>& w) const {
  w.resize(path.empty() ? 0 : path.size() - 1);
  if (path.empty()) return;
  double prev = eta(path[0]).value;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double next = eta(path[i + 1]).value;
    w[i] = 2.0 / (prev + next);
    prev = next;
  }
}

}  // namespace omtscan
