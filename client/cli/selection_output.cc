#include "client/cli/selection_output.h"

#include <sstream>

#include "absl/strings/str_cat.h"
#include "client/cli/table.h"

namespace gyrocomp::cli {

void AddSelectionJson(nlohmann::json& j, const std::vector<CandidateScore>& candidates,
                      const std::string& selected, const std::string& reason) {
  if (candidates.empty()) return;
  nlohmann::json rows = nlohmann::json::array();
  for (const CandidateScore& c : candidates) {
    rows.push_back({{"recipe", c.recipe},
                    {"heldout_ratio", c.heldout_ratio},
                    {"selection_score", c.selection_score},
                    {"worst_record_ratio", c.worst_record_ratio},
                    {"rejected", c.rejected}});
  }
  j["candidates"] = std::move(rows);
  j["selected"] = selected;
  j["selection_reason"] = reason;
}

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
