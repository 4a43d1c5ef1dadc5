#include "tracking/stereo_person_tracker.h"

#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/core/utility.hpp>
#include <string>

#include "synthetic_stereo.h"

namespace followsim {
namespace {

using testing::makeFrame;
using testing::personBox;
using testing::SyntheticPerson;
using testing::testCalibration;

class StereoPersonTrackerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cv::setNumThreads(1);
    context.calibration = testCalibration();
    tracker = makeTracker("stereo", context);
  }
  TargetEstimate step(const std::vector<SyntheticPerson>& people) {
    return tracker->update(makeFrame(context.calibration, people, k++), Odometry{});
  }
  void start(const SyntheticPerson& p) {
    tracker->init(makeFrame(context.calibration, {p}, k), personBox(context.calibration, p), Odometry{});
  }
  TrackerContext context;
  std::unique_ptr<Tracker> tracker;
  std::int64_t k = 0;
};

TEST_F(StereoPersonTrackerTest, IsRegisteredAsStereo) { EXPECT_EQ(tracker->name(), "stereo"); }

TEST_F(StereoPersonTrackerTest, TracksAWalkingPersonWithRange) {
  SyntheticPerson p;
  start(p);
  for (int i = 0; i < 30; ++i) {
    p.x_m = 0.01 * i;
    p.z_m = 3.0 + 0.02 * i;
    const TargetEstimate e = step({p});
    ASSERT_TRUE(e.seen) << "frame " << i;
    EXPECT_EQ(e.state, TrackState::kTracking);
    const cv::Rect2d truth = personBox(context.calibration, p);
    EXPECT_LT(std::abs((e.box.x + 0.5 * e.box.width) - (truth.x + 0.5 * truth.width)), 10) << i;
    EXPECT_NEAR(e.p_CT.z(), p.z_m, 0.25) << i;
  }
}

TEST_F(StereoPersonTrackerTest, StateTransitionsThroughOcclusionLossAndReacquisition) {
  SyntheticPerson p;
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(step({p}).state, TrackState::kTracking);
  // The target vanishes: coasting on the prediction first ...
  TargetEstimate e = step({});
  EXPECT_EQ(e.state, TrackState::kOccluded);
  EXPECT_FALSE(e.seen);
  EXPECT_TRUE(e.has_position);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
  const double c0 = e.confidence;
  for (int i = 0; i < 10; ++i) e = step({});
  EXPECT_EQ(e.state, TrackState::kOccluded);
  EXPECT_LT(e.confidence, c0);
  // ... then lost after the timeout (1.5 s = 23 frames at 15 Hz).
  for (int i = 0; i < 15; ++i) e = step({});
  EXPECT_EQ(e.state, TrackState::kLost);
  EXPECT_FALSE(e.has_position);
  // It comes back a little to the side and is re-acquired.
  p.x_m = 0.25;
  bool back = false;
  for (int i = 0; i < 10 && !back; ++i) back = step({p}).state == TrackState::kTracking;
  EXPECT_TRUE(back);
  e = step({p});
  EXPECT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.x(), 0.25, 0.1);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
}

TEST_F(StereoPersonTrackerTest, SameClothesCrosserInFrontDoesNotStealTheTrack) {
  SyntheticPerson target;  // 3 m away
  start(target);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(step({target}).seen);
  // A person in the same clothes walks across 1.2 m in front; the target is hidden meanwhile
  // (the crosser hides it fully while in front of it).
  SyntheticPerson crosser = target;
  crosser.z_m = 1.8;
  for (int i = 0; i <= 12; ++i) {
    crosser.x_m = -0.6 + 0.1 * i;
    const bool hides = std::abs(crosser.x_m) < 0.35;
    std::vector<SyntheticPerson> people{crosser};
    if (!hides) people.push_back(target);
    const TargetEstimate e = step(people);
    if (e.has_position) {
      EXPECT_NEAR(e.p_CT.z(), 3.0, 0.4) << "crossing frame " << i;
    }
    if (e.seen) {
      const cv::Rect2d truth = personBox(context.calibration, target);
      EXPECT_LT(std::abs((e.box.x + 0.5 * e.box.width) - (truth.x + 0.5 * truth.width)), 20)
          << "crossing frame " << i;
    }
    if (hides) {
      EXPECT_FALSE(e.seen) << "the depth gate lets the crosser in, frame " << i;
    }
  }
  TargetEstimate e;
  for (int i = 0; i < 3; ++i) e = step({target});
  EXPECT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
}

