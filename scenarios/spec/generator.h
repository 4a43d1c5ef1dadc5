#pragma once
// Procedural scenarios: `followsim generate` writes ordinary scenario YAML (scenarios/spec/spec.h)
// from a template, a world and a seed, so run, regress, dataset and sweeps take the files
// unchanged.
//
// Every draw comes from one std::mt19937_64 seeded with the seed (its output sequence is fixed by
// the C++ standard), mapped to [0, 1) by our own code, never through std::*_distribution, so the
// same (template, world, seed, options) gives a byte-identical file on every platform.
//
// A scene is drawn whole and checked against the world's static geometry (sim/static_geometry.h,
// compiled from models/worlds/<world>.xml) with the scenario loader's own check
// (scenarios/spec/scene_clearance.h): the robot's start (kRobotRadiusM), every person's start and
// every straight walk of every path (bodyRadiusM(height)) must keep clear of walls, pillars and
// furniture; the target's route keeps a further kWallMarginM so the robot can follow
// it. A scene that fails is drawn again from the same generator state (at most kSceneAttempts
// times), so the result is still a function of the seed alone.
//
// What every template draws (GeneratorRanges): the camera's mount height and baseline, the
// robot's start in the world's start area with the target kTargetAheadMinM..MaxM ahead of it, the
// target's height, clothes, walking speed and a route of straight walks with turns, up to
// kMaxBystanders people in other clothes walking routes of their own well away from the target's,
// and the template's event, placed on the target's timeline so that it happens in view. Each file
// names the template, seed and split in `generated:` with every drawn number in `params:` (names
// carry their units), says in `description:` what happens, and sets `expect:` bounds a good
// follower meets (no identity switch, no collision, never nearer the target than
// kExpectMinDistanceM).

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/spec/scene_clearance.h"  // kRobotRadiusM, bodyRadiusM and the check itself

