#include "sim/instance_masks.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/person_lod.h"
#include "sim/world.h"

namespace followsim {

namespace {

// One of a person's geoms, seen from the camera: a point p_C of the camera frame lies at
// q = R_GC p_C - c in the geom's own frame.
struct GeomInCamera {
  int type = mjGEOM_BOX;
  Eigen::Vector3f size{0, 0, 0};  // MuJoCo's geom_size
  Eigen::Matrix3f R_GC;
  Eigen::Vector3f c{0, 0, 0};
  float tolerance_m = 0;  // |signed distance| below this is on the surface
  unsigned short id = kBackgroundId;
  cv::Rect box;  // pixels the geom can cover
};

inline float maxf(float a, float b) { return a > b ? a : b; }
inline float minf(float a, float b) { return a < b ? a : b; }
inline float absf(float a) { return std::fabs(a); }

// Signed distance (negative inside) of q from the geom's surface; for ellipsoids the usual
// first-order estimate, exact on the surface and within a fraction of a millimetre of it near
// there, which is all that matters here. Written without branches, so that the scan vectorizes.
template <int kType>
inline float signedDistance(const Eigen::Vector3f& s, float x, float y, float z) {
  if constexpr (kType == mjGEOM_SPHERE) {
    return std::sqrt(x * x + y * y + z * z) - s[0];
  } else if constexpr (kType == mjGEOM_CAPSULE) {
    const float dz = z - minf(maxf(z, -s[1]), s[1]);
    return std::sqrt(x * x + y * y + dz * dz) - s[0];
  } else if constexpr (kType == mjGEOM_ELLIPSOID) {
    const float ax = x / s[0], ay = y / s[1], az = z / s[2];
    const float bx = ax / s[0], by = ay / s[1], bz = az / s[2];
    const float k0 = std::sqrt(ax * ax + ay * ay + az * az);
    const float k1 = std::sqrt(bx * bx + by * by + bz * bz);
    return k0 * (k0 - 1) / maxf(k1, 1e-9f);
  } else if constexpr (kType == mjGEOM_CYLINDER) {
    const float dr = std::sqrt(x * x + y * y) - s[0], dz = absf(z) - s[1];
    const float ox = maxf(dr, 0.0f), oz = maxf(dz, 0.0f);
    return std::sqrt(ox * ox + oz * oz) + minf(maxf(dr, dz), 0.0f);
  } else {  // box
    const float dx = absf(x) - s[0], dy = absf(y) - s[1], dz = absf(z) - s[2];
    const float ox = maxf(dx, 0.0f), oy = maxf(dy, 0.0f), oz = maxf(dz, 0.0f);
    return std::sqrt(ox * ox + oy * oy + oz * oz) + minf(maxf(maxf(dx, dy), dz), 0.0f);
  }
}

// Half extents of the geom's own bounding box.
Eigen::Vector3f halfExtents(int type, const Eigen::Vector3f& s) {
  switch (type) {
    case mjGEOM_SPHERE: return {s[0], s[0], s[0]};
    case mjGEOM_CAPSULE: return {s[0], s[0], s[1] + s[0]};
    case mjGEOM_CYLINDER: return {s[0], s[0], s[1]};
    default: return s;  // ellipsoid, box
  }
}

// Scans the geom's box: a pixel whose depth point lies on the geom's surface, nearer to it than to
// any geom scanned before, is the geom's person's.
template <int kType>
void scan(const GeomInCamera& g, const cv::Mat& depth, const std::vector<float>& ray_x,
          const std::vector<float>& ray_y, cv::Mat& best, cv::Mat& mask) {
  const Eigen::Vector3f col0 = g.R_GC.col(0), col1 = g.R_GC.col(1), col2 = g.R_GC.col(2);
  const int x0 = g.box.x, n = g.box.width;
  thread_local std::vector<float> distance;
  distance.resize(n);
  float* dist = distance.data();
  const float* rx = ray_x.data() + x0;
  const float inf = std::numeric_limits<float>::infinity();
  for (int v = g.box.y; v < g.box.br().y; ++v) {
    const float* z = depth.ptr<float>(v) + x0;
    // q = z * R_GC (x_u, y_v, 1) - c, with R_GC (x_u, y_v, 1) = x_u col0 + row_base. Two plain
    // loops (distances, then the comparison) so that the compiler can vectorize both.
    const Eigen::Vector3f row_base = ray_y[v] * col1 + col2;
    const float bx = row_base.x(), by = row_base.y(), bz = row_base.z();
    const float ax = col0.x(), ay = col0.y(), az = col0.z();
    const float cx = g.c.x(), cy = g.c.y(), cz = g.c.z();
    for (int i = 0; i < n; ++i) {
      const float zu = z[i], xu = rx[i];
      const float d = absf(signedDistance<kType>(g.size, zu * (xu * ax + bx) - cx, zu * (xu * ay + by) - cy,
                                                     zu * (xu * az + bz) - cz));
      dist[i] = zu > 0 ? d : inf;
    }
    float* b = best.ptr<float>(v) + x0;
    auto* m = mask.ptr<unsigned short>(v) + x0;
    const float tolerance = g.tolerance_m;
    const unsigned short id = g.id;
    for (int i = 0; i < n; ++i) {
      const bool on = (dist[i] < tolerance) & (dist[i] < b[i]);
      b[i] = on ? dist[i] : b[i];
      m[i] = on ? id : m[i];
    }
  }
}

}  // namespace

void instanceMaskFromDepth(const World& world, int which, const cv::Mat& depth, cv::Mat& mask) {
  CV_Assert(depth.type() == CV_32F);
  mask.create(depth.size(), CV_16U);
  mask.setTo(kBackgroundId);
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const CameraIntrinsics& k = world.calibration().intrinsics;
  const Eigen::Isometry3d X_CW = world.cameraPose_W(which).inverse();
  const cv::Rect image(0, 0, depth.cols, depth.rows);

  // MuJoCo draws curved geoms as meshes of numslices x numstacks quads, whose faces lie inside
  // the true surface by up to r (1 - cos(pi / slices) cos(pi / (2 stacks))); half as much again
  // and a millimetre for the depth's float rounding.
  const double slices = std::max(3, m->vis.quality.numslices), stacks = std::max(2, m->vis.quality.numstacks);
  const double sag = 1 - std::cos(std::numbers::pi / slices) * std::cos(std::numbers::pi / (2 * stacks));
  const CameraConfig& camera = world.config().camera;
  const double lod_px = camera.shadows ? 0 : camera.lod_px;

  std::vector<GeomInCamera> geoms;
  cv::Rect all;
  for (int gi = 0; gi < m->ngeom; ++gi) {
    const int person = world.personOfGeom(gi);
    if (person < 0) continue;
    GeomInCamera g;
    g.type = m->geom_type[gi];
    g.size = Eigen::Vector3d(m->geom_size + 3 * gi).cast<float>();
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat + 9 * gi);
    const Eigen::Map<const Eigen::Vector3d> p_WG(d->geom_xpos + 3 * gi);
    const Eigen::Matrix3d R_CG = X_CW.rotation() * R_WG;
    const Eigen::Vector3d p_CG = X_CW * p_WG;
    g.R_GC = R_CG.transpose().cast<float>();
    g.c = (R_CG.transpose() * p_CG).cast<float>();
    const double radius = g.type == mjGEOM_BOX ? 0.0
                          : g.type == mjGEOM_ELLIPSOID ? g.size.maxCoeff()
                                                       : g.size[0];
    // A distant part drawn coarser (camera lod_px, sim/person_lod.h) lies inside by its level's
    // sag; the level is looked up for a slightly smaller radius, so never a finer one than drawn.
    double part_sag = sag;
    const double near_z = p_CG.z() - m->geom_rbound[gi];
    if (lod_px > 0 && near_z > 0.05) {
      const LodLevel level = lodLevel(0.95 * k.fx * lodRadius(g.type, g.size.data()) / near_z, lod_px,
                                      m->vis.quality.numslices, m->vis.quality.numstacks);
      if (level.slices > 0) part_sag = std::max(sag, tessellationSag(level.slices, level.stacks));
    }
    g.tolerance_m = static_cast<float>(1.5 * radius * part_sag + 1e-3);
    g.id = static_cast<unsigned short>(person + 1);

    // Pixels the geom's box can cover. Corners behind the near plane are projected as if on it:
    // where the box crosses that plane its outline then still lies within the corners' projections.
    const Eigen::Vector3d e = halfExtents(g.type, g.size).cast<double>();
    constexpr double kNear = 0.05;
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    bool in_front = false;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? e.x() : -e.x(), c & 2 ? e.y() : -e.y(), c & 4 ? e.z() : -e.z());
      const Eigen::Vector3d p = p_CG + R_CG * corner;
      in_front = in_front || p.z() > kNear;
      for (double z : {std::max(p.z(), kNear), kNear}) {
        const Eigen::Vector2d uv = k.project(Eigen::Vector3d(p.x(), p.y(), z));
        u0 = std::min(u0, uv.x());
        u1 = std::max(u1, uv.x());
        v0 = std::min(v0, uv.y());
        v1 = std::max(v1, uv.y());
        if (p.z() > kNear) break;
      }
    }
    if (!in_front) continue;
    const auto pixel = [](double x) { return static_cast<int>(std::clamp(x, -1e6, 1e6)); };
    g.box = cv::Rect(cv::Point(pixel(std::floor(u0)) - 1, pixel(std::floor(v0)) - 1),
                     cv::Point(pixel(std::ceil(u1)) + 2, pixel(std::ceil(v1)) + 2)) &
            image;
    if (g.box.area() <= 0) continue;
    all |= g.box;
    geoms.push_back(g);
  }
  if (geoms.empty()) return;

  thread_local std::vector<float> ray_x, ray_y;
  ray_x.resize(depth.cols);
  ray_y.resize(depth.rows);
  for (int u = 0; u < depth.cols; ++u) ray_x[u] = static_cast<float>((u - k.cx) / k.fx);
  for (int v = 0; v < depth.rows; ++v) ray_y[v] = static_cast<float>((v - k.cy) / k.fy);
  // People stand on the floor: a depth point where a sole meets it lies within the tolerance of
  // both, and the floor's when it is nearer to it (as between two people), so a pixel showing the
  // floor beside a foot stays background. Each pixel starts at its distance from the nearest
  // floor plane.
  struct PlaneInCamera {
    Eigen::Vector3f n;
    float offset;
  };
  thread_local std::vector<PlaneInCamera> floors;
  floors.clear();
  for (int gi = 0; gi < m->ngeom; ++gi) {
    if (world.ownerOfGeom(gi) != GeomOwner::kFloor || m->geom_type[gi] != mjGEOM_PLANE) continue;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat + 9 * gi);
    const Eigen::Vector3d n_C = X_CW.rotation() * R_WG.col(2);
    const Eigen::Vector3d p_C = X_CW * Eigen::Vector3d(d->geom_xpos + 3 * gi);
    floors.push_back({n_C.cast<float>(), static_cast<float>(n_C.dot(p_C))});
  }
  thread_local cv::Mat best;
  best.create(depth.size(), CV_32F);
  best(all).setTo(std::numeric_limits<float>::infinity());
  for (const PlaneInCamera& f : floors)
    for (int v = all.y; v < all.br().y; ++v) {
      const float* z = depth.ptr<float>(v) + all.x;
      const float* rx = ray_x.data() + all.x;
      float* b = best.ptr<float>(v) + all.x;
      const float row = ray_y[v] * f.n.y() + f.n.z();
      for (int i = 0; i < all.width; ++i) {
        const float distance = absf(z[i] * (rx[i] * f.n.x() + row) - f.offset);
        b[i] = z[i] > 0 ? minf(b[i], distance) : b[i];
      }
    }

  for (const GeomInCamera& g : geoms) {
    switch (g.type) {
      case mjGEOM_SPHERE: scan<mjGEOM_SPHERE>(g, depth, ray_x, ray_y, best, mask); break;
      case mjGEOM_CAPSULE: scan<mjGEOM_CAPSULE>(g, depth, ray_x, ray_y, best, mask); break;
      case mjGEOM_ELLIPSOID: scan<mjGEOM_ELLIPSOID>(g, depth, ray_x, ray_y, best, mask); break;
      case mjGEOM_CYLINDER: scan<mjGEOM_CYLINDER>(g, depth, ray_x, ray_y, best, mask); break;
      case mjGEOM_BOX: scan<mjGEOM_BOX>(g, depth, ray_x, ray_y, best, mask); break;
      default:
        throw std::invalid_argument("instance masks: a person's geom is of a type other than sphere, capsule, "
                                    "ellipsoid, cylinder or box");
    }
  }
}

}  // namespace followsim
