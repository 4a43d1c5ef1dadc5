// Generated scenarios: every template in every world loads, keeps clear of the static geometry
// (checked here on its own with sim/static_geometry.h), is byte-identical for a seed and
// different for another, and names its split.

#include "scenarios/spec/generator.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <variant>

#include "scenarios/spec/spec.h"
#include "sim/person_script.h"
#include "sim/static_geometry.h"

namespace followsim {
namespace {

// 10 train and 10 test seeds.
std::vector<std::uint64_t> seeds() {
  std::vector<std::uint64_t> s;
  for (std::uint64_t i = 0; i < 10; ++i) s.push_back(splitSeed("train", i * 7919));
  for (std::uint64_t i = 0; i < 10; ++i) s.push_back(splitSeed("test", i * 7919));
  return s;
}

const StaticGeometry& geometry(const std::string& world) {
  static std::map<std::string, std::unique_ptr<StaticGeometry>> cache;
  auto& g = cache[world];
  if (!g) g = std::make_unique<StaticGeometry>(StaticGeometry::fromWorld(world));
  return *g;
}

// "" when clear, else what runs into what.
std::string firstViolation(const ScenarioSpec& spec) {
  const StaticGeometry& g = geometry(spec.scene.world);
  const Eigen::Vector2d robot = spec.scene.robot.start.head<2>();
  if (const Clearance c = g.pointClearance(robot, kRobotRadiusM); !c.ok())
    return "robot start in " + c.geom_name;
  for (const auto& p : spec.scene.people) {
    const double r = bodyRadiusM(p.height_m);
    if (const Clearance c = g.pointClearance(p.start, r); !c.ok()) return p.id + " start in " + c.geom_name;
    Eigen::Vector2d at = p.start;
    for (size_t k = 0; k < p.path.size(); ++k)
      if (const auto* w = std::get_if<WalkTo>(&p.path[k])) {
        if (const Clearance c = g.segmentClearance(at, w->to, r); !c.ok())
          return fmt::format("{} step {} runs into {} at ({:.2f}, {:.2f})", p.id, k, c.geom_name, c.point.x(),
                             c.point.y());
        at = w->to;
      }
  }
  return "";
}

struct Case {
  std::string template_name, world;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.template_name << " in " << c.world; }

class GeneratorEvery : public ::testing::TestWithParam<Case> {};

TEST_P(GeneratorEvery, LoadsKeepsClearIsDeterministicAndNamesItsSplit) {
  const auto& [template_name, world] = GetParam();
  std::string previous;
  for (const std::uint64_t seed : seeds()) {
    SCOPED_TRACE(generatedName(template_name, world, seed));
    const std::string text = generateScenario(template_name, world, seed);
    EXPECT_EQ(text, generateScenario(template_name, world, seed));
    EXPECT_NE(text, previous);
    previous = text;
    ScenarioSpec spec;
    try {
      spec = parseScenario(text, generatedName(template_name, world, seed) + ".yaml");
    } catch (const ScenarioError& e) {
      ADD_FAILURE() << e.what() << "\n" << text;
      continue;
    }
    EXPECT_EQ(spec.name, generatedName(template_name, world, seed));
    EXPECT_EQ(spec.scene.world, world);
    EXPECT_EQ(spec.generated.template_name, template_name);
    EXPECT_EQ(spec.generated.seed, seed);
    EXPECT_EQ(spec.generated.split, splitOfSeed(seed));
    EXPECT_FALSE(spec.generated.params.empty());
    EXPECT_FALSE(spec.description.empty());
    EXPECT_GE(spec.duration_s, GeneratorRanges::kMinDurationS);
    EXPECT_LE(spec.duration_s, GeneratorRanges::kMaxDurationS);
    EXPECT_EQ(spec.expect.tracking.id_switches_max, 0);
    EXPECT_EQ(spec.expect.safety.collisions_max, 0);
    const double mount = spec.scene.camera.mount_height_m, baseline = spec.scene.camera.baseline_m;
    EXPECT_GE(mount, GeneratorRanges::kMountHeightMinM - 1e-3);
    EXPECT_LE(mount, GeneratorRanges::kMountHeightMaxM + 1e-3);
    EXPECT_GE(baseline, GeneratorRanges::kBaselineMinM - 1e-3);
    EXPECT_LE(baseline, GeneratorRanges::kBaselineMaxM + 1e-3);
    // The target starts ahead of the robot, well inside its view (half the horizontal field of
    // view is about 37 degrees).
    const auto& target = spec.scene.people.front();
    EXPECT_TRUE(target.target);
    const Eigen::Vector2d to_target = target.start - spec.scene.robot.start.head<2>();
    const Eigen::Vector2d facing(std::cos(spec.scene.robot.start.z()), std::sin(spec.scene.robot.start.z()));
    EXPECT_GT(to_target.normalized().dot(facing), std::cos(25 / 57.2958));
    EXPECT_EQ(firstViolation(spec), "") << text;
  }
}

std::vector<Case> everyCase() {
  std::vector<Case> cases;
  for (const auto& t : generatorTemplates())
    for (const auto& w : generatorWorlds())
      if (templateAvailable(t, w)) cases.push_back({t, w});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Templates, GeneratorEvery, ::testing::ValuesIn(everyCase()),
                         [](const auto& info) { return info.param.template_name + "_" + info.param.world; });

// The independent check above is not vacuous: a generated path moved through a wall is caught in
// every world, naming the person, the step and the wall.
TEST(GeneratorCheck, CatchesAPathThroughAWallInEveryWorld) {
  const std::map<std::string, Eigen::Vector2d> beyond_wall = {
      {"hall", {0, 12}}, {"hallway", {0, -3}}, {"room", {-3, 0}}};
  for (const auto& [world, outside] : beyond_wall) {
    ScenarioSpec spec = parseScenario(generateScenario("squatting", world, 1), "w.yaml");
    auto& target = spec.scene.people.front();
    target.start = Eigen::Vector2d(0, 0);  // free in every world, with a wall straight on
    for (auto& step : target.path)
      if (auto* w = std::get_if<WalkTo>(&step)) {
        w->to = outside;
        break;
      }
    const std::string v = firstViolation(spec);
    EXPECT_NE(v.find("target step"), std::string::npos) << world << ": " << v;
    EXPECT_NE(v.find("wall"), std::string::npos) << world << ": " << v;
  }
}

TEST(GeneratorSplit, SeedsFallInTheirRanges) {
  EXPECT_EQ(splitOfSeed(0), "other");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTrainFirst), "train");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTrainLast), "train");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTrainLast + 1), "other");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTestFirst - 1), "other");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTestFirst), "test");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTestLast), "test");
  EXPECT_EQ(splitOfSeed(SeedSplit::kTestLast + 1), "other");
  EXPECT_EQ(splitSeed("train", 0), SeedSplit::kTrainFirst);
  EXPECT_EQ(splitSeed("test", 4), SeedSplit::kTestFirst + 4);
  EXPECT_EQ(splitSize("test"), SeedSplit::kTestLast - SeedSplit::kTestFirst + 1);
  EXPECT_THROW(splitSeed("test", splitSize("test")), std::invalid_argument);
  EXPECT_THROW(splitSeed("validation", 0), std::invalid_argument);
}

