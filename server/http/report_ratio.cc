#include "server/http/report_ratio.h"

#include <cstddef>
#include <string>

#include "nlohmann/json.hpp"

namespace gyrocomp {
namespace {

using nlohmann::json;

// Follows the nesting; at depth 1 (the report object's own keys) remembers
// whether the last key was "validation_ratio" and stops at its value.
class RatioFinder : public nlohmann::json_sax<json> {
 public:
  std::optional<double> ratio() const { return ratio_; }

  bool null() override { return Scalar(); }
  bool boolean(bool) override { return Scalar(); }
  bool number_integer(number_integer_t v) override { return Number(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return Number(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return Number(v); }
  bool string(string_t&) override { return Scalar(); }
  bool binary(binary_t&) override { return Scalar(); }
  bool start_object(std::size_t) override { return Open(true); }
  bool end_object() override { return Close(); }
  bool start_array(std::size_t) override { return Open(false); }
  bool end_array() override { return Close(); }
  bool key(string_t& k) override {
    wanted_ = depth_ == 1 && k == "validation_ratio";
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  // A value that is not the ratio's number: the key had another value.
  bool Scalar() {
    if (depth_ == 0) return false;  // the report is not an object
    return !wanted_;
  }
  bool Number(double v) {
    if (depth_ == 0) return false;
    if (!wanted_) return true;
    ratio_ = v;
    return false;  // found: stop reading
  }
  bool Open(bool object) {
    if (depth_ == 0 && !object) return false;
    if (wanted_) return false;  // the key's value is not a number
    ++depth_;
    return true;
  }
  bool Close() {
    --depth_;
    return true;
  }

  int depth_ = 0;
  bool wanted_ = false;
  std::optional<double> ratio_;
};

}  // namespace

std::optional<double> ReportHeldoutRatio(std::string_view report_json) {
  RatioFinder finder;
  json::sax_parse(report_json, &finder);
  return finder.ratio();
}

}  // namespace gyrocomp
