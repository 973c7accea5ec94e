#include "robots/sim/sim_robot.hpp"

#include <tbb/parallel_for.h>

#include "core/error.hpp"

namespace omtscan::sim {

SimRobot::SimRobot(int id, Pose2 start, const DepthCamera& camera, const DiscCollider& collider,
                   Rng noise, MotionOptions motion, double start_time)
    : id_(id), camera_(&camera), noise_(noise), follower_(start, collider, motion, start_time) {}

StepResult SimRobot::step() {
  StepResult r = follower_.step();
  if (r.collision) {
    r.collision->robot = id_;
    collisions_.push_back(*r.collision);
  }
  return r;
}

CaptureRequest SimRobot::request(const FrameTrigger& trigger) {
  return CaptureRequest{trigger.pose, id_, trigger.t, trigger.at_task_view(), &noise_};
}

DepthCapture SimRobot::capture(const FrameTrigger& trigger, std::vector<TeammateBody> bodies) {
  CaptureRequest req = request(trigger);
  req.bodies = std::move(bodies);
  DepthCapture c = camera_->capture(req);
  ++frames_captured_;
  return c;
}

std::optional<DepthCapture> SimRobot::advance() {
  const StepResult r = step();
  if (!r.frame) return std::nullopt;
  return capture(*r.frame);
}

StepAllResult step_all(std::span<SimRobot* const> robots,
                       const std::function<std::vector<TeammateBody>()>& bodies) {
  StepAllResult out;
  std::vector<std::pair<SimRobot*, FrameTrigger>> triggered;
  for (SimRobot* robot : robots) {
    if (!robot) throw InvalidArgument("step_all: null robot");
    const StepResult r = robot->step();
    if (r.collision) out.collisions.push_back(*r.collision);
    if (r.frame) triggered.emplace_back(robot, *r.frame);
  }
  out.frames.resize(triggered.size());
  const std::vector<TeammateBody> seen =
      bodies && !triggered.empty() ? bodies() : std::vector<TeammateBody>{};
  tbb::parallel_for(std::size_t{0}, triggered.size(), [&](std::size_t i) {
    out.frames[i] = triggered[i].first->capture(triggered[i].second, seen);
  });
  return out;
}

}  // namespace omtscan::sim
