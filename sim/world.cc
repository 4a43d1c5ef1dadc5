#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/person_model.h"
#include "sim/person_script.h"

namespace followsim {

namespace {

int requireId(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw std::runtime_error(fmt::format("the robot model lacks the {} '{}' (models/robot.xml)",
                                         what, name));
  return id;
}

// OpenCV camera axes (x right, y down, z forward) expressed in MuJoCo's camera frame
// (x right, y up, looking along -z).
const Eigen::Matrix3d kCvFromMujocoCam = Eigen::Vector3d(1, -1, -1).asDiagonal();

}  // namespace

std::filesystem::path modelsDir() {
  if (const char* env = std::getenv("FOLLOWSIM_MODELS_DIR"); env && *env) return env;
  return FOLLOWSIM_DEFAULT_MODELS_DIR;
}

std::string composeSceneXml(const SceneConfig& config) {
  const auto world_file = modelsDir() / "worlds" / (config.world + ".xml");
  if (!std::filesystem::is_regular_file(world_file))
    throw std::runtime_error(fmt::format("world '{}' not found: no file {}", config.world,
                                         world_file.string()));
  std::ostringstream xml;
  xml << "<mujoco model=\"followsim scene\">\n";
  xml << "  <include file=\"" << config.world << ".xml\"/>\n";
  xml << "  <worldbody>\n";
  for (size_t i = 0; i < config.people.size(); ++i)
    xml << personMjcf(config.people[i], fmt::format("person{}", i));
  xml << "  </worldbody>\n</mujoco>\n";
  return xml.str();
}

World::World(const SceneConfig& config) : config_(config) {
  model_ = loadModelFromXml(composeSceneXml(config),
                            (modelsDir() / "worlds" / "followsim_scene.xml").string());
  mjModel* m = model_.get();
  if (std::abs(m->opt.timestep - 1.0 / kPhysicsRateHz) > 1e-9)
    throw std::runtime_error(fmt::format("world '{}' sets timestep {} s; followsim runs physics "
                                         "at 500 Hz (timestep 0.002)", config.world, m->opt.timestep));
  data_.reset(mj_makeData(m));

  // Robot.
  robot_body_ = requireId(m, mjOBJ_BODY, "robot_base", "body");
  const int free_joint = requireId(m, mjOBJ_JOINT, "robot_free", "joint");
  robot_qpos_ = m->jnt_qposadr[free_joint];
  const char* wheel_joint[2] = {"left_wheel", "right_wheel"};
  const char* wheel_motor[2] = {"left_wheel_motor", "right_wheel_motor"};
  const char* wheel_body[2] = {"left_wheel_body", "right_wheel_body"};
  Eigen::Vector3d wheel_pos[2];
  mj_forward(m, data_.get());
  for (int w = 0; w < 2; ++w) {
    const int j = requireId(m, mjOBJ_JOINT, wheel_joint[w], "joint");
    wheel_qvel_[w] = m->jnt_dofadr[j];
    wheel_actuator_[w] = requireId(m, mjOBJ_ACTUATOR, wheel_motor[w], "actuator");
    const int b = requireId(m, mjOBJ_BODY, wheel_body[w], "body");
    wheel_pos[w] = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * b);
  }
  const int wheel_geom = requireId(m, mjOBJ_GEOM, "left_wheel_geom", "geom");
  wheel_radius_m_ = m->geom_size[3 * wheel_geom];
  wheel_separation_m_ = (wheel_pos[0] - wheel_pos[1]).norm();

