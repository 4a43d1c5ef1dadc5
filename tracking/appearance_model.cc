#include "tracking/appearance_model.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace followsim {

AppearanceModel::AppearanceModel(const AppearanceParams& params) : params_(params) {
  if (bins() > 255) throw std::invalid_argument("AppearanceModel: more than 255 colour bins");
}

int AppearanceModel::bins() const {
  return params_.hue_bins * params_.saturation_bins + params_.grey_bins;
}

double AppearanceModel::meanBrightness(const cv::Mat& bgr) {
  double sum = 0;
  int n = 0;
  for (int r = 4; r < bgr.rows; r += 8) {
    const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(r);
    for (int c = 4; c < bgr.cols; c += 8, ++n) sum += p[c][0] + p[c][1] + p[c][2];
  }
  return n > 0 ? sum / (3.0 * n) : 0;
}

void AppearanceModel::setFrame(const cv::Mat& bgr, const cv::Rect& roi, double gain) {
  roi_ = roi & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (roi_.area() <= 0) {
    bin_image_.release();
    return;
  }
  cv::cvtColor(bgr(roi_), hsv_, cv::COLOR_BGR2HSV);
  bin_image_.create(roi_.size(), CV_8U);
  const int hb = params_.hue_bins, sb = params_.saturation_bins, gb = params_.grey_bins;
  const int chroma = hb * sb;
  const int smin = params_.min_saturation, vmin = params_.min_value;
  // Hue shifted by half a bin so that red (hue 0 and 179) falls into one bin.
  const int half_bin = 90 / hb;
  uchar lut_h[256], lut_s[256], lut_v[256];
  for (int i = 0; i < 256; ++i) {
    lut_h[i] = static_cast<uchar>(std::min(hb - 1, ((i + half_bin) % 180) * hb / 180));
    lut_s[i] = static_cast<uchar>(std::clamp((i - smin) * sb / std::max(1, 256 - smin), 0, sb - 1));
    lut_v[i] = static_cast<uchar>(std::min(gb - 1, i * gb / 256));
  }
  uchar gained[256];
  for (int i = 0; i < 256; ++i) gained[i] = cv::saturate_cast<uchar>(i * gain);
  for (int r = 0; r < roi_.height; ++r) {
    const uchar* p = hsv_.ptr<uchar>(r);
    uchar* b = bin_image_.ptr<uchar>(r);
    for (int c = 0; c < roi_.width; ++c, p += 3) {
      const uchar v = gained[p[2]];
      const bool chromatic = p[1] >= smin && v >= vmin;
      b[c] = chromatic ? static_cast<uchar>(lut_h[p[0]] * sb + lut_s[p[1]])
                       : static_cast<uchar>(chroma + lut_v[v]);
    }
  }
}

cv::Rect AppearanceModel::partRect(const cv::Rect2d& box, double top, double bottom) const {
  const double w = box.width * params_.width_share;
  const cv::Rect2d part(box.x + 0.5 * (box.width - w), box.y + top * box.height, w,
                        (bottom - top) * box.height);
  return cv::Rect(part) & roi_;
}

cv::Mat AppearanceModel::histogram(const cv::Rect& part) const {
  cv::Mat h = cv::Mat::zeros(1, bins(), CV_32F);
  if (part.area() <= 0 || bin_image_.empty()) return h;
  // Integer counts in four interleaved tables: a run of one colour then does not wait on its own
  // last increment (the tracker's most frequent loop); the sums are exact, as float counts were.
  thread_local std::vector<std::uint32_t> counts;
  const int n = bins();
  counts.assign(4 * static_cast<std::size_t>(n), 0);
  std::uint32_t* c0 = counts.data();
  std::uint32_t *c1 = c0 + n, *c2 = c1 + n, *c3 = c2 + n;
  for (int r = part.y; r < part.br().y; ++r) {
    const uchar* b = bin_image_.ptr<uchar>(r - roi_.y) + (part.x - roi_.x);
    int c = 0;
    for (; c + 4 <= part.width; c += 4) {
      ++c0[b[c]];
      ++c1[b[c + 1]];
      ++c2[b[c + 2]];
      ++c3[b[c + 3]];
    }
    for (; c < part.width; ++c) ++c0[b[c]];
  }
  float* hp = h.ptr<float>();
  for (int k = 0; k < n; ++k) hp[k] = static_cast<float>(c0[k] + c1[k] + c2[k] + c3[k]);
  h /= static_cast<double>(part.area());
  return h;
}

