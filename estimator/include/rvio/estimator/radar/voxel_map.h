// Sliding-window radar voxel map and the radar depth initialisation of new image features
// (paper §III "Feature Depth Initialization"; estimator-notes §2).
//
// Points (world frame I) go into cubic voxels of edge `leaf_m`, keyed by floor(p / leaf). A voxel
// takes a point only while it holds fewer than `max_points_per_voxel` and the point is at least
// `min_point_spacing_m` from each of its points. Voxels whose mean is farther than `max_range_m`
// from the body are pruned.
//
// Depth of a new feature at pixel u: every voxel's 8 corners are moved into the camera; voxels
// with no corner in front (z > 0) are skipped; the in-front corners are projected and their
// bounding box must overlap the image and the square of half-size `patch_half_size_px` around u.
// Of these candidates, the nearest with at least `min_points_for_depth` points gives the
// distance ||mean - p_IC_I|| (from the CAMERA CENTRE: the released code takes the norm of the
// world-frame mean, the distance from the world origin). Candidates more than one leaf farther
// are erased as occluded. No candidate: nullopt, and the caller falls back to the median depth.
//
// min_points_for_depth = 5 with ">=": the paper and the issue say "at least 5"; the released
// code's strict "> 5" (i.e. 6) reads as an off-by-one, so we follow the paper.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "rvio/core/messages.h"

namespace rvio::estimator::radar {

struct VoxelMapConfig {
  double leaf_m = 0.25;
  int max_points_per_voxel = 20;
  double min_point_spacing_m = 0.05;
  double max_range_m = 20.0;  ///< prune voxels whose mean is farther from the body
  int min_points_for_depth = 5;
  double patch_half_size_px = 24.0;  ///< patchSize 6 * 2^(nLevels - 1) / 2
};

/// Integer voxel coordinates floor(p / leaf).
struct VoxelKey {
  int64_t x = 0, y = 0, z = 0;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

/// Teschner et al. (2003) spatial hash: XOR of the coordinates times three large primes.
struct VoxelKeyHash {
  size_t operator()(const VoxelKey& k) const {
    return static_cast<size_t>((k.x * 73856093) ^ (k.y * 19349663) ^ (k.z * 83492791));
  }
};

struct Voxel {
  std::vector<Eigen::Vector3d> points_I;
  Eigen::Vector3d sum_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean() const { return sum_I / static_cast<double>(points_I.size()); }
};

/// A camera pose for the depth query: p_C -> p_I = q_IC p_C + p_IC_I.
struct CameraPose {
  Eigen::Quaterniond q_IC = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_IC_I = Eigen::Vector3d::Zero();
};

class VoxelMap {
 public:
  using Voxels = std::unordered_map<VoxelKey, Voxel, VoxelKeyHash>;

  explicit VoxelMap(VoxelMapConfig config = {});

  /// Inserts one world point; false when its voxel is full or a point is too close.
  bool insert(const Eigen::Vector3d& p_I);
  /// Erases voxels whose mean is farther than max_range_m from p_IB_I; returns how many.
  size_t pruneFarFrom(const Eigen::Vector3d& p_IB_I);

  /// Initial feature distances (m, from the camera centre) for pixels of new features, in order;
  /// nullopt where no voxel qualifies. Erases the occluded candidates of each answered feature.
  std::vector<std::optional<double>> initialDistances(const std::vector<Eigen::Vector2d>& pixels,
                                                      const PinholeIntrinsics& camera,
                                                      const CameraPose& pose);

  size_t voxelCount() const { return voxels_.size(); }
  const Voxels& voxels() const { return voxels_; }
  void erase(const VoxelKey& key) { voxels_.erase(key); }
  size_t pointCount() const;
  const Voxel* find(const Eigen::Vector3d& p_I) const;
  VoxelKey keyOf(const Eigen::Vector3d& p_I) const;
  const VoxelMapConfig& config() const { return config_; }
  void clear() { voxels_.clear(); }

 private:
  VoxelMapConfig config_;
  Voxels voxels_;
};

/// The depth queries of one camera pose: the voxels' image footprints are computed once, then
/// each distanceAt() is the nearest-candidate rule of the header, erasing occluded voxels from
/// the map (the map must not be changed otherwise while the query lives).
class VoxelDepthQuery {
 public:
  VoxelDepthQuery(VoxelMap& map, const PinholeIntrinsics& camera, const CameraPose& pose);

  /// Distance from the camera centre for a new feature at `pixel`, or nullopt (fallback).
  std::optional<double> distanceAt(const Eigen::Vector2d& pixel);

 private:
  struct Footprint {
    VoxelKey key;
    double u_min, u_max, v_min, v_max;
    double distance_m;  ///< camera centre to the voxel mean
    int points;
    bool erased;
  };
  VoxelMap* map_;
  std::vector<Footprint> footprints_;
};

}  // namespace rvio::estimator::radar
