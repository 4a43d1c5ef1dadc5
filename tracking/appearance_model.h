#pragma once
// The target's colour appearance: hue-saturation histograms of the upper (shirt) and lower
// (pants) body kept apart, compared by normalized cross-correlation (the thesis's SiamMDH
// model), updated with a learning rate only when the depth ratio R of the observation is at least
// gamma (the thesis's SOAB rule: an occluder in front lowers R, and must not be learned).

#include <vector>

#include <opencv2/core.hpp>

namespace followsim {

struct AppearanceParams {
  // Body parts as fractions of the person's box (rows from the top, central share of width).
  double upper_top = 0.20, upper_bottom = 0.50;
  double lower_top = 0.55, lower_bottom = 0.90;
  double width_share = 0.60;
  // Chromatic pixels (saturation >= min_saturation and value >= min_value) fall into
  // hue_bins x saturation_bins; the others into grey_bins by value (dark to white).
  int hue_bins = 16, saturation_bins = 4, grey_bins = 4;
  int min_saturation = 50, min_value = 40;  // 0..255
  double upper_weight = 0.5;   // similarity = w * NCC(upper) + (1 - w) * NCC(lower)
  double learning_rate = 0.1;  // model <- (1 - rate) model + rate observation
  double gamma = 0.6;          // SOAB: update only when the depth ratio R >= gamma
  double silhouette_min_share = 0.12;  // silhouetteExtent(): rows of a column in person colours
};

// Histograms of one person's box: 1 x bins, CV_32F, summing to 1 (each part seen when it had
// pixels; valid when both were: close up, one part may be out of the image).
struct PartHistograms {
  cv::Mat upper, lower;
  bool upper_seen = false, lower_seen = false;
  bool valid() const { return upper_seen && lower_seen; }
};

// A placement of the box found by local search, with the mean back-projected target likelihood
// of its body parts (0..1).
struct SearchHit {
  cv::Rect2d box;
  double score = 0;
};

class AppearanceModel {
 public:
  explicit AppearanceModel(const AppearanceParams& params = {});

  // Prepares the frame: colour bins of the pixels inside roi (clipped to the image). describe()
  // and search() only see this region. Brightness (HSV value) is multiplied by gain first, so
  // that a caller that measures a global change of illumination can undo it. Reuses internal
  // buffers.
  void setFrame(const cv::Mat& bgr, const cv::Rect& roi, double gain = 1.0);
  // Histograms of the body parts of `box` (left image px; may extend past the image).
  PartHistograms describe(const cv::Rect2d& box) const;

  // Starts the model from one observation.
  void init(const PartHistograms& observation);
  bool initialized() const { return model_.valid(); }
  const PartHistograms& model() const { return model_; }
  // Weighted NCC of the observation's parts with the model's, in [-1, 1]: of the part seen
  // alone when the other was not (a person cut off by the image's edge close up); -1 when
  // neither was, or before init().
  double similarity(const PartHistograms& observation) const;
  // The SOAB rule: blends the observation into the model when depth_ratio >= gamma and the
  // observation is valid (nothing is learnt from half a person). Returns whether the model
  // changed.
  bool update(const PartHistograms& observation, double depth_ratio);

  // Slides `box` horizontally by up to max_shift_px and returns up to max_hits placements,
  // best first, whose body parts look most like the model (back-projection of the model's
  // histograms against the region's own colours). Needs init() and setFrame().
  std::vector<SearchHit> search(const cv::Rect2d& box, int max_shift_px, int max_hits) const;

  // Mean target likelihood (0..1) of the body parts of `box`, with the weights of the last
  // search(); 0 before any search.
  double likelihood(const cv::Rect2d& box) const;
  // Left and right edges (columns) of the person standing at column centre_px between rows
  // top_px and bottom_px, from a colour model of this frame alone: the colours of a central
  // strip (half-width core_half_px, surely the person) against those of the strips just beyond
  // max_half_px either side (surely background). A column belongs to the person when at least
  // silhouette_min_share of its rows have person colours; arms, hair and a stride count as well
  // as the clothes, a thin band of the clothes' colours across the background (a skirting
  // board, a dark monitor's edge) does not. False when the region has no pixels there.
  // also_person (a histogram, may be empty): colours that belong to the person wherever the
  // background strips hold next to none of them (skin and hair, which the core misses when the
  // head is out of view).
  // max_gap_px: more columns than this in a row without person colours end the silhouette (the
  // gap between a swinging arm and the body is not an edge).
  bool silhouetteExtent(double centre_px, double top_px, double bottom_px, double core_half_px,
                        double max_half_px, double* left_px, double* right_px,
                        const cv::Mat& also_person = cv::Mat(), int max_gap_px = 3) const;
  // Colour histogram (1 x bins, CV_32F, summing to 1) of the pixels of r inside the region.
  cv::Mat colours(const cv::Rect2d& r) const { return histogram(cv::Rect(r) & roi_); }
  // Top row of the shirt inside the columns of `box`, searched between rows from_px and to_px:
  // the first row whose share of shirt colours reaches half the densest row's. -1 when none.
  double shirtTop(const cv::Rect2d& box, double from_px, double to_px) const;

  // Mean grey level of a sparse grid over the whole image, for gain control.
  static double meanBrightness(const cv::Mat& bgr);

  // NCC of two histograms (cv::compareHist HISTCMP_CORREL); -1 when either holds no pixels.
  static double ncc(const cv::Mat& a, const cv::Mat& b);

 private:
  int bins() const;
  cv::Rect partRect(const cv::Rect2d& box, double top, double bottom) const;
  cv::Mat histogram(const cv::Rect& part) const;

  AppearanceParams params_;
  PartHistograms model_;
  cv::Mat bin_image_;  // CV_8U colour bin per pixel of roi_
  cv::Rect roi_;
  cv::Mat hsv_;
  mutable std::vector<float> column_, window_, w_up_, w_lo_, rows_;
};

}  // namespace followsim