PartHistograms AppearanceModel::describe(const cv::Rect2d& box) const {
  PartHistograms o;
  const cv::Rect up = partRect(box, params_.upper_top, params_.upper_bottom);
  const cv::Rect lo = partRect(box, params_.lower_top, params_.lower_bottom);
  o.upper = histogram(up);
  o.lower = histogram(lo);
  o.upper_seen = up.area() > 0;
  o.lower_seen = lo.area() > 0;
  return o;
}

void AppearanceModel::init(const PartHistograms& observation) {
  if (!observation.valid()) return;
  model_.upper = observation.upper.clone();
  model_.lower = observation.lower.clone();
  model_.upper_seen = model_.lower_seen = true;
}

double AppearanceModel::ncc(const cv::Mat& a, const cv::Mat& b) {
  // No pixels is no match (compareHist scores a constant histogram, one of zeros too, as 1).
  if (a.empty() || b.empty() || cv::sum(a)[0] <= 0 || cv::sum(b)[0] <= 0) return -1;
  return cv::compareHist(a, b, cv::HISTCMP_CORREL);
}

double AppearanceModel::similarity(const PartHistograms& observation) const {
  if (!model_.valid()) return -1;
  if (!observation.lower_seen)
    return observation.upper_seen ? ncc(model_.upper, observation.upper) : -1;
  if (!observation.upper_seen) return ncc(model_.lower, observation.lower);
  const double w = params_.upper_weight;
  return w * ncc(model_.upper, observation.upper) + (1 - w) * ncc(model_.lower, observation.lower);
}

bool AppearanceModel::update(const PartHistograms& observation, double depth_ratio) {
  if (!model_.valid() || !observation.valid() || depth_ratio < params_.gamma) return false;
  const double a = params_.learning_rate;
  cv::addWeighted(model_.upper, 1 - a, observation.upper, a, 0, model_.upper);
  cv::addWeighted(model_.lower, 1 - a, observation.lower, a, 0, model_.lower);
  return true;
}

