#include "scenarios/loop/recorders.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/loop/dataset_recorder.h"
#include "scenarios/results/timeline_file.h"
#include "sim/world.h"

namespace followsim {

namespace fs = std::filesystem;

namespace {

void writeImage(const fs::path& file, const cv::Mat& image) { writeOpenCvImageAtomic(file, image); }

}  // namespace

TimelineRecorder::TimelineRecorder(const fs::path& file) : out_(file) { out_.write(timelineHeader()); }

void TimelineRecorder::finish() { out_.commit(); }

void TimelineRecorder::onTick(const TickView& view) {
  const TickRecord& r = view.record;
  const PersonTruth& target = r.people[r.target];
  const TargetEstimate& e = r.estimate;
  TimelineRow row;
  row.t_s = r.t_s;
  row.robot_x_m = r.robot_W.x();
  row.robot_y_m = r.robot_W.y();
  row.robot_yaw_rad = r.robot_W.z();
  row.target_x_m = target.p_W_pelvis.x();
  row.target_y_m = target.p_W_pelvis.y();
  row.target_distance_m = r.target_distance_m;
  row.target_visible = target.visible_fraction;
  row.tracker_ran = r.tracker_ran;
  row.est_seen = e.seen;
  row.est_state = r.tracker_ran ? std::string(toString(e.state)) : "none";
  row.est_confidence = e.confidence;
  row.est_box = e.box;
  row.est_px_m = e.p_CT.x();
  row.est_py_m = e.p_CT.y();
  row.est_pz_m = e.p_CT.z();
  row.cmd_v_mps = r.command.v_mps;
  row.cmd_omega_radps = r.command.omega_radps;
  row.follower_mode = r.follower_mode;
  row.odom_x_m = r.odom.x_m;
  row.odom_y_m = r.odom.y_m;
  row.odom_yaw_rad = r.odom.yaw_rad;
  row.nearest_person_m = r.nearest_person_m;
  row.contacts = r.contacts;
  row.target_in_left = target.in_left;
  row.target_box = target.box_left;
  out_.write(timelineLine(row));
}

cv::Mat drawOverlay(const TickView& view) {
  cv::Mat image = view.frame.left.clone();
  const TickRecord& r = view.record;
  for (const auto& p : r.people) {
    if (!p.in_left) continue;
    const cv::Scalar colour = p.target ? cv::Scalar(0, 220, 0) : cv::Scalar(200, 200, 200);
    cv::rectangle(image, p.box_left, colour, 1);
    cv::putText(image, p.id, p.box_left.tl() + cv::Point2d(2, 12), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                colour, 1, cv::LINE_AA);
  }
  const TargetEstimate& e = r.estimate;
  if (r.tracker_ran && e.seen) {
    const cv::Scalar colour = e.state == TrackState::kTracking ? cv::Scalar(0, 140, 255)
                                                               : cv::Scalar(0, 230, 230);
    cv::rectangle(image, e.box, colour, 2);
  }
  const std::string status = fmt::format(
      "t {:5.1f} s  dist {:4.2f} m  tracker {}  conf {:.2f}  v {:+.2f} w {:+.2f}  {}", r.t_s,
      r.target_distance_m, r.tracker_ran ? toString(e.state) : "waiting", e.confidence,
      r.command.v_mps, r.command.omega_radps, r.follower_mode);
  cv::rectangle(image, cv::Rect(0, 0, image.cols, 18), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(image, status, {4, 13}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  return image;
}

VideoRecorder::VideoRecorder(const fs::path& file)
    : file_(file),
      temp_(file.parent_path() / ("." + file.stem().string() + kTempSuffix + file.extension().string())) {}

VideoRecorder::~VideoRecorder() {
  if (!writer_.isOpened()) return;
  writer_.release();
  std::error_code ec;
  fs::remove(temp_, ec);
}

void VideoRecorder::finish() {
  if (!writer_.isOpened()) return;
  writer_.release();
  // OpenCV's writer reports no write errors (a full disk): count what the file holds.
  cv::VideoCapture check(temp_.string());
  const auto held = static_cast<std::int64_t>(check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : 0);
  check.release();
  std::error_code ec;
  if (held != frames_) {
    fs::remove(temp_, ec);
    throw OutputError(fmt::format("cannot write video {}: it holds {} of {} frames (disk full?)", file_.string(),
                                  held, frames_));
  }
  fs::rename(temp_, file_, ec);
  if (ec) throw OutputError(fmt::format("cannot write video {}: {}", file_.string(), ec.message()));
}

void VideoRecorder::onStart(const ScenarioSpec& spec, const World&) {
  const auto& c = spec.scene.camera;
  writer_.open(temp_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), c.rate_hz,
               cv::Size(c.width, c.height));
  if (!writer_.isOpened())
    throw OutputError("cannot write video " + file_.string() +
                      " (OpenCV's video writer could not open it for MP4)");
}

void VideoRecorder::onTick(const TickView& view) {
  canvas_ = drawOverlay(view);
  const TickRecord& r = view.record;
  // Top-down inset: robot at the centre, heading up, 1 m = 25 px.
  const int size = std::min(canvas_.rows, canvas_.cols) / 3;
  const double scale = 25.0;
  const cv::Rect inset(canvas_.cols - size - 6, canvas_.rows - size - 6, size, size);
  cv::Mat roi = canvas_(inset);
  roi = roi * 0.3;
  const double yaw = r.robot_W.z();
  auto toInset = [&](double x, double y) {
    const double dx = x - r.robot_W.x(), dy = y - r.robot_W.y();
    const double fwd = std::cos(yaw) * dx + std::sin(yaw) * dy;
    const double left = -std::sin(yaw) * dx + std::cos(yaw) * dy;
    return cv::Point2d(size / 2.0 - left * scale, size * 0.7 - fwd * scale);
  };
  robot_trail_.emplace_back(r.robot_W.x(), r.robot_W.y());
  target_trail_.emplace_back(r.people[r.target].p_W_pelvis.x(), r.people[r.target].p_W_pelvis.y());
  for (size_t i = 1; i < robot_trail_.size(); ++i) {
    cv::line(roi, toInset(robot_trail_[i - 1].x, robot_trail_[i - 1].y),
             toInset(robot_trail_[i].x, robot_trail_[i].y), cv::Scalar(255, 160, 60), 1, cv::LINE_AA);
    cv::line(roi, toInset(target_trail_[i - 1].x, target_trail_[i - 1].y),
             toInset(target_trail_[i].x, target_trail_[i].y), cv::Scalar(0, 160, 0), 1, cv::LINE_AA);
  }
  // Field of view wedge.
  const double half_fov = std::atan(0.5 * canvas_.cols / view.world.calibration().intrinsics.fx);
  const cv::Point2d apex(size / 2.0, size * 0.7);
  for (double a : {half_fov, -half_fov})
    cv::line(roi, apex, apex + cv::Point2d(-std::sin(a), -std::cos(a)) * size, cv::Scalar(90, 90, 90), 1);
  for (const auto& p : r.people) {
    const cv::Scalar colour = p.target ? cv::Scalar(0, 220, 0) : cv::Scalar(200, 200, 200);
    cv::circle(roi, toInset(p.p_W_pelvis.x(), p.p_W_pelvis.y()), 4, colour, cv::FILLED, cv::LINE_AA);
  }
  cv::rectangle(roi, cv::Rect(static_cast<int>(apex.x) - 5, static_cast<int>(apex.y) - 6, 10, 12),
                cv::Scalar(255, 160, 60), cv::FILLED);
  if (r.tracker_ran && r.estimate.has_position) {
    const Eigen::Vector3d& p = r.estimate.p_CT;  // camera: x right, z forward
    const cv::Point2d q = apex + cv::Point2d(p.x() * scale, -p.z() * scale);
    cv::drawMarker(roi, q, cv::Scalar(0, 140, 255), cv::MARKER_CROSS, 10, 2);
  }
  cv::rectangle(canvas_, inset, cv::Scalar(255, 255, 255), 1);
  writer_.write(canvas_);
  ++frames_;
}

SnapshotRecorder::SnapshotRecorder(const fs::path& dir, double at_s) : dir_(dir), at_s_(at_s) {}

void SnapshotRecorder::onTick(const TickView& view) {
  if (written_ || view.record.t_s + 1e-9 < at_s_) return;
  written_ = true;
  writeImage(dir_ / "left.png", view.frame.left);
  writeImage(dir_ / "right.png", view.frame.right);
  writeImage(dir_ / "depth.tiff", view.depth_left);
  cv::Mat depth_mm;
  view.depth_left.convertTo(depth_mm, CV_16U, 1000.0);  // saturates beyond 65.5 m
  writeImage(dir_ / "depth_mm.png", depth_mm);
  writeImage(dir_ / "mask.png", view.mask_left);
  writeImage(dir_ / "mask_right.png", view.mask_right);
  writeImage(dir_ / "overlay.png", drawOverlay(view));
  view.world.calibration().save(dir_ / "calibration.yaml");

  // The dataset's labels, as the sequence's first frame.
  writeFileAtomic(dir_ / "labels.json", labelsText(frameLabels(view, 1)));
}

ThumbnailRecorder::ThumbnailRecorder(const fs::path& dir) : dir_(dir) {
  // Pictures of an earlier run into the same folder must not pass for this run's.
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir_, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().extension() == ".jpg") fs::remove(it->path(), ec);
}

cv::Mat ThumbnailRecorder::small(const TickView& view) const {
  const cv::Mat& left = view.frame.left;
  const double k = static_cast<double>(kWidth) / left.cols;
  cv::Mat out;
  cv::resize(left, out, cv::Size(kWidth, std::max(1, static_cast<int>(std::lround(left.rows * k)))), 0, 0,
             cv::INTER_AREA);
  auto scaled = [k](const cv::Rect2d& b) { return cv::Rect2d(b.x * k, b.y * k, b.width * k, b.height * k); };
  const TickRecord& r = view.record;
  const PersonTruth& target = r.people[r.target];
  if (target.in_left) cv::rectangle(out, scaled(target.box_left), cv::Scalar(0, 220, 0), 1);
  if (r.tracker_ran && r.estimate.seen) cv::rectangle(out, scaled(r.estimate.box), cv::Scalar(0, 140, 255), 1);
  return out;
}

void ThumbnailRecorder::write(std::int64_t tick, const std::string& reason, const cv::Mat& image) {
  if (written_ >= kMaxThumbnails || image.empty()) return;
  if (written_ == 0) prepareOutputDir(dir_);
  writeImage(dir_ / fmt::format("{:05d}_{}.jpg", tick, reason), image);
  ++written_;
}

void ThumbnailRecorder::onTick(const TickView& view) {
  const TickRecord& r = view.record;
  if (!r.tracker_ran) return;
  if (!started_) {
    started_ = true;
    first_tick_ = r.index;
    write(r.index, "start", small(view));
    seen_ = true;  // a target never seen from the first tick is a loss from there
  }
  // One slot stays free for the closest approach, and a loss is only pictured with room for its
  // reacquisition.
  const int room = kMaxThumbnails - 1 - written_;
  if (r.estimate.seen) {
    if (in_loss_) write(r.index, "reacquired", small(view));
    in_loss_ = false;
    unseen_ticks_ = 0;
    loss_image_.release();
  } else {
    if (seen_) {
      loss_tick_ = r.index;
      if (room >= 2) loss_image_ = small(view);
    }
    if (++unseen_ticks_ == kMinLossTicks && !loss_image_.empty()) {
      write(loss_tick_, "lost", loss_image_);
      in_loss_ = true;
      loss_image_.release();
    }
  }
  seen_ = r.estimate.seen;
  // A new picture only for a new minimum by kClosestStepM: a slow approach would otherwise scale one
  // down nearly every tick.
  if (r.nearest_person_m < closest_m_ - kClosestStepM) {
    closest_m_ = r.nearest_person_m;
    closest_tick_ = r.index;
    closest_image_ = small(view);
  }
}

void ThumbnailRecorder::finish() {
  // Not twice the same picture when the run starts at its closest.
  if (!(started_ && closest_tick_ == first_tick_)) write(closest_tick_, "closest", closest_image_);
  closest_image_.release();
}

ProgressLine::ProgressLine() : enabled_(isatty(STDERR_FILENO) != 0) {}

void ProgressLine::onStart(const ScenarioSpec& spec, const World&) {
  name_ = spec.name;
  duration_s_ = spec.duration_s;
  started_ = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void ProgressLine::onTick(const TickView& view) {
  if (!enabled_ || view.record.index % 5 != 0) return;
  const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  const double rtf = view.record.t_s / std::max(1e-6, now - started_);
  std::fprintf(stderr, "\r%s  %5.1f / %.0f s  distance %4.2f m  tracker %-8s  %4.2fx real time ",
               name_.c_str(), view.record.t_s, duration_s_, view.record.target_distance_m,
               view.record.tracker_ran ? std::string(toString(view.record.estimate.state)).c_str() : "waiting",
               rtf);
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

namespace {
nlohmann::json stageJson(std::vector<double> ms) {
  if (ms.empty()) return nullptr;
  std::sort(ms.begin(), ms.end());
  double sum = 0;
  for (double v : ms) sum += v;
  auto pct = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<size_t>(q * ms.size()))]; };
  return {{"mean_ms", sum / ms.size()}, {"median_ms", pct(0.5)}, {"p95_ms", pct(0.95)}, {"max_ms", ms.back()}};
}
}  // namespace

