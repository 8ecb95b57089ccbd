#include "rvio/estimator/radar/voxel_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rvio::estimator::radar {

VoxelMap::VoxelMap(VoxelMapConfig config) : config_(config) {}

VoxelKey VoxelMap::keyOf(const Eigen::Vector3d& p_I) const {
  const Eigen::Vector3d s = p_I / config_.leaf_m;
  return {static_cast<int64_t>(std::floor(s.x())),
          static_cast<int64_t>(std::floor(s.y())),
          static_cast<int64_t>(std::floor(s.z()))};
}

bool VoxelMap::insert(const Eigen::Vector3d& p_I) {
  if (!p_I.allFinite()) return false;
  Voxel& voxel = voxels_[keyOf(p_I)];
  if (static_cast<int>(voxel.points_I.size()) >= config_.max_points_per_voxel) return false;
  const double min_sq = config_.min_point_spacing_m * config_.min_point_spacing_m;
  for (const Eigen::Vector3d& q : voxel.points_I) {
    if ((q - p_I).squaredNorm() < min_sq) return false;
  }
  voxel.points_I.push_back(p_I);
  voxel.sum_I += p_I;
  return true;
}

size_t VoxelMap::pruneFarFrom(const Eigen::Vector3d& p_IB_I) {
  const double max_sq = config_.max_range_m * config_.max_range_m;
  size_t erased = 0;
  for (auto it = voxels_.begin(); it != voxels_.end();) {
    if (it->second.points_I.empty() || (it->second.mean() - p_IB_I).squaredNorm() > max_sq) {
      it = voxels_.erase(it);
      ++erased;
    } else {
      ++it;
    }
  }
  return erased;
}

size_t VoxelMap::pointCount() const {
  size_t n = 0;
  for (const auto& [key, voxel] : voxels_) n += voxel.points_I.size();
  return n;
}

const Voxel* VoxelMap::find(const Eigen::Vector3d& p_I) const {
  const auto it = voxels_.find(keyOf(p_I));
  return it == voxels_.end() ? nullptr : &it->second;
}

std::vector<std::optional<double>> VoxelMap::initialDistances(
    const std::vector<Eigen::Vector2d>& pixels,
    const PinholeIntrinsics& camera,
    const CameraPose& pose) {
  VoxelDepthQuery query(*this, camera, pose);
  std::vector<std::optional<double>> out;
  for (const Eigen::Vector2d& px : pixels) out.push_back(query.distanceAt(px));
  return out;
}

VoxelDepthQuery::VoxelDepthQuery(VoxelMap& map,
                                 const PinholeIntrinsics& camera,
                                 const CameraPose& pose)
    : map_(&map) {
  const double leaf = map.config().leaf_m;
  const Eigen::Matrix3d R_CI = pose.q_IC.conjugate().toRotationMatrix();
  for (const auto& [key, voxel] : map.voxels()) {
    if (voxel.points_I.empty()) continue;
    Footprint f{key,
                INFINITY,
                -INFINITY,
                INFINITY,
                -INFINITY,
                0.0,
                static_cast<int>(voxel.points_I.size()),
                false};
    bool in_front = false;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner_I =
          leaf * Eigen::Vector3d(static_cast<double>(key.x + (c & 1)),
                                 static_cast<double>(key.y + ((c >> 1) & 1)),
                                 static_cast<double>(key.z + ((c >> 2) & 1)));
      const Eigen::Vector3d p_C = R_CI * (corner_I - pose.p_IC_I);
      if (p_C.z() <= 1e-6) continue;
      in_front = true;
      const double u = camera.fx * p_C.x() / p_C.z() + camera.cx;
      const double v = camera.fy * p_C.y() / p_C.z() + camera.cy;
      f.u_min = std::min(f.u_min, u);
      f.u_max = std::max(f.u_max, u);
      f.v_min = std::min(f.v_min, v);
      f.v_max = std::max(f.v_max, v);
    }
    if (!in_front) continue;
    if (f.u_max < -0.5 || f.u_min > camera.width - 0.5 || f.v_max < -0.5 ||
        f.v_min > camera.height - 0.5) {
      continue;  // outside the image
    }
    f.distance_m = (voxel.mean() - pose.p_IC_I).norm();
    footprints_.push_back(f);
  }
}

std::optional<double> VoxelDepthQuery::distanceAt(const Eigen::Vector2d& px) {
  const VoxelMapConfig& cfg = map_->config();
  const double h = cfg.patch_half_size_px;
  std::vector<Footprint*> candidates;
  double best = std::numeric_limits<double>::infinity();
  for (Footprint& f : footprints_) {
    if (f.erased || f.u_max < px.x() - h || f.u_min > px.x() + h || f.v_max < px.y() - h ||
        f.v_min > px.y() + h) {
      continue;  // erased or not overlapping the patch square
    }
    candidates.push_back(&f);
    if (f.points >= cfg.min_points_for_depth) best = std::min(best, f.distance_m);
  }
  if (!std::isfinite(best)) return std::nullopt;
  for (Footprint* f : candidates) {
    if (f->distance_m > best + cfg.leaf_m) {  // occluded by the chosen voxel
      f->erased = true;
      map_->erase(f->key);
    }
  }
  return best;
}

}  // namespace rvio::estimator::radar