std::vector<SearchHit> AppearanceModel::search(const cv::Rect2d& box, int max_shift_px,
                                               int max_hits) const {
  std::vector<SearchHit> hits;
  if (!model_.valid() || bin_image_.empty() || max_hits <= 0) return hits;
  const cv::Rect up = partRect(box, params_.upper_top, params_.upper_bottom);
  const cv::Rect lo = partRect(box, params_.lower_top, params_.lower_bottom);
  const int core = std::max(2, static_cast<int>(box.width * params_.width_share));
  const int left = std::max(roi_.x, static_cast<int>(box.x) - max_shift_px);
  const int right = std::min(roi_.br().x, static_cast<int>(box.br().x) + max_shift_px);
  if (right - left < core) return hits;

  // Likelihood of each colour bin being the target's rather than the region's: the model
  // against the region's own histogram (Swain and Ballard's ratio histogram).
  const cv::Rect band_up(left, up.y, right - left, up.height), band_lo(left, lo.y, right - left, lo.height);
  const cv::Mat region_up = histogram(band_up & roi_), region_lo = histogram(band_lo & roi_);
  const int n = bins();
  std::vector<float>& w_up = w_up_;
  std::vector<float>& w_lo = w_lo_;
  w_up.assign(n, 0.f);
  w_lo.assign(n, 0.f);
  for (int b = 0; b < n; ++b) {
    const float mu = model_.upper.at<float>(b), ml = model_.lower.at<float>(b);
    w_up[b] = mu / (mu + region_up.at<float>(b) + 1e-3f);
    w_lo[b] = ml / (ml + region_lo.at<float>(b) + 1e-3f);
  }
  const int width = right - left;
  column_.assign(width, 0.f);
  auto accumulate = [&](const cv::Rect& part, const std::vector<float>& w) {
    const cv::Rect rows = cv::Rect(left, part.y, width, part.height) & roi_;
    for (int r = rows.y; r < rows.br().y; ++r) {
      const uchar* b = bin_image_.ptr<uchar>(r - roi_.y) + (left - roi_.x);
      for (int c = 0; c < width; ++c) column_[c] += w[b[c]];
    }
    return std::max(1, rows.height);
  };
  const int rows = accumulate(up, w_up) + accumulate(lo, w_lo);
  // Window sums of the core width, by a running sum.
  const int positions = width - core + 1;
  window_.assign(positions, 0.f);
  float s = 0;
  for (int c = 0; c < core; ++c) s += column_[c];
  for (int p = 0; p < positions; ++p) {
    window_[p] = s / static_cast<float>(core * rows);
    if (p + core < width) s += column_[p + core] - column_[p];
  }
  // Best placements, at least half a core width apart.
  std::vector<char> taken(positions, 0);
  for (int k = 0; k < max_hits; ++k) {
    int best = -1;
    for (int p = 0; p < positions; ++p)
      if (!taken[p] && (best < 0 || window_[p] > window_[best])) best = p;
    if (best < 0 || window_[best] <= 0) break;
    // Mean shift on the column profile with the whole box width: the window maximum sits
    // anywhere on the plateau of a person wider than the core, the centre of mass does not.
    double centre = left + best + 0.5 * core;
    for (int it = 0; it < 4; ++it) {
      const int a = std::max(0, static_cast<int>(centre - 0.5 * box.width) - left);
      const int e = std::min(width, static_cast<int>(centre + 0.5 * box.width) - left);
      double mass = 0, moment = 0;
      for (int c = a; c < e; ++c) mass += column_[c], moment += column_[c] * (left + c + 0.5);
      if (mass <= 0) break;
      const double next = moment / mass;
      if (std::abs(next - centre) < 0.5) break;
      centre = next;
    }
    hits.push_back({cv::Rect2d(centre - 0.5 * box.width, box.y, box.width, box.height), window_[best]});
    for (int p = std::max(0, best - core / 2); p < std::min(positions, best + core / 2 + 1); ++p) taken[p] = 1;
  }
  return hits;
}


double AppearanceModel::likelihood(const cv::Rect2d& box) const {
  if (w_up_.empty() || bin_image_.empty()) return 0;
  double sum = 0;
  int count = 0;
  auto add = [&](const cv::Rect& part, const std::vector<float>& w) {
    for (int r = part.y; r < part.br().y; ++r) {
      const uchar* b = bin_image_.ptr<uchar>(r - roi_.y) + (part.x - roi_.x);
      for (int c = 0; c < part.width; ++c) sum += w[b[c]];
    }
    count += std::max(0, part.area());
  };
  add(partRect(box, params_.upper_top, params_.upper_bottom), w_up_);
  add(partRect(box, params_.lower_top, params_.lower_bottom), w_lo_);
  return count > 0 ? sum / count : 0;
}

