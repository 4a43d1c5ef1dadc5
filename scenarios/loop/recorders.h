#pragma once
// Observers of the closed loop that write a run's outputs.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/videoio.hpp>
#include <string>

#include "scenarios/loop/runner.h"
#include "scenarios/results/output_files.h"

namespace followsim {

// timeline.csv: one row per camera tick. Deterministic: fixed decimals, no wall-clock values.
// Written into a temporary that finish() renames, so a run that fails leaves no half timeline.
class TimelineRecorder : public RunObserver {
 public:
  explicit TimelineRecorder(const std::filesystem::path& file);
  void onTick(const TickView& view) override;
  void finish();

 private:
  AtomicFileWriter out_;
};

// An MP4 of the left image with the estimate (orange: tracking, yellow: coasting) and the
// target's ground-truth box (green) drawn, a status line, and a top-down inset of robot and people.
// Written into a temporary (OpenCV picks the container by the name's extension, so it is
// ".<stem>.partial.mp4") that finish() checks frame by frame and renames.
class VideoRecorder : public RunObserver {
 public:
  explicit VideoRecorder(const std::filesystem::path& file);
  ~VideoRecorder() override;
  void onStart(const ScenarioSpec& spec, const World& world) override;
  void onTick(const TickView& view) override;
  void finish();  // throws OutputError when the video holds fewer frames than were written

 private:
  std::filesystem::path file_, temp_;
  cv::VideoWriter writer_;
  std::int64_t frames_ = 0;
  cv::Mat canvas_;
  std::vector<cv::Point2d> robot_trail_, target_trail_;
};

// Writes the files of `followsim snapshot` for the first tick at or after `at_s`: left.png,
// right.png, depth.tiff (float metres), depth_mm.png (16-bit millimetres, 0 = no return),
// mask.png (16-bit person index + 1, 0 = background), labels.json and calibration.yaml.
class SnapshotRecorder : public RunObserver {
 public:
  SnapshotRecorder(const std::filesystem::path& dir, double at_s);
  void onTick(const TickView& view) override;
  bool wantsRightMask() const override { return true; }
  bool wantsAmodalBoxes() const override { return true; }
  bool written() const { return written_; }

 private:
  std::filesystem::path dir_;
  double at_s_;
  bool written_ = false;
};

// A single updating progress line on a terminal (stderr); silent when stderr is not a terminal.
class ProgressLine : public RunObserver {
 public:
  ProgressLine();
  void onStart(const ScenarioSpec& spec, const World& world) override;
  void onTick(const TickView& view) override;
  void finish();

 private:
  bool enabled_;
  std::string name_;
  double duration_s_ = 0;
  double started_ = 0;
};

// Small left-camera JPEGs at key moments of a run, for the regression report: dir/NNNNN_<reason>.jpg
// (NNNNN the tick index, so the names sort in time order), about 160x120, the target's true box in
// green and the estimate in orange. Reasons: start (the tracker's first tick), lost (the estimate
// stops being seen for at least kMinLossTicks ticks; the picture is of its first unseen tick),
// reacquired (seen again after such a loss) and closest (nearest approach to any person, to within
// kClosestStepM; written by finish()). At most kMaxThumbnails in all; later losses past the limit are not pictured.
// Only those ticks are scaled down and encoded, so the run is not slowed.
class ThumbnailRecorder : public RunObserver {
 public:
  static constexpr int kMaxThumbnails = 8;
  static constexpr int kMinLossTicks = 3;  // shorter gaps (a single dropped frame) are not news
  static constexpr int kWidth = 160;
  static constexpr double kClosestStepM = 0.02;

  explicit ThumbnailRecorder(const std::filesystem::path& dir);
  void onTick(const TickView& view) override;
  // Writes the closest-approach picture; call once after the run.
  void finish();
  int written() const { return written_; }

 private:
  cv::Mat small(const TickView& view) const;
  void write(std::int64_t tick, const std::string& reason, const cv::Mat& image);

  std::filesystem::path dir_;
  int written_ = 0;
  bool started_ = false;
  std::int64_t first_tick_ = 0;
  bool seen_ = false;          // the estimate was seen at the last tick the tracker ran
  bool in_loss_ = false;       // a written loss waits for its reacquisition
  int unseen_ticks_ = 0;
  cv::Mat loss_image_;         // the first unseen tick of the current gap, until it is long enough
  std::int64_t loss_tick_ = 0;
  double closest_m_ = HUGE_VAL;
  cv::Mat closest_image_;
  std::int64_t closest_tick_ = 0;
};

// Draws an OpenCV image of the person boxes and the estimate on a copy of the left image.
cv::Mat drawOverlay(const TickView& view);

// metrics.json, cost.json (wall-clock figures, apart from the deterministic outputs).
void writeCostJson(const RunResult& result, const std::filesystem::path& file);

}  // namespace followsim
