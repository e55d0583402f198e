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

// Candidate k's comparison with the default, as a sentence fragment.
std::string Against(const std::vector<CandidateHeldOut>& candidates, std::size_t k) {
  const PairedComparison c = ComparePaired(candidates[0].records, candidates[k].records);
  if (c.records < 2) {
    return absl::StrFormat("%s: no paired held-out records to compare", candidates[k].score.recipe);
  }
  return absl::StrFormat("%s: held-out ratios x%.3f of %s's, standard error x%.3f",
                         candidates[k].score.recipe, std::exp(c.mean_log_diff),
                         candidates[0].score.recipe, std::exp(c.standard_error));
}

std::string Reason(const std::vector<CandidateHeldOut>& candidates, std::size_t best) {
  std::vector<std::string> rejected;
  for (const CandidateHeldOut& c : candidates) {
    if (c.score.rejected) rejected.push_back(c.score.recipe);
  }
  const CandidateScore& w = candidates[best].score;
  const CandidateScore& d = candidates[0].score;
  const std::size_t records = candidates[best].records.size();
  const std::string tail = rejected.empty()
                               ? ""
                               : absl::StrCat("; rejected as worse than no compensation: ",
                                              absl::StrJoin(rejected, ", "));
  if (w.rejected) {
    return absl::StrFormat(
        "every candidate was worse than no compensation on held-out records; %s is the least bad "
        "(selection score %.4f, held-out ratio %.4f)",
        w.recipe, w.selection_score, w.heldout_ratio);
  }
  if (d.rejected) {
    return absl::StrFormat(
        "the default %s was worse than no compensation on held-out records; %s has the lowest "
        "selection score of the others (%.4f: geometric mean of %d training records' "
        "leave-one-record-out ratios on the live path; held-out ratio %.4f)%s",
        d.recipe, w.recipe, w.selection_score, records, w.heldout_ratio, tail);
  }
  if (best == 0) {
    std::vector<std::string> others;
    for (std::size_t k = 1; k < candidates.size(); ++k) {
      if (!candidates[k].score.rejected) others.push_back(Against(candidates, k));
    }
    return absl::StrFormat(
        "%s, the default, kept: no other candidate beat it by more than one standard error on %d "
        "training records held out one at a time on the live path (%s; selection score %.4f, "
        "held-out ratio %.4f)%s",
        w.recipe, records, others.empty() ? "no other candidate left" : absl::StrJoin(others, "; "),
        w.selection_score, w.heldout_ratio, tail);
  }
  return absl::StrFormat(
      "%s beat the default %s by more than one standard error on %d training records held out one "
      "at a time on the live path (%s; selection score %.4f against %.4f, held-out ratio %.4f "
      "against %.4f)%s",
      w.recipe, d.recipe, records, Against(candidates, best), w.selection_score, d.selection_score,
      w.heldout_ratio, d.heldout_ratio, tail);
}

// Whether a beats b on score: lower, and a NaN never beats a number.
bool LowerScore(const CandidateScore& a, const CandidateScore& b) {
  return a.selection_score < b.selection_score ||
         (std::isnan(b.selection_score) && !std::isnan(a.selection_score));
}

}  // namespace

PairedComparison ComparePaired(const std::vector<HeldOutRecordScore>& base,
                               const std::vector<HeldOutRecordScore>& other) {
  PairedComparison c;
  if (base.size() != other.size()) return c;
  std::vector<double> d;
  for (std::size_t r = 0; r < base.size(); ++r) {
    if (base[r].name != other[r].name || base[r].index != other[r].index) return c;
    d.push_back(std::log(other[r].ratio) - std::log(base[r].ratio));
  }
  c.records = static_cast<int>(d.size());
  if (d.empty()) return c;
  double sum = 0.0;
  for (double x : d) sum += x;
  c.mean_log_diff = sum / static_cast<double>(d.size());
  if (d.size() < 2) return c;
  double sq = 0.0;
  for (double x : d) sq += (x - c.mean_log_diff) * (x - c.mean_log_diff);
  const double n = static_cast<double>(d.size());
  c.standard_error = std::sqrt(sq / (n - 1.0) / n);
  return c;
}

bool BeatsDefault(const PairedComparison& c) {
  return c.records >= 2 && c.mean_log_diff + c.standard_error < 0.0;  // false for NaN
}

std::size_t PickCandidate(const std::vector<CandidateHeldOut>& candidates) {
  std::size_t best = 0;
  if (!candidates[0].score.rejected) {
    // The default stays unless another beats it beyond the held-out noise.
    for (std::size_t k = 1; k < candidates.size(); ++k) {
      const CandidateHeldOut& a = candidates[k];
      if (a.score.rejected || !BeatsDefault(ComparePaired(candidates[0].records, a.records))) {
        continue;
      }
      if (best == 0 || LowerScore(a.score, candidates[best].score)) best = k;
    }
    return best;
  }
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    const CandidateScore& a = candidates[k].score;
    const CandidateScore& b = candidates[best].score;
    // Not rejected beats rejected; then the lower score (NaN never wins).
    if (a.rejected != b.rejected) {
      if (!a.rejected) best = k;
    } else if (LowerScore(a, b)) {
      best = k;
    }
  }
  return best;
}

double SelectionScore(const std::vector<HeldOutRecordScore>& records) {
  if (records.empty()) return 0.0;
  double sum = 0.0;
  for (const HeldOutRecordScore& r : records) {
    if (!(r.ratio > 0.0) || !std::isfinite(r.ratio)) return std::nan("");
    sum += std::log(r.ratio);
  }
  return std::exp(sum / static_cast<double>(records.size()));
}

absl::StatusOr<FitResult> FitFamilies(const std::string& serial, const std::vector<Record>& records,
                                      const Recipe& recipe, const FitHooks& hooks) {
  std::vector<CandidateHeldOut> scores;
  std::vector<FitResult> fits;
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
    scores.push_back({std::move(s), held});
    fits.push_back(std::move(fit));
  }
  if (fits.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("recipe '", recipe.name, "' has no candidates"));
  }
  const std::size_t best = PickCandidate(scores);
  FitResult out = std::move(fits[best]);
  out.model.recipe = recipe.name;
  out.report.recipe = recipe.name;
  out.report.selected = scores[best].score.recipe;
  out.report.selection_reason = Reason(scores, best);
  for (CandidateHeldOut& c : scores) out.report.candidates.push_back(std::move(c.score));
  return out;
}

}  // namespace gyrocomp
