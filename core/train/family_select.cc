#include "core/train/family_select.h"

#include <chrono>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/base/status_macros.h"
#include "core/live/evaluate.h"
#include "core/train/heldout_live.h"
#include "core/train/recipe_options.h"

namespace gyrocomp {
namespace {

// Record q of `records` compensated raw by `recipe` fitted on the others.
absl::StatusOr<HeldOutRecordScore> RefitWithout(const std::string& serial,
                                                const std::vector<Record>& records, std::size_t q,
                                                const Recipe& recipe, const FitHooks& hooks) {
  std::vector<Record> others;
  for (std::size_t r = 0; r < records.size(); ++r) {
    if (r != q) others.push_back(records[r]);
  }
  GYRO_ASSIGN_OR_RETURN(FitResult fit, Fit(serial, others, recipe, hooks));
  GYRO_ASSIGN_OR_RETURN(Evaluation e, EvaluateModel(fit.model, {records[q]}));
  const RecordScore& s = e.records.front().score;
  return HeldOutRecordScore{.name = records[q].name,
                            .index = static_cast<int>(q),
                            .num_samples = s.num_samples,
                            .std_before_hz = s.std_before_hz,
                            .std_after_hz = s.std_after_hz,
                            .ratio = s.ratio};
}

// The candidate's leave-one-record-out scores on the live path (header).
absl::StatusOr<std::vector<HeldOutRecordScore>> HeldOutScores(const std::string& serial,
                                                              const std::vector<Record>& records,
                                                              const Recipe& recipe,
                                                              const FitResult& fit,
                                                              const FitHooks& hooks) {
  if (fit.report.heldout_basis == kHeldOutWhole || records.size() < 2) {
    return fit.report.heldout_records;
  }
  std::vector<HeldOutRecordScore> out;
  for (std::size_t q = 0; q < records.size(); ++q) {
    GYRO_ASSIGN_OR_RETURN(HeldOutRecordScore s, RefitWithout(serial, records, q, recipe, hooks));
    out.push_back(std::move(s));
  }
  return out;
}

bool WorseThanNone(double ratio) { return !(ratio < 1.0); }  // NaN included

std::string Reason(const std::vector<CandidateScore>& candidates, std::size_t best,
                   std::size_t records) {
  std::vector<std::string> rejected;
  for (const CandidateScore& c : candidates) {
    if (c.rejected) rejected.push_back(c.recipe);
  }
  const CandidateScore& w = candidates[best];
  if (w.rejected) {
    return absl::StrFormat(
        "every candidate was worse than no compensation on held-out records; %s is the least bad "
        "(selection score %.4f, held-out ratio %.4f)",
        w.recipe, w.selection_score, w.heldout_ratio);
  }
  return absl::StrFormat(
      "%s has the lowest selection score of %d candidates (%.4f: root mean square of %d training "
      "records' leave-one-record-out ratios on the live path; held-out ratio %.4f)%s",
      w.recipe, candidates.size(), w.selection_score, records, w.heldout_ratio,
      rejected.empty() ? ""
                       : absl::StrCat("; rejected as worse than no compensation: ",
                                      absl::StrJoin(rejected, ", "))
                             .c_str());
}

}  // namespace

std::size_t PickCandidate(const std::vector<CandidateScore>& candidates) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    const CandidateScore& a = candidates[k];
    const CandidateScore& b = candidates[best];
    // Not rejected beats rejected; then the lower score (NaN never wins).
    if (a.rejected != b.rejected) {
      if (!a.rejected) best = k;
    } else if (a.selection_score < b.selection_score || std::isnan(b.selection_score)) {
      best = k;
    }
  }
  return best;
}

double SelectionScore(const std::vector<HeldOutRecordScore>& records) {
  if (records.empty()) return 0.0;
  double sq = 0.0;
  for (const HeldOutRecordScore& r : records) sq += r.ratio * r.ratio;
  return std::sqrt(sq / static_cast<double>(records.size()));
}

absl::StatusOr<FitResult> FitFamilies(const std::string& serial, const std::vector<Record>& records,
                                      const Recipe& recipe, const FitHooks& hooks) {
  std::vector<CandidateScore> scores;
  std::vector<FitResult> fits;
  std::size_t heldout_records = 0;
  for (std::size_t k = 0; k < recipe.candidates.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    const std::string& spec = recipe.candidates[k];
    absl::StatusOr<Recipe> candidate = RecipeFromSpec(spec);
    if (!candidate.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("recipe '", recipe.name, "' candidate '", spec,
                                                     "': ", candidate.status().message()));
    }
    if (!candidate->candidates.empty()) {
      return absl::InvalidArgumentError(absl::StrCat("recipe '", recipe.name, "' candidate '", spec,
                                                     "' itself selects between families"));
    }
    candidate->seed = recipe.seed;
    if (hooks.on_progress) hooks.on_progress({"select", static_cast<int>(k), 0, 0.0, 0.0});
    GYRO_ASSIGN_OR_RETURN(FitResult fit, Fit(serial, records, *candidate, hooks));
    GYRO_ASSIGN_OR_RETURN(const std::vector<HeldOutRecordScore> held,
                          HeldOutScores(serial, records, *candidate, fit, hooks));
    CandidateScore s;
    s.recipe = spec;
    s.heldout_ratio = PooledHeldOutRatio(held);
    s.selection_score = SelectionScore(held);
    for (const HeldOutRecordScore& r : held) {
      s.worst_record_ratio = std::max(s.worst_record_ratio, r.ratio);
    }
    s.rejected = WorseThanNone(s.heldout_ratio) || WorseThanNone(s.selection_score);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    heldout_records = held.size();
    scores.push_back(std::move(s));
    fits.push_back(std::move(fit));
  }
  if (fits.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("recipe '", recipe.name, "' has no candidates"));
  }
  const std::size_t best = PickCandidate(scores);
  FitResult out = std::move(fits[best]);
  out.model.recipe = recipe.name;
  out.report.recipe = recipe.name;
  out.report.selected = scores[best].recipe;
  out.report.selection_reason = Reason(scores, best, heldout_records);
  out.report.candidates = std::move(scores);
  return out;
}

}  // namespace gyrocomp
