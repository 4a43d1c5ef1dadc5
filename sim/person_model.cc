#include "sim/person_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace followsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond rotX(double a) { return Quaterniond(AngleAxisd(a, Vector3d::UnitX())); }
Quaterniond rotY(double a) { return Quaterniond(AngleAxisd(a, Vector3d::UnitY())); }
Quaterniond rotZ(double a) { return Quaterniond(AngleAxisd(a, Vector3d::UnitZ())); }

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// Sagittal joint angles (degrees) over one gait cycle of one leg, heel strike at 0, toe-off near
// 0.62, keyed every 10 % and rounded from Winter's normal-cadence curves. The foot angle is the
// sole's pitch against the floor (toes up positive), which keeps the stance foot flat from 10 % to
// 40 % and rolls it over the toes to toe-off.
constexpr int kGaitKeys = 10;
constexpr double kHipFlexDeg[kGaitKeys] = {22, 20, 12, 4, -4, -10, -6, 8, 20, 25};
constexpr double kKneeFlexDeg[kGaitKeys] = {4, 15, 16, 8, 5, 10, 35, 58, 50, 20};
constexpr double kFootPitchDeg[kGaitKeys] = {15, 0, 0, 0, -5, -20, -50, -30, -5, 10};

// Periodic Catmull-Rom interpolation of a keyed gait curve at phase (cycles).
double gaitCurve(const double (&keys)[kGaitKeys], double phase) {
  double u = (phase - std::floor(phase)) * kGaitKeys;
  const int i1 = static_cast<int>(u) % kGaitKeys;
  u -= std::floor(u);
  const double p0 = keys[(i1 + kGaitKeys - 1) % kGaitKeys], p1 = keys[i1];
  const double p2 = keys[(i1 + 1) % kGaitKeys], p3 = keys[(i1 + 2) % kGaitKeys];
  return 0.5 * (2 * p1 + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u +
                (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u);
}

// Part poses in the person frame (origin on the floor under the pelvis, x forward, z up).
PersonPose poseInPersonFrame(const PersonShape& sh, const PersonState& st) {
  const double squat = std::clamp(st.squat, 0.0, 1.0);
  // Gait amplitude: the stride relative to a 1.3 m/s walk, faded out towards standing still.
  const double speed = std::max(0.0, st.speed_mps);
  const double fade = smoothstep(speed / 0.4);
  const double w = fade * std::clamp(strideLength(sh.height_m, speed) /
                                         strideLength(sh.height_m, 1.3), 0.5, 1.3);
  const double phase = st.gait_phase;
  const double cycle = std::cos(2 * kPi * phase);  // +1 at left heel strike

  PersonPose pose;
  auto& pelvis = pose[static_cast<int>(PersonPart::kPelvis)];
  auto& torso = pose[static_cast<int>(PersonPart::kTorso)];
  auto& head = pose[static_cast<int>(PersonPart::kHead)];

  const double pelvis_yaw = -4 * kDeg * w * cycle;  // the forward leg's hip leads
  pelvis.pos = Vector3d::Zero();
  pelvis.quat = rotZ(pelvis_yaw) * rotY(20 * kDeg * squat);

  const double torso_lean = 3 * kDeg * fade + 40 * kDeg * squat;
  const double torso_yaw = 3 * kDeg * w * cycle;  // shoulders counter-rotate
  torso.pos = pelvis.pos + pelvis.quat * Vector3d(0, 0, sh.lumbar_above_hip_m);
  torso.quat = rotZ(torso_yaw) * rotY(torso_lean);
  head.pos = torso.pos + torso.quat * Vector3d(0, 0, sh.torso_length_m);
  head.quat = rotY(0.4 * torso_lean);  // looks ahead

  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1 : -1;  // left is +y
    const double leg_phase = phase + (side == 0 ? 0 : 0.5);
    const auto part = [&](PersonPart left, PersonPart right) -> PartPose& {
      return pose[static_cast<int>(side == 0 ? left : right)];
    };
    auto& thigh = part(PersonPart::kThighL, PersonPart::kThighR);
    auto& shin = part(PersonPart::kShinL, PersonPart::kShinR);
    auto& foot = part(PersonPart::kFootL, PersonPart::kFootR);
    auto& upper_arm = part(PersonPart::kUpperArmL, PersonPart::kUpperArmR);
    auto& lower_arm = part(PersonPart::kLowerArmL, PersonPart::kLowerArmR);

    const double hip_flex = (w * gaitCurve(kHipFlexDeg, leg_phase) + 100 * squat) * kDeg;
    const double knee_flex = (w * gaitCurve(kKneeFlexDeg, leg_phase) + 130 * squat) * kDeg;
    const double foot_pitch = w * gaitCurve(kFootPitchDeg, leg_phase) * kDeg;
    const double hip_abduction = (1 + 12 * squat) * kDeg;
    thigh.pos = pelvis.pos + pelvis.quat * Vector3d(0, sign * sh.hip_half_width_m, 0);
    thigh.quat = rotZ(pelvis_yaw) * rotX(sign * hip_abduction) * rotY(-hip_flex);
    shin.pos = thigh.pos + thigh.quat * Vector3d(0, 0, -sh.thigh_length_m);
    shin.quat = thigh.quat * rotY(knee_flex);
    foot.pos = shin.pos + shin.quat * Vector3d(0, 0, -sh.shin_length_m);
    foot.quat = rotZ(pelvis_yaw + sign * (5 + 8 * squat) * kDeg) * rotY(-foot_pitch);

    // The arm swings with the opposite leg: forward when that leg is forward.
    const double arm_swing = -sign * 25 * w * cycle;
    const double shoulder_flex = (arm_swing + 55 * squat) * kDeg;
    const double elbow_flex = (12 + w * (8 + 0.5 * std::max(arm_swing, 0.0)) + 25 * squat) * kDeg;
    upper_arm.pos = torso.pos + torso.quat * Vector3d(0, sign * sh.shoulder_half_width_m,
                                                      sh.torso_length_m - sh.shoulder_below_neck_m);
    upper_arm.quat = rotZ(torso_yaw) * rotX(sign * 7 * kDeg) * rotY(-shoulder_flex);
    lower_arm.pos = upper_arm.pos + upper_arm.quat * Vector3d(0, 0, -sh.upper_arm_length_m);
    lower_arm.quat = upper_arm.quat * rotY(-elbow_flex);
  }

  // Stand on the lowest corner of either sole; in a squat keep the feet where they were.
  double lowest = 0;
  bool first = true;
  for (const auto p : {PersonPart::kFootL, PersonPart::kFootR}) {
    const auto& foot = pose[static_cast<int>(p)];
    for (const double x : {-sh.heel_length_m, sh.foot_length_m - sh.heel_length_m})
      for (const double y : {-sh.foot_half_width_m, sh.foot_half_width_m}) {
        const double z = (foot.pos + foot.quat * Vector3d(x, y, -sh.ankle_height_m)).z();
        lowest = first ? z : std::min(lowest, z);
        first = false;
      }
  }
  const double ankle_mid_x = 0.5 * (pose[static_cast<int>(PersonPart::kFootL)].pos.x() +
                                    pose[static_cast<int>(PersonPart::kFootR)].pos.x());
  const Vector3d shift(squat > 0 ? -ankle_mid_x : 0, 0, -lowest);
  for (auto& part : pose) part.pos += shift;
  return pose;
}