// The lights drop to 30 % and come back: every frame is still the target's, and as sure as in
// full light.
TEST_F(StereoPersonTrackerTest, KeepsTheTargetThroughSuddenChangesOfLight) {
  struct Outcome {
    int seen = 0;
    double lowest_confidence = 1;
  };
  auto run = [&](Tracker& t) {
    SyntheticPerson p;
    p.pants = cv::Scalar(70, 40, 40);
    k = 0;
    t.init(makeFrame(context.calibration, {p}, k), personBox(context.calibration, p), Odometry{});
    Outcome o;
    for (int i = 0; i < 60; ++i) {
      StereoFrame f = makeFrame(context.calibration, {p}, ++k);
      if (i >= 15 && i < 40) {
        f.left.convertTo(f.left, -1, 0.3);
        f.right.convertTo(f.right, -1, 0.3);
      }
      const TargetEstimate e = t.update(f, Odometry{});
      o.seen += e.seen;
      o.lowest_confidence = std::min(o.lowest_confidence, e.confidence);
    }
    return o;
  };
  const Outcome with_gain = run(*tracker);
  EXPECT_EQ(with_gain.seen, 60);
  EXPECT_GT(with_gain.lowest_confidence, 0.8);
  // Without gain control the dimmed target looks less like itself: the test sees the gain work.
  StereoPersonTrackerParams no_gain;
  no_gain.max_gain = 1;
  StereoPersonTracker plain(context, no_gain);
  const Outcome without = run(plain);
  EXPECT_LT(without.lowest_confidence, with_gain.lowest_confidence - 0.1)
      << "with gain " << with_gain.lowest_confidence << ", without " << without.lowest_confidence;
}

// A child stands in front of the waiting target for 3 s, hiding it from the chest down; the
// target's shirt is smooth, so only its head and shoulders, above the child, have texture to
// range. The target stays seen at its own range (and is not lost after 1.5 s unseen).
TEST_F(StereoPersonTrackerTest, RangesATargetHiddenBelowTheChestFromItsHeadAndShoulders) {
  struct Outcome {
    int seen = 0, lost = 0;
    double worst_range_error_m = 0, worst_centre_error_px = 0;  // of the frames seen
  };
  SyntheticPerson target;  // 3 m
  target.plain_shirt = true;
  SyntheticPerson child;
  child.z_m = 2.2;
  child.height_m = 1.05;
  child.width_m = 0.6;
  child.shirt = cv::Scalar(40, 160, 60);
  child.pants = target.pants;  // dark trousers like the target's
  const cv::Rect2d truth = personBox(context.calibration, target);
  auto run = [&](Tracker& t) {
    k = 0;
    t.init(makeFrame(context.calibration, {target}, k), truth, Odometry{});
    for (int i = 0; i < 10; ++i) EXPECT_TRUE(t.update(makeFrame(context.calibration, {target}, ++k), Odometry{}).seen);
    Outcome o;
    for (int i = 0; i < 45; ++i) {
      const TargetEstimate e = t.update(makeFrame(context.calibration, {target, child}, ++k), Odometry{});
      o.lost += e.state == TrackState::kLost;
      if (!e.seen) continue;
      ++o.seen;
      o.worst_range_error_m = std::max(o.worst_range_error_m, std::abs(e.p_CT.z() - target.z_m));
      o.worst_centre_error_px = std::max(o.worst_centre_error_px, std::abs((e.box.x + 0.5 * e.box.width) -
                                                                           (truth.x + 0.5 * truth.width)));
    }
    return o;
  };
  const Outcome o = run(*tracker);
  EXPECT_GE(o.seen, 40);
  EXPECT_EQ(o.lost, 0);
  EXPECT_LT(o.worst_range_error_m, 0.3);
  EXPECT_LT(o.worst_centre_error_px, 20);
  // Ranged from the hidden chest and legs only, it is lost: the test sees the rule work.
  StereoPersonTrackerParams chest_down;
  chest_down.above_occluder_min_frac = 2;
  StereoPersonTracker without(context, chest_down);
  const Outcome w = run(without);
  EXPECT_GT(w.lost, 0) << "seen in " << w.seen << " frames";
}

