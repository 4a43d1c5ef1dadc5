#pragma once
// Level of detail for distant body parts (camera `lod_px`). On llvmpipe a person costs its
// ~2600 triangles (MuJoCo's 14 x 8 tessellation of 13 round parts) and ~4 us of GL state per part
// and view; 40 people cost several times the rest of the hall. A part whose silhouette would move
// by at most lod_px pixels when drawn with fewer slices leaves MuJoCo's scene and joins one
// batch, drawn after mjr_render with MuJoCo's lights and material state in one call: coarser
// where it is small on screen, and with none of the per-geom state changes.

#include <mujoco/mujoco.h>

#include <vector>

namespace followsim {

// How far inside the true surface a round solid tessellated with `slices` around and `stacks`
// from pole to pole lies at most, as a share of its radius: 1 - cos(pi / slices) cos(pi / (2 stacks)).
double tessellationSag(int slices, int stacks);

// The tessellation a round part is drawn with. slices == 0: MuJoCo's own (the part stays in
// MuJoCo's scene).
struct LodLevel {
  int slices = 0, stacks = 0;
};

// The coarsest of the batch's levels whose silhouette lies at most budget_px pixels inside that
// of MuJoCo's tessellation (model_slices x model_stacks) for a part of radius radius_px pixels on
// screen; {0, 0} when none does or budget_px <= 0.
LodLevel lodLevel(double radius_px, double budget_px, int model_slices, int model_stacks);

// The radius (metres) lodLevel is judged by for a person's geom: an ellipsoid's largest semi-axis,
// a sphere's or capsule's radius; 0 for a box (drawn exactly at any level); -1 for a type the
// batch does not draw.
double lodRadius(int type, const float* size);

// Triangles of body parts in the world frame, drawn in one call.
class LodBatch {
 public:
  // Whether geom can join the batch at all: a sphere, capsule, ellipsoid or box, opaque, without
  // material (texture) or emission, with the batch's specular and shininess (those of the first
  // geom added since clear()).
  bool accepts(const mjvGeom& geom) const;
  // Appends geom's triangles at `level` (ignored for a box).
  void add(const mjvGeom& geom, LodLevel level);
  void clear();
  bool empty() const { return positions_.empty(); }
  int triangles() const { return static_cast<int>(indices_.size() / 3); }

  // Draws the batch into the current framebuffer with the GL state mjr_render leaves behind
  // (the camera's projection and modelview, lighting on, its lights placed and switched off,
  // colour material tracking ambient and diffuse): switches on `nlight` lights for the draw.
  void draw(int nlight) const;

 private:
  std::vector<float> positions_, normals_, colours_;
  std::vector<unsigned> indices_;
  float specular_ = 0, shininess_ = 0;
};

}  // namespace followsim
