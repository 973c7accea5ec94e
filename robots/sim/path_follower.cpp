#include "robots/sim/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {

void MotionOptions::validate() const {
  auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InvalidArgument(std::string("MotionOptions.") + field + " must be finite and > 0");
    }
  };
  positive(speed, "speed");
  positive(max_yaw_rate, "max_yaw_rate");
  positive(dt, "dt");
  positive(radius, "radius");
  positive(trigger_distance, "trigger_distance");
  positive(trigger_angle, "trigger_angle");
  if (!(task_view_yaw_tolerance >= 0.0)) {
    throw InvalidArgument("MotionOptions.task_view_yaw_tolerance must be >= 0");
  }
}

PathFollower::PathFollower(Pose2 start, const DiscCollider& collider, MotionOptions options,
                           double start_time)
    : collider_(&collider), options_(options), pose_(start), time_(start_time) {
  options_.validate();
  pose_.theta = wrap_angle(pose_.theta);
}

void PathFollower::follow(TimedPath path) {
  path.validate();
  look_.reset();
  const TimedPathSample& first = path.samples.front();
  const double gap = distance(first.position(), pose_.position());
  if (gap > 1e-6) {
    // Drive straight to the path's start first, at the robot's speed.
    TimedPathSample lead{first.t - gap / options_.speed, pose_.x, pose_.y, pose_.theta, false};
    path.samples.insert(path.samples.begin(), lead);
    lead_ = 1;
  } else {
    lead_ = 0;
  }
  path_ = std::move(path);
  const double t0 = path_.samples.front().t;
  times_.resize(path_.samples.size());
  for (std::size_t i = 0; i < times_.size(); ++i) times_[i] = path_.samples[i].t - t0;
  lengths_ = cumulative_lengths(path_);
  yaws_ = unwrapped_yaws(path_);
  // Keep the camera turning the short way from where it points now.
  const double shift = pose_.theta + angle_diff(yaws_.front(), pose_.theta) - yaws_.front();
  for (double& y : yaws_) y += shift;
  elapsed_ = 0.0;
  tau_ = 0.0;
  pending_task_view_ = next_task_view(0);
  task_views_reached_ = 0;
  has_path_ = true;
  blocked_ = false;
}

void PathFollower::stop() {
  has_path_ = false;
  look_.reset();
}

double PathFollower::clearance_ahead(Point2 p, double metres) const {
  if (!has_path_) return std::numeric_limits<double>::infinity();
  const double s0 = length_at(tau_), s1 = std::min(s0 + metres, lengths_.back());
  double best = distance(pose_.position(), p);
  constexpr double kStep = 0.05;
  for (double s = s0; s < s1 + kStep; s += kStep)
    best = std::min(best, distance(position_at(tau_at_length(std::min(s, s1))), p));
  return best;
}

std::optional<Point2> PathFollower::motion_direction(double ahead) const {
  if (!has_path_ || blocked_) return std::nullopt;
  const double s = length_at(tau_);
  const Point2 p = position_at(tau_at_length(std::min(s + ahead, lengths_.back())));
  const Point2 d = p - pose_.position();
  const double n = d.norm();
  if (n < 1e-9) return std::nullopt;
  return d / n;
}

int PathFollower::next_task_view(int from) const {
  for (int i = std::max(from, 0); i < static_cast<int>(path_.samples.size()); ++i) {
    if (path_.samples[i].task_view) return i;
  }
  return -1;
}

// Sample times are strictly increasing, so tau falls in exactly one segment [i, i + 1].
static std::size_t segment_of(const std::vector<double>& times, double tau) {
  if (times.size() < 2) return 0;
  const auto it = std::upper_bound(times.begin(), times.end(), tau);
  const std::size_t i =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times.begin() - 1, 0));
  return std::min(i, times.size() - 2);
}

