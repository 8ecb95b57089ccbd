#include "rvio/sim/world/mujoco_ray_caster.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rvio::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxCellsPerAxis = 512;
constexpr double kMaxGridRadius = 50.0;  // larger static geoms are tested on every ray

bool invisible(const mjModel* m, int g) {
  const int mat = m->geom_matid[g];
  return mat >= 0 ? m->mat_rgba[4 * mat + 3] == 0.0f : m->geom_rgba[4 * g + 3] == 0.0f;
}

// does the ray miss the bounding sphere (centre c, radius r)?
bool missesSphere(const mjtNum c[3], double r, const mjtNum p[3], const mjtNum v[3]) {
  const double ox = c[0] - p[0], oy = c[1] - p[1], oz = c[2] - p[2];
  const double tc = ox * v[0] + oy * v[1] + oz * v[2];
  const double oc2 = ox * ox + oy * oy + oz * oz;
  if (tc < 0.0 && oc2 > r * r) return true;  // behind the origin, origin outside
  return oc2 - tc * tc > r * r;
}

}  // namespace

MujocoRayCaster::MujocoRayCaster(const mjModel* model, const mjData* data,
                                 const MujocoRayCasterOptions& options)
    : model_(model), data_(data), options_(options) {
  const mjModel* m = model_;
  is_static_.assign(static_cast<size_t>(m->ngeom), 0);
  stamp_.assign(static_cast<size_t>(m->ngeom), 0);
  double xmin = kInf, ymin = kInf, xmax = -kInf, ymax = -kInf;
  for (int g = 0; g < m->ngeom; ++g) {
    const int group = std::clamp(m->geom_group[g], 0, 5);
    const int body = m->geom_bodyid[g];
    if (!options_.groups[static_cast<size_t>(group)] || body == options_.exclude_body ||
        invisible(m, g)) {
      continue;
    }
    const bool is_static = m->body_weldid[body] == 0 && m->body_mocapid[body] < 0;
    is_static_[static_cast<size_t>(g)] = is_static;
    const int type = m->geom_type[g];
    const double r = m->geom_rbound[g];
    if (!options_.use_grid || !is_static || type == mjGEOM_PLANE || type == mjGEOM_HFIELD ||
        !(r > 0.0) || r > kMaxGridRadius) {
      always_.push_back(g);
      continue;
    }
    grid_geoms_.push_back(g);
    const mjtNum* c = data_->geom_xpos + 3 * g;
    xmin = std::min(xmin, c[0] - r);
    xmax = std::max(xmax, c[0] + r);
    ymin = std::min(ymin, c[1] - r);
    ymax = std::max(ymax, c[1] + r);
  }
  if (grid_geoms_.empty()) return;
  cell_ = std::max({options_.cell_m, (xmax - xmin) / kMaxCellsPerAxis,
                    (ymax - ymin) / kMaxCellsPerAxis, 1e-3});
  x0_ = xmin;
  y0_ = ymin;
  nx_ = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell_)));
  cells_.assign(static_cast<size_t>(nx_ * ny_), {});
  for (int g : grid_geoms_) {
    const mjtNum* c = data_->geom_xpos + 3 * g;
    const double r = m->geom_rbound[g];
    const int i0 = std::clamp(static_cast<int>((c[0] - r - x0_) / cell_), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((c[0] + r - x0_) / cell_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((c[1] - r - y0_) / cell_), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((c[1] + r - y0_) / cell_), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) cells_[static_cast<size_t>(j * nx_ + i)].push_back(g);
    }
  }
}

double MujocoRayCaster::rayGeom(int g, const mjtNum pnt[3], const mjtNum vec[3]) const {
  const mjModel* m = model_;
  const int type = m->geom_type[g];
  const mjtNum* pos = data_->geom_xpos + 3 * g;
  if (type != mjGEOM_PLANE && m->geom_rbound[g] > 0.0 &&
      missesSphere(pos, m->geom_rbound[g], pnt, vec)) {
    return -1.0;
  }
  if (type == mjGEOM_MESH) return mj_rayMesh(m, data_, g, pnt, vec);
  if (type == mjGEOM_HFIELD) return mj_rayHfield(m, data_, g, pnt, vec);
  return mju_rayGeom(pos, data_->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt, vec, type);
}

void MujocoRayCaster::testGeom(int g, const mjtNum pnt[3], const mjtNum vec[3], double& best,
                               int& best_g) const {
  uint32_t& stamp = stamp_[static_cast<size_t>(g)];
  if (stamp == ray_counter_) return;  // already tested from another cell
  stamp = ray_counter_;
  const double t = rayGeom(g, pnt, vec);
  if (t >= 0.0 && t < best) {
    best = t;
    best_g = g;
  }
}

