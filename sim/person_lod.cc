#include "sim/person_lod.h"

#include <GL/gl.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace followsim {

namespace {

// The batch's levels, coarsest first; stacks even, as MuJoCo's numstacks (half of them to each pole).
constexpr std::array<LodLevel, 5> kLevels{{{4, 2}, {6, 4}, {8, 4}, {10, 6}, {12, 6}}};

// A ring of a round solid: cos and sin of its elevation, and its offset along z in half lengths
// (a capsule's caps sit at -1 and +1).
struct Ring {
  float c, s, offset;
};

// Rings from the -z pole to the +z pole: a sphere's, or a capsule's (two half spheres, the
// cylinder between their equators).
std::vector<Ring> ringsOf(LodLevel level, bool capsule) {
  std::vector<Ring> rings;
  const int half = level.stacks / 2;
  for (int i = -half; i <= half; ++i) {
    const double el = 0.5 * std::numbers::pi * i / half;
    const float c = i == -half || i == half ? 0.0f : static_cast<float>(std::cos(el));
    const auto s = static_cast<float>(std::sin(el));
    if (!capsule) {
      rings.push_back({c, s, 0});
    } else {
      if (i <= 0) rings.push_back({c, s, -1});
      if (i >= 0) rings.push_back({c, s, 1});
    }
  }
  return rings;
}

// cos and sin of each slice's azimuth, interleaved; computed once per slice count.
const std::vector<float>& azimuthsOf(int slices) {
  thread_local std::array<std::vector<float>, 16> table;
  std::vector<float>& t = table[slices];
  if (t.empty()) {
    for (int j = 0; j < slices; ++j) {
      const double az = 2 * std::numbers::pi * j / slices;
      t.push_back(static_cast<float>(std::cos(az)));
      t.push_back(static_cast<float>(std::sin(az)));
    }
  }
  return t;
}

}  // namespace

double tessellationSag(int slices, int stacks) {
  return 1 - std::cos(std::numbers::pi / slices) * std::cos(std::numbers::pi / (2 * stacks));
}

LodLevel lodLevel(double radius_px, double budget_px, int model_slices, int model_stacks) {
  if (!(budget_px > 0) || !(radius_px >= 0)) return {};
  const double model_sag = tessellationSag(std::max(3, model_slices), std::max(2, model_stacks));
  for (const LodLevel& level : kLevels) {
    if (level.slices >= model_slices) break;  // no coarser than the model's own: leave it to MuJoCo
    if (radius_px * (tessellationSag(level.slices, level.stacks) - model_sag) <= budget_px) return level;
  }
  return {};
}

double lodRadius(int type, const float* size) {
  switch (type) {
    case mjGEOM_SPHERE:
    case mjGEOM_CAPSULE: return size[0];
    case mjGEOM_ELLIPSOID: return std::max({size[0], size[1], size[2]});
    case mjGEOM_BOX: return 0;
    default: return -1;
  }
}

bool LodBatch::accepts(const mjvGeom& geom) const {
  if (lodRadius(geom.type, geom.size) < 0) return false;
  if (geom.texid >= 0 || geom.emission != 0 || geom.rgba[3] < 0.995f) return false;
  return empty() || (geom.specular == specular_ && geom.shininess == shininess_);
}

void LodBatch::clear() {
  positions_.clear();
  normals_.clear();
  indices_.clear();
  colours_.clear();
}

void LodBatch::add(const mjvGeom& geom, LodLevel level) {
  if (empty()) {
    specular_ = geom.specular;
    shininess_ = geom.shininess;
  }
  using Vec = Eigen::Vector3f;
  const Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>> R_WG(geom.mat);
  const Vec p_WG(geom.pos[0], geom.pos[1], geom.pos[2]);
  const Vec size(geom.size[0], geom.size[1], geom.size[2]);
  const auto first = static_cast<unsigned>(positions_.size() / 3);
  const auto vertex = [&](const Vec& p_G, const Vec& n_G) {
    const Vec p = p_WG + R_WG * p_G, n = (R_WG * n_G).normalized();
    positions_.insert(positions_.end(), {p.x(), p.y(), p.z()});
    normals_.insert(normals_.end(), {n.x(), n.y(), n.z()});
    colours_.insert(colours_.end(), {geom.rgba[0], geom.rgba[1], geom.rgba[2], geom.rgba[3]});
  };
  const auto triangle = [&](unsigned a, unsigned b, unsigned c) {
    indices_.insert(indices_.end(), {first + a, first + b, first + c});
  };

  if (geom.type == mjGEOM_BOX) {
    // Six faces, counter-clockwise seen from outside.
    unsigned face = 0;
    for (int axis = 0; axis < 3; ++axis) {
      for (float sign : {-1.0f, 1.0f}) {
        Vec n = Vec::Zero();
        n[axis] = sign;
        Vec u = Vec::Zero(), v = Vec::Zero();
        u[(axis + 1) % 3] = 1;
        v[(axis + 2) % 3] = sign;  // u x v = sign e_axis: outward
        constexpr float kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : kCorners) vertex((n + c[0] * u + c[1] * v).cwiseProduct(size), n);
        triangle(4 * face, 4 * face + 1, 4 * face + 2);
        triangle(4 * face, 4 * face + 2, 4 * face + 3);
        ++face;
      }
    }
    return;
  }

  // Round solids: a sphere or ellipsoid scales the unit sphere by its semi-axes; a capsule is a
  // sphere of its radius cut at the equator, the halves moved out to +-half length. One vertex per
  // ring and slice (a pole ring's all at the pole), shared by the triangles around it.
  const bool capsule = geom.type == mjGEOM_CAPSULE;
  const std::vector<Ring> rings = ringsOf(level, capsule);
  const Vec scale = capsule || geom.type == mjGEOM_SPHERE ? Vec::Constant(size[0]) : size;
  const float half_length = capsule ? size[2] : 0;
  const auto slices = static_cast<unsigned>(level.slices);
  const std::vector<float>& cos_sin = azimuthsOf(level.slices);
  for (const Ring& ring : rings) {
    for (unsigned j = 0; j < slices; ++j) {
      const Vec u(ring.c * cos_sin[2 * j], ring.c * cos_sin[2 * j + 1], ring.s);
      // The scaled sphere's normal is u / scale (normalized by vertex()).
      vertex(u.cwiseProduct(scale) + Vec(0, 0, ring.offset * half_length), u.cwiseQuotient(scale));
    }
  }
  for (unsigned r = 0; r + 1 < rings.size(); ++r) {
    for (unsigned j = 0; j < slices; ++j) {
      const unsigned j1 = (j + 1) % slices;
      const unsigned lo = r * slices, hi = (r + 1) * slices;
      // Counter-clockwise from outside; at a pole ring one triangle of the quad collapses.
      if (rings[r].c != 0) triangle(lo + j, lo + j1, hi + j1);
      if (rings[r + 1].c != 0) triangle(lo + j, hi + j1, hi + j);
    }
  }
}

void LodBatch::draw(int nlight) const {
  if (empty()) return;
  const float none[4] = {0, 0, 0, 1};
  const float specular[4] = {specular_, specular_, specular_, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, none);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess_ * 128.0f);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  for (int i = 0; i < nlight; ++i) glEnable(GL_LIGHT0 + i);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions_.data());
  glNormalPointer(GL_FLOAT, 0, normals_.data());
  glColorPointer(4, GL_FLOAT, 0, colours_.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_.size()), GL_UNSIGNED_INT, indices_.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  for (int i = 0; i < nlight; ++i) glDisable(GL_LIGHT0 + i);
}

}  // namespace followsim
