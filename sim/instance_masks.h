#pragma once
// Instance masks from a rendered depth image, without a render pass of their own.
//
// A pixel shows person i when the surface point its depth puts there lies on one of person i's
// geoms: the point is within the tessellation of MuJoCo's meshes (a few millimetres) of the geom's
// true surface. The masks are therefore exactly the colour render's own pixels (the same
// rasterization made the depth), edges included, and cost a few passes of arithmetic over the
// people's part of the image instead of another render (on llvmpipe, one costs 2 to 3 ms).

#include <opencv2/core.hpp>

namespace followsim {

class World;

// Value of background (no person) in an instance mask; person i is stored as i + 1.
inline constexpr unsigned short kBackgroundId = 0;

// Instance mask of camera `which` (0 left, 1 right) from that camera's depth (CV_32F metres along
// the optical axis, 0 = no return, as StereoRenderer::renderColour gives it) of the world as it is
// now: CV_16U, person index + 1, kBackgroundId elsewhere. Where two people's surfaces meet
// within the tolerance, the one the point lies closer to wins; so does the floor (the world's
// geoms named "floor") where a foot stands on it.
void instanceMaskFromDepth(const World& world, int which, const cv::Mat& depth, cv::Mat& mask);

}  // namespace followsim
