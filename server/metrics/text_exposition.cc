#include "server/metrics/text_exposition.h"

#include <cmath>
#include <cstdio>

#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

const char* TypeName(TextExposition::Type type) {
  switch (type) {
    case TextExposition::Type::kCounter:
      return "counter";
    case TextExposition::Type::kGauge:
      return "gauge";
    case TextExposition::Type::kHistogram:
      return "histogram";
  }
  return "untyped";
}

// Help text escapes backslash and newline; label values also the quote.
std::string Escape(const std::string& in, bool quote) {
  std::string out;
  out.reserve(in.size());
  for (char c : in) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (quote && c == '"') {
      out += "\\\"";
    } else {
      out += c;
    }
  }
  return out;
}

std::string FormatValue(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    return absl::StrCat(static_cast<long long>(v));
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

}  // namespace

void TextExposition::Family(const std::string& name, Type type, const std::string& help) {
  absl::StrAppend(&text_, "# HELP ", name, " ", Escape(help, false), "\n", "# TYPE ", name, " ",
                  TypeName(type), "\n");
}

void TextExposition::Sample(const std::string& name, const Labels& labels, double value) {
  Line(name, labels, FormatValue(value));
}

void TextExposition::HistogramSeries(const std::string& name, const Labels& labels,
                                     const Histogram::Snapshot& snapshot) {
  Labels with_le = labels;
  with_le.emplace_back("le", "");
  for (std::size_t i = 0; i < snapshot.cumulative.size(); ++i) {
    with_le.back().second =
        i < snapshot.upper_bounds.size() ? FormatValue(snapshot.upper_bounds[i]) : "+Inf";
    Line(name + "_bucket", with_le, absl::StrCat(snapshot.cumulative[i]));
  }
  Line(name + "_sum", labels, FormatValue(snapshot.sum));
  Line(name + "_count", labels, absl::StrCat(snapshot.count));
}

void TextExposition::Line(const std::string& name, const Labels& labels, const std::string& value) {
  text_ += name;
  if (!labels.empty()) {
    text_ += '{';
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (i > 0) text_ += ',';
      absl::StrAppend(&text_, labels[i].first, "=\"", Escape(labels[i].second, true), "\"");
    }
    text_ += '}';
  }
  absl::StrAppend(&text_, " ", value, "\n");
}

const char* TextExposition::ContentType() { return "text/plain; version=0.0.4; charset=utf-8"; }

}  // namespace gyrocomp
