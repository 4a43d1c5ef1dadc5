#pragma once
// Full (amodal) boxes of people: the pixels a person's rendering would cover if nothing stood in
// front of it and the image had no border.
//
// MuJoCo 2.2.2 draws a sphere, an ellipsoid or a capsule as a convex polyhedron whose vertices lie
// on the true surface (vis.quality.numslices around the axis; numstacks / 2 rings from the
// equator to each pole), a cylinder as two rings of numslices, a box as its corners; OpenGL clips
// what lies nearer than the near plane, puts the projected vertices on a grid of 1/256 pixel and
// fills a pixel when its centre lies inside a projected triangle (on a left or top edge counts as
// inside, on a right or bottom edge not). amodalBox() repeats these steps: each drawn geom of the
// person, clipped by the near plane, projects to a convex polygon, and the box spans the pixels
// whose centres lie in one of the polygons. Where nothing hides or cuts the person it is
// therefore the visible box of the instance mask (sim/ground_truth.h), pixel for pixel; elsewhere
// it holds every pixel the person shows. (The true surfaces reach up to r (1 - cos(pi /
// numslices)) beyond the polyhedra: 1.5 px at each side of the torso at 1.5 m with the worlds'
// 14 slices, so their closed-form outlines would not agree with the masks.) It samples pixel
// centres, as a render without multisampling does (camera antialias 0, the default); it is not
// checked against multisampled renders.

#include <opencv2/core/types.hpp>
#include <optional>

namespace followsim {

class World;

// Amodal box of person `person` in camera `which` (0 left, 1 right) as the world is posed now, in
// the visible boxes' convention: pixel (u, v) spans [u, u + 1) x [v, v + 1), so x, y, w and h are
// whole numbers. Not clipped to the image. Only geoms of the groups the cameras draw count
// (camerasDrawGeomGroup). nullopt when the person covers no pixel centre (behind the camera, or
// smaller than a pixel). Throws std::invalid_argument for a person's geom of a type other than
// sphere, capsule, ellipsoid, cylinder or box, or for vis.quality.numslices < 3 or numstacks < 2.
std::optional<cv::Rect2d> amodalBox(const World& world, int person, int which);

}  // namespace followsim
