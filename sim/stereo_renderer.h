#pragma once
// Off-screen rendering of the robot's stereo pair with MuJoCo's OpenGL renderer, and the
// ground-truth passes (metric depth, instance masks). Needs a current EglContext.

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/scene_config.h"
#include "tracking/types.h"

namespace followsim {

class World;

// Value of "no return" in a depth image (the ray hit nothing closer than the far plane).
inline constexpr float kNoDepth = 0.0f;
// Value of background (no person) in an instance mask; person i is stored as i + 1.
inline constexpr unsigned short kBackgroundId = 0;

class StereoRenderer {
 public:
  // Sizes MuJoCo's off-screen buffer to the camera and builds the GPU resources for `world`'s
  // model. Throws MujocoError when MuJoCo cannot make its context (no current GL context, or
  // the GL lacks what it needs).
  StereoRenderer(World& world, const CameraConfig& camera);
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  // Both colour images (BGR, 8-bit, row 0 at the top) of the world as it is now; with
  // depth_left, also the left camera's metric depth (CV_32F metres along the optical axis,
  // kNoDepth where nothing was hit).
  void renderColour(cv::Mat& left, cv::Mat& right, cv::Mat* depth_left);
  // Instance masks (CV_16U: person index + 1, kBackgroundId elsewhere) of the left camera and,
  // when mask_right is given, of the right one. Unlit flat colours, so cheaper than a colour render.
  void renderInstances(cv::Mat& mask_left, cv::Mat* mask_right);

 private:
  // Updates the scene for camera `which` (0 left, 1 right), culls it, and renders it.
  void draw(int which, bool segmentation);

  World& world_;
  int width_, height_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;       // colour passes
  mjrContext mask_context_;  // mask passes: coarser meshes
  std::vector<unsigned char> rgb_;
  std::vector<float> zbuffer_;
  std::vector<unsigned short> segment_to_mask_;
};

}  // namespace followsim
