#include "sim/stereo_renderer.h"

#include <GL/gl.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/mujoco_util.h"
#include "sim/person_lod.h"
#include "sim/splitmix64.h"
#include "sim/world.h"

namespace followsim {

namespace {
constexpr int kRobotGeomGroup = 1;  // models/robot.xml: the robot's own body is hidden from its cameras
}  // namespace

bool camerasDrawGeomGroup(int group) {
  static const mjvOption option = [] {
    mjvOption o;
    mjv_defaultOption(&o);
    o.geomgroup[kRobotGeomGroup] = 0;
    return o;
  }();
  return group >= 0 && group < mjNGROUP && option.geomgroup[group] != 0;
}

double cameraNearPlane_m(const mjModel* m) {
  // In float, as the depth conversion has always taken it.
  return m->vis.map.znear * static_cast<float>(m->stat.extent);
}

StereoRenderer::StereoRenderer(World& world, const CameraConfig& camera)
    : world_(world), width_(camera.width), height_(camera.height), noise_sigma_(camera.noise_sigma),
      rate_hz_(camera.rate_hz), lod_px_(camera.shadows ? 0 : camera.lod_px) {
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
  for (int g = 0; g < mjNGROUP; ++g) option_.geomgroup[g] = camerasDrawGeomGroup(g);
  camera_.type = mjCAMERA_FIXED;

  rgb_.resize(3 * width_ * height_);
  zbuffer_.resize(width_ * height_);
}

StereoRenderer::~StereoRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void StereoRenderer::draw(int which) {
  camera_.fixedcamid = world_.cameraId(which);
  mjv_updateScene(world_.model(), const_cast<mjData*>(world_.data()), &option_, nullptr, &camera_,
                  mjCAT_ALL, &scene_);
  // Leave out geoms wholly outside the view: MuJoCo does not cull, and on llvmpipe every geom
  // drawn costs tens of microseconds.
  const Eigen::Isometry3d X_CW = world_.cameraPose_W(which).inverse();
  const CameraIntrinsics& k = world_.calibration().intrinsics;
  // The batch is drawn after everything mjr_render draws, so only where nothing is blended over it.
  bool batch = lod_px_ > 0;
  const Eigen::Vector3d p_WC = X_CW.inverse().translation();
  for (int g = 0; g < scene_.ngeom && batch; ++g) {
    const mjvGeom& geom = scene_.geoms[g];
    const bool plane_from_behind =
        geom.type == mjGEOM_PLANE && (p_WC.x() - geom.pos[0]) * geom.mat[2] + (p_WC.y() - geom.pos[1]) * geom.mat[5] +
                                             (p_WC.z() - geom.pos[2]) * geom.mat[8] < 0;
    batch = geom.rgba[3] >= 0.995f && !plane_from_behind;
  }
  lod_batch_.clear();
  const mjModel* m = world_.model();
  int kept = 0;
  for (int g = 0; g < scene_.ngeom; ++g) {
    const mjvGeom& geom = scene_.geoms[g];
    bool skip = false;
    if (geom.modelrbound > 0) {
      const Eigen::Vector3d p = X_CW * Eigen::Vector3d(geom.pos[0], geom.pos[1], geom.pos[2]);
      const double r = geom.modelrbound;
      // Screen extent of the bounding sphere (conservative), or the whole view when the
      // sphere reaches the camera.
      if (p.z() + r <= 0) {
        skip = true;
      } else if (p.z() - r > 0.05) {
        const double zn = p.z() - r;
        const double u0 = k.cx + k.fx * std::min((p.x() - r) / zn, (p.x() - r) / (p.z() + r));
        const double u1 = k.cx + k.fx * std::max((p.x() + r) / zn, (p.x() + r) / (p.z() + r));
        const double v0 = k.cy + k.fy * std::min((p.y() - r) / zn, (p.y() - r) / (p.z() + r));
        const double v1 = k.cy + k.fy * std::max((p.y() + r) / zn, (p.y() + r) / (p.z() + r));
        skip = u1 < 0 || u0 > k.width || v1 < 0 || v0 > k.height;
        // A person's part far enough that a coarser tessellation moves its outline by at most
        // lod_px: into the batch, judged at the nearest point of its bounding sphere.
        if (!skip && batch && geom.objtype == mjOBJ_GEOM && world_.personOfGeom(geom.objid) >= 0 &&
            lod_batch_.accepts(geom)) {
          const LodLevel level = lodLevel(k.fx * lodRadius(geom.type, geom.size) / zn, lod_px_,
                                          m->vis.quality.numslices, m->vis.quality.numstacks);
          if (level.slices > 0) {
            lod_batch_.add(geom, level);
            skip = true;
          }
        }
      }
    }
    if (!skip) scene_.geoms[kept++] = geom;
  }
  scene_.ngeom = kept;
  mjr_render(mjrRect{0, 0, width_, height_}, &scene_, &context_);
  lod_batch_.draw(std::min(mjMAXLIGHT, scene_.nlight));
}

void StereoRenderer::renderColour(cv::Mat& left, cv::Mat& right, cv::Mat* depth_left, cv::Mat* depth_right) {
  const mjrRect viewport{0, 0, width_, height_};
  const cv::Mat rgb(height_, width_, CV_8UC3, rgb_.data());
  const mjModel* m = world_.model();
  const float extent = static_cast<float>(m->stat.extent);
  const float znear = static_cast<float>(cameraNearPlane_m(m));
  const float zfar = m->vis.map.zfar * extent;
  for (int c = 0; c < 2; ++c) {
    cv::Mat& out = c == 0 ? left : right;
    cv::Mat* depth = c == 0 ? depth_left : depth_right;
    draw(c);
    mjr_readPixels(rgb_.data(), depth ? zbuffer_.data() : nullptr, viewport, &context_);
    // OpenGL rows run bottom-up and RGB: flip and swap in one pass, row by row.
    out.create(height_, width_, CV_8UC3);
    for (int r = 0; r < height_; ++r) {
      cv::Mat dst = out.row(r);
      cv::cvtColor(rgb.row(height_ - 1 - r), dst, cv::COLOR_RGB2BGR);
    }
    if (noise_sigma_ > 0) {
      const auto tick = static_cast<std::int64_t>(std::llround(world_.time() * rate_hz_));
      addCameraNoise(out, noise_sigma_, cameraNoiseKey(world_.config().seed, tick, c));
    }
    if (depth) {
      depth->create(height_, width_, CV_32F);
      const float near_far = znear * zfar, span = zfar - znear;
      for (int r = 0; r < height_; ++r) {
        const float* __restrict src = zbuffer_.data() + (height_ - 1 - r) * width_;
        float* __restrict dst = depth->ptr<float>(r);
        // Invert the perspective depth mapping of the z-buffer, then mark the far plane: two
        // plain loops, which the compiler vectorizes (one with the condition it does not).
        for (int x = 0; x < width_; ++x) dst[x] = near_far / (zfar - src[x] * span);
        for (int x = 0; x < width_; ++x) dst[x] = src[x] >= 1.0f ? kNoDepth : dst[x];
      }
    }
  }
  throwIfMujocoFailed("rendering the stereo pair");
}

namespace {
}  // namespace

std::uint64_t cameraNoiseKey(std::uint64_t seed, std::int64_t tick, int which) {
  std::uint64_t state = seed ^ 0x4E4F495345ull;  // "NOISE": apart from the seed's other uses
  std::uint64_t key = splitmix64(state);
  key ^= static_cast<std::uint64_t>(tick) * 2 + static_cast<std::uint64_t>(which);
  return splitmix64(key);
}

void addCameraNoise(cv::Mat& image, double sigma, std::uint64_t key) {
  CV_Assert(image.depth() == CV_8U);
  // Sum of four uniform bytes: 0 .. 1020, mean 510, standard deviation sqrt(4 (256^2 - 1) / 12).
  const double unit = std::sqrt(4 * (256.0 * 256.0 - 1) / 12);
  short table[1021];
  for (int s = 0; s <= 1020; ++s) table[s] = static_cast<short>(std::lround(sigma * (s - 510) / unit));
  std::uint64_t state = key;
  const int row_values = image.cols * image.channels();
  for (int r = 0; r < image.rows; ++r) {
    unsigned char* p = image.ptr<unsigned char>(r);
    for (int i = 0; i < row_values; i += 2) {
      const std::uint64_t u = splitmix64(state);
      const int a = static_cast<int>((u & 0xff) + ((u >> 8) & 0xff) + ((u >> 16) & 0xff) + ((u >> 24) & 0xff));
      const int b = static_cast<int>(((u >> 32) & 0xff) + ((u >> 40) & 0xff) + ((u >> 48) & 0xff) + (u >> 56));
      p[i] = cv::saturate_cast<unsigned char>(p[i] + table[a]);
      if (i + 1 < row_values) p[i + 1] = cv::saturate_cast<unsigned char>(p[i + 1] + table[b]);
    }
  }
}

}  // namespace followsim
