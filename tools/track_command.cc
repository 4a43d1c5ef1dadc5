// followsim track: runs a tracker from the registry on a recorded stereo sequence from disk, as it
// would run on the robot, and writes one CSV row per frame. No simulator is involved.
//
// Input layouts:
//   --left DIR --right DIR   numbered PNGs (frame_000012.png, 12.png, left_12.png, ...): the last
//                            run of digits in the name is the frame number, frames are taken in
//                            that order and left and right are paired by it. PNGs without a digit
//                            in their name are ignored.
//   --left FILE --right FILE one stereo pair.
//   --sequence DIR           DIR/left and DIR/right when those folders exist, else DIR itself
//                            for both (the folder `followsim snapshot` writes: left.png and
//                            right.png), with DIR/calibration.yaml unless --calib says otherwise.
// A folder without numbered PNGs but with left.png (for --left) or right.png (for --right) is a
// one-frame sequence, so --left SNAP --right SNAP works too.
//
// Odometry and time stamps: a sequence that `followsim dataset` wrote (--sequence DIR with
// DIR/labels/NNNNNN.json for every frame) gives each frame the robot's pose and time from its
// labels: the wheel odometry the robot had (its true pose in datasets older than that key), so
// the stereo tracker, which predicts its target in the odometry frame, runs as it ran on the
// robot. Other recordings carry neither: every frame gets zero odometry (a robot standing
// still) and stamp index / --rate-hz.
// --init may be left out for such a sequence: the first line of DIR/groundtruth_rect.txt (the
// target's visible box in the first frame) is used.

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/dataset_formats.h"
#include "tools/commands.h"
#include "tracking/camera_model.h"
#include "tracking/tracker.h"

