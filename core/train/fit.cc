#include "core/train/fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "core/base/status_macros.h"
#include "core/data/features.h"
#include "core/data/preprocess.h"
#include "core/live/live_score.h"
#include "core/metrics/pooled.h"
#include "core/model/compensator.h"
#include "core/train/confidence.h"
#include "core/train/drift_refine.h"
#include "core/train/family_select.h"
#include "core/train/heldout_live.h"
#include "core/train/hop_fit.h"
#include "core/train/recipe_options.h"
#include "core/train/record_split.h"
#include "core/train/train_member.h"

namespace gyrocomp {
namespace {

// Fewest feature samples a fit accepts: a 3x5x1 network has 26 parameters.
constexpr int kMinTrainingSamples = 50;

// A restart's network and how it did on the held-out data.
struct Candidate {
  TrainedMember member;
  std::vector<Eigen::VectorXd> held_out_drift;  // records left out whole, if any
  std::vector<Eigen::VectorXd> held_out_theta;  // the solves behind held_out_drift
  Eigen::VectorXd mode_coefficients;            // hop tracking, if any
  double ratio = 0.0;  // compensated std / raw std, pooled over held-out records
  int index = 0;
};

// The per-step mean squared error of the steps D̄_t - D̄_{t-1}, t >= 2, of
// leave-one-record-out drift curves (normalised units): `drift[r]` belongs
// to records[r]; several members' curves are averaged first. (The held-out
// ratio comes from the live path instead: LeaveOneOutLive.)
double LeaveOneOutStepMse(const std::vector<DriftRecord>& records,
                          const std::vector<const Candidate*>& members) {
  double step_sq = 0.0;
  long steps = 0;
  for (std::size_t r = 0; r < records.size(); ++r) {
    Eigen::VectorXd drift = Eigen::VectorXd::Zero(records[r].bias.size());
    for (const Candidate* c : members) drift += c->held_out_drift[r];
    drift /= static_cast<double>(members.size());
    const Eigen::VectorXd raw = records[r].bias.array() - records[r].bias.mean();
    for (Eigen::Index t = kFirstFeatureSample; t < raw.size(); ++t) {
      const double e = (raw[t] - raw[t - 1]) - (drift[t] - drift[t - 1]);
      step_sq += e * e;
      ++steps;
    }
  }
  return steps > 0 ? step_sq / static_cast<double>(steps) : 0.0;
}

// Pooled (degrees-of-freedom weighted) std ratio of a model over records,
// each run through the live path and scored as `gyrocomp score` scores it:
// the figure that selects models. With `per_record`, also each record's
// score, and with `traces` the records' ValidationTraces from those runs.
double CompensatedRatio(const Model& model, const std::vector<Record>& records,
                        std::vector<HeldOutRecordScore>* per_record = nullptr,
                        std::vector<ValidationTrace>* traces = nullptr) {
  PooledRatio pooled;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Record& r = records[k];
    const LiveRun run = RunLive(model, r);
    const RecordScore score = ScoreLiveRun(model, r, run);
    KeepValidationTrace(k, records.size(), r.name, r.t_s, r.bias_hz,
                        run.compensation.compensated_bias_hz, run.compensation.predicted_drift_hz,
                        score, traces);
    pooled.Add(score.std_before_hz, score.std_after_hz, static_cast<double>(r.size()) - 1.0);
    if (per_record != nullptr) {
      per_record->push_back(HeldOutRecordScore{.name = r.name,
                                               .index = static_cast<int>(per_record->size()),
                                               .num_samples = static_cast<long>(r.size()),
                                               .std_before_hz = score.std_before_hz,
                                               .std_after_hz = score.std_after_hz,
                                               .ratio = score.ratio});
    }
  }
  return pooled.Ratio();
}

// The members' networks and, with hop tracking, the mean of their mode
// terms (SetModeTerms).
void SetMembers(const std::vector<const Candidate*>& members, Model& model) {
  model.ensemble.clear();
  std::vector<const Eigen::VectorXd*> coefficients;
  for (const Candidate* c : members) {
    model.ensemble.push_back(c->member.network);
    coefficients.push_back(&c->mode_coefficients);
  }
  SetModeTerms(coefficients, model);
}

// Leave-one-record-out scores of `members` on the live path
// (LeaveOneOutLive): `model` with these members, each record run raw;
// with `traces`, their ValidationTraces too.
std::vector<HeldOutRecordScore> MembersLeaveOneOut(const std::vector<const Candidate*>& members,
                                                   const Model& model,
                                                   const std::vector<const Record*>& raw,
                                                   const std::vector<Record>& clean,
                                                   std::vector<ValidationTrace>* traces = nullptr,
                                                   std::vector<RecordTrace>* runs = nullptr) {
  Model with = model;
  SetMembers(members, with);
  std::vector<const std::vector<Eigen::VectorXd>*> theta;
  for (const Candidate* c : members) theta.push_back(&c->held_out_theta);
  return LeaveOneOutLive(with, theta, raw, clean, traces, runs);
}

// Root mean squared error of the compensated bias steps b_t - b_{t-1}
// against the predicted drift steps, t >= 2, over records, in Hz (the live
// path's output).
double CompensatedStepRmse(const Model& model, const std::vector<Record>& records) {
  PooledRms rms;
  for (const Record& r : records) {
    const Compensation c = RunLive(model, r).compensation;
    for (std::size_t t = kFirstFeatureSample; t < r.size(); ++t) {
      rms.AddSquare(c.compensated_bias_hz[t] - c.compensated_bias_hz[t - 1]);
    }
  }
  return rms.Value();
}

// Mean squared per-step error of the model on features, normalised units.
double FeatureMse(const Model& model, const FeatureSet& f) {
  PooledRms rms;
  for (int i = 0; i < f.num_samples(); ++i) {
    rms.AddSquare(f.y[static_cast<std::size_t>(i)] -
                  model.PredictStep(&f.x[3 * static_cast<std::size_t>(i)]));
  }
  return rms.MeanSquare();
}

std::uint64_t MemberSeed(std::uint64_t recipe_seed, int restart) {
  // SplitMix64 step: decorrelates consecutive restarts' initialisations.
  std::uint64_t z = recipe_seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(restart + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

absl::Status CheckRecords(const std::vector<Record>& records) {
  if (records.empty()) return absl::InvalidArgumentError("no training records");
  for (std::size_t k = 0; k < records.size(); ++k) {
    GYRO_RETURN_IF_ERROR(ValidateRecord(records[k], 3));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<FitResult> Fit(const std::string& serial, const std::vector<Record>& records,
                              const Recipe& recipe, const FitHooks& hooks) {
  GYRO_RETURN_IF_ERROR(ValidateRecipe(recipe));
  if (!recipe.candidates.empty()) return FitFamilies(serial, records, recipe, hooks);
  GYRO_RETURN_IF_ERROR(CheckRecords(records));
  auto progress = [&](FitProgress p) {
    if (hooks.on_progress) hooks.on_progress(p);
  };
  progress({"preprocess", 0, 0, 0.0, 0.0});

  FitReport report;
  report.recipe = recipe.name;
  report.num_records = static_cast<int>(records.size());
  report.data_fingerprint = FingerprintRecords(records);
  std::vector<Record> clean;
  std::vector<const Record*> clean_raw;  // the raw record of each clean one
  for (const Record& raw : records) {
    PreprocessReport pre;
    GYRO_ASSIGN_OR_RETURN(Record rec, Preprocess(raw, recipe.preprocess, &pre));
    report.glitches_replaced += pre.bias_replaced + pre.intensity_replaced;
    report.num_samples += static_cast<long>(rec.size());
    if (rec.size() < 3) continue;
    clean.push_back(std::move(rec));
    clean_raw.push_back(&raw);
  }

  Model model;
  model.serial = serial;
  model.recipe = recipe.name;
  model.preprocess = recipe.preprocess;
  model.anchored = recipe.anchored;
  if (clean.empty()) {
    return absl::InvalidArgumentError("no record has 3 samples after preprocessing");
  }
  // The first record's median spacing, as scoring measures it: a gap in a
  // training record must not shift the period every later record is
  // checked against.
  model.sample_period_s = MedianSamplePeriod(clean.front());
  GYRO_ASSIGN_OR_RETURN(model.normaliser, Normaliser::Fit(clean));

  const RecordSplit split = SplitRecords(clean, recipe.validation_fraction);
  const FeatureSet train = MakeFeatures(split.train, model.normaliser);
  const FeatureSet held_out = MakeFeatures(split.held_out, model.normaliser);
  if (train.num_samples() < kMinTrainingSamples) {
    return absl::InvalidArgumentError(absl::StrCat(
        "too few samples to train: ", train.num_samples(), " training steps after preprocessing",
        " and hold-out, at least ", kMinTrainingSamples, " are needed"));
  }
  // Selection records: the held-out tails, or the training records
  // themselves when every record was too short to hold a tail out.
  const std::vector<Record>& selection = split.held_out.empty() ? split.train : split.held_out;
  const double span_hz = model.normaliser.bias_span_hz();
  const double goal_mse = std::pow(recipe.goal_rmse_hz / span_hz, 2.0);

  if (recipe.hop_tracking) {
    model.hops = FindHopModes(split.train, model.normaliser, {}, &report.hops_found);
    if (!model.hops.enabled()) model.hops = HopModes{};
    report.modes_tracked = static_cast<int>(model.hops.levels.size());
  }
  MemberData data{train, held_out, {}, {}, goal_mse};
  if (recipe.drift_epochs > 0 || recipe.start == MemberStart::kOutputError) {
    data.drift_train =
        MakeDriftRecords(split.train, model.normaliser, recipe.drift_weight_exponent, &model.hops);
    data.drift_held_out = MakeDriftRecords(split.held_out, model.normaliser,
                                           recipe.drift_weight_exponent, &model.hops);
  }

  const int restarts = recipe.trainer == TrainerKind::kLinear ? 1 : recipe.restarts;
  std::vector<Candidate> candidates;
  for (int k = 0; k < restarts; ++k) {
    auto on_member = [&](const char* phase, int epoch, double train_figure, double held_figure) {
      // One-step phases report MSE (normalised), refinement reports ratios.
      const bool mse = std::string(phase) == "train";
      progress({phase, k, epoch, mse ? std::sqrt(train_figure) * span_hz : train_figure,
                mse ? std::sqrt(held_figure) * span_hz : held_figure});
    };
    GYRO_ASSIGN_OR_RETURN(BuiltMember built, BuildMember(recipe, data, MemberSeed(recipe.seed, k),
                                                         on_member, hooks.cancelled));
    Candidate c{std::move(built.member),
                std::move(built.held_out_drift),
                std::move(built.held_out_theta),
                std::move(built.mode_coefficients),
                0.0,
                k};
    if (!c.held_out_theta.empty()) {
      // Records held out whole: this member alone, each record compensated
      // raw through the live path by the member solved without it.
      c.ratio = PooledHeldOutRatio(MembersLeaveOneOut({&c}, model, clean_raw, split.train));
    } else {
      Model single = model;
      SetMembers({&c}, single);
      c.ratio = CompensatedRatio(single, selection);
    }
    candidates.push_back(std::move(c));
  }

  progress({"select", 0, 0, 0.0, 0.0});
  // Best held-out compensated ratio first; the restart index breaks ties so
  // the choice is deterministic.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.ratio < b.ratio; });
  const int members = std::min<int>(recipe.ensemble, static_cast<int>(candidates.size()));
  std::vector<const Candidate*> chosen;
  for (int k = 0; k < members; ++k) chosen.push_back(&candidates[k]);
  SetMembers(chosen, model);

  report.layer_sizes = model.ensemble.front().layer_sizes();
  report.ensemble_size = members;
  report.epochs = candidates.front().member.epochs;
  // With hop tracking the one-step features are not the model's: its steps
  // come from the compensator.
  report.train_rmse_hz = model.hops.enabled() ? CompensatedStepRmse(model, split.train)
                                              : std::sqrt(FeatureMse(model, train)) * span_hz;
  std::vector<RecordTrace> heldout_runs;
  if (!candidates.front().held_out_theta.empty()) {
    // Records held out whole: the ensemble of the chosen members, each
    // solved without the record it is scored on, run raw through the live
    // path; the per-step figure from the held-out curves.
    report.heldout_records = MembersLeaveOneOut(chosen, model, clean_raw, split.train,
                                                &report.validation_traces, &heldout_runs);
    report.validation_ratio = PooledHeldOutRatio(report.heldout_records);
    report.validation_rmse_hz = std::sqrt(LeaveOneOutStepMse(data.drift_train, chosen)) * span_hz;
    report.heldout_basis = kHeldOutWhole;
  } else {
    report.validation_rmse_hz = std::sqrt(FeatureMse(model, held_out)) * span_hz;
    report.validation_ratio =
        CompensatedRatio(model, selection, &report.heldout_records, &report.validation_traces);
    report.heldout_basis = split.held_out.empty() ? kHeldOutTraining : kHeldOutTails;
  }
  if (model.ensemble.size() >= 2) {
    const ConfidenceCalibration cal = !heldout_runs.empty() ? CalibrateOnHeldOutRuns(heldout_runs)
                                                            : CalibrateOnLivePath(model, selection);
    model.confidence_scale = cal.scale;
    report.confidence_scale = cal.scale;
    report.confidence_coverage = cal.coverage;
    report.confidence_samples = cal.samples;
  }
  return FitResult{std::move(model), std::move(report)};
}

}  // namespace gyrocomp