void MujocoRayCaster::walkGrid(const mjtNum pnt[3], const mjtNum vec[3], double max_distance,
                               double& best, int& best_g) const {
  if (cells_.empty()) return;
  // clip the ray's x-y projection to the grid rectangle
  const double lo[2] = {x0_, y0_}, hi[2] = {x0_ + nx_ * cell_, y0_ + ny_ * cell_};
  double t_lo = 0.0, t_hi = std::min(max_distance, best);
  for (int a = 0; a < 2; ++a) {
    if (std::abs(vec[a]) < 1e-12) {
      if (pnt[a] < lo[a] || pnt[a] > hi[a]) return;
      continue;
    }
    double t1 = (lo[a] - pnt[a]) / vec[a], t2 = (hi[a] - pnt[a]) / vec[a];
    if (t1 > t2) std::swap(t1, t2);
    t_lo = std::max(t_lo, t1);
    t_hi = std::min(t_hi, t2);
  }
  if (t_lo > t_hi) return;

  // Amanatides–Woo walk over the cells, nearest first
  int cell[2];
  int step[2];
  double t_next[2], t_delta[2];
  const int n[2] = {nx_, ny_};
  for (int a = 0; a < 2; ++a) {
    const double s = pnt[a] + t_lo * vec[a];
    cell[a] = std::clamp(static_cast<int>(std::floor((s - lo[a]) / cell_)), 0, n[a] - 1);
    if (std::abs(vec[a]) < 1e-12) {
      step[a] = 0;
      t_next[a] = t_delta[a] = kInf;
    } else {
      step[a] = vec[a] > 0 ? 1 : -1;
      const double boundary = lo[a] + (cell[a] + (vec[a] > 0 ? 1 : 0)) * cell_;
      t_next[a] = (boundary - pnt[a]) / vec[a];
      t_delta[a] = cell_ / std::abs(vec[a]);
    }
  }
  for (;;) {
    for (int g : cells_[static_cast<size_t>(cell[1] * nx_ + cell[0])]) testGeom(g, pnt, vec, best, best_g);
    const int a = t_next[0] < t_next[1] ? 0 : 1;
    const double t_cell_end = t_next[a];
    if (best <= t_cell_end || t_cell_end > t_hi) return;  // nothing nearer lies further on
    cell[a] += step[a];
    if (cell[a] < 0 || cell[a] >= n[a]) return;
    t_next[a] += t_delta[a];
  }
}

Eigen::Vector3d MujocoRayCaster::normalAt(int g, const Eigen::Vector3d& p_I) const {
  // geom_xmat is row-major R_IG: p_I = pos + R_IG p_G
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(data_->geom_xmat + 9 * g);
  const Eigen::Map<const Eigen::Vector3d> pos(data_->geom_xpos + 3 * g);
  const Eigen::Map<const Eigen::Vector3d> size(model_->geom_size + 3 * g);
  const Eigen::Vector3d p = R.transpose() * (p_I - pos);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  switch (model_->geom_type[g]) {
    case mjGEOM_PLANE:
      n = Eigen::Vector3d::UnitZ();
      break;
    case mjGEOM_SPHERE:
      n = p;
      break;
    case mjGEOM_CAPSULE:
      n = p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -size.y(), size.y()));
      break;
    case mjGEOM_ELLIPSOID:
      n = p.cwiseQuotient(size.cwiseProduct(size));
      break;
    case mjGEOM_CYLINDER: {
      const double radial = std::hypot(p.x(), p.y());
      if (std::abs(std::abs(p.z()) - size.y()) < std::abs(radial - size.x())) {
        n = Eigen::Vector3d(0, 0, p.z() > 0 ? 1 : -1);
      } else {
        n = Eigen::Vector3d(p.x(), p.y(), 0);
      }
      break;
    }
    case mjGEOM_BOX: {
      Eigen::Index axis = 0;
      p.cwiseAbs().cwiseQuotient(size).maxCoeff(&axis);
      n[axis] = p[axis] > 0 ? 1 : -1;
      break;
    }
    default:
      return n;  // meshes, height fields: unknown
  }
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(R * n / len) : Eigen::Vector3d::Zero();
}

sensors::RayHit MujocoRayCaster::cast(const Eigen::Vector3d& origin_I, const Eigen::Vector3d& dir_I,
                                      double max_distance) const {
  if (++ray_counter_ == 0) {  // wrapped: forget old stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    ray_counter_ = 1;
  }
  const mjtNum pnt[3] = {origin_I.x(), origin_I.y(), origin_I.z()};
  const mjtNum vec[3] = {dir_I.x(), dir_I.y(), dir_I.z()};
  double best = kInf;
  int g = -1;
  for (int k : always_) testGeom(k, pnt, vec, best, g);
  walkGrid(pnt, vec, max_distance, best, g);

  sensors::RayHit hit;
  if (g < 0 || best > max_distance) return hit;
  hit.distance = best;
  hit.target_id = g;
  hit.point_I = origin_I + best * dir_I;
  hit.reflectivity = model_->nuser_geom > 0 ? model_->geom_user[g * model_->nuser_geom]
                                            : options_.default_reflectivity;
  hit.normal_I = normalAt(g, hit.point_I);
  if (hit.normal_I.dot(dir_I) > 0) hit.normal_I = -hit.normal_I;
  if (!is_static_[static_cast<size_t>(g)]) {
    mjtNum v6[6];  // angular, linear at geom_xpos; world frame
    mj_objectVelocity(model_, data_, mjOBJ_GEOM, g, v6, 0);
    const Eigen::Vector3d w(v6[0], v6[1], v6[2]), v(v6[3], v6[4], v6[5]);
    const Eigen::Map<const Eigen::Vector3d> pos(data_->geom_xpos + 3 * g);
    hit.velocity_I = v + w.cross(hit.point_I - pos);
  }
  return hit;
}

}  // namespace rvio::sim
