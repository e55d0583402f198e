#include "client/model_selector.h"

#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {

ModelSelector ModelSelector::Version(std::int64_t version) {
  ModelSelector s;
  s.kind_ = Kind::kVersion;
  s.version_ = version;
  s.alias_.clear();
  return s;
}

ModelSelector ModelSelector::Alias(std::string alias) {
  ModelSelector s;
  s.alias_ = std::move(alias);
  return s;
}

ModelSelector ModelSelector::Latest() {
  ModelSelector s;
  s.kind_ = Kind::kLatest;
  s.alias_.clear();
  return s;
}

std::string ModelSelector::ToString() const {
  switch (kind_) {
    case Kind::kVersion:
      return absl::StrCat("version ", version_);
    case Kind::kLatest:
      return "latest";
    case Kind::kAlias:
      break;
  }
  return absl::StrCat("alias ", alias_);
}

absl::StatusOr<ModelSelector> ParseModelSelector(const std::string& text) {
  if (text.empty()) return absl::InvalidArgumentError("empty model selector");
  if (text == "latest") return ModelSelector::Latest();
  std::string digits = text;
  if ((digits[0] == 'v' || digits[0] == 'V') && digits.size() > 1 &&
      absl::ascii_isdigit(static_cast<unsigned char>(digits[1]))) {
    digits.erase(0, 1);
  }
  const bool numeric = absl::ascii_isdigit(static_cast<unsigned char>(digits[0])) ||
                       digits[0] == '-' || digits[0] == '+';
  if (!numeric) return ModelSelector::Alias(text);
  std::int64_t version = 0;
  if (!absl::SimpleAtoi(digits, &version)) {
    return absl::InvalidArgumentError(
        absl::StrCat("model selector '", text, "' is neither a version number nor an alias"));
  }
  if (version < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("model version must be at least 1, got ", version));
  }
  return ModelSelector::Version(version);
}

}  // namespace gyrocomp