double PathFollower::length_at(double tau) const {
  if (times_.size() < 2) return 0.0;
  const std::size_t i = segment_of(times_, tau);
  const double f = std::clamp((tau - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
  return lengths_[i] + f * (lengths_[i + 1] - lengths_[i]);
}

double PathFollower::tau_at_length(double s) const {
  // First segment whose end reaches s (a segment that does not move cannot contain it).
  for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
    if (lengths_[i + 1] >= s && lengths_[i + 1] > lengths_[i]) {
      const double f = std::clamp((s - lengths_[i]) / (lengths_[i + 1] - lengths_[i]), 0.0, 1.0);
      return times_[i] + f * (times_[i + 1] - times_[i]);
    }
  }
  return times_.back();
}

Point2 PathFollower::position_at(double tau) const {
  const auto& s = path_.samples;
  if (s.size() < 2) return s.front().position();
  const std::size_t i = segment_of(times_, tau);
  const double f = std::clamp((tau - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
  return s[i].position() + (s[i + 1].position() - s[i].position()) * f;
}

double PathFollower::yaw_at(double tau) const {
  if (yaws_.size() < 2) return yaws_.front();
  const std::size_t i = segment_of(times_, tau);
  const double f = std::clamp((tau - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
  return yaws_[i] + f * (yaws_[i + 1] - yaws_[i]);
}

std::optional<FrameTrigger> PathFollower::check_triggers(bool at_task_view, int sample,
                                                         bool look_done) {
  std::uint8_t reasons = look_done ? kFrameLook : 0;
  if (!has_frame_) {
    reasons |= kFrameInitial;
  } else {
    if (distance(pose_.position(), last_frame_.position()) > options_.trigger_distance) {
      reasons |= kFrameMoved;
    }
    if (std::abs(angle_diff(pose_.theta, last_frame_.theta)) > options_.trigger_angle) {
      reasons |= kFrameTurned;
    }
  }
  if (at_task_view) reasons |= kFrameTaskView;
  if (reasons == 0) return std::nullopt;
  has_frame_ = true;
  last_frame_ = pose_;
  ++frames_triggered_;
  return FrameTrigger{time_, pose_, reasons, at_task_view ? sample : -1};
}

Point2 PathFollower::contact_direction(Point2 attempted) const {
  // Probe a small move in 16 directions, like the sides of a bumper.
  constexpr int kProbes = 16;
  constexpr double kProbe = 0.02;  // m
  Point2 sum{};
  for (int k = 0; k < kProbes; ++k) {
    const double a = kTwoPi * k / kProbes;
    const Point2 d{std::cos(a), std::sin(a)};
    if (collider_->collides(pose_.position() + d * kProbe, options_.radius)) sum += d;
  }
  if (sum.norm() < 1e-9) sum = attempted - pose_.position();
  return sum.norm() > 1e-12 ? sum / sum.norm()
                            : Point2{std::cos(pose_.theta), std::sin(pose_.theta)};
}

bool PathFollower::turn_camera_to(double target) {
  const double diff = angle_diff(target, pose_.theta);
  const double max_turn = options_.max_yaw_rate * options_.dt;
  if (std::abs(diff) <= max_turn) {
    pose_.theta = wrap_angle(target);
    return true;
  }
  pose_.theta = wrap_angle(pose_.theta + std::copysign(max_turn, diff));
  return false;
}

StepResult PathFollower::step() {
  StepResult result;
  const double dt = options_.dt;
  time_ += dt;
  bool at_task_view = false;
  int task_sample = -1;
  bool look_done = false;
  if (has_path_ && look_) {
    // Looking: the path waits as when held; the camera turns to the look's yaw, rate limited,
    // and the frame there ends the look.
    if (turn_camera_to(*look_)) {
      look_.reset();
      look_done = true;
    }
  } else if (has_path_ && held_) {
    // Waiting: the path's clock waits too (elapsed_ does not advance).
  } else if (has_path_ && !blocked_) {
    elapsed_ += dt;
    const double end = times_.back();
    double tau_cap = std::min(elapsed_, end);
    if (pending_task_view_ >= 0) tau_cap = std::min(tau_cap, times_[pending_task_view_]);
    tau_cap = std::max(tau_cap, tau_);
    // Move along the path by at most speed * dt.
    const double s_now = length_at(tau_);
    const double s_cap = length_at(tau_cap);
    const double step_len = options_.speed * dt;
    const double tau_new =
        s_cap - s_now > step_len ? std::max(tau_, tau_at_length(s_now + step_len)) : tau_cap;
    const Point2 p_new = position_at(tau_new);
    const double moved = length_at(tau_new) - s_now;  // along the path, corners included
    if (p_new != pose_.position() && collider_->collides(p_new, options_.radius)) {
      CollisionEvent ev{-1, time_, p_new, pose_.position(), contact_direction(p_new)};
      collisions_.push_back(ev);
      result.collision = ev;
      blocked_ = true;
    } else {
      pose_.x = p_new.x;
      pose_.y = p_new.y;
      odometer_ += moved;
      tau_ = tau_new;
      // Camera yaw towards the path's yaw, rate limited; snapped when within one step.
      const double target = yaw_at(tau_);
      turn_camera_to(target);
      const bool yaw_settled =
          std::abs(angle_diff(target, pose_.theta)) <= options_.task_view_yaw_tolerance;
      if (pending_task_view_ >= 0 && tau_ >= times_[pending_task_view_] && yaw_settled) {
        at_task_view = true;
        task_sample = pending_task_view_ - lead_;
        ++task_views_reached_;
        pending_task_view_ = next_task_view(pending_task_view_ + 1);
      }
      if (tau_ >= end && pending_task_view_ < 0 && yaw_settled) has_path_ = false;
    }
  }
  result.frame = check_triggers(at_task_view, task_sample, look_done);
  return result;
}

}  // namespace omtscan::sim
