// What omtscan_ros shows while it scans: RViz markers (task views coloured by the robot they were
// assigned to, grey when unassigned; planned paths per robot; robot footprints), the 2D floor
// map as nav_msgs/OccupancyGrid (unknown -1, free 0, occupied 100) and a one-line status, all
// latched, refreshed at every planning interval. A LoopObserver of the scan loop.
#pragma once

#include <ros/ros.h>

#include <functional>
#include <string>

#include "robots/turtlebot/turtlebot_team.hpp"
#include "scanner/loop/scan_loop.hpp"

namespace omtscan::turtlebot {

class RosPublishers : public LoopObserver {
 public:
  /// Topics under `prefix` (e.g. "omtscan"): markers, map, status. Frames: `map_frame`.
  RosPublishers(ros::NodeHandle& nh, const std::string& prefix, const std::string& map_frame,
                const RobotTeam& team, double mount_height, std::function<bool()> should_stop);

  void on_plan(const IntervalRecord& record, const IntervalPlan& plan,
               const PlanningMaps& maps) override;
  void on_interval(const IntervalRecord& record) override;
  bool should_stop() override { return should_stop_ && should_stop_(); }
  void status(const std::string& text);

 private:
  void publish_map(const PlanningMaps& maps);
  void publish_markers(const IntervalPlan& plan);

  ros::Publisher markers_, map_, status_;
  std::string frame_;
  const RobotTeam& team_;
  double mount_height_;
  std::function<bool()> should_stop_;
};

}  // namespace omtscan::turtlebot
