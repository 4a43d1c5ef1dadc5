#pragma once
// Off-screen rendering of the robot's stereo pair with MuJoCo's OpenGL renderer, and the metric
// depth of the same render. Needs a current EglContext.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/person_lod.h"
#include "sim/scene_config.h"
#include "tracking/types.h"

namespace followsim {

class World;

// Value of "no return" in a depth image (the ray hit nothing closer than the far plane).
inline constexpr float kNoDepth = 0.0f;

// Whether the robot's cameras draw geoms of MuJoCo geom group `group`: MuJoCo's default groups
// (mjv_defaultOption) less the robot's own body (group 1). False outside 0..mjNGROUP - 1.
bool camerasDrawGeomGroup(int group);
// The cameras' near clipping plane, metres along the optical axis: what mjr_render clips at,
// vis.map.znear * stat.extent.
double cameraNearPlane_m(const mjModel* m);

class StereoRenderer {
 public:
  // Geoms the render scene holds: the world's, the robot's and every person's must fit.
  static constexpr int kMaxSceneGeoms = 4000;

  // Sizes MuJoCo's off-screen buffer to the camera and builds the GPU resources for `world`'s
  // model. Throws MujocoError when MuJoCo cannot make its context (no current GL context, or
  // the GL lacks what it needs).
  StereoRenderer(World& world, const CameraConfig& camera);
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  // Both colour images (BGR, 8-bit, row 0 at the top) of the world as it is now; with depth_left
  // or depth_right, also that camera's metric depth (CV_32F metres along the optical axis,
  // kNoDepth where nothing was hit), from the same render: instanceMaskFromDepth
  // (sim/instance_masks.h) makes the instance masks from it. With camera.noise_sigma > 0 both
  // colour images get sensor noise (addCameraNoise) keyed by the scene's seed, the tick
  // (round(time * rate_hz)) and the camera; the depth is never noisy.
  void renderColour(cv::Mat& left, cv::Mat& right, cv::Mat* depth_left, cv::Mat* depth_right = nullptr);

 private:
  // Updates the scene for camera `which` (0 left, 1 right), culls it, and renders it.
  void draw(int which);

  World& world_;
  int width_, height_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
  std::vector<unsigned char> rgb_;
  std::vector<float> zbuffer_;
  double noise_sigma_ = 0, rate_hz_ = 15;
  // camera.lod_px, 0 with shadows (the batch casts none); the distant parts of this view.
  double lod_px_ = 0;
  LodBatch lod_batch_;
};

// Adds zero-mean, approximately Gaussian noise of standard deviation `sigma` (grey levels) to
// every channel of every pixel of an 8-bit image, saturating at 0 and 255. Each sample is the sum
// of four uniform bytes (Irwin-Hall, within 0.5 % of a Gaussian's spread; tails end at 3.5 sigma)
// from a splitmix64 stream started at `key`: fixed integer arithmetic, so the same key gives the
// same noise on every platform, and cheap (a 640x480 colour image in 1 to 2 ms).
void addCameraNoise(cv::Mat& image, double sigma, std::uint64_t key);
// The key of camera `which`'s noise at tick `tick` of a scene with `seed`.
std::uint64_t cameraNoiseKey(std::uint64_t seed, std::int64_t tick, int which);

}  // namespace followsim
