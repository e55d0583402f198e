#include "matlab/mat_value.h"

#include <algorithm>

namespace gyrocomp::matlab {
namespace {

bool IsLetter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool IsNameChar(char c) { return IsLetter(c) || (c >= '0' && c <= '9') || c == '_'; }
constexpr std::size_t kMaxNameLength = 63;

}  // namespace

MatValue MatValue::Matrix(std::vector<double> column_major, std::size_t rows, std::size_t cols) {
  MatValue v;
  v.kind = Kind::kDouble;
  v.rows = rows;
  v.cols = cols;
  v.numbers = std::move(column_major);
  return v;
}

MatValue MatValue::Column(std::vector<double> values) {
  const std::size_t n = values.size();
  return n == 0 ? Empty() : Matrix(std::move(values), n, 1);
}

MatValue MatValue::Scalar(double value) { return Matrix({value}, 1, 1); }

MatValue MatValue::Empty() { return Matrix({}, 0, 0); }

MatValue MatValue::Logical(bool value) {
  MatValue v;
  v.kind = Kind::kLogical;
  v.numbers = {value ? 1.0 : 0.0};
  return v;
}

MatValue MatValue::Text(std::string text) {
  MatValue v;
  v.kind = Kind::kText;
  v.text = std::move(text);
  return v;
}

MatValue MatValue::Struct() {
  MatValue v;
  v.kind = Kind::kStruct;
  return v;
}

MatValue MatValue::StructArray(std::vector<MatValue> elements) {
  std::vector<std::string> names;
  for (const MatValue& e : elements) {
    for (const auto& [name, value] : e.fields) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  MatValue v;
  v.kind = Kind::kStructs;
  for (MatValue& e : elements) {
    MatValue aligned = Struct();
    for (const std::string& name : names) {
      const MatValue* field = e.Find(name);
      aligned.fields.push_back(MatField{name, field != nullptr ? *field : Empty()});
    }
    v.elements.push_back(std::move(aligned));
  }
  return v;
}

MatValue MatValue::Cell(std::vector<MatValue> elements) {
  MatValue v;
  v.kind = Kind::kCell;
  v.elements = std::move(elements);
  return v;
}

MatValue& MatValue::Set(const std::string& name, MatValue value) {
  for (auto& [field_name, field] : fields) {
    if (field_name == name) {
      field = std::move(value);
      return *this;
    }
  }
  fields.push_back(MatField{name, std::move(value)});
  return *this;
}

const MatValue* MatValue::Find(const std::string& name) const {
  for (const auto& [field_name, field] : fields) {
    if (field_name == name) return &field;
  }
  return nullptr;
}

bool IsMatName(const std::string& name) {
  return !name.empty() && name.size() <= kMaxNameLength && IsLetter(name[0]) &&
         std::all_of(name.begin(), name.end(), IsNameChar);
}

std::string ToMatName(const std::string& name) {
  std::string out(name);
  for (char& c : out) {
    if (!IsNameChar(c)) c = '_';
  }
  if (out.empty() || !IsLetter(out[0])) out.insert(out.begin(), 'x');
  if (out.size() > kMaxNameLength) out.resize(kMaxNameLength);
  return out;
}

}  // namespace gyrocomp::matlab
