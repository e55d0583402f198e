#include "client/cli/selection_output.h"

#include <sstream>

#include "absl/strings/str_cat.h"
#include "client/cli/table.h"

namespace gyrocomp::cli {

std::string SelectionText(const std::vector<CandidateScore>& candidates,
                          const std::string& selected, const std::string& reason) {
  if (candidates.empty()) return "";
  Table t({"candidate", "heldout_ratio", "selection_score", "worst_record", "rejected", "stored"});
  for (const CandidateScore& c : candidates) {
    t.AddRow({c.recipe, Fixed(c.heldout_ratio, 4), Fixed(c.selection_score, 4),
              Fixed(c.worst_record_ratio, 4), c.rejected ? "yes" : "no",
              c.recipe == selected ? "*" : ""});
  }
  std::ostringstream out;
  t.Print(out);
  out << "selected " << selected << ": " << reason << '\n';
  return out.str();
}

}  // namespace gyrocomp::cli
