// followsim eval: OTB-style scores of a tracker's boxes on a dataset sequence.
//
// The ground truth is the sequence's groundtruth_rect.txt (the target's visible box; frames
// written 0,0,0,0 have the target not visible and are not scored, as the closed-loop metrics
// skip such ticks). The prediction is an OTB x,y,w,h file (one line per frame; 0,0,0,0 or NaN =
// no box) or the CSV `followsim track` writes. It must have one box per ground-truth frame.
// Scores as scenarios/metrics.h defines them: precision at 20 and 50 px, success at IoU > 0.5 and
// the success AUC (a perfect tracker's is 20/21). Writes precision.png, success.png and eval.json.

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "scenarios/dataset_formats.h"
#include "scenarios/metrics.h"
#include "scenarios/recorders.h"
#include "tools/commands.h"

namespace followsim::tools {

namespace {
namespace fs = std::filesystem;

struct EvalArgs {
  std::string dataset;
  std::string sequence;
  std::string pred;
  std::string out;
  std::string label;
};

constexpr const char* kGroundTruth = "groundtruth_rect.txt";

// The sequence folder: DIR itself when it holds the ground truth, else DIR/--sequence, else the
// one sequence under DIR.
fs::path sequenceDir(const EvalArgs& args) {
  const fs::path root = args.dataset;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw std::invalid_argument("--dataset " + root.string() + " is not a folder");
  if (!args.sequence.empty()) {
    const fs::path dir = root / args.sequence;
    if (!fs::is_regular_file(dir / kGroundTruth, ec))
      throw std::invalid_argument(fmt::format("{} has no {}", dir.string(), kGroundTruth));
    return dir;
  }
  if (fs::is_regular_file(root / kGroundTruth, ec)) return root;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory() && fs::is_regular_file(it->path() / kGroundTruth)) found.push_back(it->path());
  if (found.size() == 1) return found.front();
  if (found.empty())
    throw std::invalid_argument(fmt::format("--dataset {} holds no {} (nor does any folder in it)", root.string(),
                                            kGroundTruth));
  std::string names;
  for (const auto& p : found) names += " " + p.filename().string();
  throw std::invalid_argument(
      fmt::format("--dataset {} holds {} sequences; name one with --sequence:{}", root.string(), found.size(), names));
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

int eval(const EvalArgs& args) {
  const fs::path seq = sequenceDir(args);
  const auto truth = readOtb(seq / kGroundTruth);
  const auto predicted = readPredictions(args.pred);
  if (predicted.size() != truth.size())
    throw std::invalid_argument(fmt::format("{} has {} frames but {} has {}: one box (or 0,0,0,0) per frame",
                                            args.pred, predicted.size(), (seq / kGroundTruth).string(),
                                            truth.size()));
  std::vector<FrameScore> scores;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth[i]) scores.push_back(scoreFrame(predicted[i], *truth[i]));

  Metrics metrics;
  metrics.tracking.visible_ticks = static_cast<int>(scores.size());
  otbScores(scores, metrics.tracking);
  const TrackingMetrics& t = metrics.tracking;

  const fs::path out = args.out.empty() ? fs::path(args.pred).replace_extension().concat("_eval") : fs::path(args.out);
  prepareOutputDir(out);
  const std::string label = args.label.empty() ? fs::path(args.pred).stem().string() : args.label;
  writeCurvePlots(metrics, out, label);
  nlohmann::json j{{"sequence", seq.string()},
                   {"prediction", args.pred},
                   {"frames", truth.size()},
                   {"scored_frames", scores.size()},
                   {"precision_20px", num(t.precision_20px)},
                   {"precision_50px", num(t.precision_50px)},
                   {"success_50", num(t.success_50)},
                   {"auc", num(t.auc)},
                   {"precision_curve", t.precision_curve},
                   {"success_curve", t.success_curve},
                   {"precision_thresholds_px", "0, 1, ..., 50"},
                   {"success_thresholds_iou", "0, 0.05, ..., 1 (success = IoU > threshold)"}};
  writeFileAtomic(out / "eval.json", j.dump(2) + "\n");
  std::cout << fmt::format(
      "{} on {}: {} frames, {} scored (target visible)\n"
      "  precision at 20 px {:.3f}, at 50 px {:.3f}; success at IoU 0.5 {:.3f}; AUC {:.3f}\n"
      "  wrote {}\n",
      label, seq.filename().string(), truth.size(), scores.size(), t.precision_20px, t.precision_50px, t.success_50,
      t.auc, out.string());
  return kExitOk;
}
}  // namespace

void registerEval(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("eval", "OTB precision and success of a tracker's boxes on a dataset sequence");
  cmd->add_option("--dataset", args->dataset, "sequence folder (or a dataset folder holding one)")->required();
  cmd->add_option("--sequence", args->sequence, "sequence name inside --dataset");
  cmd->add_option("--pred", args->pred, "predicted boxes: OTB x,y,w,h per line, or followsim track's CSV")->required();
  cmd->add_option("--out", args->out, "output folder (default: PRED without extension + _eval)");
  cmd->add_option("--label", args->label, "name in the plots' legend (default: PRED's file name)");
  cmd->callback([args] { guarded([args] { return eval(*args); }); });
}

}  // namespace followsim::tools