  // Cameras: place them at the configured height and baseline, in the robot frame, before the
  // robot is moved to its start (the base is still at the model's origin, unrotated).
  const char* camera_name[2] = {"left_camera", "right_camera"};
  const Eigen::Vector3d base0 = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * robot_body_);
  for (int c = 0; c < 2; ++c) {
    const int id = requireId(m, mjOBJ_CAMERA, camera_name[c], "camera");
    camera_ids_[c] = id;
    const Eigen::Vector3d now_R = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * id) - base0;
    const double y = (c == 0 ? 0.5 : -0.5) * config.camera.baseline_m;
    const double z = config.camera.mount_height_m - base0.z();
    // The camera's parent bodies are not rotated relative to the base, so a shift in the base
    // frame is the same shift of cam_pos.
    m->cam_pos[3 * id + 1] += y - now_R.y();
    m->cam_pos[3 * id + 2] += z - now_R.z();
    m->cam_fovy[id] = config.camera.fovy_deg;
  }
  mj_forward(m, data_.get());
  left_camera_R_ = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * camera_ids_[0]) - base0;
  left_camera_R_.z() += base0.z();  // height above the floor, not above the base origin
  calibration_.intrinsics =
      CameraIntrinsics::fromFovy(config.camera.width, config.camera.height, config.camera.fovy_deg);
  calibration_.baseline_m = config.camera.baseline_m;

  // Robot start pose.
  double* q = data_->qpos + robot_qpos_;
  q[0] = config.robot.start.x();
  q[1] = config.robot.start.y();
  const double yaw = config.robot.start.z();
  q[3] = std::cos(0.5 * yaw);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(0.5 * yaw);

  // Geom owners.
  geom_person_.assign(m->ngeom, -1);
  geom_owner_.assign(m->ngeom, GeomOwner::kOther);
  const int robot_root = m->body_rootid[robot_body_];
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (m->body_rootid[body] == robot_root) {
      geom_owner_[g] = GeomOwner::kRobot;
    } else if (body == 0) {
      const std::string n = name ? name : "";
      geom_owner_[g] = n == "floor"     ? GeomOwner::kFloor
                       : n == "ceiling" ? GeomOwner::kCeiling
                                        : GeomOwner::kObstacle;
    } else if (const char* bname = mj_id2name(m, mjOBJ_BODY, body);
               bname && std::string(bname).rfind("person", 0) == 0) {
      geom_person_[g] = std::atoi(bname + 6);
      geom_owner_[g] = GeomOwner::kPerson;
    } else if (m->body_mocapid[body] < 0 && m->body_weldid[body] == 0) {
      geom_owner_[g] = GeomOwner::kObstacle;  // static bodies of the world (furniture)
    }
  }

  // People.
  for (size_t i = 0; i < config.people.size(); ++i) {
    people_.push_back(std::make_unique<PersonScript>(config.people[i]));
    shapes_.push_back(std::make_unique<PersonShape>(PersonShape::fromHeight(config.people[i].height_m)));
    std::vector<int> mocap;
    for (int p = 0; p < kPartCount; ++p) {
      const std::string body = fmt::format("person{}_{}", i, partName(static_cast<PersonPart>(p)));
      const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
      if (id < 0 || m->body_mocapid[id] < 0)
        throw std::runtime_error("composed scene lacks the mocap body " + body);
      mocap.push_back(m->body_mocapid[id]);
    }
    person_mocap_.push_back(std::move(mocap));
  }

  // Lights, as authored, so events can scale them.
  light_diffuse0_.assign(m->light_diffuse, m->light_diffuse + 3 * m->nlight);
  light_ambient0_.assign(m->light_ambient, m->light_ambient + 3 * m->nlight);
  light_specular0_.assign(m->light_specular, m->light_specular + 3 * m->nlight);
  std::copy_n(m->vis.headlight.diffuse, 3, headlight_diffuse0_);
  std::copy_n(m->vis.headlight.ambient, 3, headlight_ambient0_);

  posePeople();
  mj_forward(m, data_.get());
  throwIfMujocoFailed("starting the scene");
}

World::~World() = default;

void World::posePeople() {
  for (size_t i = 0; i < people_.size(); ++i) {
    const auto pose = posePerson(*shapes_[i], people_[i]->at(data_->time));
    for (int p = 0; p < kPartCount; ++p) {
      const int k = person_mocap_[i][p];
      Eigen::Map<Eigen::Vector3d>(data_->mocap_pos + 3 * k) = pose[p].pos;
      const auto& quat = pose[p].quat;
      data_->mocap_quat[4 * k + 0] = quat.w();
      data_->mocap_quat[4 * k + 1] = quat.x();
      data_->mocap_quat[4 * k + 2] = quat.y();
      data_->mocap_quat[4 * k + 3] = quat.z();
    }
  }
}

