#pragma once
// The body of a simulated person: 13 rigid parts, their sizes from the person's height, their
// world poses from a PersonState (forward kinematics of a scripted gait), and the MJCF that
// gives each part a mocap body with coloured geoms.
//
// Part frames. Every part's frame has, in the upright standing pose, the same axes as the person
// frame: x forward (the heading), y to the person's left, z up. Its origin is the part's proximal
// joint:
//   pelvis      midpoint between the hip joints        torso  lumbar joint, top of the pelvis
//   head        neck base (top of the torso)           upper arm  shoulder joint
//   lower arm   elbow (the part includes the hand)     thigh  hip joint
//   shin        knee                                   foot   ankle joint
// Torso and head extend along +z from their origin; arms and legs hang along -z; the foot
// reaches forward along +x from the heel (behind the ankle) to the toe, its sole at
// z = -ankle_height_m.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "sim/person_script.h"
#include "sim/scene_config.h"

namespace followsim {

enum class PersonPart : int {
  kPelvis,
  kTorso,
  kHead,
  kUpperArmL,
  kLowerArmL,
  kUpperArmR,
  kLowerArmR,
  kThighL,
  kShinL,
  kFootL,
  kThighR,
  kShinR,
  kFootR,
};
inline constexpr int kPartCount = 13;

// Lower-case name used in MJCF body and geom names ("pelvis", "upper_arm_l", "foot_r", ...).
const char* partName(PersonPart part);

// Segment lengths and radii in metres. fromHeight() scales anthropometric fractions of height
// (Winter, Biomechanics and Motor Control of Human Movement, segment-length diagram): hip joint
// 0.530 H, knee 0.285 H, ankle 0.039 H, shoulder 0.818 H, chin 0.870 H, upper arm 0.186 H,
// forearm 0.146 H, hand 0.108 H, foot 0.152 H long and 0.055 H wide, shoulders 0.259 H wide,
// hips 0.191 H wide. Girths are rounded values for a slim adult in everyday clothes.
struct PersonShape {
  double height_m = 1.75;
  // Legs.
  double hip_height_m = 0;       // hip joint above the floor, standing
  double hip_half_width_m = 0;   // hip joint from the mid-sagittal plane
  double thigh_length_m = 0;     // hip to knee
  double shin_length_m = 0;      // knee to ankle
  double ankle_height_m = 0;     // ankle joint above the sole
  double foot_length_m = 0;      // heel to toe
  double heel_length_m = 0;      // heel behind the ankle joint
  double foot_half_width_m = 0;
  double thigh_radius_m = 0;     // one capsule from the hip to the knee
  double shin_radius_m = 0;      // one capsule from the knee to the ankle
  // Trunk.
  Eigen::Vector3d pelvis_semi_axes_m{0, 0, 0};  // ellipsoid, centred pelvis_centre_z_m above the hips
  double pelvis_centre_z_m = 0;
  double lumbar_above_hip_m = 0;  // torso origin above the pelvis origin
  double torso_length_m = 0;      // lumbar joint to neck base
  Eigen::Vector3d torso_semi_axes_m{0, 0, 0};  // one ellipsoid, waist to shoulders
  double torso_centre_z_m = 0;    // above the lumbar joint
  // Arms.
  double shoulder_half_width_m = 0;  // shoulder joint from the mid-sagittal plane
  double shoulder_below_neck_m = 0;  // shoulder joint below the neck base
  double upper_arm_length_m = 0;
  double forearm_length_m = 0;
  double hand_length_m = 0;
  double upper_arm_radius_m = 0;
  double forearm_radius_m = 0;  // one capsule from the elbow to the fingertips
  // Head.
  double neck_length_m = 0;   // neck base to chin level
  // Head and neck as one ellipsoid: its lower end is the neck, its top at height_m standing.
  Eigen::Vector3d head_semi_axes_m{0, 0, 0};
  double head_centre_z_m = 0;  // above the neck base

  // Throws std::invalid_argument unless 0.5 m <= height_m <= 2.5 m.
  static PersonShape fromHeight(double height_m);
};

// A part's pose in the world frame: the position of its origin and its orientation.
struct PartPose {
  Eigen::Vector3d pos{0, 0, 0};
  Eigen::Quaterniond quat{1, 0, 0, 0};
};
using PersonPose = std::array<PartPose, kPartCount>;

// Forward kinematics in the world frame, indexed by PersonPart. The gait (hip, knee and foot
// angles from normal-gait curves, opposite arm swing of +-25 deg, pelvis yaw) scales with the
// stride at state.speed_mps and fades to nothing below about 0.4 m/s, so a standing person
// stands straight. The pelvis height is chosen so the lowest point of the soles touches z = 0.
// A squat flexes hips about 100 deg and knees 130 deg with flat feet, leans the torso forward and
// moves the pelvis back so the feet stay at state.position.
PersonPose posePerson(const PersonShape& shape, const PersonState& state);

// World position of the pelvis origin (midpoint between the hip joints).
inline Eigen::Vector3d pelvisPosition(const PersonPose& pose) {
  return pose[static_cast<int>(PersonPart::kPelvis)].pos;
}

// About 45 points spread along the centre lines of all parts, in the world frame (for visibility:
// project them and look them up in the instance mask). The order is fixed for a given shape.
std::vector<Eigen::Vector3d> skeletonSamplePoints(const PersonShape& shape, const PersonPose& pose);

// A <worldbody>-level MJCF fragment: one body "PREFIX_part" with mocap="true" per part, placed at
// the pose of PersonScript(config).at(0), with geoms named PREFIX_part or PREFIX_part_N in the
// part frame, coloured from config.clothes. Every geom costs a draw call in each render pass (on
// llvmpipe about 45 us whatever its shape), so each part is one geom, plus the hair on the head
// (PREFIX_head_1): 14 geoms a person. Colours: torso and upper arms shirt; pelvis, thighs and
// shins pants; head, forearms and hands skin (sleeves end at the elbow); hair; shoes. Geoms have contype 0, conaffinity 2 (the robot's
// contype bit 2 touches them; people touch neither each other nor the floor) and group 2.
// Throws std::invalid_argument for an invalid height or path (see PersonScript).
std::string personMjcf(const PersonConfig& config, const std::string& name_prefix);

// The <asset>-level MJCF the person's textured clothes need: a texture and a material
// "PREFIX_shirt" / "PREFIX_pants" for each of config.clothes.shirt_texture / pants_texture that
// is set (the material's texture carries the colours; personMjcf then names the material instead
// of an rgba). Empty when the clothes have no textures.
std::string personAssetsMjcf(const PersonConfig& config, const std::string& name_prefix);
// One texture "NAME_tex" and material "NAME" for `texture`, or "" when texture.builtin is empty.
std::string textureMaterialMjcf(const SurfaceTexture& texture, const std::string& name);

}  // namespace followsim