namespace followsim {

// The fixed split of seeds: tune only on train seeds; test seeds are for reporting and no tuning
// may look at them; any other seed is "other".
struct SeedSplit {
  static constexpr std::uint64_t kTrainFirst = 1, kTrainLast = 99'999;
  static constexpr std::uint64_t kTestFirst = 1'000'001, kTestLast = 1'099'999;
};
// "train", "test" or "other".
std::string splitOfSeed(std::uint64_t seed);
// The index-th seed (from 0) of split "train" or "test". Throws std::invalid_argument for another
// split name or an index past the split's end.
std::uint64_t splitSeed(const std::string& split, std::uint64_t index);
// How many seeds split "train" or "test" holds (throws like splitSeed).
std::uint64_t splitSize(const std::string& split);

// The ranges every template draws from (closed intervals; uniform unless said otherwise).
struct GeneratorRanges {
  // Camera: optical centres above the floor, and the stereo baseline. GeneratorOptions::
  // fixed_camera keeps kFixedMount/kFixedBaseline (what the stereo tracker is tuned for) instead;
  // the scene is otherwise the same draw.
  static constexpr double kMountHeightMinM = 0.4, kMountHeightMaxM = 1.5;
  static constexpr double kBaselineMinM = 0.06, kBaselineMaxM = 0.3;
  static constexpr double kFixedMountHeightM = 1.0, kFixedBaselineM = 0.12;
  // The target stands this far ahead of the robot (a straight line of sight) at the start.
  static constexpr double kTargetAheadMinM = 1.5, kTargetAheadMaxM = 2.5;
  static constexpr double kFollowDistanceMinM = 1.4, kFollowDistanceMaxM = 1.8;
  static constexpr double kHeightMinM = 1.6, kHeightMaxM = 1.9;        // adults
  static constexpr double kSpeedMinMps = 0.7, kSpeedMaxMps = 1.1;      // the target's walking speed
  static constexpr double kStartWaitMinS = 0.5, kStartWaitMaxS = 1.5;  // before the target sets off
  // The route: straight walks of this length, each turning by at most kTurnMaxDeg from the one
  // before, until the target has walked kWalkMinS..kWalkMaxS (room: kRoomWalk*), in at most
  // kMaxRouteLegs legs.
  static constexpr double kLegMinM = 1.5, kLegMaxM = 5.0;
  static constexpr double kTurnMaxDeg = 75;
  static constexpr double kWalkMinS = 12, kWalkMaxS = 20;
  static constexpr double kRoomWalkMinS = 8, kRoomWalkMaxS = 12;
  // The room is small: shorter legs and sharper turns, so routes loop round the furniture.
  static constexpr double kRoomLegMinM = 1.2, kRoomTurnMaxDeg = 110;
  // Routes shorter than this (in all) are drawn again.
  static constexpr double kMinRouteM = 6, kRoomMinRouteM = 4;
  static constexpr int kMaxRouteLegs = 10;
  // A leg keeps this far from the route's earlier legs (not the one before it): no loops back to
  // where the robot following it is.
  static constexpr double kRouteSelfClearM = 1.5;
  // Clothes: HSV value and saturation of shirts and trousers; people in "other" clothes differ
  // from the target's shirt by at least kOtherHueMinDeg of hue.
  static constexpr double kShirtValueMin = 0.35, kShirtValueMax = 0.9, kShirtSaturationMin = 0.45;
  static constexpr double kPantsValueMin = 0.1, kPantsValueMax = 0.45, kPantsSaturationMax = 0.5;
  static constexpr double kOtherHueMinDeg = 60;
  // Bystanders: how many (hall, hallway, room), their speed, and how far their routes keep from
  // the target's route and the robot's start.
  static constexpr int kMaxBystandersHall = 2, kMaxBystandersHallway = 1, kMaxBystandersRoom = 1;
  static constexpr double kBystanderClearOfTargetM = 1.5;
  // Scenario length: the target's script plus kTailS, at least kMinDurationS, at most kMaxDurationS.
  static constexpr double kTailS = 2.0, kMinDurationS = 15, kMaxDurationS = 30;
};

// Per-template ranges.
struct CrossingRanges {  // crossing_other, crossing_same, mixture
  static constexpr int kMinCrossers = 1, kMaxCrossers = 2;
  // When the crosser passes the target's line of sight, s after the target sets off, at least
  // kSpacingS apart and kEndMarginS before the target's script ends.
  static constexpr double kFirstS = 4, kSpacingS = 4, kEndMarginS = 2;
  // Where it crosses: this far behind the target along its route (between it and the robot).
  static constexpr double kBehindTargetMinM = 0.4, kBehindTargetMaxM = 0.7;
  // The crossing keeps this far (centre to line) from where the robot following at its follow
  // distance will be, so the crosser does not walk into it.
  static constexpr double kClearOfRobotM = 0.9;
  // Where it stops after crossing is at least this far from the rest of the target's route.
  static constexpr double kEndClearOfRouteM = 1.0;
  // From this far to the side, to as far on the other (shortened until clear of the walls).
  static constexpr double kSideMinM = 1.2, kSideMaxM = 3.5;
  static constexpr double kSpeedMinMps = 0.9, kSpeedMaxMps = 1.4;
  // crossing_same: `clothes: same_as target` and the target's height within this.
  static constexpr double kSameHeightJitterM = 0.02;
};
struct PersonOcclusionRanges {  // occlusion_person_partial (a child), occlusion_person_full (an adult)
  static constexpr double kChildHeightMinM = 1.05, kChildHeightMaxM = 1.3;
  static constexpr double kAdultHeightMinM = 1.65, kAdultHeightMaxM = 1.9;
  // The target waits at its start; the occluder sets off kArriveAfter* after the start from kSide*
  // to the side, stops this far in front of the target (towards the robot), faces the robot for
  // kStand*, and walks on; the target then walks its route.
  static constexpr double kGapMinM = 0.45, kGapMaxM = 0.8;
  static constexpr double kStandMinS = 2.5, kStandMaxS = 4.5;
  // An adult hides the target completely: briefly, under the trackers' and follower's 1.5 s
  // lost timeouts, as a person stepping past would.
  static constexpr double kFullStandMinS = 0.8, kFullStandMaxS = 1.4;
  static constexpr double kSideMinM = 1.5, kSideMaxM = 3.0;
  static constexpr double kArriveAfterMinS = 0.5, kArriveAfterMaxS = 1.5;
  // Room for the occluder: the target starts further ahead, the robot follows further back and
  // holds its place while the target is hidden (last_seen_stop = follow_distance).
  static constexpr double kTargetAheadMinM = 2.2, kTargetAheadMaxM = 2.6;
  static constexpr double kFollowDistanceMinM = 2.0, kFollowDistanceMaxM = 2.5;
};
struct PillarOcclusionRanges {  // occlusion_pillar
  // Occluders: static geoms at least this tall and at most this wide (a pillar, a door leaf, a
  // tall piece of furniture); the robot waits kRobot* from its centre, the target walks across
  // kBehind* behind it from kSide* to one side to as far on the other, then walks on.
  static constexpr double kMinTopM = 0.9, kMaxWidthM = 1.6;
  static constexpr double kRobotMinM = 1.2, kRobotMaxM = 2.0;
  static constexpr double kBehindMinM = 0.5, kBehindMaxM = 1.2;
  static constexpr double kSideMinM = 1.0, kSideMaxM = 1.8;
  static constexpr double kSpeedMinMps = 0.6, kSpeedMaxMps = 0.9;
  // The 2-D line of sight from the robot's start to the target's centre must be blocked this long.
  static constexpr double kMinHiddenS = 0.5;
  static constexpr double kLastSeenStopM = 2.5;  // the robot holds its place while it is hidden
};
struct SideBySideRanges {  // side_by_side_same
  static constexpr double kApartMinM = 0.6, kApartMaxM = 0.9;  // centre to centre
  static constexpr double kTogetherMinM = 4, kTogetherMaxM = 8;  // walked together before parting
  static constexpr double kRoomTogetherMinM = 2.5, kRoomTogetherMaxM = 4;
  static constexpr double kPartTurnMinDeg = 25, kPartTurnMaxDeg = 60;  // the look-alike bears off
  static constexpr double kPartLegMinM = 3, kPartLegMaxM = 6;
};
struct SquatRanges {  // squatting, mixture
  static constexpr int kMinSquats = 1, kMaxSquats = 2;
  static constexpr double kDownMinS = 1.5, kDownMaxS = 3.0;   // the squat, down and up
  static constexpr double kPauseMinS = 0.5, kPauseMaxS = 1.5;  // standing before and after
};
struct TurnRanges {  // turning_sideways, mixture
  // Stops and turns by one of +-90 degrees (side-on) or 180 (facing the robot), stands, turns back.
  static constexpr double kStandMinS = 2.0, kStandMaxS = 4.0;
  static constexpr double kRateMinDps = 80, kRateMaxDps = 140;
};
struct LightRanges {  // illumination, mixture
  static constexpr double kChangeAtMinS = 4, kChangeAtMaxS = 9;
  static constexpr double kDimMin = 0.25, kDimMax = 0.5;        // or brighter: kBrightMin..Max
  static constexpr double kBrightMin = 1.5, kBrightMax = 2.0;
  static constexpr double kBrightChance = 0.25;
  static constexpr double kHoldMinS = 4, kHoldMaxS = 8;          // before the lights come back
};
struct LeaveViewRanges {  // leaving_view
  // The target walks kAway* away (room: kRoomAway*), steps kSide* to one side, hurries back past
  // the robot at kPass* and stops kBehind* behind where the robot stands (about the follow
  // distance from it), faster than this robot (turning at most kRobotTurnRadps) can turn, so it
  // leaves the image; it stands kWait* while the robot turns round, then walks on kOn* (room:
  // kRoomOn*) the way it came. A draw whose target would not leave the image for at least
  // kMinOutOfViewS (a robot standing at the follow distance behind the turn, turning at the
  // cap) is drawn again.
  static constexpr double kAwayMinM = 3, kAwayMaxM = 5;
  static constexpr double kSideMinM = 0.9, kSideMaxM = 1.4;
  static constexpr double kSideShortestM = 0.8;  // shortened down to this where walls are nearer
  static constexpr double kPassMinMps = 1.2, kPassMaxMps = 1.5;
  static constexpr double kBehindMinM = 0.6, kBehindMaxM = 1.2;
  static constexpr double kWaitMinS = 4, kWaitMaxS = 6;
  static constexpr double kOnMinM = 3, kOnMaxM = 5;
  static constexpr double kOnShortestM = 1;  // shortened down to this where walls are nearer
  static constexpr double kRoomAwayMinM = 1.5, kRoomAwayMaxM = 2.5, kRoomOnMinM = 1, kRoomOnMaxM = 2;
  static constexpr double kRobotTurnRadps = 0.3;
  static constexpr double kMinOutOfViewS = 0.7;
};
struct MixtureRanges {  // mixture: a crossing plus each of these with this chance
  static constexpr double kSquatChance = 0.5, kTurnChance = 0.5, kLightChance = 0.5;
};

struct GeneratorOptions {
  // Keep the camera at GeneratorRanges::kFixedMountHeightM and kFixedBaselineM (the stereo
  // tracker's tuning) instead of the drawn values; everything else is drawn as without it.
  bool fixed_camera = false;
};

// The template names, in a fixed order.
const std::vector<std::string>& generatorTemplates();
// The worlds a template can be drawn in (models/worlds/<world>.xml).
const std::vector<std::string>& generatorWorlds();

// Whether a template can be drawn in a world: occlusion_pillar needs a tall, narrow static geom
// with room to walk behind it (hall: its pillars; hallway: the lobby's pillar_occluder), which the
// room lacks (its furniture stands against walls or round the table).
bool templateAvailable(const std::string& template_name, const std::string& world);

// The scenario YAML of (template, world, seed). Throws std::invalid_argument for an unknown
// template or world or one not available there, std::runtime_error when no valid scene was found
// in kSceneAttempts draws.
std::string generateScenario(const std::string& template_name, const std::string& world,
                             std::uint64_t seed, const GeneratorOptions& options = {});
// "<template>_<world>_<seed>": the scenario's name and file stem (letters, digits, '_').
std::string generatedName(const std::string& template_name, const std::string& world,
                          std::uint64_t seed);

// Scenes drawn before generateScenario gives up.
inline constexpr int kSceneAttempts = 200;
// Further clearance the target's route keeps from walls, so the robot following it fits.
inline constexpr double kWallMarginM = 0.3;
// `expect: following: min_distance_min`.
inline constexpr double kExpectMinDistanceM = 0.5;

}  // namespace followsim
