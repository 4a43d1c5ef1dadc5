#pragma once
// What a scene is made of: the plain configuration the simulator is built from. The scenario
// loader (scenarios/) fills it from YAML; sim/ never reads YAML itself.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace followsim {

struct CameraConfig {
  int width = 640;
  int height = 480;
  double fovy_deg = 60;
  double baseline_m = 0.12;
  double mount_height_m = 1.0;  // optical centres above the floor
  double pitch_rad = 0;         // optical axes tilted below the horizontal (positive: looking down)
  double rate_hz = 15;          // camera and control rate
  double latency_ms = 0;        // frames reach the tracker this late
  bool shadows = false;         // off by default: they cost frame rate on llvmpipe
  int antialias_samples = 0;    // MuJoCo offsamples; 0 = off (half the frame rate on llvmpipe)
  // Standard deviation (8-bit grey levels) of per-pixel sensor noise added to both colour images;
  // 0 = none. Drawn per tick from the scene's seed and the tick, so a seed replays the same noise;
  // depth and instance masks are never noisy.
  double noise_sigma = 0;
  // Level of detail for distant people (sim/person_lod.h): a body part whose silhouette moves by
  // at most this many pixels when drawn coarser is drawn coarser, in one batch; 0 = off (every
  // part as MuJoCo draws it). Off with shadows.
  double lod_px = 0;
};

// Where the controller's obstacle scan comes from (`robot: {scan: {...}}`; tracking/planar_scan.h).
// kLaser: a planar laser scanner on the robot (sim/laser_scanner.h: MuJoCo ray casts against the
// static geometry and people, never the robot itself). kStereo: per image column, the nearest
// stereo depth in a height band above the floor (tracking/depth_scan.h). kNone: no scan.
enum class ScanSource { kNone, kLaser, kStereo };
struct ScanConfig {
  ScanSource source = ScanSource::kNone;
  int beams = 360;                     // laser: beams spread evenly over fov_rad
  double fov_rad = 6.283185307179586;  // laser: centred on forward (2 pi: all round)
  double range_min_m = 0.05;           // returns nearer than this are dropped
  double range_max_m = 10;             // returns farther than this are none
  double rate_hz = 0;                  // scans per second, at most the camera rate; 0: every tick
  double noise_sigma_m = 0.01;         // laser: Gaussian range noise, drawn from the scene's seed
  double height_m = 0.27;              // laser: beam plane above the floor (below the knee)
  double forward_m = 0.2;              // laser: ahead of the robot base origin
  double band_min_m = 0.1, band_max_m = 1.8;  // stereo: the heights above the floor that count
};

struct RobotConfig {
  Eigen::Vector3d start{0, 0, 0};  // x_m, y_m, yaw_rad in the world frame
  double max_speed_mps = 1.2;
  ScanConfig scan;
};

// A MuJoCo builtin texture (<texture builtin=...>) for a surface: clothes, floor or walls.
// builtin "" (the default) means none: clothes keep their plain colour, floor and walls the world
// file's material. Colours are RGB in 0..1.
struct SurfaceTexture {
  std::string builtin;  // "", "checker", "gradient" or "flat"
  Eigen::Vector3d rgb1{0.5, 0.5, 0.5}, rgb2{0.5, 0.5, 0.5};
  std::string mark;     // "", "edge", "cross" or "random" (MuJoCo's texture marks)
  Eigen::Vector3d markrgb{0, 0, 0};
  double random = 0.01;  // share of marked pixels with mark "random"
  double repeat = 1;     // texture repeats per metre (texuniform)
  bool operator==(const SurfaceTexture&) const = default;
};

// Colours are RGB in 0..1.
struct Clothes {
  Eigen::Vector3d shirt{0.2, 0.3, 0.7};
  Eigen::Vector3d pants{0.15, 0.15, 0.2};
  Eigen::Vector3d skin{0.85, 0.65, 0.5};
  Eigen::Vector3d hair{0.15, 0.1, 0.05};
  Eigen::Vector3d shoes{0.08, 0.08, 0.08};
  // Textures of shirt (torso, upper arms) and pants (pelvis, thighs, shins); none by default.
  SurfaceTexture shirt_texture, pants_texture;
};

// One step of a person's scripted path, executed in order.
struct WalkTo {
  Eigen::Vector2d to{0, 0};  // world x, y, metres
  double speed_mps = 1.0;
};
struct Wait {
  double duration_s = 0;
};
struct WaitUntil {
  double time_s = 0;  // simulation time; no-op when already past
};
struct Turn {
  double angle_rad = 0;          // relative, counter-clockwise positive
  double rate_radps = 1.5;
};
struct Squat {
  double duration_s = 0;         // total time down and up again
};
using PathStep = std::variant<WalkTo, Wait, WaitUntil, Turn, Squat>;

struct PersonConfig {
  std::string id;
  bool target = false;
  double height_m = 1.75;
  Clothes clothes;
  Eigen::Vector2d start{0, 0};
  // Heading at the start, world frame, counter-clockwise from +x. When has_start_heading is
  // false the person faces its first waypoint (or +x when it has none).
  double start_heading_rad = 0;
  bool has_start_heading = false;
  std::vector<PathStep> path;
  // Reactive: walks its path's waypoints at their speeds but steers round other people, static
  // geometry and the robot by the social force model (sim/reactive_people.h), and slows or stops
  // when blocked. False (the default): follows the script exactly (sim/person_script.h).
  bool reactive = false;
  // A crowd walker (reactive, no path): walks at wander_speed_mps to goals drawn at random in
  // wander_region (x0, y0, x1, y1), a new one whenever it reaches one, from wander_seed.
  bool wanders = false;
  Eigen::Vector4d wander_region{0, 0, 0, 0};
  double wander_speed_mps = 1.0;
  std::uint64_t wander_seed = 0;
};

// `crowd:` walkers, spawned by spawnCrowd() (sim/reactive_people.h) when the world is built: count
// reactive people at random clear starts in region (x0, y0, x1, y1), each with a desired speed
// drawn from [speed_min_mps, speed_max_mps], wandering between random goals in the region.
struct CrowdConfig {
  int count = 0;  // 0: no crowd
  Eigen::Vector4d region{0, 0, 0, 0};
  double speed_min_mps = 0.8, speed_max_mps = 1.4;
  std::optional<std::uint64_t> seed;  // default: the scene's seed
};

// A change of the scene at a given time.
struct LightEvent {
  double at_s = 0;
  double intensity = 1.0;  // factor on every light's diffuse colour as the world file sets it
};

// How the world looks beyond its file (domain randomization); the defaults leave it as authored.
struct SceneLook {
  double light_intensity = 1.0;  // factor on every light and the headlight; events scale from here
  // Direction (world frame, pointing away from the light) of the world's first light.
  bool has_light_direction = false;
  Eigen::Vector3d light_direction{0, 0, -1};
  SurfaceTexture floor;  // the geom named "floor"
  SurfaceTexture wall;   // every world-body geom whose name starts with "wall"
};

struct SceneConfig {
  std::string world = "hall";  // models/worlds/<world>.xml
  CameraConfig camera;
  SceneLook look;
  RobotConfig robot;
  std::vector<PersonConfig> people;
  CrowdConfig crowd;  // walkers World adds after `people`
  std::vector<LightEvent> light_events;
  std::uint64_t seed = 0;
};

}  // namespace followsim
