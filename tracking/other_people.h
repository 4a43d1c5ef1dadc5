#pragma once
// Ground-plane tracks of the people near the target who are not the target (crossers,
// look-alikes, bystanders), each with its own constant-velocity filter in the odometry frame. A
// person in the target's clothes cannot be told from the target by colour; where each person is
// and how each moves can. So a detection that one of these tracks explains better than the
// target's own filter does is that person, not the target, and the target tracker leaves it alone
// (the target coasts behind a crosser instead of following it off).
//
// Tracks start only from people seen at the same time as the target and away from it, so that the
// target itself never gets a second track; detections are associated with the tracks jointly (a
// global assignment over Mahalanobis distances) each frame.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "tracking/ground_kalman.h"

namespace followsim {

struct OtherPeopleParams {
  GroundKalmanParams kalman{3.0};  // people stop, start and sway, as the target's filter
  double gate_chi2 = 13.8;         // Mahalanobis gate (99.9 % for 2 degrees of freedom)
  double timeout_s = 1.0;          // a track unseen this long is dropped
  double spawn_separation_m = 0.6; // a new track starts only this far from the seen target
  double duplicate_m = 0.4;        // a detection this near a track's position is that person again
  double merge_m = 0.3;            // a track this near the seen target is the target: dropped,
  double passing_speed_mps = 1.0;  // ... unless its velocity differs from the target's by this,
  double passing_chi2 = 9.21;      // ... significantly (99 % for 2 degrees of freedom),
  double passing_seen_s = 0.25;    // ... and it was seen within this: someone passing
  double claim_seen_s = 0.5;       // a track unseen longer claims nothing from a tracked target
  int confirm_hits = 3;            // a track claims nothing until seen in this many frames (one
                                   // detection is no track: its filter's wide start gates all)
  int max_tracks = 8;
};

// One detection of a person, as a ground-plane position with its covariance (odometry frame).
struct PersonMeasurement {
  Eigen::Vector2d p_O{0, 0};
  Eigen::Matrix2d R_O = Eigen::Matrix2d::Identity();
};

class OtherPeople {
 public:
  struct Track {
    GroundKalman kalman;
    double last_seen_s = 0;
    int hits = 1;  // frames seen in, the first included
  };

  explicit OtherPeople(const OtherPeopleParams& params = {}) : params_(params) {}

  // Advances every track to stamp_s and drops those unseen for longer than the timeout.
  void predict(double stamp_s);
  // Whether one of the confirmed tracks (seen in confirm_hits frames) seen lately explains m
  // better than the target does: m lies inside that track's gate, nearer it (Mahalanobis) than
  // target_d2, m's squared Mahalanobis distance from the target's prediction. Uses the tracks as
  // predicted for this frame.
  bool claims(const PersonMeasurement& m, double target_d2) const;
  // Whether m is a confirmed track's person without a target to compare with (the target lost):
  // m lies inside that track's gate and within duplicate_m of its position.
  bool claimsOutright(const PersonMeasurement& m) const;
  // Whether a track's position lies within radius_m of p_O.
  bool anyWithin(const Eigen::Vector2d& p_O, double radius_m) const;
  // This frame's detections of people other than the target: associated with the tracks jointly;
  // a detection left over that is no track's duplicate starts a track when the target was seen
  // this frame at target_p_O (and the detection is away from it and outside the target's gate).
  // With the target unseen, a detection nearer the target's prediction than a track's (it may be
  // the target) is not that track's. A track that has come within merge_m of the seen target is
  // dropped, unless it passes the target (seen lately, moving clearly otherwise).
  void update(const std::vector<PersonMeasurement>& detections, double stamp_s,
              const std::optional<Eigen::Vector2d>& target_p_O, const GroundKalman& target);
  void clear() { tracks_.clear(); }

  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  bool confirmed(const Track& t) const { return t.hits >= params_.confirm_hits; }

  OtherPeopleParams params_;
  std::vector<Track> tracks_;
  double stamp_s_ = 0;
};

}  // namespace followsim
