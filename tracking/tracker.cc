#include "tracking/tracker.h"

#include <stdexcept>

namespace followsim {

void Tracker::init(const StereoFrame& frame, const cv::Rect2d& initial_box, const Odometry& odom) {
  if (frame.left.empty() || frame.right.empty())
    throw std::invalid_argument(name() + ": init() needs both images of the stereo pair");
  const cv::Rect2d image(0, 0, frame.left.cols, frame.left.rows);
  if (initial_box.width <= 0 || initial_box.height <= 0 || (initial_box & image).area() <= 0)
    throw std::invalid_argument(name() + ": the initial box lies outside the image");
  doInit(frame, initial_box, odom);
  initialized_ = true;
}

TargetEstimate Tracker::update(const StereoFrame& frame, const Odometry& odom) {
  if (!initialized_) throw std::logic_error(name() + ": update() called before init()");
  if (frame.left.empty() || frame.right.empty())
    throw std::invalid_argument(name() + ": update() needs both images of the stereo pair");
  return doUpdate(frame, odom);
}

}  // namespace followsim
