// The loader checks a scene against its world's static geometry (scenarios/spec/scene_clearance.h,
// the generator's own check): starts and walks that run into walls, pillars or furniture are
// errors naming the person, the step, the geom and the point, at the file, line and column of the
// key, with every other problem of the file.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "scenarios/spec/scene_clearance.h"
#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

std::string problemsOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

// A scenario in `world` whose target starts at `start` and walks to `to` (path[1]), after a wait.
std::string walk(const std::string& world, const Eigen::Vector2d& start, const Eigen::Vector2d& to) {
  return fmt::format(R"(name: t
duration: 10
world: {}
people:
  - id: target
    target: true
    start: [{}, {}]
    path:
      - {{wait: 1}}
      - {{to: [{}, {}], speed: 1.0}}
)",
                     world, start.x(), start.y(), to.x(), to.y());
}

std::string xy(const Eigen::Vector2d& p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }

TEST(ScenarioClearance, APathThroughAWallIsRejectedInEveryWorldNamingPersonStepGeomAndPoint) {
  // From a free point straight through the nearest wall; the hall's is the issue's x = 30, five
  // metres past its east wall.
  const struct {
    std::string world;
    Eigen::Vector2d start, to;
  } cases[] = {{"hall", {20, 0}, {30, 0}}, {"hallway", {0, 0}, {0, -3}}, {"room", {0, 0}, {-3, 0}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.world);
    // What runs into what, from the geometry itself.
    const Clearance expected =
        worldStaticGeometry(c.world).segmentClearance(c.start, c.to, bodyRadiusM(PersonConfig{}.height_m));
    ASSERT_FALSE(expected.ok());
    EXPECT_NE(expected.geom_name.find("wall"), std::string::npos) << expected.geom_name;
    const std::string msg = problemsOf(walk(c.world, c.start, c.to));
    EXPECT_NE(msg.find("test.yaml:10:14: key 'people[0].path[1].to': person 'target' step 1 (the walk from " +
                       xy(c.start) + " to " + xy(c.to) + ") runs into static geom '" + expected.geom_name + "' at " +
                       xy(expected.point)),
              std::string::npos)
        << msg;
    // The same walk stopped short of the wall loads.
    EXPECT_NO_THROW(parseScenario(walk(c.world, c.start, c.start + 0.3 * (c.to - c.start)), "ok.yaml"));
  }
}

TEST(ScenarioClearance, RobotStartInsideAPillarIsRejected) {
  // pillar_n: a round column of radius 0.3 m at (12, 6) in the hall.
  const std::string msg = problemsOf(R"(name: t
duration: 10
world: hall
robot: {start: [12.2, 6, 0]}
people:
  - id: target
    target: true
    start: [14, 6]
)");
  EXPECT_NE(msg.find("test.yaml:4:16: key 'robot.start': the robot's start (12.20, 6.00) runs into static geom "
                     "'pillar_n': the robot's footprint (radius 0.35 m) overlaps it by 0.45 m"),
            std::string::npos)
      << msg;
}

TEST(ScenarioClearance, PersonStartInsideAWallIsRejected) {
  const std::string msg = problemsOf(R"(name: t
duration: 10
world: hall
people:
  - id: target
    target: true
    start: [2, 0]
  - id: leaning
    start: [3, 9.9]
)");
  EXPECT_NE(msg.find("test.yaml:9:12: key 'people[1].start': person 'leaning' starts at (3.00, 9.90) in static geom "
                     "'wall_"),
            std::string::npos)
      << msg;
}

TEST(ScenarioClearance, OnlyWalksMoveAndEachStartsWhereThePreviousEnded) {
  // Turning, squatting and waiting beside a pillar are in place; the walk after them starts where
  // the first walk ended (from the start it would run into pillar_n).
  const std::string text = R"(name: t
duration: 20
world: hall
people:
  - id: target
    target: true
    start: [10, 6]
    path:
      - {to: [11.2, 5.2], speed: 1.0}
      - {turn: 90, rate_dps: 90}
      - {squat: 1.5}
      - {wait: 1}
      - {to: [13, 5.2], speed: 1.0}
)";
  ASSERT_FALSE(worldStaticGeometry("hall").segmentClearance({10, 6}, {13, 5.2}, 0.25).ok());
  EXPECT_NO_THROW(parseScenario(text, "ok.yaml"));
}