// Numbers for MJCF: at most 4 decimals, no trailing zeros, no "-0".
std::string num(double v) {
  if (std::abs(v) < 0.00005) return fmt::format("{}", 0);
  std::string s = fmt::format("{:.4f}", v);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string vec(const Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string rgb(const Vector3d& c) {
  return fmt::format("{} {} {}", num(std::clamp(c.x(), 0.0, 1.0)), num(std::clamp(c.y(), 0.0, 1.0)),
                     num(std::clamp(c.z(), 0.0, 1.0)));
}

std::string rgba(const Vector3d& c) { return rgb(c) + " 1"; }

}  // namespace

const char* partName(PersonPart part) {
  switch (part) {
    case PersonPart::kPelvis: return "pelvis";
    case PersonPart::kTorso: return "torso";
    case PersonPart::kHead: return "head";
    case PersonPart::kUpperArmL: return "upper_arm_l";
    case PersonPart::kLowerArmL: return "lower_arm_l";
    case PersonPart::kUpperArmR: return "upper_arm_r";
    case PersonPart::kLowerArmR: return "lower_arm_r";
    case PersonPart::kThighL: return "thigh_l";
    case PersonPart::kShinL: return "shin_l";
    case PersonPart::kFootL: return "foot_l";
    case PersonPart::kThighR: return "thigh_r";
    case PersonPart::kShinR: return "shin_r";
    case PersonPart::kFootR: return "foot_r";
  }
  return "unknown";
}

PersonShape PersonShape::fromHeight(double height_m) {
  if (!(height_m >= 0.5 && height_m <= 2.5))
    throw std::invalid_argument(fmt::format("person height {} m is outside 0.5..2.5 m", height_m));
  const double h = height_m;
  PersonShape s;
  s.height_m = h;
  s.hip_height_m = 0.530 * h;
  s.hip_half_width_m = 0.050 * h;
  s.thigh_length_m = (0.530 - 0.285) * h;
  s.shin_length_m = (0.285 - 0.039) * h;
  s.ankle_height_m = 0.039 * h;
  s.foot_length_m = 0.152 * h;
  s.heel_length_m = 0.035 * h;
  s.foot_half_width_m = 0.0275 * h;
  s.thigh_radius_m = 0.053 * h;  // between 0.063 H at the hip and 0.046 H at the knee
  s.shin_radius_m = 0.039 * h;   // between 0.044 H at the calf and 0.034 H at the ankle

  s.pelvis_semi_axes_m = Vector3d(0.065, 0.104, 0.065) * h;
  s.pelvis_centre_z_m = 0.030 * h;
  s.lumbar_above_hip_m = 0.070 * h;
  s.torso_length_m = (0.830 - 0.600) * h;
  // One ellipsoid from 0.035 H below the lumbar joint (inside the pelvis, so the waist is
  // closed) to 0.035 H above the neck base (the collar), filling the shoulders out to the arms.
  // Its smooth front leaves stereo matching only the shading: a narrower ellipsoid (more shading
  // across the chest) keeps the stereo disparity test's error on the chest under 0.5 px at 2 m.
  s.torso_semi_axes_m = Vector3d(0.064, 0.120, 0.150) * h;
  s.torso_centre_z_m = 0.115 * h;

  s.shoulder_half_width_m = 0.100 * h;
  s.shoulder_below_neck_m = (0.830 - 0.818) * h;
  s.upper_arm_length_m = 0.186 * h;
  s.forearm_length_m = 0.146 * h;
  s.hand_length_m = 0.108 * h;
  s.upper_arm_radius_m = 0.035 * h;
  s.forearm_radius_m = 0.024 * h;  // between 0.028 H at the forearm and 0.020 H at the hand

  s.neck_length_m = (0.870 - 0.830) * h;
  s.head_semi_axes_m = Vector3d(0.062, 0.053, 0.080) * h;
  s.head_centre_z_m = (1.0 - 0.830 - 0.080) * h;
  return s;
}

PersonPose posePerson(const PersonShape& shape, const PersonState& state) {
  PersonPose pose = poseInPersonFrame(shape, state);
  const Quaterniond q_WP = rotZ(state.heading_rad);
  const Vector3d p_WP(state.position.x(), state.position.y(), 0);
  for (auto& part : pose) {
    part.pos = p_WP + q_WP * part.pos;
    part.quat = (q_WP * part.quat).normalized();
  }
  return pose;
}

std::vector<Vector3d> skeletonSamplePoints(const PersonShape& sh, const PersonPose& pose) {
  std::vector<Vector3d> out;
  out.reserve(48);
  const auto add = [&](PersonPart part, const Vector3d& p_local) {
    const auto& X = pose[static_cast<int>(part)];
    out.push_back(X.pos + X.quat * p_local);
  };
  const double pc = sh.pelvis_centre_z_m;
  add(PersonPart::kPelvis, {0, 0, pc});
  add(PersonPart::kPelvis, {0, 0.6 * sh.pelvis_semi_axes_m.y(), pc});
  add(PersonPart::kPelvis, {0, -0.6 * sh.pelvis_semi_axes_m.y(), pc});
  for (const double f : {0.05, 0.25, 0.5, 0.75, 0.95})
    add(PersonPart::kTorso, {0, 0, f * sh.torso_length_m});
  for (const double y : {sh.shoulder_half_width_m, -sh.shoulder_half_width_m})
    add(PersonPart::kTorso, {0, 0.8 * y, sh.torso_length_m - sh.shoulder_below_neck_m});
  add(PersonPart::kHead, {0, 0, 0.5 * sh.neck_length_m});
  add(PersonPart::kHead, {0, 0, sh.head_centre_z_m});
  add(PersonPart::kHead, {0, 0, sh.head_centre_z_m + 0.6 * sh.head_semi_axes_m.z()});
  const auto limb = [&](PersonPart part, double length, std::initializer_list<double> fractions) {
    for (const double f : fractions) add(part, {0, 0, -f * length});
  };
  for (const auto p : {PersonPart::kUpperArmL, PersonPart::kUpperArmR})
    limb(p, sh.upper_arm_length_m, {0.15, 0.5, 0.85});
  for (const auto p : {PersonPart::kLowerArmL, PersonPart::kLowerArmR}) {
    limb(p, sh.forearm_length_m, {0.25, 0.75});
    add(p, {0, 0, -sh.forearm_length_m - 0.5 * sh.hand_length_m});
  }
  for (const auto p : {PersonPart::kThighL, PersonPart::kThighR})
    limb(p, sh.thigh_length_m, {0.1, 0.37, 0.63, 0.9});
  for (const auto p : {PersonPart::kShinL, PersonPart::kShinR})
    limb(p, sh.shin_length_m, {0.1, 0.37, 0.63, 0.9});
  for (const auto p : {PersonPart::kFootL, PersonPart::kFootR}) {
    const double z = -0.5 * sh.ankle_height_m;
    add(p, {0, 0, z});
    add(p, {sh.foot_length_m - sh.heel_length_m - 0.05 * sh.height_m, 0, z});
  }
  return out;
}

std::string textureMaterialMjcf(const SurfaceTexture& t, const std::string& name) {
  if (t.builtin.empty()) return "";
  std::string marks;
  if (!t.mark.empty())
    marks = fmt::format(" mark=\"{}\" markrgb=\"{}\" random=\"{}\"", t.mark, rgb(t.markrgb), num(t.random));
  // 64 px is plenty for cloth seen at metres and keeps the upload and the texture cache small.
  return fmt::format(
      "    <texture name=\"{0}_tex\" type=\"2d\" builtin=\"{1}\" rgb1=\"{2}\" rgb2=\"{3}\"{4} "
      "width=\"64\" height=\"64\"/>\n"
      "    <material name=\"{0}\" texture=\"{0}_tex\" texuniform=\"true\" texrepeat=\"{5} {5}\" "
      "specular=\"0.1\"/>\n",
      name, t.builtin, rgb(t.rgb1), rgb(t.rgb2), marks, num(t.repeat));
}

std::string personAssetsMjcf(const PersonConfig& config, const std::string& name_prefix) {
  return textureMaterialMjcf(config.clothes.shirt_texture, name_prefix + "_shirt") +
         textureMaterialMjcf(config.clothes.pants_texture, name_prefix + "_pants");
}

std::string personMjcf(const PersonConfig& config, const std::string& name_prefix) {
  const PersonShape sh = PersonShape::fromHeight(config.height_m);
  const PersonPose pose = posePerson(sh, PersonScript(config).at(0));
  const Clothes& c = config.clothes;
  const std::string common = R"(contype="0" conaffinity="2" group="2")";

  std::string xml;
  int geom_index = 0;
  std::string body_name;
  // A textured shirt or pants geom names its material (personAssetsMjcf) instead of a colour.
  const std::string shirt_material =
      c.shirt_texture.builtin.empty() ? "" : fmt::format("material=\"{}_shirt\"", name_prefix);
  const std::string pants_material =
      c.pants_texture.builtin.empty() ? "" : fmt::format("material=\"{}_pants\"", name_prefix);
  const auto geom = [&](const std::string& shape_attrs, const Vector3d& colour) {
    const std::string name =
        geom_index == 0 ? body_name : fmt::format("{}_{}", body_name, geom_index);
    ++geom_index;
    const std::string& material = &colour == &c.shirt ? shirt_material
                                  : &colour == &c.pants ? pants_material
                                                        : std::string();
    if (!material.empty())
      xml += fmt::format("      <geom name=\"{}\" {} {} {}/>\n", name, shape_attrs, material, common);
    else
      xml += fmt::format("      <geom name=\"{}\" {} rgba=\"{}\" {}/>\n", name, shape_attrs,
                         rgba(colour), common);
  };
  const auto ellipsoid = [&](const Vector3d& pos, const Vector3d& semi, const Vector3d& colour) {
    geom(fmt::format("type=\"ellipsoid\" pos=\"{}\" size=\"{}\"", vec(pos), vec(semi)), colour);
  };
  const auto capsule = [&](const Vector3d& from, const Vector3d& to, double radius,
                           const Vector3d& colour) {
    geom(fmt::format("type=\"capsule\" fromto=\"{} {}\" size=\"{}\"", vec(from), vec(to),
                     num(radius)),
         colour);
  };

  for (int p = 0; p < kPartCount; ++p) {
    const auto part = static_cast<PersonPart>(p);
    body_name = fmt::format("{}_{}", name_prefix, partName(part));
    geom_index = 0;
    const auto& X = pose[p];
    xml += fmt::format("    <body name=\"{}\" mocap=\"true\" pos=\"{}\" quat=\"{} {} {} {}\">\n",
                       body_name, vec(X.pos), num(X.quat.w()), num(X.quat.x()), num(X.quat.y()),
                       num(X.quat.z()));
    switch (part) {
      case PersonPart::kPelvis:
        ellipsoid({0, 0, sh.pelvis_centre_z_m}, sh.pelvis_semi_axes_m, c.pants);
        break;
      case PersonPart::kTorso:
        ellipsoid({0, 0, sh.torso_centre_z_m}, sh.torso_semi_axes_m, c.shirt);
        break;
      case PersonPart::kHead: {
        const Vector3d& a = sh.head_semi_axes_m;
        const double top = sh.head_centre_z_m + a.z();
        ellipsoid({0, 0, sh.head_centre_z_m}, a, c.skin);
        // Hair: a cap over the crown, sides and back, leaving the face and forehead bare.
        const Vector3d hair(1.08 * a.x(), 1.1 * a.y(), 0.68 * a.z());
        ellipsoid({-0.12 * a.x(), 0, top + 0.04 * a.z() - hair.z()}, hair, c.hair);
        break;
      }
      case PersonPart::kUpperArmL:
      case PersonPart::kUpperArmR:
        // Starts a little below the shoulder joint, whose top the torso rounds off.
        capsule({0, 0, -0.2 * sh.upper_arm_radius_m}, {0, 0, -sh.upper_arm_length_m},
                sh.upper_arm_radius_m, c.shirt);
        break;
      case PersonPart::kLowerArmL:
      case PersonPart::kLowerArmR: {
        // Bare forearm and hand in one capsule, its tip at the fingertips.
        const double r = sh.forearm_radius_m;
        capsule({0, 0, 0}, {0, 0, -(sh.forearm_length_m + sh.hand_length_m - r)}, r, c.skin);
        break;
      }
      case PersonPart::kThighL:
      case PersonPart::kThighR:
        capsule({0, 0, 0}, {0, 0, -sh.thigh_length_m}, sh.thigh_radius_m, c.pants);
        break;
      case PersonPart::kShinL:
      case PersonPart::kShinR: {
        const double r = sh.shin_radius_m;
        capsule({0, 0, 0}, {0, 0, -sh.shin_length_m + 0.6 * r}, r, c.pants);
        break;
      }
      case PersonPart::kFootL:
      case PersonPart::kFootR: {
        const double half_z = 0.55 * sh.ankle_height_m;
        const Vector3d centre(0.5 * sh.foot_length_m - sh.heel_length_m, 0,
                              -sh.ankle_height_m + half_z);
        geom(fmt::format("type=\"box\" pos=\"{}\" size=\"{} {} {}\"", vec(centre),
                         num(0.5 * sh.foot_length_m), num(sh.foot_half_width_m), num(half_z)),
             c.shoes);
        break;
      }
    }
    xml += "    </body>\n";
  }
  return xml;
}

}  // namespace followsim