namespace followsim::tools {

namespace {
namespace fs = std::filesystem;

struct TrackArgs {
  std::string left;
  std::string right;
  std::string sequence;
  std::string calib;
  std::string init;
  std::string tracker;
  std::string out;
  double rate_hz = 15.0;
};

struct FramePair {
  fs::path left;
  fs::path right;
};

bool isPng(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png";
}

// The last run of digits in the file's stem, or -1 when it has none.
long long frameNumber(const fs::path& p) {
  const std::string stem = p.stem().string();
  const auto last = std::find_if(stem.rbegin(), stem.rend(), [](unsigned char c) { return std::isdigit(c); });
  if (last == stem.rend()) return -1;
  const auto first = std::find_if(last, stem.rend(), [](unsigned char c) { return !std::isdigit(c); });
  const std::string digits(first.base(), last.base());
  try {
    return std::stoll(digits);
  } catch (const std::out_of_range&) {
    throw std::invalid_argument("frame number in " + p.string() + " is too large");
  }
}

// The images of one side, by frame number. `side` is "left" or "right", for messages and for the
// one-frame fallback (SIDE.png in the folder).
std::map<long long, fs::path> listSide(const fs::path& path, const std::string& side) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw std::invalid_argument(fmt::format("--{}: {} does not exist", side, path.string()));
  std::map<long long, fs::path> frames;
  if (fs::is_regular_file(path, ec)) {
    frames[0] = path;
    return frames;
  }
  if (!fs::is_directory(path, ec))
    throw std::invalid_argument(fmt::format("--{}: {} is neither a folder nor a file", side, path.string()));
  fs::directory_iterator it(path, ec);
  if (ec) throw std::invalid_argument(fmt::format("--{}: cannot list {}: {}", side, path.string(), ec.message()));
  for (const auto& entry : it) {
    if (!entry.is_regular_file(ec) || !isPng(entry.path())) continue;
    const long long n = frameNumber(entry.path());
    if (n < 0) continue;
    const auto [where, inserted] = frames.emplace(n, entry.path());
    if (!inserted)
      throw std::invalid_argument(fmt::format("{} folder {}: {} and {} both have frame number {}", side,
                                              path.string(), where->second.filename().string(),
                                              entry.path().filename().string(), n));
  }
  if (frames.empty()) {
    const fs::path single = path / (side + ".png");
    if (fs::is_regular_file(single, ec)) {
      frames[0] = single;
      return frames;
    }
    throw std::invalid_argument(
        fmt::format("{} folder {} holds no numbered PNG files (nor {}.png)", side, path.string(), side));
  }
  return frames;
}

std::vector<FramePair> pairFrames(const fs::path& left_path, const fs::path& right_path) {
  const auto left = listSide(left_path, "left");
  const auto right = listSide(right_path, "right");
  if (left.size() != right.size())
    throw std::invalid_argument(fmt::format("left {} has {} frames but right {} has {}", left_path.string(),
                                            left.size(), right_path.string(), right.size()));
  std::vector<FramePair> pairs;
  pairs.reserve(left.size());
  for (auto l = left.begin(), r = right.begin(); l != left.end(); ++l, ++r) {
    if (l->first != r->first) {
      // Name the first frame number that one side has and the other lacks.
      const bool left_lacks = r->first < l->first;
      const fs::path& orphan = left_lacks ? r->second : l->second;
      throw std::invalid_argument(fmt::format("{} has no frame {} to pair with {}",
                                              (left_lacks ? left_path : right_path).string(),
                                              std::min(l->first, r->first), orphan.string()));
    }
    pairs.push_back({l->second, r->second});
  }
  return pairs;
}

cv::Rect2d parseBox(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (item.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      v.clear();
      break;
    }
  }
  if (v.size() != 4 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    throw std::invalid_argument("--init '" + text + "' is not four numbers x,y,w,h (pixels)");
  if (v[2] <= 0 || v[3] <= 0) throw std::invalid_argument("--init '" + text + "': width and height must be positive");
  return {v[0], v[1], v[2], v[3]};
}

cv::Mat readImage(const fs::path& file, const CameraIntrinsics& k, const fs::path& calib) {
  cv::Mat image;
  try {
    image = cv::imread(file.string(), cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) throw std::invalid_argument("cannot read image " + file.string());
  if (image.cols != k.width || image.rows != k.height)
    throw std::invalid_argument(fmt::format("image {} is {}x{} but calibration {} says {}x{}", file.string(),
                                            image.cols, image.rows, calib.string(), k.width, k.height));
  return image;
}

// The robot's pose and time per frame from a dataset sequence's labels (frame numbers as the
// images'), or nothing when the folder has no labels/.
std::optional<std::vector<Odometry>> datasetMotion(const fs::path& dir, const std::vector<FramePair>& frames) {
  const fs::path labels = dir / "labels";
  std::error_code ec;
  if (!fs::is_directory(labels, ec)) return std::nullopt;
  std::vector<Odometry> motion;
  motion.reserve(frames.size());
  for (const auto& f : frames) {
    const fs::path file = labels / (f.left.stem().string() + ".json");
    std::ifstream in(file);
    if (!in) throw std::invalid_argument("sequence " + dir.string() + " has labels/ but no " + file.filename().string() +
                                         " for " + f.left.filename().string());
    Odometry o;
    try {
      const auto j = nlohmann::json::parse(in);
      o.stamp_s = j.at("time_s").get<double>();
      // The wheel odometry the robot had, else (older datasets) its true pose: the tracker uses
      // the pose only.
      const auto& pose = j.contains("odometry") ? j.at("odometry") : j.at("robot_world");
      o.x_m = pose.at("x_m").get<double>();
      o.y_m = pose.at("y_m").get<double>();
      o.yaw_rad = pose.at("yaw_rad").get<double>();
      o.v_mps = pose.value("v_mps", 0.0);
      o.omega_radps = pose.value("omega_radps", 0.0);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(fmt::format("{}: no robot pose and time in it ({})", file.string(), e.what()));
    }
    if (!motion.empty() && !(o.stamp_s > motion.back().stamp_s))
      throw std::invalid_argument(fmt::format("{}: time {} s does not follow the previous frame's {} s",
                                              file.string(), o.stamp_s, motion.back().stamp_s));
    motion.push_back(o);
  }
  return motion;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

int track(TrackArgs args) {
  if (!args.sequence.empty()) {
    if (!args.left.empty() || !args.right.empty())
      throw std::invalid_argument("give either --sequence or --left and --right, not both");
    const fs::path dir(args.sequence);
    if (!fs::is_directory(dir)) throw std::invalid_argument("--sequence: " + dir.string() + " is not a folder");
    args.left = fs::is_directory(dir / "left") ? (dir / "left").string() : dir.string();
    args.right = fs::is_directory(dir / "right") ? (dir / "right").string() : dir.string();
    if (args.calib.empty()) args.calib = (dir / "calibration.yaml").string();
  }
  if (args.left.empty() || args.right.empty())
    throw std::invalid_argument("track needs --left and --right (or --sequence)");
  if (args.calib.empty()) throw std::invalid_argument("track needs --calib (OpenCV YAML with fx, fy, cx, cy, baseline, width, height)");
  if (!(args.rate_hz > 0)) throw std::invalid_argument("--rate-hz must be positive");
  if (args.tracker == "oracle")
    throw std::invalid_argument("the oracle reports ground truth, which a recorded sequence does not have; "
                                "choose a real tracker with --tracker");

  const fs::path truth = fs::path(args.sequence) / "groundtruth_rect.txt";
  if (args.init.empty() && (args.sequence.empty() || !fs::is_regular_file(truth)))
    throw std::invalid_argument("track needs --init x,y,w,h (or a --sequence with groundtruth_rect.txt)");
  std::optional<cv::Rect2d> first_truth;
  if (args.init.empty()) {
    const auto boxes = readOtb(truth);  // throws naming the file and line of a malformed one
    if (boxes.empty() || !boxes.front())
      throw std::invalid_argument(truth.string() +
                                  ": no box in its first line (is the target out of view in the first frame?); give --init");
    first_truth = boxes.front();
  }
  const cv::Rect2d init_box = first_truth ? *first_truth : parseBox(args.init);
  const std::vector<FramePair> frames = pairFrames(args.left, args.right);
  const auto motion = args.sequence.empty() ? std::nullopt : datasetMotion(args.sequence, frames);
  const fs::path calib_file(args.calib);
  if (!fs::exists(calib_file)) throw std::invalid_argument("calibration file " + calib_file.string() + " does not exist");
  TrackerContext context;
  context.calibration = StereoCalibration::load(calib_file);
  const CameraIntrinsics& k = context.calibration.intrinsics;
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0) || !(context.calibration.baseline_m > 0))
    throw std::invalid_argument("calibration " + calib_file.string() +
                                ": width, height, fx, fy and baseline must be positive");
  if (init_box.x < 0 || init_box.y < 0 || init_box.br().x > k.width || init_box.br().y > k.height)
    throw std::invalid_argument(fmt::format("initial box {},{},{},{} lies outside the {}x{} image", init_box.x,
                                            init_box.y, init_box.width, init_box.height, k.width, k.height));
  auto tracker = makeTracker(args.tracker, context);

  const fs::path out(args.out);
  std::ofstream csv(out);
  if (!csv) throw std::invalid_argument("cannot write " + out.string());
  // A run that stops half-way leaves no half-written CSV behind.
  try {
    csv << "frame,file,seen,state,confidence,x,y,w,h,range_m,px,py,pz\n";
    int seen = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const Odometry odom = motion ? (*motion)[i] : Odometry{};
      StereoFrame frame;
      frame.index = static_cast<std::int64_t>(i);
      frame.stamp_s = motion ? odom.stamp_s : static_cast<double>(i) / args.rate_hz;
      frame.left = readImage(frames[i].left, k, calib_file);
      frame.right = readImage(frames[i].right, k, calib_file);
      // As in the simulator's loop: init on the first frame, then an estimate for every frame
      // including that one.
      if (i == 0) tracker->init(frame, init_box, odom);
      const TargetEstimate e = tracker->update(frame, odom);
      seen += e.seen ? 1 : 0;
      csv << fmt::format("{},{},{},{},{:.3f},", i, csvField(frames[i].left.filename().string()), e.seen ? 1 : 0,
                         toString(e.state), e.confidence);
      if (e.seen || e.state != TrackState::kLost)
        csv << fmt::format("{:.2f},{:.2f},{:.2f},{:.2f},", e.box.x, e.box.y, e.box.width, e.box.height);
      else
        csv << ",,,,";
      if (e.has_position)
        csv << fmt::format("{:.4f},{:.4f},{:.4f},{:.4f}\n", e.p_CT.z(), e.p_CT.x(), e.p_CT.y(), e.p_CT.z());
      else
        csv << ",,,\n";
    }
    csv.close();
    if (!csv) throw std::runtime_error("writing " + out.string() + " failed");
    std::cout << fmt::format("{}: {} frames, target seen in {}{}; wrote {}\n", tracker->name(), frames.size(), seen,
                             motion ? " (odometry from the sequence's labels)" : "", out.string());
  } catch (...) {
    csv.close();
    std::error_code ec;
    fs::remove(out, ec);
    throw;
  }
  return kExitOk;
}

