// followsim bench: render-only stereo pairs per second against closed-loop ticks per second on
// the same scenario, measured alternately in one process so both see the same machine state; or,
// with --people, render-only pairs per second of the same scene with several numbers of people,
// and the social force model's cost per tick.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <fstream>

#include "scenarios/results/output_files.h"
#include "scenarios/loop/runner.h"
#include "scenarios/spec/spec.h"
#include "scenarios/spec/sweep.h"
#include "tools/commands.h"
#include "scenarios/loop/render_bench.h"
#include "sim/egl_context.h"

namespace followsim::tools {

namespace {

// Renders per measurement and measurements: a typo (--frames 1500000) is refused rather than run for
// days.
constexpr int kMaxBenchFrames = 10000;
constexpr int kMaxBenchRepeats = 100;

struct BenchArgs {
  std::string scenario;
  std::string variant;  // of a sweep file (scenarios/sweep.h): name, suffix after '@', or index
  int frames = 150;
  int repeats = 3;
  std::string tracker = "oracle";
  std::string json;
  std::vector<int> people;  // --people: render-only per number of people
  double lod_px = -1;       // --lod: replaces camera.lod_px; < 0: the scenario's
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double closedLoop(const ScenarioSpec& spec, int frames, const std::string& tracker, RunCost* cost) {
  RunOptions options;
  options.tracker = tracker;
  options.stop_at_s = frames / spec.scene.camera.rate_hz;
  Runner runner(spec, options);
  const RunResult r = runner.run();
  *cost = r.cost;
  return r.ticks.size() / r.cost.wall_s;
}

// Render-only pairs/s for each number of people, the counts alternating within each repeat; the
// social force model's milliseconds per tick with the last count's people.
int peopleBench(const BenchArgs& args, const ScenarioSpec& spec) {
  std::vector<ScenarioSpec> specs;
  for (int n : args.people) specs.push_back(withPeopleCount(spec, n));
  std::vector<std::vector<double>> fps(specs.size());
  std::vector<double> social_ms;
  for (int r = 0; r < args.repeats; ++r) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      fps[i].push_back(renderOnlyPairsPerSecond(specs[i], args.frames));
      std::cerr << fmt::format("repeat {}: {} people, render-only {:.1f} pairs/s\n", r + 1, args.people[i],
                               fps[i].back());
    }
    social_ms.push_back(socialForceMsPerTick(specs.back(), args.frames));
  }
  const auto& c = spec.scene.camera;
  const EglContext& egl = processEglContext();
  std::cout << fmt::format("bench {} by people ({}x{}, shadows {}, antialias {}, lod {} px, {} on {})\n"
                           "  render-only stereo pairs/s, median of {}:\n"
                           "  {:>6}  {:>8}  {:>10}\n",
                           spec.name, c.width, c.height, c.shadows ? "on" : "off", c.antialias_samples,
                           c.lod_px, egl.renderer(), egl.platform(), args.repeats, "people", "pairs/s",
                           fmt::format("ratio to {}", args.people.front()));
  std::vector<double> medians;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    medians.push_back(median(fps[i]));
    std::cout << fmt::format("  {:>6}  {:>8.1f}  {:>10.2f}\n", args.people[i], medians.back(),
                             medians.back() / medians.front());
  }
  // The laser scan's cost per tick belongs beside this line, measured the same way.
  const double social = median(social_ms);
  std::cout << fmt::format("  social force, {} reactive people: {:.3f} ms per tick (median of {})\n",
                           args.people.back(), social, args.repeats);
  if (!args.json.empty()) {
    nlohmann::json counts = nlohmann::json::array();
    for (std::size_t i = 0; i < specs.size(); ++i)
      counts.push_back({{"people", args.people[i]},
                        {"render_only_pairs_per_s", medians[i]},
                        {"ratio", medians[i] / medians.front()},
                        {"render_only_runs", fps[i]}});
    nlohmann::json j{{"scenario", spec.name},          {"lod_px", c.lod_px},
                     {"counts", counts},               {"social_force_ms_per_tick", social},
                     {"social_force_runs", social_ms}, {"gl_renderer", egl.renderer()}};
    writeFileAtomic(args.json, j.dump(2) + "\n");
  }
  return kExitOk;
}

