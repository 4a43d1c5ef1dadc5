#pragma once
// Synthetic stereo pairs for tracker unit tests: a textured far background and box-shaped
// "people" (textured shirt and pants colours) drawn at a metric range with the right disparity.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tracking/camera_model.h"
#include "tracking/types.h"

namespace followsim::testing {

inline StereoCalibration testCalibration() {
  StereoCalibration c;
  c.intrinsics = CameraIntrinsics::fromFovy(640, 480, 60.0);
  c.baseline_m = 0.12;
  return c;
}

struct SyntheticPerson {
  double x_m = 0, z_m = 3;  // camera frame
  cv::Scalar shirt{30, 30, 200}, pants{90, 30, 30};  // BGR
  double height_m = 1.75, width_m = 0.5;
  bool plain_shirt = false;  // smooth clothes: no texture on the shirt for stereo to match
};

// Box of a person standing on the floor 1 m below the camera.
inline cv::Rect2d personBox(const StereoCalibration& c, const SyntheticPerson& p) {
  const auto& K = c.intrinsics;
  const double top = K.cy + K.fy * (1.0 - p.height_m) / p.z_m;
  const double bottom = K.cy + K.fy * 1.0 / p.z_m;
  const double w = K.fx * p.width_m / p.z_m, u = K.cx + K.fx * p.x_m / p.z_m;
  return {u - 0.5 * w, top, w, bottom - top};
}

inline StereoFrame makeFrame(const StereoCalibration& c, const std::vector<SyntheticPerson>& people,
                             std::int64_t index, double rate_hz = 15.0) {
  StereoFrame f;
  f.index = index;
  f.stamp_s = static_cast<double>(index) / rate_hz;
  const int W = c.intrinsics.width, H = c.intrinsics.height;
  // Background texture at 10 m, fixed by a seed.
  std::mt19937 rng(7);
  cv::Mat tex(H, W + 64, CV_8UC3);
  cv::randu(tex, cv::Scalar(60, 60, 60), cv::Scalar(200, 200, 200));
  cv::GaussianBlur(tex, tex, cv::Size(3, 3), 0);
  const int d_bg = static_cast<int>(std::lround(c.disparityPx(10.0)));
  f.left = tex(cv::Rect(0, 0, W, H)).clone();
  f.right = tex(cv::Rect(d_bg, 0, W, H)).clone();
  // Farthest first, so nearer people occlude.
  std::vector<SyntheticPerson> order = people;
  std::sort(order.begin(), order.end(), [](auto& a, auto& b) { return a.z_m > b.z_m; });
  for (const auto& p : order) {
    const cv::Rect2d b = personBox(c, p);
    const double d = c.disparityPx(p.z_m);
    cv::Mat skin(cv::Size(static_cast<int>(b.width), static_cast<int>(b.height)), CV_8UC3);
    cv::Mat noise(skin.size(), CV_8UC3);
    cv::RNG r(11);
    r.fill(noise, cv::RNG::UNIFORM, cv::Scalar(0, 0, 0), cv::Scalar(60, 60, 60));
    const int split = static_cast<int>(0.52 * skin.rows);
    skin(cv::Rect(0, 0, skin.cols, split)).setTo(p.shirt);
    skin(cv::Rect(0, split, skin.cols, skin.rows - split)).setTo(p.pants);
    const int head = static_cast<int>(0.15 * skin.rows);
    skin(cv::Rect(0, 0, skin.cols, head)).setTo(cv::Scalar(60, 90, 160));
    if (p.plain_shirt) noise(cv::Rect(0, head, skin.cols, split - head)).setTo(cv::Scalar::all(0));
    cv::add(skin, noise, skin);
    for (int k = 0; k < 2; ++k) {
      cv::Mat& img = k == 0 ? f.left : f.right;
      const int x = static_cast<int>(std::lround(b.x - (k == 0 ? 0 : d)));
      const cv::Rect dst = cv::Rect(x, static_cast<int>(b.y), skin.cols, skin.rows) & cv::Rect(0, 0, W, H);
      if (dst.area() <= 0) continue;
      skin(cv::Rect(dst.x - x, dst.y - static_cast<int>(b.y), dst.width, dst.height)).copyTo(img(dst));
    }
  }
  return f;
}

// Scenes seen through the calibration's camera mount (height, pitch): people are upright boxes
// standing on the floor, a SyntheticPerson's x_m to the right of the left camera and z_m ahead of
// it horizontally (for a level camera, its depth), textured in metres so that a
// scene looks the same at any resolution. Each image is ray-cast pixel by pixel, so the rows of
// a person seen by a pitched camera hold the disparities of their own depths.
inline StereoCalibration testCalibration(int width, int height, const CameraMount& mount = {}) {
  StereoCalibration c;
  c.intrinsics = CameraIntrinsics::fromFovy(width, height, 60.0);
  c.baseline_m = 0.12;
  c.mount = mount;
  return c;
}

// Camera-frame point of the point height_m above the floor on the person's vertical centre line.
inline cv::Point3d mountedPoint(const StereoCalibration& c, const SyntheticPerson& p, double height_m) {
  const double cp = std::cos(c.mount.pitch_rad), sp = std::sin(c.mount.pitch_rad);
  const double below = c.mount.height_m - height_m;
  return {p.x_m, cp * below - sp * p.z_m, cp * p.z_m + sp * below};
}

// The person's box: head and feet rows, the width at the depth of the pelvis (53 % up).
inline cv::Rect2d mountedPersonBox(const StereoCalibration& c, const SyntheticPerson& p) {
  const auto& K = c.intrinsics;
  const cv::Point3d head = mountedPoint(c, p, p.height_m), feet = mountedPoint(c, p, 0);
  const cv::Point3d pelvis = mountedPoint(c, p, 0.53 * p.height_m);
  const double top = K.cy + K.fy * head.y / head.z, bottom = K.cy + K.fy * feet.y / feet.z;
  const double w = K.fx * p.width_m / pelvis.z, u = K.cx + K.fx * p.x_m / pelvis.z;
  return {u - 0.5 * w, top, w, bottom - top};
}

inline StereoFrame makeMountedFrame(const StereoCalibration& c, const std::vector<SyntheticPerson>& people,
                                    std::int64_t index, double rate_hz = 15.0) {
  StereoFrame f;
  f.index = index;
  f.stamp_s = static_cast<double>(index) / rate_hz;
  const auto& K = c.intrinsics;
  const int W = K.width, H = K.height;
  const double cp = std::cos(c.mount.pitch_rad), sp = std::sin(c.mount.pitch_rad);
  // Background: a texture of 4 cm texels on a wall 10 m away, along the optical axis; people's
  // texels are 2 cm (at 3 m, 1.4 px at 320x240 and 4.2 px at 1280x720).
  constexpr double kPersonTexel = 0.02, kWallTexel = 0.04, kWallM = 10.0;
  cv::Mat wall(1024, 2048, CV_8UC3);
  cv::RNG wall_rng(7);
  wall_rng.fill(wall, cv::RNG::UNIFORM, cv::Scalar(60, 60, 60), cv::Scalar(200, 200, 200));
  cv::GaussianBlur(wall, wall, cv::Size(3, 3), 0);
  cv::Mat noise(512, 512, CV_8UC3);
  cv::RNG person_rng(11);
  person_rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar(0, 0, 0), cv::Scalar(60, 60, 60));
  auto texel = [](const cv::Mat& t, double size_m, double x_m, double y_m) {
    const int ix = static_cast<int>(std::floor(x_m / size_m)), iy = static_cast<int>(std::floor(y_m / size_m));
    return t.at<cv::Vec3b>(((iy % t.rows) + t.rows) % t.rows, ((ix % t.cols) + t.cols) % t.cols);
  };
  std::vector<SyntheticPerson> order = people;
  std::sort(order.begin(), order.end(), [](auto& a, auto& b) { return a.z_m > b.z_m; });
  for (int k = 0; k < 2; ++k) {
    cv::Mat img(H, W, CV_8UC3);
    const double camera_x = k == 0 ? 0.0 : c.baseline_m;  // optical centre, left camera frame
    for (int v = 0; v < H; ++v) {
      const double b = (v - K.cy) / K.fy;  // ray (a, b, 1) in the camera frame
      cv::Vec3b* row = img.ptr<cv::Vec3b>(v);
      for (int u = 0; u < W; ++u) {
        const double a = (u - K.cx) / K.fx;
        row[u] = texel(wall, kWallTexel, a * kWallM + camera_x + 10.0, b * kWallM + 5.0);
      }
      if (cp - sp * b <= 0) continue;  // rays at or above the horizon meet no upright plane ahead
      for (const auto& p : order) {
        const double t = p.z_m / (cp - sp * b);  // depth where the ray meets the person's plane
        const double height = c.mount.height_m - t * (cp * b + sp);
        if (height < 0 || height > p.height_m) continue;
        const double from_top = (p.height_m - height) / p.height_m;
        const cv::Scalar base = from_top < 0.15 ? cv::Scalar(60, 90, 160) : from_top < 0.52 ? p.shirt : p.pants;
        for (int u = 0; u < W; ++u) {
          const double across = (u - K.cx) / K.fx * t + camera_x - (p.x_m - 0.5 * p.width_m);
          if (across < 0 || across > p.width_m) continue;
          const cv::Vec3b n = texel(noise, kPersonTexel, across, p.height_m - height);
          for (int ch = 0; ch < 3; ++ch) row[u][ch] = cv::saturate_cast<uchar>(base[ch] + n[ch]);
        }
      }
    }
    (k == 0 ? f.left : f.right) = img;
  }
  return f;
}

}  // namespace followsim::testing
