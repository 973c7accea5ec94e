// Private-parameter helpers shared by the two nodes (omtscan_ros, omtscan_fake_turtlebot).
// Internal header: includes ROS.
#pragma once

#include <ros/ros.h>

#include <sstream>
#include <string>
#include <vector>

namespace omtscan::turtlebot {

/// A list parameter: a YAML list, or one string with entries separated by ';' or white space.
inline std::vector<std::string> list_param(ros::NodeHandle& pnh, const std::string& name) {
  std::vector<std::string> v;
  if (pnh.getParam(name, v)) return v;
  std::string s;
  if (pnh.getParam(name, s)) {
    for (char& c : s) {
      if (c == ';') c = ' ';
    }
    std::istringstream in(s);
    for (std::string w; in >> w;) v.push_back(w);
  }
  return v;
}

}  // namespace omtscan::turtlebot