TEST(GeneratorSplit, OtherSeedsAreMarkedOther) {
  const ScenarioSpec spec = parseScenario(generateScenario("squatting", "hall", 500000), "x.yaml");
  EXPECT_EQ(spec.generated.split, "other");
}

TEST(GeneratorInput, UnknownTemplateOrWorldIsNamed) {
  try {
    generateScenario("no_such_template", "hall", 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_template"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("crossing_same"), std::string::npos);  // lists the known ones
  }
  EXPECT_THROW(generateScenario("squatting", "garden", 1), std::invalid_argument);
  EXPECT_FALSE(templateAvailable("occlusion_pillar", "room"));
  EXPECT_THROW(generateScenario("occlusion_pillar", "room", 1), std::invalid_argument);
}

TEST(GeneratorCamera, FixedCameraKeepsTheTunedMountAndTheRestOfTheScene) {
  GeneratorOptions fixed;
  fixed.fixed_camera = true;
  const ScenarioSpec drawn = parseScenario(generateScenario("crossing_other", "hall", 3), "a.yaml");
  const ScenarioSpec kept = parseScenario(generateScenario("crossing_other", "hall", 3, fixed), "b.yaml");
  EXPECT_DOUBLE_EQ(kept.scene.camera.mount_height_m, GeneratorRanges::kFixedMountHeightM);
  EXPECT_DOUBLE_EQ(kept.scene.camera.baseline_m, GeneratorRanges::kFixedBaselineM);
  EXPECT_EQ(kept.generated.params.at("camera_fixed"), 1);
  ASSERT_EQ(kept.scene.people.size(), drawn.scene.people.size());
  for (size_t i = 0; i < kept.scene.people.size(); ++i) EXPECT_EQ(kept.scene.people[i].start, drawn.scene.people[i].start);
}

TEST(GeneratorEvents, CrosserPassesBetweenRobotAndTarget) {
  // At the drawn time the crosser is within a body width of the line from the target back to
  // where it was follow_distance earlier along its walk, which is where the robot follows.
  const ScenarioSpec spec = parseScenario(generateScenario("crossing_other", "hall", 11), "c.yaml");
  ASSERT_GE(spec.scene.people.size(), 2u);
  EXPECT_EQ(spec.scene.people[1].id, "crosser1");
  const double at = spec.generated.params.at("crosser1_at_s");
  const PersonState target = PersonScript(spec.scene.people[0]).at(at);
  const PersonState crosser = PersonScript(spec.scene.people[1]).at(at);
  const double behind = spec.generated.params.at("crosser1_behind_target_m");
  EXPECT_NEAR((crosser.position - target.position).norm(), behind, 0.25);
}

TEST(GeneratorEvents, LeavingViewTargetOutrunsTheRobotsTurnAndStopsBehindIt) {
  // Checked on the file alone: a robot standing the follow distance behind where the target
  // turns aside, turning towards it as fast as the scene lets it, has it outside the image's
  // horizontal field of view at some time during its hurried walk back past; the target then
  // stands behind that robot within the following band's reach, and walks on.
  constexpr double kPi = 3.14159265358979323846, kDt = 0.02;
  const double half_fov = std::atan(std::tan(30 / 180.0 * kPi) * 640 / 480);
  const auto angle = [](const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); };
  const auto wrap = [](double a) { return std::atan2(std::sin(a), std::cos(a)); };
  for (const std::string world : {"hall", "hallway", "room"})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      SCOPED_TRACE(fmt::format("{} seed {}", world, seed));
      const ScenarioSpec spec = parseScenario(generateScenario("leaving_view", world, seed), "l.yaml");
      const PersonConfig& target = spec.scene.people.at(0);
      std::vector<WalkTo> walks;
      for (const auto& step : target.path)
        if (const auto* w = std::get_if<WalkTo>(&step)) walks.push_back(*w);
      ASSERT_GE(walks.size(), 4u);
      const double fd = spec.controller.follow_distance_m;
      const double turn_radps = spec.controller.max_omega_radps;
      EXPECT_LE(turn_radps, 0.3 + 1e-9);
      const Eigen::Vector2d heading = (walks[0].to - target.start).normalized();
      const Eigen::Vector2d robot_at = walks[0].to - fd * heading;
      const Eigen::Vector2d p2 = walks[1].to, p3 = walks[2].to;
      double yaw = angle(p2 - robot_at), worst = 0;
      const double pass_s = (p3 - p2).norm() / walks[2].speed_mps;
      for (double t = 0; t <= pass_s; t += kDt) {
        const double bearing = angle(p2 + (p3 - p2) * (t / pass_s) - robot_at);
        yaw += std::clamp(wrap(bearing - yaw), -turn_radps * kDt, turn_radps * kDt);
        worst = std::max(worst, std::abs(wrap(bearing - yaw)));
      }
      EXPECT_GT(worst, half_fov) << "the target never leaves the image";
      EXPECT_LT((p3 - robot_at).dot(heading), 0) << "the target stops in front of the robot";
      EXPECT_LT((p3 - robot_at).norm(), fd + 0.5) << "the target stops out of the following band's reach";
      EXPECT_GT(walks[2].speed_mps, walks[1].speed_mps) << "the walk back past is not hurried";
    }
}

}  // namespace
}  // namespace followsim
