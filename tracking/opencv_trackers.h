#pragma once
// OpenCV's single-object trackers as baselines behind the Tracker interface: KCF, CSRT, MIL and
// Boosting (the online AdaBoost tracker, the thesis's OAB baseline). Each runs on the left image
// only; the box it reports is given range by the same StereoRange module as our tracker. They are
// reported as they are: no re-detection, no coasting, no recovery beyond what OpenCV itself does.

#include <memory>
#include <string>
#include <string_view>

#include "tracking/stereo_range.h"
#include "tracking/tracker.h"

namespace followsim {

enum class OpenCvTrackerKind {
  kKcf,       // cv::TrackerKCF (opencv_contrib tracking): kernelized correlation filter
  kCsrt,      // cv::TrackerCSRT (opencv_contrib tracking): channel and spatial reliability DCF
  kMil,       // cv::TrackerMIL (opencv video): multiple-instance learning
  kBoosting,  // cv::legacy::TrackerBoosting (opencv_contrib tracking, legacy API): online AdaBoost
};

// The registry name of a kind: "kcf", "csrt", "mil", "boosting".
std::string_view trackerName(OpenCvTrackerKind kind);

class OpenCvTracker : public Tracker {
 public:
  // Confidence while OpenCV reports the target found and the stereo module gives no valid range:
  // none of these four trackers exposes a score in OpenCV 4.6, so "found" alone is worth this.
  static constexpr double kFoundConfidence = 0.5;

  // Uses context.calibration for range; ignores seed, oracle settings and truth (OpenCV's
  // trackers are deterministic for the same frames).
  OpenCvTracker(OpenCvTrackerKind kind, const TrackerContext& context);
  ~OpenCvTracker() override;

  std::string name() const override { return std::string(trackerName(kind_)); }
  OpenCvTrackerKind kind() const { return kind_; }

 protected:
  // Builds a fresh OpenCV tracker on the left image, initial_box clipped to the image. Throws
  // std::invalid_argument when the clipped box is under 2 px either way or OpenCV refuses it.
  void doInit(const StereoFrame& frame, const cv::Rect2d& initial_box,
              const Odometry& odom) override;
  // OpenCV found the target: seen, kTracking, OpenCV's box (even when it has drifted off the
  // person), confidence 0.5 + 0.5 * range confidence when the range is valid, else 0.5.
  // OpenCV did not find it (update() false, or OpenCV threw): not seen, kLost, confidence 0,
  // with the last box OpenCV reported kept in `box` and no position.
  TargetEstimate doUpdate(const StereoFrame& frame, const Odometry& odom) override;

 private:
  struct Impl;  // the OpenCV tracker object; the two APIs (cv:: and cv::legacy::) differ

  OpenCvTrackerKind kind_;
  StereoRange range_;
  std::unique_ptr<Impl> impl_;
  cv::Rect2d last_box_;
};

}  // namespace followsim