std::string defaultTracker() {
  const auto names = trackerNames();
  return std::find(names.begin(), names.end(), "stereo") != names.end() ? "stereo" : "kcf";
}
}  // namespace

void registerTrack(CLI::App& app) {
  auto args = std::make_shared<TrackArgs>();
  args->tracker = defaultTracker();
  auto* cmd = app.add_subcommand("track", "Run a tracker on a recorded stereo sequence; write one CSV row per frame");
  cmd->add_option("--left", args->left, "folder of numbered left PNGs, or one left PNG");
  cmd->add_option("--right", args->right, "folder of numbered right PNGs (same frame numbers), or one right PNG");
  cmd->add_option("--sequence", args->sequence,
                  "folder with left/ and right/ (or left.png and right.png) and calibration.yaml");
  cmd->add_option("--calib", args->calib, "stereo calibration, OpenCV YAML (fx, fy, cx, cy, baseline, width, height)");
  cmd->add_option("--init", args->init,
                  "target box in the first left image: x,y,w,h (pixels); default for a dataset sequence: the "
                  "first line of its groundtruth_rect.txt");
  std::string known;
  for (const auto& n : trackerNames())
    if (n != "oracle") known += (known.empty() ? "" : ", ") + n;
  cmd->add_option("--tracker", args->tracker, "tracker: " + known)->capture_default_str();
  cmd->add_option("--out", args->out, "output CSV file")->required();
  cmd->add_option("--rate-hz", args->rate_hz,
                  "frame rate of the recording, for the frames' time stamps (a dataset sequence's labels give its own)")
      ->capture_default_str();
  cmd->callback([args] { guarded([args] { return track(*args); }); });
}

}  // namespace followsim::tools
