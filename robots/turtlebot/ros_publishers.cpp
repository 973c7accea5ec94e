#include "robots/turtlebot/ros_publishers.hpp"

#include <fmt/format.h>
#include <nav_msgs/OccupancyGrid.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "run/topview.hpp"
#include "scanner/mapping/planning_maps.hpp"

namespace omtscan::turtlebot {

namespace {

std_msgs::ColorRGBA color(Rgb c, double a = 1.0) {
  std_msgs::ColorRGBA m;
  m.r = static_cast<float>(c.r);
  m.g = static_cast<float>(c.g);
  m.b = static_cast<float>(c.b);
  m.a = static_cast<float>(a);
  return m;
}

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

}  // namespace

RosPublishers::RosPublishers(ros::NodeHandle& nh, const std::string& prefix,
                             const std::string& map_frame, const RobotTeam& team,
                             double mount_height, std::function<bool()> should_stop)
    : markers_(nh.advertise<visualization_msgs::MarkerArray>(prefix + "/markers", 1, true)),
      map_(nh.advertise<nav_msgs::OccupancyGrid>(prefix + "/map", 1, true)),
      status_(nh.advertise<std_msgs::String>(prefix + "/status", 1, true)),
      frame_(map_frame),
      team_(team),
      mount_height_(mount_height),
      should_stop_(std::move(should_stop)) {}

void RosPublishers::status(const std::string& text) {
  std_msgs::String s;
  s.data = text;
  status_.publish(s);
}

void RosPublishers::on_plan(const IntervalRecord& rec, const IntervalPlan& plan,
                            const PlanningMaps& maps) {
  publish_map(maps);
  publish_markers(plan);
  status(fmt::format("interval {}: {} tasks, {} assigned, {} robots", rec.index, rec.tasks,
                     rec.assigned, rec.active_robots));
}

void RosPublishers::on_interval(const IntervalRecord& rec) {
  status(fmt::format("interval {} done at t = {:.1f} s, {} frames", rec.index, rec.t_end,
                     rec.frames_total));
}

void RosPublishers::publish_map(const PlanningMaps& maps) {
  const Grid2D<std::uint8_t>& f = maps.floor.floor;
  const GridGeometry& g = f.geometry();
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame_;
  m.header.stamp = ros::Time::now();
  m.info.resolution = static_cast<float>(g.resolution);
  m.info.width = static_cast<std::uint32_t>(g.width);
  m.info.height = static_cast<std::uint32_t>(g.height);
  m.info.origin.position.x = g.origin.x;
  m.info.origin.position.y = g.origin.y;
  m.info.origin.orientation.w = 1.0;
  m.data.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto s = static_cast<FloorState>(f[g.cell_of_index(i)]);
    m.data[i] = s == FloorState::kFree ? 0 : s == FloorState::kOccupied ? 100 : -1;
  }
  map_.publish(m);
}

void RosPublishers::publish_markers(const IntervalPlan& plan) {
  // The plan names robots by their team ids, as the loop does.
  visualization_msgs::MarkerArray a;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_;
  clear.action = visualization_msgs::Marker::DELETEALL;
  a.markers.push_back(clear);
  const ros::Time now = ros::Time::now();
  int id = 0;
  auto marker = [&](const std::string& ns, int type) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_;
    m.header.stamp = now;
    m.ns = ns;
    m.id = id++;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    return m;
  };
  for (std::size_t k = 0; k < plan.tasks.tasks.size(); ++k) {
    const TaskView& t = plan.tasks.tasks[k];
    const int r = k < plan.robot_of_task.size() ? plan.robot_of_task[k] : -1;
    visualization_msgs::Marker m = marker("task_views", visualization_msgs::Marker::ARROW);
    m.pose.position.x = t.view.x;
    m.pose.position.y = t.view.y;
    m.pose.position.z = mount_height_;
    m.pose.orientation = yaw_quaternion(t.view.theta);
    m.scale.x = 0.35;
    m.scale.y = 0.05;
    m.scale.z = 0.05;
    m.color = r >= 0 ? color(palette_color(r)) : color({0.6, 0.6, 0.6}, 0.7);
    a.markers.push_back(m);
  }
  for (const RobotPlan& p : plan.plans) {
    const int r = p.robot;
    visualization_msgs::Marker m = marker("paths", visualization_msgs::Marker::LINE_STRIP);
    m.scale.x = 0.04;
    m.color = color(palette_color(std::max(r, 0)));
    for (const Point2& q : p.smoothing.path) {
      geometry_msgs::Point pt;
      pt.x = q.x;
      pt.y = q.y;
      pt.z = 0.02;
      m.points.push_back(pt);
    }
    if (m.points.size() >= 2) a.markers.push_back(m);
  }
  for (int i = 0; i < team_.size(); ++i) {
    const RobotState s = team_.state(i);
    visualization_msgs::Marker m = marker("robots", visualization_msgs::Marker::CYLINDER);
    m.pose.position.x = s.pose.x;
    m.pose.position.y = s.pose.y;
    m.pose.position.z = 0.05;
    m.scale.x = m.scale.y = 2.0 * s.radius;
    m.scale.z = 0.1;
    m.color = s.responsive ? color(palette_color(i), 0.8) : color({0.2, 0.2, 0.2}, 0.8);
    a.markers.push_back(m);
  }
  markers_.publish(a);
}

}  // namespace omtscan::turtlebot