void writeCostJson(const RunResult& result, const fs::path& file) {
  const RunCost& c = result.cost;
  nlohmann::json j;
  j["scenario"] = result.spec.name;
  j["egl_platform"] = c.egl_platform;
  j["gl_renderer"] = c.gl_renderer;
  j["ticks"] = result.ticks.size();
  j["sim_s"] = c.sim_s;
  j["wall_s"] = c.wall_s;
  j["real_time_factor"] = c.wall_s > 0 ? c.sim_s / c.wall_s : 0.0;
  j["ticks_per_s"] = c.wall_s > 0 ? result.ticks.size() / c.wall_s : 0.0;
  j["stages"] = {{"physics", stageJson(c.stages.physics_ms)},
                 {"render", stageJson(c.stages.render_ms)},
                 {"ground_truth", stageJson(c.stages.ground_truth_ms)},
                 {"tracker", stageJson(c.stages.tracker_ms)},
                 {"tracker_wait", stageJson(c.stages.tracker_wait_ms)},
                 {"controller", stageJson(c.stages.controller_ms)},
                 {"scan", stageJson(c.stages.scan_ms)},
                 {"tick", stageJson(c.stages.tick_ms)}};
  writeFileAtomic(file, j.dump(2) + "\n");
}

}  // namespace followsim
