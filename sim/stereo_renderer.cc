#include "sim/stereo_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "sim/mujoco_util.h"
#include "sim/world.h"

namespace followsim {

namespace {
constexpr int kMaxSceneGeoms = 4000;
constexpr int kRobotGeomGroup = 1;  // models/robot.xml: the robot's own body is hidden from its cameras
}  // namespace

StereoRenderer::StereoRenderer(World& world, const CameraConfig& camera)
    : world_(world), width_(camera.width), height_(camera.height) {
  mjModel* m = world.mutableModel();
  m->vis.global.offwidth = width_;
  m->vis.global.offheight = height_;
  m->vis.quality.offsamples = camera.antialias_samples;

  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, kMaxSceneGeoms);
  mjr_makeContext(m, &context_, mjFONTSCALE_100);
  throwIfMujocoFailed("making MuJoCo's rendering context");
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width_ ||
      context_.offHeight < height_)
    throw MujocoError("MuJoCo's off-screen buffer could not be made at the camera's size");

  // Trilinear filtering is the costliest part of texturing on llvmpipe; picking the nearest
  // mipmap level keeps distant floors from aliasing at ~20 % less render time.
  for (int t = 0; t < context_.ntexture; ++t) {
    if (context_.textureType[t] != mjTEXTURE_2D) continue;
    glBindTexture(GL_TEXTURE_2D, context_.texture[t]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  }
  glBindTexture(GL_TEXTURE_2D, 0);

  // What a camera sees: no decorations, nothing only a viewer would want.
  scene_.flags[mjRND_SHADOW] = camera.shadows;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  scene_.flags[mjRND_HAZE] = 0;
  option_.geomgroup[kRobotGeomGroup] = 0;
  camera_.type = mjCAMERA_FIXED;

  rgb_.resize(3 * width_ * height_);
  zbuffer_.resize(width_ * height_);
}

StereoRenderer::~StereoRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void StereoRenderer::draw(int camera_id, bool segmentation) {
  camera_.fixedcamid = camera_id;
  scene_.flags[mjRND_SEGMENT] = segmentation;
  scene_.flags[mjRND_IDCOLOR] = segmentation;
  mjv_updateScene(world_.model(), const_cast<mjData*>(world_.data()), &option_, nullptr, &camera_,
                  mjCAT_ALL, &scene_);
  if (segmentation) {
    // Floor and ceiling can hide no one but fill most pixels: leave them out of the mask pass.
    int kept = 0;
    for (int g = 0; g < scene_.ngeom; ++g) {
      const mjvGeom& geom = scene_.geoms[g];
      const bool skip = geom.objtype == mjOBJ_GEOM &&
                        (world_.ownerOfGeom(geom.objid) == GeomOwner::kFloor ||
                         world_.ownerOfGeom(geom.objid) == GeomOwner::kCeiling);
      if (!skip) scene_.geoms[kept++] = geom;
    }
    scene_.ngeom = kept;
  }
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
}

void StereoRenderer::renderColour(cv::Mat& left, cv::Mat& right, cv::Mat* depth_left) {
  const mjrRect viewport{0, 0, width_, height_};
  const cv::Mat rgb(height_, width_, CV_8UC3, rgb_.data());
  for (int c = 0; c < 2; ++c) {
    cv::Mat& out = c == 0 ? left : right;
    const bool with_depth = c == 0 && depth_left;
    draw(world_.cameraId(c), false);
    mjr_readPixels(rgb_.data(), with_depth ? zbuffer_.data() : nullptr, viewport, &context_);
    // OpenGL rows run bottom-up: flip once, here.
    cv::flip(rgb, out, 0);
    cv::cvtColor(out, out, cv::COLOR_RGB2BGR);
    if (with_depth) {
      const mjModel* m = world_.model();
      const float extent = static_cast<float>(m->stat.extent);
      const float znear = m->vis.map.znear * extent;
      const float zfar = m->vis.map.zfar * extent;
      depth_left->create(height_, width_, CV_32F);
      for (int r = 0; r < height_; ++r) {
        const float* src = zbuffer_.data() + (height_ - 1 - r) * width_;
        float* dst = depth_left->ptr<float>(r);
        for (int x = 0; x < width_; ++x) {
          const float d = src[x];
          // Invert the perspective depth mapping of the z-buffer.
          dst[x] = d >= 1.0f ? kNoDepth : znear * zfar / (zfar - d * (zfar - znear));
        }
      }
    }
  }
  throwIfMujocoFailed("rendering the stereo pair");
}

void StereoRenderer::renderInstances(cv::Mat& mask_left, cv::Mat* mask_right) {
  const mjrRect viewport{0, 0, width_, height_};
  for (int c = 0; c < (mask_right ? 2 : 1); ++c) {
    cv::Mat& out = c == 0 ? mask_left : *mask_right;
    draw(world_.cameraId(c), true);
    mjr_readPixels(rgb_.data(), nullptr, viewport, &context_);
    // The colour of a pixel is its scene geom's segid + 1; map that to a person.
    int max_segid = 0;
    for (int g = 0; g < scene_.ngeom; ++g) max_segid = std::max(max_segid, scene_.geoms[g].segid);
    segment_to_mask_.assign(max_segid + 2, kBackgroundId);
    for (int g = 0; g < scene_.ngeom; ++g) {
      const mjvGeom& geom = scene_.geoms[g];
      if (geom.objtype != mjOBJ_GEOM || geom.segid < 0) continue;
      const int person = world_.personOfGeom(geom.objid);
      if (person >= 0) segment_to_mask_[geom.segid + 1] = static_cast<unsigned short>(person + 1);
    }
    out.create(height_, width_, CV_16U);
    const int n = static_cast<int>(segment_to_mask_.size());
    for (int r = 0; r < height_; ++r) {
      const unsigned char* src = rgb_.data() + 3 * (height_ - 1 - r) * width_;
      auto* dst = out.ptr<unsigned short>(r);
      for (int x = 0; x < width_; ++x) {
        const int id = src[3 * x] | (src[3 * x + 1] << 8) | (src[3 * x + 2] << 16);
        dst[x] = id < n ? segment_to_mask_[id] : kBackgroundId;
      }
    }
  }
  throwIfMujocoFailed("rendering the instance masks");
}

}  // namespace followsim
