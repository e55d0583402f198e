#include "client/cli/confidence_output.h"

#include "absl/strings/str_cat.h"
#include "client/cli/table.h"

namespace gyrocomp::cli {

std::string ConfidenceLine(double scale, double coverage, long samples) {
  if (!(scale > 0.0)) return "";
  return absl::StrCat("confidence: 1 sigma = ", Fixed(scale, 3), " x the members' drift spread; ",
                      Percent(coverage), " of ", samples,
                      " held-out drift errors fall within it\n");
}

}  // namespace gyrocomp::cli
