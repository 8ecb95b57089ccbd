// Conversions between the harness's types and ROS messages (private to the ros library).
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Vector3.h>
#include <ros/time.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rvio/core/time.h"
#include "rvio/ros/messages.h"

namespace rvio::ros1 {

/// Bag times must be at least 1 ns (rosbag's TIME_MIN); a stamp of 0 is kept in the header.
inline ros::Time bagTime(TimeNs t_ns) {
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(t_ns < 1 ? 1 : t_ns));
  return t;
}

/// geometry_msgs/Vector3 or Point.
template <typename M>
M toXyz(const Eigen::Vector3d& v) {
  M m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}
inline geometry_msgs::Vector3 toVector3(const Eigen::Vector3d& v) {
  return toXyz<geometry_msgs::Vector3>(v);
}
inline geometry_msgs::Point toPoint(const Eigen::Vector3d& v) {
  return toXyz<geometry_msgs::Point>(v);
}

inline geometry_msgs::Quaternion toQuaternion(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

template <typename V>
Eigen::Vector3d fromVector3(const V& m) {
  return {m.x, m.y, m.z};
}

inline Eigen::Quaterniond fromQuaternion(const geometry_msgs::Quaternion& m) {
  return Eigen::Quaterniond(m.w, m.x, m.y, m.z);
}

}  // namespace rvio::ros1
