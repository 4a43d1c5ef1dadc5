#pragma once
// Synthetic stereo pairs for tracker unit tests: a textured far background and box-shaped
// "people" (textured shirt and pants colours) drawn at a metric range with the right disparity.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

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
    skin(cv::Rect(0, 0, skin.cols, static_cast<int>(0.15 * skin.rows))).setTo(cv::Scalar(60, 90, 160));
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

}  // namespace followsim::testing