TEST_F(StereoPersonTrackerTest, ReacquiresALostTargetAtAnotherRange) {
  SyntheticPerson p;  // 3 m
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(step({p}).seen);
  TargetEstimate e;
  for (int i = 0; i < 30; ++i) e = step({});
  ASSERT_EQ(e.state, TrackState::kLost);
  // Back, twice as far and off to the side: the search looks for people of every size.
  p.z_m = 6.0;
  p.x_m = -1.2;
  int frames = 0;
  for (; frames < 15 && !step({p}).seen; ++frames) {
  }
  EXPECT_LT(frames, 15) << "not re-acquired within 1 s";
  e = step({p});
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.z(), 6.0, 0.5);
  EXPECT_NEAR(e.p_CT.x(), -1.2, 0.2);
}

// The target walks away, is hidden while it stops and comes back a little, and is seen again
// much nearer than its prediction, which walked on. With nobody else about, what stands at the
// predicted bearing in the target's clothes, as near as the target could have come, is the
// target: the track restarts there at once (not only once lost, 1.5 s later, while a robot
// drove on towards the prediction and into the target).
TEST_F(StereoPersonTrackerTest, RestartsAtOnceOnATargetFoundMuchNearerThanItsPrediction) {
  SyntheticPerson p;
  p.z_m = 2.5;
  start(p);
  for (int i = 0; i < 12; ++i) {
    p.z_m += 0.08;  // 1.2 m/s away
    ASSERT_TRUE(step({p}).seen) << "walking away, frame " << i;
  }
  TargetEstimate e;
  for (int i = 0; i < 6; ++i) e = step({});
  ASSERT_EQ(e.state, TrackState::kOccluded);
  p.z_m = 3.0;  // stopped and came back: the prediction is near 4 m by now
  ASSERT_GT(e.p_CT.z() - p.z_m, 0.7);
  int frames = 0;
  for (; frames < 10 && !(e = step({p})).seen; ++frames) {
  }
  EXPECT_LE(frames, 1) << "seen again only after " << frames << " frames";
  e = step({p});
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
}

// The target, close up in a smooth shirt, stands 0.7 m further off than the track has it (in
// the generated crossing_same scenes a look-alike passing in front had dragged the prediction to
// 1 m of a target 2 m away). The box at the predicted range holds no range (bearing only) but
// looks like the target, so it could hold the track there for as long as it stays close; yet
// its patches match what lies far behind that range, which a person that near would hide: the
// track takes the target where it stands instead.
TEST_F(StereoPersonTrackerTest, DoesNotHoldATargetAtACloseRangeWhereItsBoxShowsWhatLiesBehind) {
  SyntheticPerson p;
  p.z_m = 1.1;
  p.plain_shirt = true;
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(step({p}).seen) << "frame " << i;
  p.z_m = 1.8;
  TargetEstimate e;
  for (int i = 0; i < 15; ++i) e = step({p});
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.z(), 1.8, 0.2) << "held 1 s at the close range it was predicted at";
}

