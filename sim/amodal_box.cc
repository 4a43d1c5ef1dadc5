#include "sim/amodal_box.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/stereo_renderer.h"
#include "sim/world.h"

namespace followsim {

namespace {

// A convex polyhedron as MuJoCo draws it, before it is scaled to a geom's size: a vertex of a
// geom of scale S and half length l (a capsule's) lies at S unit + end l z in the geom's frame.
// The edges are those of its faces: enough to clip it by a plane (the clipped solid's vertices
// are the kept vertices and the crossings of the plane with these edges).
struct UnitSolid {
  std::vector<Eigen::Vector3d> unit;
  std::vector<double> end;  // -1, 0 or +1: which end of a capsule's segment the vertex hangs from
  std::vector<std::pair<int, int>> edges;
};

// Rings of `slices` vertices at azimuths 2 pi j / slices (MuJoCo's builtin meshes all start at
// azimuth 0), ring k of radius r and height z hung from end `end`; each ring joined to itself
// and to the next, poles (when `poles`) to the first and last ring.
struct Ring {
  double r, z, end;
};
UnitSolid ringSolid(const std::vector<Ring>& rings, int slices, bool poles) {
  UnitSolid p;
  const auto index = [&](int ring, int j) { return ring * slices + (j % slices); };
  for (const Ring& ring : rings)
    for (int j = 0; j < slices; ++j) {
      const double az = 2 * std::numbers::pi * j / slices;
      p.unit.emplace_back(ring.r * std::cos(az), ring.r * std::sin(az), ring.z);
      p.end.push_back(ring.end);
    }
  const int n = static_cast<int>(rings.size());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < slices; ++j) {
      p.edges.emplace_back(index(k, j), index(k, j + 1));
      if (k + 1 < n) p.edges.emplace_back(index(k, j), index(k + 1, j));
    }
  if (poles)
    for (const int ring : {0, n - 1}) {
      p.unit.emplace_back(0, 0, ring == 0 ? -1 : 1);
      p.end.push_back(rings[ring].end);
      const int pole = static_cast<int>(p.unit.size()) - 1;
      for (int j = 0; j < slices; ++j) p.edges.emplace_back(pole, index(ring, j));
    }
  return p;
}

// MuJoCo 2.2.2's builtin meshes (render_context.c: makeBuiltin) for numslices `slices` and
// numstacks `stacks`, as mjr_render draws them: a sphere (ellipsoids too) with numstacks / 2
// rings from the equator to each pole, at elevations pi / 2 * i / (numstacks / 2); a capsule as
// an open cylinder between two such half spheres; a closed cylinder; a box.
struct UnitSolids {
  int slices = -1, stacks = -1;
  UnitSolid round, capsule, cylinder, box;
};
const UnitSolids& unitSolids(int slices, int stacks) {
  thread_local UnitSolids s;
  if (s.slices == slices && s.stacks == stacks) return s;
  s.slices = slices;
  s.stacks = stacks;
  const int half = stacks / 2;  // rings from the equator to a pole, the equator included
  const auto elevation = [&](int i) { return 0.5 * std::numbers::pi * i / half; };
  std::vector<Ring> rings;
  for (int i = -(half - 1); i <= half - 1; ++i) rings.push_back({std::cos(elevation(i)), std::sin(elevation(i)), 0});
  s.round = ringSolid(rings, slices, true);
  rings.clear();
  for (int i = half - 1; i >= 0; --i) rings.push_back({std::cos(elevation(i)), -std::sin(elevation(i)), -1});
  for (int i = 0; i <= half - 1; ++i) rings.push_back({std::cos(elevation(i)), std::sin(elevation(i)), 1});
  s.capsule = ringSolid(rings, slices, true);
  s.cylinder = ringSolid({{1, -1, 0}, {1, 1, 0}}, slices, false);
  s.box = {};
  for (int k = 0; k < 8; ++k) {
    s.box.unit.emplace_back(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    s.box.end.push_back(0);
    for (int bit : {1, 2, 4})
      if (!(k & bit)) s.box.edges.emplace_back(k, k | bit);
  }
  return s;
}

// The unit solid of a geom of `type` with MuJoCo's geom_size `size`, its scale and half length.
const UnitSolid& solidOf(const UnitSolids& solids, int type, const double* size, Eigen::Vector3d& scale,
                         double& half_length) {
  half_length = 0;
  switch (type) {
    case mjGEOM_SPHERE: scale.setConstant(size[0]); return solids.round;
    case mjGEOM_ELLIPSOID: scale = Eigen::Vector3d(size[0], size[1], size[2]); return solids.round;
    case mjGEOM_CAPSULE:
      scale.setConstant(size[0]);
      half_length = size[1];
      return solids.capsule;
    case mjGEOM_CYLINDER: scale = Eigen::Vector3d(size[0], size[0], size[1]); return solids.cylinder;
    case mjGEOM_BOX: scale = Eigen::Vector3d(size[0], size[1], size[2]); return solids.box;
    default:
      throw std::invalid_argument("amodal box: a person's geom is of a type other than sphere, capsule, "
                                  "ellipsoid, cylinder or box");
  }
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull (Andrew's monotone chain) of `points` (which it sorts), counter-clockwise, without
// repeated points.
void convexHull(std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& hull) {
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  hull.clear();
  if (points.size() < 3) {
    hull = points;
    return;
  }
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
}

// Where the line {coordinate `axis` = c} crosses a convex polygon: [lo, hi] of the other
// coordinate, or lo > hi when it misses.
std::pair<double, double> slice(const std::vector<Eigen::Vector2d>& polygon, int axis, double c) {
  const int other = 1 - axis;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    if (c < std::min(a[axis], b[axis]) || c > std::max(a[axis], b[axis])) continue;
    if (a[axis] == b[axis]) {
      lo = std::min({lo, a[other], b[other]});
      hi = std::max({hi, a[other], b[other]});
      continue;
    }
    const double t = (c - a[axis]) / (b[axis] - a[axis]);
    const double x = a[other] + t * (b[other] - a[other]);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

// Whether the polygon fills a pixel centre on the line {axis = c}: one at a whole number of the
// other coordinate in [lo, hi), as the rasterizer's top-left rule has it (a centre on the
// polygon's left or top edge is inside, on its right or bottom edge outside).
bool lineHasCentre(const std::vector<Eigen::Vector2d>& polygon, int axis, double c) {
  const auto [lo, hi] = slice(polygon, axis, c);
  return std::ceil(lo) < hi;
}

// The polygon's first and last lines {axis = c} with a filled pixel centre, c whole in [lo, hi)
// of the polygon's extent on that axis (the top-left rule again); nullopt when it fills none
// before `stop` (lines the box already holds need no look).
std::optional<double> firstFilledLine(const std::vector<Eigen::Vector2d>& polygon, int axis, double lo,
                                      double hi, double stop) {
  for (double c = std::ceil(lo); c < hi && c <= stop; ++c)
    if (lineHasCentre(polygon, axis, c)) return c;
  return std::nullopt;
}
std::optional<double> lastFilledLine(const std::vector<Eigen::Vector2d>& polygon, int axis, double lo,
                                     double hi, double stop) {
  for (double c = std::ceil(hi) - 1; c >= lo && c >= stop; --c)
    if (lineHasCentre(polygon, axis, c)) return c;
  return std::nullopt;
}

// OpenGL rasterizers place vertices on a grid of 1/256 pixel (GL_SUBPIXEL_BITS 8: llvmpipe and
// common GPUs) before they test pixel centres; without it a silhouette edge within 1/512 pixel of
// a row or column of centres (a foot's vertical edge, say) falls on the wrong side of it. The
// grid is the same in project()'s coordinates (window coordinates less half a pixel).
constexpr double kSubpixels = 256;
double snapToSubpixel(double x) { return std::nearbyint(x * kSubpixels) / kSubpixels; }

}  // namespace

std::optional<cv::Rect2d> amodalBox(const World& world, int person, int which) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int slices = m->vis.quality.numslices, stacks = m->vis.quality.numstacks;
  if (slices < 3 || stacks < 2)
    throw std::invalid_argument("amodal box: vis.quality.numslices must be at least 3 and numstacks at least 2");
  const Eigen::Isometry3d X_CW = world.cameraPose_W(which).inverse();
  const CameraIntrinsics& k = world.calibration().intrinsics;
  const double near_m = cameraNearPlane_m(m);
  const UnitSolids& solids = unitSolids(slices, stacks);

  // The outermost columns and rows of filled pixel centres (whole numbers in project()'s
  // coordinates).
  double left = INFINITY, top = INFINITY, right = -INFINITY, bottom = -INFINITY;
  thread_local std::vector<Eigen::Vector3d> p_C;
  thread_local std::vector<Eigen::Vector2d> uv, polygon;
  for (int g = 0; g < m->ngeom; ++g) {
    if (world.personOfGeom(g) != person || !camerasDrawGeomGroup(m->geom_group[g])) continue;
    Eigen::Vector3d scale;
    double half_length = 0;
    const UnitSolid& solid = solidOf(solids, m->geom_type[g], m->geom_size + 3 * g, scale, half_length);
    const Eigen::Map<const Eigen::Vector3d> p_WG(d->geom_xpos + 3 * g);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat + 9 * g);
    const Eigen::Matrix3d R_CG = X_CW.rotation() * R_WG;
    const Eigen::Matrix3d A = R_CG * scale.asDiagonal();
    const Eigen::Vector3d end_C = half_length * R_CG.col(2);
    const Eigen::Vector3d p_CG = X_CW * p_WG;

    // The solid as OpenGL keeps it: the part beyond the near plane.
    p_C.clear();
    uv.clear();
    for (std::size_t i = 0; i < solid.unit.size(); ++i) p_C.push_back(A * solid.unit[i] + solid.end[i] * end_C + p_CG);
    const auto pixel = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector2d q = k.project(p);
      return Eigen::Vector2d(snapToSubpixel(q.x()), snapToSubpixel(q.y()));
    };
    for (const auto& p : p_C)
      if (p.z() >= near_m) uv.push_back(pixel(p));
    for (const auto& [i, j] : solid.edges) {
      const Eigen::Vector3d &a = p_C[i], &b = p_C[j];
      if ((a.z() < near_m) == (b.z() < near_m)) continue;
      const double t = (near_m - a.z()) / (b.z() - a.z());
      Eigen::Vector3d crossing = a + t * (b - a);
      crossing.z() = near_m;
      uv.push_back(pixel(crossing));
    }
    if (uv.empty()) continue;

    // The polygon's extent is its vertices'; the lines it could fill lie in it, and when the box
    // already holds them the hull need not be built.
    double u0 = INFINITY, v0 = INFINITY, u1 = -INFINITY, v1 = -INFINITY;
    for (const auto& q : uv) {
      u0 = std::min(u0, q.x());
      u1 = std::max(u1, q.x());
      v0 = std::min(v0, q.y());
      v1 = std::max(v1, q.y());
    }
    if (std::ceil(u0) >= left && std::ceil(u1) <= right + 1 && std::ceil(v0) >= top && std::ceil(v1) <= bottom + 1)
      continue;
    convexHull(uv, polygon);
    if (const auto c = firstFilledLine(polygon, 0, u0, u1, left - 1)) left = *c;
    if (const auto c = lastFilledLine(polygon, 0, u0, u1, right + 1)) right = *c;
    if (const auto r = firstFilledLine(polygon, 1, v0, v1, top - 1)) top = *r;
    if (const auto r = lastFilledLine(polygon, 1, v0, v1, bottom + 1)) bottom = *r;
  }
  if (!(left <= right) || !(top <= bottom)) return std::nullopt;
  // Pixel u, its centre at u in project()'s coordinates, spans [u, u + 1) in the box's.
  return cv::Rect2d(left, top, right - left + 1, bottom - top + 1);
}

PersonBox3d_W personBox3d(const World& world, int person) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const double heading = world.personHeading(person);
  // The box's axes: forward (heading), left, up.
  const Eigen::Vector3d axes[3] = {{std::cos(heading), std::sin(heading), 0},
                                   {-std::sin(heading), std::cos(heading), 0},
                                   {0, 0, 1}};
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int g = 0; g < m->ngeom; ++g) {
    if (world.personOfGeom(g) != person || !camerasDrawGeomGroup(m->geom_group[g])) continue;
    const double* size = m->geom_size + 3 * g;
    const Eigen::Map<const Eigen::Vector3d> p_WG(d->geom_xpos + 3 * g);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat + 9 * g);
    for (int k = 0; k < 3; ++k) {
      // The geom's support along axes[k]: how far its surface reaches from its centre that way.
      const Eigen::Vector3d a = R_WG.transpose() * axes[k];  // the axis in the geom's frame
      double reach = 0;
      switch (m->geom_type[g]) {
        case mjGEOM_SPHERE: reach = size[0]; break;
        case mjGEOM_ELLIPSOID: reach = Eigen::Vector3d(size[0] * a.x(), size[1] * a.y(), size[2] * a.z()).norm(); break;
        case mjGEOM_CAPSULE: reach = size[0] + size[1] * std::abs(a.z()); break;
        case mjGEOM_CYLINDER:
          reach = size[0] * std::sqrt(std::max(0.0, 1 - a.z() * a.z())) + size[1] * std::abs(a.z());
          break;
        case mjGEOM_BOX:
          reach = size[0] * std::abs(a.x()) + size[1] * std::abs(a.y()) + size[2] * std::abs(a.z());
          break;
        default:
          throw std::invalid_argument("person box: a person's geom is of a type other than sphere, capsule, "
                                      "ellipsoid, cylinder or box");
      }
      const double c = axes[k].dot(p_WG);
      lo[k] = std::min(lo[k], c - reach);
      hi[k] = std::max(hi[k], c + reach);
    }
  }
  PersonBox3d_W box;
  box.forward_W = axes[0];
  if (!(lo[0] <= hi[0])) {  // no drawn geom: a point at the pelvis
    box.bottom_centre_W = world.personPelvis_W(person);
    return box;
  }
  box.length_m = hi[0] - lo[0];
  box.width_m = hi[1] - lo[1];
  box.height_m = hi[2] - lo[2];
  box.bottom_centre_W = 0.5 * (lo[0] + hi[0]) * axes[0] + 0.5 * (lo[1] + hi[1]) * axes[1] + lo[2] * axes[2];
  return box;
}

}  // namespace followsim