int bench(const BenchArgs& args) {
  ScenarioSpec spec = loadScenarioVariant(args.scenario, args.variant);
  if (args.lod_px >= 0) spec.scene.camera.lod_px = args.lod_px;
  if (!args.people.empty()) return peopleBench(args, spec);
  std::vector<double> render_fps, loop_fps;
  RunCost cost;
  for (int r = 0; r < args.repeats; ++r) {
    render_fps.push_back(renderOnlyPairsPerSecond(spec, args.frames));
    loop_fps.push_back(closedLoop(spec, args.frames, args.tracker, &cost));
    std::cerr << fmt::format("repeat {}: render-only {:.1f} pairs/s, closed loop {:.1f} ticks/s\n", r + 1,
                             render_fps.back(), loop_fps.back());
  }
  const double render = median(render_fps), loop = median(loop_fps);
  const auto& c = spec.scene.camera;
  std::cout << fmt::format(
      "bench {} ({} people, {}x{}, shadows {}, antialias {}, {} on {})\n"
      "  render-only: {:.1f} stereo pairs/s (median of {})\n"
      "  closed loop ({} tracker): {:.1f} ticks/s (median of {})\n"
      "  ratio closed loop / render-only: {:.2f}\n"
      "  last closed-loop run, mean ms per tick: physics {:.2f}, render {:.2f}, ground truth {:.2f}, "
      "tracker {:.2f}, controller {:.3f}\n",
      spec.name, spec.scene.people.size() + static_cast<std::size_t>(spec.scene.crowd.count), c.width, c.height, c.shadows ? "on" : "off",
      c.antialias_samples, cost.gl_renderer, cost.egl_platform, render, args.repeats, args.tracker,
      loop, args.repeats, loop / render, meanOf(cost.stages.physics_ms), meanOf(cost.stages.render_ms),
      meanOf(cost.stages.ground_truth_ms), meanOf(cost.stages.tracker_ms),
      meanOf(cost.stages.controller_ms));
  if (!args.json.empty()) {
    nlohmann::json j{{"scenario", spec.name},
                     {"render_only_pairs_per_s", render},
                     {"closed_loop_ticks_per_s", loop},
                     {"ratio", loop / render},
                     {"render_only_runs", render_fps},
                     {"closed_loop_runs", loop_fps},
                     {"gl_renderer", cost.gl_renderer}};
    writeFileAtomic(args.json, j.dump(2) + "\n");
  }
  return kExitOk;
}
}  // namespace

void registerBench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Render-only stereo pairs/s against closed-loop ticks/s");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--variant", args->variant,
                  "of a sweep file: the variant (full name, the part after '@', or its index); default the first");
  cmd->add_option("--frames", args->frames, "ticks per measurement")->check(CLI::Range(1, kMaxBenchFrames));
  cmd->add_option("--repeats", args->repeats, "measurements of each, alternating")
      ->check(CLI::Range(1, kMaxBenchRepeats));
  cmd->add_option("--tracker", args->tracker, "tracker for the closed loop");
  cmd->add_option("--json", args->json, "also write the figures to this JSON file");
  cmd->add_option("--people", args->people,
                  "render-only only, for each of these numbers of people (the scenario's first N: listed, then "
                  "crowd walkers), e.g. 1,5,10,20,40; and the social force's cost per tick with the last")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--lod", args->lod_px, "replaces the scenario's camera lod_px (level of detail, px; 0 = off)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->callback([args] { guarded([args] { return bench(*args); }); });
}

}  // namespace followsim::tools
