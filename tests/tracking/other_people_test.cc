#include "tracking/other_people.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace followsim {
namespace {

// Stereo-like noise: range (x, away from the robot at the origin) worse than bearing (y).
const Eigen::Matrix2d kR = Eigen::Vector2d(0.2 * 0.2, 0.05 * 0.05).asDiagonal();
constexpr double kDt = 1.0 / 15;
constexpr double kGate = 13.8;

struct Walk {
  Eigen::Vector2d start, velocity;
  Eigen::Vector2d at(double t) const { return start + t * velocity; }
};

// Runs the target's filter and the other people's tracks over the two walks, with exact
// measurements of both every frame, and checks each frame that the other person's detection is
// claimed (not the target) and the target's is not. Returns the frames where the other
// person's detection lay inside the target's own gate (where the target alone would take it).
int crossInTurn(const Walk& target_walk, const Walk& other_walk, double seconds) {
  GroundKalman target(GroundKalmanParams{3.0});
  OtherPeople others;
  target.init(target_walk.at(0), kR);
  others.predict(0);
  int inside_target_gate = 0;
  for (int k = 1; k * kDt <= seconds; ++k) {
    const double t = k * kDt;
    target.predict(kDt);
    others.predict(t);
    const PersonMeasurement mine{target_walk.at(t), kR}, theirs{other_walk.at(t), kR};
    const double other_d2 = target.mahalanobis2(theirs.p_O, theirs.R_O);
    inside_target_gate += other_d2 < kGate;
    if (k > OtherPeopleParams{}.confirm_hits) {
      EXPECT_TRUE(others.claims(theirs, other_d2)) << "t = " << t;
      EXPECT_FALSE(others.claims(mine, target.mahalanobis2(mine.p_O, mine.R_O))) << "t = " << t;
    }
    target.update(mine.p_O, mine.R_O);
    others.update({theirs}, t, mine.p_O, target);
    EXPECT_EQ(others.tracks().size(), 1u) << "t = " << t;
  }
  return inside_target_gate;
}

TEST(OtherPeople, ACrosserInFrontIsExplainedByItsOwnTrack) {
  // The target walks away at 0.8 m/s; someone crosses 0.5 m in front of it at 1.2 m/s, passing
  // its line at 3 s.
  const Walk target{{3, 0}, {0.8, 0}};
  const Walk crosser{{3 + 0.8 * 3 - 0.5, 1.2 * 3}, {0, -1.2}};
  EXPECT_GT(crossInTurn(target, crosser, 6), 3) << "the crosser never came inside the target's gate: "
                                                   "the test would show nothing";
}

TEST(OtherPeople, ALookAlikeBesideThenPartingKeepsItsOwnTrack) {
  // Side by side 0.7 m apart at 1 m/s, and from 3 s the look-alike bears off to the left.
  const Walk target{{2.5, 0}, {1.0, 0}};
  const Walk beside{{2.5, 0.7}, {1.0, 0}};
  const Walk parting{beside.at(3), {0.8, 0.6}};
  GroundKalman kf(GroundKalmanParams{3.0});
  OtherPeople others;
  kf.init(target.at(0), kR);
  others.predict(0);
  for (int k = 1; k * kDt <= 6; ++k) {
    const double t = k * kDt;
    kf.predict(kDt);
    others.predict(t);
    const PersonMeasurement mine{target.at(t), kR};
    const PersonMeasurement theirs{t < 3 ? beside.at(t) : parting.at(t - 3), kR};
    if (k > OtherPeopleParams{}.confirm_hits) {
      EXPECT_TRUE(others.claims(theirs, kf.mahalanobis2(theirs.p_O, theirs.R_O))) << "t = " << t;
      EXPECT_FALSE(others.claims(mine, kf.mahalanobis2(mine.p_O, mine.R_O))) << "t = " << t;
    }
    kf.update(mine.p_O, mine.R_O);
    others.update({theirs}, t, mine.p_O, kf);
    ASSERT_EQ(others.tracks().size(), 1u) << "t = " << t;
    EXPECT_LT((others.tracks()[0].kalman.position() - theirs.p_O).norm(), 0.15) << "t = " << t;
  }
}

TEST(OtherPeople, TwoCrossersAreAssociatedJointly) {
  // Two people walk towards each other along lines 0.5 m apart, passing at 2 s, inside each
  // other's gates; each track must keep its own person (detections come in the other order).
  const Walk a{{4, 1.6}, {0, -0.8}}, b{{4.5, -1.6}, {0, 0.8}};
  const Walk target{{8, 0}, {0, 0}};
  GroundKalman kf(GroundKalmanParams{3.0});
  kf.init(target.at(0), kR);
  OtherPeople others;
  others.predict(0);
  others.update({{a.at(0), kR}, {b.at(0), kR}}, 0, target.at(0), kf);
  ASSERT_EQ(others.tracks().size(), 2u);
  for (int k = 1; k * kDt <= 4; ++k) {
    const double t = k * kDt;
    kf.predict(kDt);
    others.predict(t);
    others.update({{b.at(t), kR}, {a.at(t), kR}}, t, target.at(t), kf);
    ASSERT_EQ(others.tracks().size(), 2u) << "t = " << t;
  }
  // Track 0 started on a: it must still be on a.
  EXPECT_LT((others.tracks()[0].kalman.position() - a.at(4)).norm(), 0.2);
  EXPECT_LT((others.tracks()[1].kalman.position() - b.at(4)).norm(), 0.2);
}

TEST(OtherPeople, StartsTracksOnlyBesideASeenTargetAndAwayFromIt) {
  GroundKalman kf(GroundKalmanParams{3.0});
  const Eigen::Vector2d target(3, 0);
  kf.init(target, kR);
  OtherPeople others;
  others.predict(0);
  // Unseen target: a detection starts nothing (it may be the target itself).
  others.update({{{3, 2}, kR}}, 0, std::nullopt, kf);
  EXPECT_TRUE(others.tracks().empty());
  // Next to the target (a second placement on it), or inside its gate: nothing either.
  others.update({{{3.2, 0}, kR}, {{3.5, 0.1}, kR}}, 0, target, kf);
  EXPECT_TRUE(others.tracks().empty());
  // Away from it: a track.
  others.update({{{3, 2}, kR}}, 0, target, kf);
  EXPECT_EQ(others.tracks().size(), 1u);
  // The same person seen twice in one frame is one track.
  others.update({{{5, -2}, kR}, {{5.1, -2}, kR}}, 0, target, kf);
  EXPECT_EQ(others.tracks().size(), 2u);
}

TEST(OtherPeople, SaysWhetherATrackIsWithinARadius) {
  GroundKalman kf(GroundKalmanParams{3.0});
  kf.init({3, 0}, kR);
  OtherPeople others;
  others.predict(0);
  EXPECT_FALSE(others.anyWithin({3, 2}, 1.0));  // no tracks at all
  others.update({{{3, 2}, kR}}, 0, Eigen::Vector2d(3, 0), kf);
  ASSERT_EQ(others.tracks().size(), 1u);
  EXPECT_TRUE(others.anyWithin({3.5, 2.5}, 1.0));   // 0.71 m away
  EXPECT_FALSE(others.anyWithin({3.5, 2.5}, 0.5));
  EXPECT_FALSE(others.anyWithin({3, 0}, 1.0));      // 2 m away
}

TEST(OtherPeople, DropsTracksUnseenForTheTimeoutOrMergedWithTheTarget) {
  OtherPeopleParams params;
  GroundKalman kf(params.kalman);
  kf.init({3, 0}, kR);
  OtherPeople others(params);
  others.predict(0);
  others.update({{{3, 2}, kR}, {{6, -2}, kR}}, 0, Eigen::Vector2d(3, 0), kf);
  ASSERT_EQ(others.tracks().size(), 2u);
  // The second one is seen again; the first is not, and goes after the timeout.
  for (double t = kDt; t < params.timeout_s + 0.2; t += kDt) {
    others.predict(t);
    others.update({{{6, -2}, kR}}, t, Eigen::Vector2d(3, 0), kf);
  }
  ASSERT_EQ(others.tracks().size(), 1u);
  EXPECT_LT((others.tracks()[0].kalman.position() - Eigen::Vector2d(6, -2)).norm(), 0.05);
  // A track that reaches the seen target is the target: gone.
  const double t = params.timeout_s + 0.3;
  others.predict(t);
  others.update({{{3.1, 0}, kR}}, t, Eigen::Vector2d(3.1, 0), kf);
  others.update({}, t, Eigen::Vector2d(6.1, -2), kf);
  EXPECT_TRUE(others.tracks().empty());
}

TEST(OtherPeople, KeepsATrackThatPassesTheTargetMovingOtherwise) {
  // The target walks away at 0.8 m/s; someone crosses at 1.3 m/s passing 0.15 m in front of it
  // at 2 s, seen every frame. Within merge_m of the target but moving unlike it: not the target.
  OtherPeopleParams params;
  const Walk target_walk{{3, 0}, {0.8, 0}};
  const Walk crosser{{3 + 0.8 * 2 - 0.15, 1.3 * 2}, {0, -1.3}};
  GroundKalman target(params.kalman);
  target.init(target_walk.at(0), kR);
  OtherPeople others(params);
  others.predict(0);
  bool came_near = false;
  for (int k = 1; k * kDt <= 2.5; ++k) {
    const double t = k * kDt;
    target.predict(kDt);
    others.predict(t);
    target.update(target_walk.at(t), kR);
    // The crosser's first detection must start its track beside the seen target.
    others.update({{crosser.at(t), kR}}, t, target_walk.at(t), target);
    if (k == 1) continue;
    ASSERT_EQ(others.tracks().size(), 1u) << "t = " << t;
    came_near = came_near || (others.tracks()[0].kalman.position() - target_walk.at(t)).norm() < params.merge_m;
  }
  EXPECT_TRUE(came_near) << "the track never came within merge_m: the test would show nothing";
  EXPECT_LT((others.tracks()[0].kalman.position() - crosser.at(2.5)).norm(), 0.2);
}

// The target's filter at (3, 0), seen there beside one other person standing at p, whose track
// has been seen in confirm_hits frames, the last at time 0.
struct OneOtherTrack {
  OtherPeopleParams params;
  GroundKalman kf{params.kalman};
  OtherPeople others{params};
  explicit OneOtherTrack(const Eigen::Vector2d& p) {
    kf.init({3, 0}, kR);
    for (int k = params.confirm_hits - 1; k >= 0; --k) {
      others.predict(-k * kDt);
      others.update({{p, kR}}, -k * kDt, Eigen::Vector2d(3, 0), kf);
    }
  }
};

TEST(OtherPeople, AFreshTrackClaimsNothingUntilConfirmed) {
  // The target stands at (3, 0), tracked for a second; someone steps in 1 m in front of it and
  // is seen once. The next frame the target's detection reads nearer (partly hidden, its range
  // pulled towards the other's), and the new track's filter, wide from its single start,
  // explains it better than the target's settled one.
  OtherPeopleParams params;
  GroundKalman kf(params.kalman);
  kf.init({3, 0}, kR);
  for (int k = 1; k <= 15; ++k) {
    kf.predict(kDt);
    kf.update({3, 0}, kR);
  }
  const PersonMeasurement in_front{{2, 0}, kR};
  OtherPeople others(params);
  others.predict(0);
  others.update({in_front}, 0, Eigen::Vector2d(3, 0), kf);
  ASSERT_EQ(others.tracks().size(), 1u);
  kf.predict(kDt);
  others.predict(kDt);
  const PersonMeasurement pulled{{2.45, 0}, kR};
  const double target_d2 = kf.mahalanobis2(pulled.p_O, pulled.R_O);
  const double track_d2 = others.tracks()[0].kalman.mahalanobis2(pulled.p_O, pulled.R_O);
  ASSERT_LT(track_d2, target_d2) << "the track must explain it better, or the test shows nothing";
  ASSERT_LT(track_d2, params.gate_chi2);
  EXPECT_FALSE(others.claims(pulled, target_d2));
  // Seen where it stands in confirm_hits frames, it claims what stands there.
  for (int k = 1; k < params.confirm_hits; ++k) {
    EXPECT_FALSE(others.claims(in_front, 100)) << "frame " << k;
    EXPECT_FALSE(others.claimsOutright(in_front)) << "frame " << k;
    others.update({in_front}, k * kDt, Eigen::Vector2d(3, 0), kf);
    others.predict((k + 1) * kDt);
  }
  EXPECT_TRUE(others.claims(in_front, 100));
  EXPECT_TRUE(others.claimsOutright(in_front));
}

TEST(OtherPeople, ATrackUnseenForAWhileClaimsNothing) {
  OneOtherTrack f({3, 2});
  const OtherPeopleParams& params = f.params;
  OtherPeople& others = f.others;
  ASSERT_EQ(others.tracks().size(), 1u);
  const PersonMeasurement there{{3, 2}, kR};
  const double t_fresh = 0.5 * params.claim_seen_s, t_stale = params.claim_seen_s + kDt;
  ASSERT_LT(t_stale, params.timeout_s);
  others.predict(t_fresh);
  EXPECT_TRUE(others.claims(there, 100));
  others.predict(t_stale);
  ASSERT_EQ(others.tracks().size(), 1u);
  ASSERT_LT(others.tracks()[0].kalman.mahalanobis2(there.p_O, there.R_O), params.gate_chi2);
  EXPECT_FALSE(others.claims(there, 100));
}

TEST(OtherPeople, ALostTargetIsNotFoundWhereAnotherPersonStands) {
  OneOtherTrack f({3, 2});
  const OtherPeopleParams& params = f.params;
  OtherPeople& others = f.others;
  // Unseen for a while: its gate has grown to hold points well away from it.
  others.predict(0.6);
  ASSERT_EQ(others.tracks().size(), 1u);
  const PersonMeasurement at_it{{3.1, 2.1}, kR}, away{{3.6, 2}, kR};
  ASSERT_LT(others.tracks()[0].kalman.mahalanobis2(away.p_O, away.R_O), params.gate_chi2);
  EXPECT_TRUE(others.claimsOutright(at_it));
  EXPECT_FALSE(others.claimsOutright(away));
}

TEST(OtherPeople, AnUnseenTargetsOwnDetectionDoesNotFeedAnotherTrack) {
  OneOtherTrack f({3, 1.5});
  const OtherPeopleParams& params = f.params;
  GroundKalman& kf = f.kf;
  OtherPeople& others = f.others;
  ASSERT_EQ(others.tracks().size(), 1u);
  // Both filters coast; the target is not seen this frame, and a detection lies nearer its
  // prediction than the other track's, though inside that track's gate too.
  const double t = 0.4;
  kf.predict(t);
  others.predict(t);
  const PersonMeasurement target_like{{3, 0.6}, kR};
  ASSERT_LT(others.tracks()[0].kalman.mahalanobis2(target_like.p_O, target_like.R_O), params.gate_chi2);
  others.update({target_like}, t, std::nullopt, kf);
  ASSERT_EQ(others.tracks().size(), 1u);
  EXPECT_LT(others.tracks()[0].last_seen_s, t);
  // Nearer the other track: that person's.
  others.update({{{3, 1.45}, kR}}, t, std::nullopt, kf);
  EXPECT_EQ(others.tracks()[0].last_seen_s, t);
}

}  // namespace
}  // namespace followsim
