#include "sim/profile.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp::sim {

absl::StatusOr<SimProfile> ParseSimProfile(std::string_view name) {
  if (name == "easy") return SimProfile::kEasy;
  if (name == "hard") return SimProfile::kHard;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown simulator profile '", std::string(name), "': expected easy or hard"));
}

std::string_view SimProfileName(SimProfile profile) {
  return profile == SimProfile::kHard ? "hard" : "easy";
}

}  // namespace gyrocomp::sim