TEST(ScenarioClearance, EveryProblemOfTheFileIsReportedAtOnce) {
  const std::string msg = problemsOf(R"(name: t
duration: 10
world: hall
robot: {start: [5, 6, 0]}
people:
  - id: target
    target: true
    start: [0, 0]
    path:
      - {to: [0, 12], speed: 1.0}
      - {to: [0, 0], speed: 1.0}
      - {to: [1, 0], speed: fast}
)");
  EXPECT_NE(msg.find("test.yaml:4:16: key 'robot.start': the robot's start (5.00, 6.00) runs into static geom 'pillar_nw'"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("test.yaml:10:14: key 'people[0].path[0].to': person 'target' step 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.yaml:11:14: key 'people[0].path[1].to': person 'target' step 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.yaml:12:29: key 'people[0].path[2].speed': expected a number"), std::string::npos) << msg;
}

TEST(ScenarioClearance, AValidFilePassesInEveryWorld) {
  // Each world's own example route from its map comment.
  const std::map<std::string, std::string> routes = {
      {"hall", "start: [2, 0]\n    path:\n      - {to: [20, 0]}\n      - {to: [20, 3]}\n      - {to: [2, 3]}\n"},
      {"hallway", "start: [2.5, 0]\n    path:\n      - {to: [11, 0]}\n      - {to: [13.8, 1.6]}\n"},
      {"room", "start: [1.5, 0]\n    path:\n      - {to: [5, 0]}\n      - {to: [5, -2.3]}\n      - {to: [3, -2.3]}\n"}};
  for (const auto& [world, route] : routes) {
    const std::string text = "name: t\nduration: 10\nworld: " + world +
                             "\npeople:\n  - id: target\n    target: true\n    " + route;
    EXPECT_NO_THROW(parseScenario(text, world + ".yaml")) << text;
  }
}

TEST(ScenarioClearance, ClipsAcceptsOnlyTheWalkIntoTheGeomItNames) {
  const std::string base = R"(name: t
duration: 10
world: hall
people:
  - id: target
    target: true
    start: [11, 5]
    path:
      - {to: [13, 7], speed: 1.0, clips: CLIPS}
)";
  auto with = [&](const std::string& geom) {
    std::string text = base;
    text.replace(text.find("CLIPS"), 5, geom);
    return text;
  };
  EXPECT_NO_THROW(parseScenario(with("pillar_n"), "ok.yaml"));
  EXPECT_NE(problemsOf(with("pillar_s")).find("test.yaml:9:42: key 'people[0].path[0].clips': person 'target' step 0 "
                                              "runs into static geom 'pillar_n' at"),
            std::string::npos)
      << problemsOf(with("pillar_s"));
  // A waiver on a walk that keeps clear is stale.
  std::string clear = with("pillar_n");
  clear.replace(clear.find("[13, 7]"), 7, "[11, 3]");
  EXPECT_NE(problemsOf(clear).find("test.yaml:9:42: key 'people[0].path[0].clips': the walk keeps clear of static "
                                   "geometry; remove clips: 'pillar_n'"),
            std::string::npos)
      << problemsOf(clear);
}

TEST(ScenarioClearance, UnknownWorldIsReportedAtTheWorldKey) {
  const std::string msg = problemsOf("name: t\nduration: 10\nworld: atlantis\npeople: [{id: a, target: true, start: [0, 0]}]\n");
  EXPECT_NE(msg.find("test.yaml:3:8: key 'world': world 'atlantis' not found: no file "), std::string::npos) << msg;
  EXPECT_NE(msg.find("atlantis.xml"), std::string::npos) << msg;
}

TEST(ScenarioClearance, EachWorldIsCompiledOncePerProcess) {
  const StaticGeometry* first = &worldStaticGeometry("hallway");
  EXPECT_EQ(&worldStaticGeometry("hallway"), first);
  EXPECT_NE(&worldStaticGeometry("room"), first);
}

}  // namespace
}  // namespace followsim