// A target in a tracksuit, white stripes down shirt and trousers, comes back standing on a
// white floor. The floor below its feet matches the trousers' histogram far less than the
// trousers do, so it is not the rest of a nearer person. (Scored by the search's likelihood,
// whose weights hold only for the rows it searched, the white floor looked nearly as much like
// the target as the target did, and the target was never found again.)
TEST_F(StereoPersonTrackerTest, ReacquiresALostTargetStandingOnAFloorInItsStripesColour) {
  const cv::Scalar white(230, 230, 230);
  SyntheticPerson p;  // 3 m
  auto frame = [&](const SyntheticPerson& person, bool in_view) {
    StereoFrame f = makeFrame(context.calibration, in_view ? std::vector{person} : std::vector<SyntheticPerson>{}, k++);
    const cv::Rect2d box = personBox(context.calibration, person);
    const int d = static_cast<int>(std::lround(context.calibration.disparityPx(person.z_m)));
    const int bottom = static_cast<int>(box.br().y);
    for (int side = 0; side < 2; ++side) {
      cv::Mat& img = side == 0 ? f.left : f.right;
      const int shift = side == 0 ? 0 : d;
      img(cv::Rect(0, bottom + 1, img.cols, img.rows - bottom - 1)).setTo(white);
      if (!in_view) continue;
      for (const double at : {0.2, 0.7}) {
        const cv::Rect stripe(static_cast<int>(box.x + at * box.width) - shift,
                              static_cast<int>(box.y + 0.15 * box.height), static_cast<int>(0.1 * box.width),
                              static_cast<int>(0.85 * box.height));
        img(stripe & cv::Rect(0, 0, img.cols, img.rows)).setTo(white);
      }
    }
    return f;
  };
  auto seen = [&](const SyntheticPerson& person, bool in_view) {
    return tracker->update(frame(person, in_view), Odometry{});
  };
  tracker->init(frame(p, true), personBox(context.calibration, p), Odometry{});
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(seen(p, true).seen);
  TargetEstimate e;
  for (int i = 0; i < 30; ++i) e = seen(p, false);
  ASSERT_EQ(e.state, TrackState::kLost);
  p.x_m = -0.6;
  int frames = 0;
  for (; frames < 15 && !seen(p, true).seen; ++frames) {
  }
  EXPECT_LT(frames, 15) << "not re-acquired within 1 s";
  e = seen(p, true);
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.x(), -0.6, 0.15);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
}

TEST_F(StereoPersonTrackerTest, BoxWidthFollowsTheSilhouette) {
  SyntheticPerson p;  // starts in a front view, 0.5 m wide
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(step({p}).seen);
  p.width_m = 0.3;  // turns sideways
  TargetEstimate e;
  for (int i = 0; i < 3; ++i) e = step({p});
  ASSERT_TRUE(e.seen);
  const cv::Rect2d truth = personBox(context.calibration, p);
  EXPECT_NEAR(e.box.width, truth.width, 8);
}

// The box follows a squat down, but not a shirt that a bright light washes out: without its
// colours low on the body, with no head above them, the person has not squatted.
TEST_F(StereoPersonTrackerTest, BoxFollowsASquatButNotAShirtWashedOutByLight) {
  auto topAfter = [&](Tracker& t, const SyntheticPerson& first, const SyntheticPerson& then) {
    k = 0;
    t.init(makeFrame(context.calibration, {first}, k), personBox(context.calibration, first), Odometry{});
    for (int i = 0; i < 5; ++i) EXPECT_TRUE(t.update(makeFrame(context.calibration, {first}, ++k), Odometry{}).seen);
    TargetEstimate e;
    for (int i = 0; i < 8; ++i) e = t.update(makeFrame(context.calibration, {then}, ++k), Odometry{});
    EXPECT_TRUE(e.seen);
    return e.box.y;
  };
  SyntheticPerson standing;
  standing.shirt = cv::Scalar(200, 120, 30);
  SyntheticPerson squatting = standing;
  squatting.height_m = 1.2;
  const double standing_top = personBox(context.calibration, standing).y;
  const double squat_top = personBox(context.calibration, squatting).y;
  // Most of the way down (the head above the shirt was learnt standing, in metres).
  EXPECT_GT(topAfter(*tracker, standing, squatting), standing_top + 0.75 * (squat_top - standing_top));

  SyntheticPerson washed_out = standing;
  washed_out.shirt = cv::Scalar(235, 235, 225);
  EXPECT_NEAR(topAfter(*tracker, standing, washed_out), standing_top, 12);
  // Without the head above the shirt the washed-out shirt shrinks the box: the test sees the
  // check work.
  StereoPersonTrackerParams unchecked;
  unchecked.squat_head_share = 0;
  StereoPersonTracker plain(context, unchecked);
  EXPECT_GT(topAfter(plain, standing, washed_out), standing_top + 30);
}