int World::countRobotContacts() const {
  int n = 0;
  for (int c = 0; c < data_->ncon; ++c) {
    const GeomOwner a = geom_owner_[data_->contact[c].geom1];
    const GeomOwner b = geom_owner_[data_->contact[c].geom2];
    const bool robot = a == GeomOwner::kRobot || b == GeomOwner::kRobot;
    const auto other = a == GeomOwner::kRobot ? b : a;
    if (robot && (other == GeomOwner::kPerson || other == GeomOwner::kObstacle)) ++n;
  }
  return n;
}

void World::integrateOdometry(double dt_s) {
  const double wl = data_->qvel[wheel_qvel_[0]];
  const double wr = data_->qvel[wheel_qvel_[1]];
  const double v = 0.5 * wheel_radius_m_ * (wl + wr);
  const double omega = wheel_radius_m_ * (wr - wl) / wheel_separation_m_;
  // Midpoint integration of the unicycle model.
  const double mid = odometry_.yaw_rad + 0.5 * omega * dt_s;
  odometry_.x_m += v * dt_s * std::cos(mid);
  odometry_.y_m += v * dt_s * std::sin(mid);
  odometry_.yaw_rad = std::remainder(odometry_.yaw_rad + omega * dt_s, 2 * M_PI);
  odometry_.v_mps = v;
  odometry_.omega_radps = omega;
  odometry_.stamp_s = data_->time;
}

int World::advanceTo(double t_s) {
  const double dt = model_->opt.timestep;
  int worst = 0;
  // Half a step of slack so that t_s = k / rate lands on the step nearest to it.
  while (data_->time + 0.5 * dt < t_s) {
    mj_step(model_.get(), data_.get());
    throwIfMujocoFailed(fmt::format("physics step at t = {:.3f} s", data_->time));
    posePeople();
    integrateOdometry(dt);
    worst = std::max(worst, countRobotContacts());
  }
  // mj_step leaves positions from before its integration: bring them (and the mocap people and
  // the cameras) up to the current state for rendering and labels.
  mj_kinematics(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
  return worst;
}

void World::setCommand(double v_mps, double omega_radps) {
  const double half = 0.5 * wheel_separation_m_;
  const double target[2] = {(v_mps - omega_radps * half) / wheel_radius_m_,
                            (v_mps + omega_radps * half) / wheel_radius_m_};
  for (int w = 0; w < 2; ++w) {
    const int a = wheel_actuator_[w];
    double u = target[w];
    if (model_->actuator_ctrllimited[a])
      u = std::clamp(u, model_->actuator_ctrlrange[2 * a], model_->actuator_ctrlrange[2 * a + 1]);
    data_->ctrl[a] = u;
  }
}

Pose2 World::robotPose() const {
  const double* q = data_->qpos + robot_qpos_;
  const double yaw = std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
  return {q[0], q[1], yaw};
}

void World::setLightIntensity(double factor) {
  mjModel* m = model_.get();
  const auto f = static_cast<float>(factor);
  for (int i = 0; i < 3 * m->nlight; ++i) {
    m->light_diffuse[i] = light_diffuse0_[i] * f;
    m->light_ambient[i] = light_ambient0_[i] * f;
    m->light_specular[i] = light_specular0_[i] * f;
  }
  for (int i = 0; i < 3; ++i) {
    m->vis.headlight.diffuse[i] = headlight_diffuse0_[i] * f;
    m->vis.headlight.ambient[i] = headlight_ambient0_[i] * f;
  }
}

Eigen::Vector3d World::personPelvis_W(int i) const {
  const int k = person_mocap_[i][static_cast<int>(PersonPart::kPelvis)];
  return Eigen::Map<const Eigen::Vector3d>(data_->mocap_pos + 3 * k);
}

double World::personHeading(int i) const { return people_[i]->at(data_->time).heading_rad; }

std::vector<Eigen::Vector3d> World::personSkeleton_W(int i) const {
  return skeletonSamplePoints(*shapes_[i], posePerson(*shapes_[i], people_[i]->at(data_->time)));
}

Eigen::Isometry3d World::cameraPose_W(int which) const {
  const int id = camera_ids_[which];
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WM(data_->cam_xmat + 9 * id);
  X_WC.linear() = R_WM * kCvFromMujocoCam;
  X_WC.translation() = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * id);
  return X_WC;
}

}  // namespace followsim
