#pragma once
// The simulated scene: the MJCF composed from models/ and a SceneConfig, physics at 500 Hz,
// the differential-drive robot and the scripted people.

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/mujoco_util.h"
#include "sim/scene_config.h"
#include "tracking/camera_model.h"
#include "tracking/types.h"

namespace followsim {

class PersonScript;
struct PersonShape;

// Folder holding robot.xml, person.xml and worlds/: $FOLLOWSIM_MODELS_DIR, else the source tree's.
std::filesystem::path modelsDir();

// The MJCF text of a whole scene: the world file (which includes the robot) plus one mocap body
// per body part of every person. Throws std::runtime_error naming the world file if it is missing.
std::string composeSceneXml(const SceneConfig& config);

// Planar pose in the world frame.
struct Pose2 {
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

// Which kind of thing a geom belongs to, for contacts and labels.
enum class GeomOwner : unsigned char { kOther, kFloor, kCeiling, kRobot, kPerson, kObstacle };

class World {
 public:
  static constexpr double kPhysicsRateHz = 500;

  // Composes and compiles the scene, sets the cameras from config.camera and places the robot
  // and the people at their starts. Throws std::runtime_error (or MujocoError) on bad input.
  explicit World(const SceneConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances physics to time t_s (whole 2 ms steps), posing people each step and driving the
  // wheels towards the last command. Returns the largest number of robot contacts with people or
  // obstacles seen in any of those steps.
  int advanceTo(double t_s);
  double time() const { return data_->time; }

  // Body-frame velocity command; converted to wheel speeds, limited to the wheel motors' range.
  void setCommand(double v_mps, double omega_radps);
  // Wheel odometry since the start (pose relative to the start pose).
  const Odometry& odometry() const { return odometry_; }
  // Ground-truth robot base pose in the world frame.
  Pose2 robotPose() const;

  // Scales every light's colour relative to the world file (1 = as authored).
  void setLightIntensity(double factor);

  int personCount() const { return static_cast<int>(people_.size()); }
  const PersonConfig& personConfig(int i) const { return config_.people[i]; }
  Eigen::Vector3d personPelvis_W(int i) const;
  double personHeading(int i) const;
  // Points along the centre lines of person i's body parts, world frame, as posed now.
  std::vector<Eigen::Vector3d> personSkeleton_W(int i) const;
  // Person index owning a geom, or -1.
  int personOfGeom(int geom_id) const { return geom_person_[geom_id]; }
  GeomOwner ownerOfGeom(int geom_id) const { return geom_owner_[geom_id]; }

  // Left (0) and right (1) camera: MuJoCo camera id, and the OpenCV-convention pose in the world.
  int cameraId(int which) const { return camera_ids_[which]; }
  Eigen::Isometry3d cameraPose_W(int which) const;
  // Left camera optical centre in the robot frame (x forward, y left, z up).
  Eigen::Vector3d leftCamera_R() const { return left_camera_R_; }
  const StereoCalibration& calibration() const { return calibration_; }
  const SceneConfig& config() const { return config_; }

  const mjModel* model() const { return model_.get(); }
  mjModel* mutableModel() { return model_.get(); }
  const mjData* data() const { return data_.get(); }

 private:
  void posePeople();
  int countRobotContacts() const;
  void integrateOdometry(double dt_s);

  SceneConfig config_;
  MjModelPtr model_;
  MjDataPtr data_;
  StereoCalibration calibration_;
  std::vector<std::unique_ptr<PersonScript>> people_;
  std::vector<std::unique_ptr<PersonShape>> shapes_;
  std::vector<std::vector<int>> person_mocap_;  // per person, per body part: mocap index
  std::vector<int> geom_person_;
  std::vector<GeomOwner> geom_owner_;
  int camera_ids_[2] = {-1, -1};
  Eigen::Vector3d left_camera_R_{0, 0, 0};
  int robot_body_ = -1;
  int robot_qpos_ = -1;   // address of the free joint in qpos
  int wheel_qvel_[2] = {-1, -1};
  int wheel_actuator_[2] = {-1, -1};
  double wheel_radius_m_ = 0;
  double wheel_separation_m_ = 0;
  Odometry odometry_;
  std::vector<float> light_diffuse0_, light_ambient0_, light_specular0_;
  float headlight_diffuse0_[3] = {0, 0, 0}, headlight_ambient0_[3] = {0, 0, 0};
};

}  // namespace followsim