bool AppearanceModel::silhouetteExtent(double centre_px, double top_px, double bottom_px,
                                       double core_half_px, double max_half_px, double* left_px,
                                       double* right_px, const cv::Mat& also_person,
                                       int max_gap_px) const {
  if (bin_image_.empty()) return false;
  const int r0 = std::max(roi_.y, static_cast<int>(top_px));
  const int r1 = std::min(roi_.br().y, static_cast<int>(bottom_px));
  const int rows = r1 - r0;
  if (rows < 4) return false;
  auto columns = [&](double from, double to) {
    return cv::Rect(static_cast<int>(from), r0, std::max(0, static_cast<int>(to) - static_cast<int>(from)), rows) & roi_;
  };
  const cv::Rect core = columns(centre_px - core_half_px, centre_px + core_half_px + 1);
  const double surround = std::max(4.0, 0.6 * max_half_px);
  const cv::Rect left_bg = columns(centre_px - max_half_px - surround, centre_px - max_half_px);
  const cv::Rect right_bg = columns(centre_px + max_half_px + 1, centre_px + max_half_px + 1 + surround);
  if (core.area() <= 0 || left_bg.area() + right_bg.area() <= 0) return false;
  const cv::Mat person = histogram(core);
  cv::Mat background = cv::Mat::zeros(1, bins(), CV_32F);
  for (const cv::Rect& bg : {left_bg, right_bg})
    if (bg.area() > 0) background += histogram(bg) * (static_cast<double>(bg.area()) / (left_bg.area() + right_bg.area()));
  // A bin is the person's when the core holds clearly more of it than the background does.
  std::vector<uchar> is_person(bins(), 0);
  for (int b = 0; b < bins(); ++b) {
    const float f = person.at<float>(b), g = background.at<float>(b);
    is_person[b] = f > 0.005f && f > 1.5f * g;
    if (!also_person.empty() && also_person.at<float>(b) >= 0.1f && g <= 0.005f) is_person[b] = 1;
  }
  const int c_lo = std::max(roi_.x, static_cast<int>(centre_px - max_half_px));
  const int c_hi = std::min(roi_.br().x - 1, static_cast<int>(centre_px + max_half_px));
  const int c0 = std::clamp(static_cast<int>(centre_px), c_lo, c_hi);
  if (c_hi < c_lo) return false;
  const int min_count = std::max(3, static_cast<int>(params_.silhouette_min_share * rows));
  auto is_person_column = [&](int c) {
    int n = 0;
    for (int r = r0; r < r1; ++r) n += is_person[bin_image_.at<uchar>(r - roi_.y, c - roi_.x)];
    return n >= min_count;
  };
  // Outwards from the centre until more than max_gap_px columns in a row hold no person colours.
  auto edge = [&](int step) {
    int last = c0, misses = 0;
    for (int c = c0; c >= c_lo && c <= c_hi; c += step) {
      if (is_person_column(c)) last = c, misses = 0;
      else if (++misses > max_gap_px) break;
    }
    return last;
  };
  *left_px = edge(-1);
  *right_px = edge(+1) + 1;
  return true;
}

double AppearanceModel::shirtTop(const cv::Rect2d& box, double from_px, double to_px) const {
  if (!model_.valid() || bin_image_.empty()) return -1;
  const cv::Rect cols = partRect(cv::Rect2d(box.x, roi_.y, box.width, roi_.height), 0, 1);
  const int r0 = std::max(roi_.y, static_cast<int>(from_px));
  const int r1 = std::min(roi_.br().y, static_cast<int>(to_px));
  if (cols.width <= 0 || r1 - r0 < 3) return -1;
  // The shirt's colours against those of the scanned rows themselves: a colour the model holds
  // only a trace of (background at the model's edges, the ceiling above a head) must not count.
  const cv::Mat scanned = histogram(cv::Rect(cols.x, r0, cols.width, r1 - r0));
  std::vector<float> w(bins());
  for (int b = 0; b < bins(); ++b) {
    const float m = model_.upper.at<float>(b);
    w[b] = m / (m + scanned.at<float>(b) + 1e-3f);
  }
  rows_.assign(r1 - r0, 0.f);
  float densest = 0;
  for (int r = r0; r < r1; ++r) {
    const uchar* b = bin_image_.ptr<uchar>(r - roi_.y) + (cols.x - roi_.x);
    float s = 0;
    for (int c = 0; c < cols.width; ++c) s += w[b[c]];
    rows_[r - r0] = s / static_cast<float>(cols.width);
    densest = std::max(densest, rows_[r - r0]);
  }
  if (densest <= 0.05f) return -1;
  for (int r = r0; r < r1; ++r)
    if (rows_[r - r0] >= 0.5f * densest) return r;
  return -1;
}

}  // namespace followsim