// What the tracker reported over a synthetic walk seen through a given camera.
struct WalkOutcome {
  int frames = 0, seen = 0;
  double max_ground_error_m = 0;  // reported ground-plane position against the truth
  double max_camera_error_m = 0;  // reported camera-frame pelvis against the truth
  double max_centre_error = 0;    // box centre column, shares of the true box width
  double min_iou = 1;
};

// The person walks away and to the right, 3 m to 3.4 m ahead, in scenes ray-cast through the
// calibration's mount; the tracker is told `told` (the true calibration, or a wrong one).
WalkOutcome walk(const StereoCalibration& truth, const StereoCalibration& told) {
  TrackerContext context;
  context.calibration = told;
  auto tracker = makeTracker("stereo", context);
  SyntheticPerson p;
  std::int64_t k = 0;
  tracker->init(testing::makeMountedFrame(truth, {p}, k), testing::mountedPersonBox(truth, p), Odometry{});
  WalkOutcome o;
  for (int i = 1; i <= 20; ++i) {
    p.x_m = 0.01 * i;
    p.z_m = 3.0 + 0.02 * i;
    const TargetEstimate e = tracker->update(testing::makeMountedFrame(truth, {p}, ++k), Odometry{});
    ++o.frames;
    if (!e.seen) continue;
    ++o.seen;
    const Eigen::Vector2d ground = cameraToOdom(e.p_CT, Odometry{}, told.mount);
    const Eigen::Vector2d ground_truth(truth.mount.forward_m + p.z_m, truth.mount.left_m - p.x_m);
    o.max_ground_error_m = std::max(o.max_ground_error_m, (ground - ground_truth).norm());
    const cv::Point3d pelvis = testing::mountedPoint(truth, p, 0.53 * p.height_m);
    o.max_camera_error_m = std::max(o.max_camera_error_m,
                                    (e.p_CT - Eigen::Vector3d(pelvis.x, pelvis.y, pelvis.z)).norm());
    const cv::Rect2d box = testing::mountedPersonBox(truth, p);
    o.max_centre_error = std::max(
        o.max_centre_error, std::abs((e.box.x + 0.5 * e.box.width) - (box.x + 0.5 * box.width)) / box.width);
    const cv::Rect2d clipped_truth = box & cv::Rect2d(0, 0, truth.intrinsics.width, truth.intrinsics.height);
    o.min_iou = std::min(o.min_iou, (e.box & clipped_truth).area() / (e.box | clipped_truth).area());
  }
  return o;
}

std::string describe(const WalkOutcome& o) {
  return ::testing::PrintToString(o.seen) + "/" + ::testing::PrintToString(o.frames) + " seen, ground error " +
         ::testing::PrintToString(o.max_ground_error_m) + " m, camera-frame error " +
         ::testing::PrintToString(o.max_camera_error_m) + " m, centre error " +
         ::testing::PrintToString(o.max_centre_error) + " of the width, IoU >= " + ::testing::PrintToString(o.min_iou);
}

struct MountCase {
  double height_m, forward_m, left_m, pitch_deg;
};

// The camera's height, offsets and pitch come from the calibration: the tracker reports the
// person where the mounted camera sees it, on the floor and in the camera frame.
TEST(StereoPersonTrackerMount, ReportsTheTruePositionFromAnyMount) {
  cv::setNumThreads(1);
  const MountCase cases[] = {{0.4, 0.11, 0.06, 0}, {0.7, 0.11, 0.06, 0}, {1.0, 0.11, 0.06, 0},
                             {1.3, 0.11, 0.06, 0}, {1.0, 0.35, -0.15, 0}, {1.0, 0.11, 0.06, 10},
                             {1.3, 0.11, 0.06, 15}};
  for (const MountCase& m : cases) {
    const CameraMount mount{m.height_m, m.forward_m, m.left_m, m.pitch_deg * std::numbers::pi / 180};
    const StereoCalibration calib = testing::testCalibration(640, 480, mount);
    const WalkOutcome o = walk(calib, calib);
    SCOPED_TRACE(::testing::Message() << "mount height " << m.height_m << " forward " << m.forward_m << " left "
                                      << m.left_m << " pitch " << m.pitch_deg << ": " << describe(o));
    EXPECT_EQ(o.seen, o.frames);
    EXPECT_LT(o.max_ground_error_m, 0.06);
    EXPECT_LT(o.max_camera_error_m, 0.06);
    EXPECT_LT(o.max_centre_error, 0.1);
    EXPECT_GT(o.min_iou, 0.85);
  }
}

