#include "tracking/opencv_trackers.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
// tracking_legacy.hpp only compiles after tracking.hpp.
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
#include <stdexcept>

namespace followsim {

std::string_view trackerName(OpenCvTrackerKind kind) {
  switch (kind) {
    case OpenCvTrackerKind::kKcf: return "kcf";
    case OpenCvTrackerKind::kCsrt: return "csrt";
    case OpenCvTrackerKind::kMil: return "mil";
    case OpenCvTrackerKind::kBoosting: return "boosting";
  }
  return "unknown";
}

// KCF, CSRT and MIL share cv::Tracker (integer boxes, init returns nothing); Boosting only exists
// behind cv::legacy::Tracker (double boxes, init returns false when it refuses).
struct OpenCvTracker::Impl {
  cv::Ptr<cv::Tracker> modern;
  cv::Ptr<cv::legacy::Tracker> legacy;
  bool wants_gray = false;
  cv::Mat gray;  // reused every frame

  // OpenCV 4.6's MIL does not convert colour itself: on a BGR image its Haar features read the
  // three-channel integral image as if it were one channel and it drifts within a few frames.
  // Boosting converts BGR itself (and throws on a one-channel image); KCF and CSRT use colour.
  const cv::Mat& input(const cv::Mat& bgr) {
    if (!wants_gray) return bgr;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    return gray;
  }
};

OpenCvTracker::OpenCvTracker(OpenCvTrackerKind kind, const TrackerContext& context)
    : kind_(kind), range_(context.calibration), impl_(std::make_unique<Impl>()) {}

OpenCvTracker::~OpenCvTracker() = default;

void OpenCvTracker::doInit(const StereoFrame& frame, const cv::Rect2d& initial_box,
                           const Odometry& /*odom*/) {
  const cv::Rect2d image(0, 0, frame.left.cols, frame.left.rows);
  const cv::Rect2d clipped = initial_box & image;
  if (clipped.width < 2 || clipped.height < 2)
    throw std::invalid_argument(name() + ": the initial box is under 2 px wide or high inside the image");

  // A new OpenCV object every init: OpenCV's trackers do not promise that a second init resets
  // everything the first one learnt.
  *impl_ = Impl{};
  try {
    switch (kind_) {
      case OpenCvTrackerKind::kKcf: impl_->modern = cv::TrackerKCF::create(); break;
      case OpenCvTrackerKind::kCsrt: impl_->modern = cv::TrackerCSRT::create(); break;
      case OpenCvTrackerKind::kMil:
        impl_->modern = cv::TrackerMIL::create();
        impl_->wants_gray = true;
        break;
      case OpenCvTrackerKind::kBoosting: impl_->legacy = cv::legacy::TrackerBoosting::create(); break;
    }
    if (impl_->modern) {
      // Rounded inwards so the integer box stays inside the image.
      const cv::Rect box(cv::Point(cvCeil(clipped.x), cvCeil(clipped.y)),
                         cv::Point(cvFloor(clipped.br().x), cvFloor(clipped.br().y)));
      impl_->modern->init(impl_->input(frame.left), box);
      last_box_ = box;
    } else {
      if (!impl_->legacy->init(frame.left, clipped))
        throw std::invalid_argument(name() + ": OpenCV refused the initial box");
      last_box_ = clipped;
    }
  } catch (const cv::Exception& e) {
    *impl_ = Impl{};
    throw std::invalid_argument(name() + ": OpenCV could not start on the initial box: " + e.what());
  }
}

TargetEstimate OpenCvTracker::doUpdate(const StereoFrame& frame, const Odometry& /*odom*/) {
  bool found = false;
  cv::Rect2d box = last_box_;
  // An exception inside OpenCV (a box that has wandered off the image, a degenerate patch) is the
  // baseline failing on this frame, not a reason to stop the run: it counts as not found.
  try {
    if (impl_->modern) {
      cv::Rect int_box = last_box_;
      found = impl_->modern->update(impl_->input(frame.left), int_box);
      if (found) box = int_box;
    } else if (impl_->legacy) {
      found = impl_->legacy->update(frame.left, box);
    }
  } catch (const cv::Exception&) {
    found = false;
  }

  TargetEstimate e;
  if (!found) {
    e.state = TrackState::kLost;
    e.box = last_box_;
    return e;
  }
  last_box_ = box;
  e.seen = true;
  e.state = TrackState::kTracking;
  e.box = box;
  const RegionRange r = range_.measure(frame, box);
  if (r.valid) {
    e.has_position = true;
    e.p_CT = r.p_C;
    e.confidence = kFoundConfidence + (1.0 - kFoundConfidence) * std::clamp(r.confidence, 0.0, 1.0);
  } else {
    e.confidence = kFoundConfidence;
  }
  return e;
}

}  // namespace followsim
