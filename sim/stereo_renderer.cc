#include "sim/stereo_renderer.h"

#include <GL/gl.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/mujoco_util.h"
#include "sim/world.h"

namespace followsim {

namespace {
constexpr int kMaxSceneGeoms = 4000;
constexpr int kRobotGeomGroup = 1;  // models/robot.xml: the robot's own body is hidden from its cameras
constexpr int kMaskSlices = 10, kMaskStacks = 5;
}  // namespace

StereoRenderer::StereoRenderer(World& world, const CameraConfig& camera)
    : world_(world), width_(camera.width), height_(camera.height), noise_sigma_(camera.noise_sigma),
      rate_hz_(camera.rate_hz) {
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
  // The mask pass draws from coarser built-in meshes: llvmpipe's cost grows with triangles,
  // and 10 slices keep a limb's outline within 5 % of its radius (under a pixel beyond 1.3 m).
  const int slices = m->vis.quality.numslices, stacks = m->vis.quality.numstacks;
  m->vis.quality.numslices = std::min(slices, kMaskSlices);
  m->vis.quality.numstacks = std::min(stacks, kMaskStacks);
  mjr_defaultContext(&mask_context_);
  mjr_makeContext(m, &mask_context_, mjFONTSCALE_100);
  m->vis.quality.numslices = slices;
  m->vis.quality.numstacks = stacks;
  throwIfMujocoFailed("making MuJoCo's rendering context for the mask pass");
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
  mjr_freeContext(&mask_context_);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

namespace {

// Where in the image a person can be, and how far: the mask pass needs nothing else.
struct ScreenRegion {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;  // pixels
  double z_max = 0;                                  // metres along the optical axis
  bool overlaps(double a0, double b0, double a1, double b1, double z_min) const {
    return z_min <= z_max && a1 >= u0 && a0 <= u1 && b1 >= v0 && b0 <= v1;
  }
};

constexpr double kLimbMargin_m = 0.25;  // skeleton points lie inside limbs this thick, or less

// One region per person in view.
std::vector<ScreenRegion> peopleRegions(const World& world, int which) {
  std::vector<ScreenRegion> regions;
  const Eigen::Isometry3d X_CW = world.cameraPose_W(which).inverse();
  const CameraIntrinsics& k = world.calibration().intrinsics;
  for (int i = 0; i < world.personCount(); ++i) {
    ScreenRegion r;
    for (const auto& p_W : world.personSkeleton_W(i)) {
      const Eigen::Vector3d p = X_CW * p_W;
      r.z_max = std::max(r.z_max, p.z() + kLimbMargin_m);
      if (p.z() <= kLimbMargin_m) {
        // A person at the camera may cover the whole image.
        r.u0 = r.v0 = -1e9;
        r.u1 = r.v1 = 1e9;
        continue;
      }
      const double m = k.fx * kLimbMargin_m / (p.z() - kLimbMargin_m);
      const Eigen::Vector2d uv = k.project(p);
      r.u0 = std::min(r.u0, uv.x() - m);
      r.u1 = std::max(r.u1, uv.x() + m);
      r.v0 = std::min(r.v0, uv.y() - m);
      r.v1 = std::max(r.v1, uv.y() + m);
    }
    if (r.u1 >= 0 && r.u0 <= k.width && r.v1 >= 0 && r.v0 <= k.height) regions.push_back(r);
  }
  return regions;
}

}  // namespace

void StereoRenderer::draw(int which, bool segmentation) {
  camera_.fixedcamid = world_.cameraId(which);
  scene_.flags[mjRND_SEGMENT] = segmentation;
  scene_.flags[mjRND_IDCOLOR] = segmentation;
  mjv_updateScene(world_.model(), const_cast<mjData*>(world_.data()), &option_, nullptr, &camera_,
                  mjCAT_ALL, &scene_);
  // Leave out what cannot show (MuJoCo does not cull, and on llvmpipe every geom drawn costs
  // tens of microseconds): geoms wholly outside the view; and in the mask pass everything that
  // cannot hide a person: the floor and ceiling, and whatever lies outside every person's part
  // of the view or behind it.
  const Eigen::Isometry3d X_CW = world_.cameraPose_W(which).inverse();
  const CameraIntrinsics& k = world_.calibration().intrinsics;
  std::vector<ScreenRegion> regions;
  if (segmentation) regions = peopleRegions(world_, which);
  int kept = 0;
  for (int g = 0; g < scene_.ngeom; ++g) {
    const mjvGeom& geom = scene_.geoms[g];
    const GeomOwner owner = geom.objtype == mjOBJ_GEOM ? world_.ownerOfGeom(geom.objid) : GeomOwner::kOther;
    bool skip = segmentation && (owner == GeomOwner::kFloor || owner == GeomOwner::kCeiling);
    if (!skip && geom.modelrbound > 0) {
      const Eigen::Vector3d p = X_CW * Eigen::Vector3d(geom.pos[0], geom.pos[1], geom.pos[2]);
      const double r = geom.modelrbound;
      // Screen extent of the bounding sphere (conservative), or the whole view when the
      // sphere reaches the camera.
      double u0 = 0, u1 = k.width, v0 = 0, v1 = k.height;
      if (p.z() + r <= 0) {
        skip = true;
      } else if (p.z() - r > 0.05) {
        const double zn = p.z() - r;
        u0 = k.cx + k.fx * std::min((p.x() - r) / zn, (p.x() - r) / (p.z() + r));
        u1 = k.cx + k.fx * std::max((p.x() + r) / zn, (p.x() + r) / (p.z() + r));
        v0 = k.cy + k.fy * std::min((p.y() - r) / zn, (p.y() - r) / (p.z() + r));
        v1 = k.cy + k.fy * std::max((p.y() + r) / zn, (p.y() + r) / (p.z() + r));
      }
      if (!skip) {
        const bool in_view = u1 >= 0 && u0 <= k.width && v1 >= 0 && v0 <= k.height;
        // An occluder matters only in front of some person, over its part of the image.
        const bool near_people =
            owner == GeomOwner::kPerson ||
            std::any_of(regions.begin(), regions.end(),
                        [&](const ScreenRegion& s) { return s.overlaps(u0, v0, u1, v1, p.z() - r); });
        skip = !in_view || (segmentation && !near_people);
      }
    }
    if (!skip) scene_.geoms[kept++] = geom;
  }
  scene_.ngeom = kept;
  mjrRect viewport{0, 0, width_, height_};
  if (segmentation) {
    // Outside every person's region the mask is background: render only their bounding
    // rectangle. The frustum is narrowed to it (the same pixels but for float rounding at the
    // odd edge pixel, fewer of them), and MuJoCo sets the horizontal extent from the viewport's
    // aspect, which matches the rectangle's.
    cv::Rect2d area;
    for (const auto& r : regions) area |= cv::Rect2d(r.u0 - 2, r.v0 - 2, r.u1 - r.u0 + 4, r.v1 - r.v0 + 4);
    const cv::Rect image(0, 0, width_, height_);
    mask_rect_ = regions.empty() ? cv::Rect() : cv::Rect(area) & image;
    if (mask_rect_.area() <= 0) return;
    for (mjvGLCamera& cam : scene_.camera) {
      const float s = (cam.frustum_top - cam.frustum_bottom) / static_cast<float>(height_);
      const float top = cam.frustum_top;
      cam.frustum_top = top - s * static_cast<float>(mask_rect_.y);
      cam.frustum_bottom = top - s * static_cast<float>(mask_rect_.br().y);
      cam.frustum_center += s * (0.5f * static_cast<float>(mask_rect_.x + mask_rect_.br().x) -
                                 0.5f * static_cast<float>(width_));
    }
    viewport = mjrRect{0, 0, mask_rect_.width, mask_rect_.height};
  }
  mjrContext& context = segmentation ? mask_context_ : context_;
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  mjr_render(viewport, &scene_, &context);
}

void StereoRenderer::renderColour(cv::Mat& left, cv::Mat& right, cv::Mat* depth_left) {
  const mjrRect viewport{0, 0, width_, height_};
  const cv::Mat rgb(height_, width_, CV_8UC3, rgb_.data());
  for (int c = 0; c < 2; ++c) {
    cv::Mat& out = c == 0 ? left : right;
    const bool with_depth = c == 0 && depth_left;
    draw(c, false);
    mjr_readPixels(rgb_.data(), with_depth ? zbuffer_.data() : nullptr, viewport, &context_);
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
  for (int c = 0; c < (mask_right ? 2 : 1); ++c) {
    cv::Mat& out = c == 0 ? mask_left : *mask_right;
    out.create(height_, width_, CV_16U);
    out.setTo(kBackgroundId);
    draw(c, true);
    const cv::Rect& a = mask_rect_;
    if (a.area() <= 0) continue;  // nobody in view
    mjr_readPixels(rgb_.data(), nullptr, mjrRect{0, 0, a.width, a.height}, &mask_context_);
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
    const int n = static_cast<int>(segment_to_mask_.size());
    for (int r = 0; r < a.height; ++r) {
      const unsigned char* src = rgb_.data() + 3 * (a.height - 1 - r) * a.width;
      auto* dst = out.ptr<unsigned short>(a.y + r) + a.x;
      for (int x = 0; x < a.width; ++x) {
        const int id = src[3 * x] | (src[3 * x + 1] << 8) | (src[3 * x + 2] << 16);
        dst[x] = id < n ? segment_to_mask_[id] : kBackgroundId;
      }
    }
  }
  throwIfMujocoFailed("rendering the instance masks");
}

namespace {
// splitmix64 (Steele, Lea and Flood 2014): a full-period 64-bit generator of plain integer steps.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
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