// A high camera close up: the legs leave the image as the target walks up to the robot, and
// the track holds on what is left in view (head and shirt).
TEST(StereoPersonTrackerMount, KeepsATargetWhoseLegsLeaveTheImageCloseUp) {
  cv::setNumThreads(1);
  const StereoCalibration calib = testing::testCalibration(640, 480, CameraMount{1.4, 0.11, 0.06, 0});
  TrackerContext context;
  context.calibration = calib;
  auto tracker = makeTracker("stereo", context);
  SyntheticPerson p;
  p.z_m = 2.2;
  std::int64_t k = 0;
  tracker->init(testing::makeMountedFrame(calib, {p}, k), testing::mountedPersonBox(calib, p), Odometry{});
  int seen = 0, frames = 0;
  double max_range_error_m = 0;
  while (p.z_m > 0.85) {
    p.z_m -= 0.04;  // 0.6 m/s
    const TargetEstimate e = tracker->update(testing::makeMountedFrame(calib, {p}, ++k), Odometry{});
    ++frames;
    if (!e.seen) continue;
    ++seen;
    max_range_error_m = std::max(max_range_error_m, std::abs(e.p_CT.z() - p.z_m));
  }
  // By the end the lower body (from 55 % of the box down) is out of the image.
  const cv::Rect2d last = testing::mountedPersonBox(calib, p);
  ASSERT_GT(last.y + 0.55 * last.height, calib.intrinsics.height);
  EXPECT_EQ(seen, frames);
  EXPECT_LT(max_range_error_m, 0.15);
}

// The same scenes with the tracker told the default mount (1 m, level) instead: the test sees
// the mount matter.
TEST(StereoPersonTrackerMount, AWrongMountMisplacesThePerson) {
  cv::setNumThreads(1);
  const MountCase cases[] = {{0.4, 0.11, 0.06, 0}, {1.3, 0.11, 0.06, 15}, {1.0, 0.35, -0.15, 0}};
  for (const MountCase& m : cases) {
    const CameraMount mount{m.height_m, m.forward_m, m.left_m, m.pitch_deg * std::numbers::pi / 180};
    const WalkOutcome o =
        walk(testing::testCalibration(640, 480, mount), testing::testCalibration(640, 480, CameraMount{}));
    SCOPED_TRACE(::testing::Message() << "mount height " << m.height_m << " pitch " << m.pitch_deg << ": "
                                      << describe(o));
    EXPECT_TRUE(o.seen < o.frames || std::max(o.max_ground_error_m, o.max_camera_error_m) > 0.25);
  }
}

// Sizes in the image follow the intrinsics: the same walk is followed as well at a quarter, the
// same and (for a wider 16:9 view) about twice the pixel count.
TEST(StereoPersonTrackerResolution, FollowsEquallyWellAtAnyResolution) {
  cv::setNumThreads(1);
  const cv::Size sizes[] = {{320, 240}, {640, 480}, {1280, 720}};
  for (const cv::Size& size : sizes) {
    const StereoCalibration calib = testing::testCalibration(size.width, size.height);
    const WalkOutcome o = walk(calib, calib);
    SCOPED_TRACE(::testing::Message() << size.width << "x" << size.height << ": " << describe(o));
    EXPECT_EQ(o.seen, o.frames);
    EXPECT_LT(o.max_ground_error_m, 0.1);
    EXPECT_LT(o.max_centre_error, 0.1);
    EXPECT_GT(o.min_iou, 0.85);
  }
}

}  // namespace
}  // namespace followsim
