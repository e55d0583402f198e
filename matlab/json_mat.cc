#include "matlab/json_mat.h"

#include <limits>
#include <vector>

namespace gyrocomp::matlab {
namespace {

bool IsNumberOrNull(const nlohmann::json& j) { return j.is_number() || j.is_null(); }

double NumberOrNaN(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

bool AllNumbers(const nlohmann::json& array) {
  for (const nlohmann::json& e : array) {
    if (!IsNumberOrNull(e)) return false;
  }
  return true;
}

bool AllObjects(const nlohmann::json& array) {
  for (const nlohmann::json& e : array) {
    if (!e.is_object()) return false;
  }
  return true;
}

// Every element an object with the first one's keys, all numbers or nulls.
bool IsTable(const nlohmann::json& array) {
  const nlohmann::json& first = array.front();
  for (const nlohmann::json& e : array) {
    if (e.size() != first.size()) return false;
    for (const auto& [key, value] : e.items()) {
      if (!first.contains(key) || !IsNumberOrNull(value)) return false;
    }
  }
  return true;
}

MatValue ArrayToMat(const nlohmann::json& array) {
  if (array.empty()) return MatValue::Empty();
  if (AllNumbers(array)) {
    std::vector<double> column;
    for (const nlohmann::json& e : array) column.push_back(NumberOrNaN(e));
    return MatValue::Column(std::move(column));
  }
  std::vector<MatValue> elements;
  if (AllObjects(array)) {
    if (IsTable(array)) {
      MatValue table = MatValue::Struct();
      for (const auto& [key, unused] : array.front().items()) {
        std::vector<double> column;
        for (const nlohmann::json& e : array) column.push_back(NumberOrNaN(e.at(key)));
        table.Set(ToMatName(key), MatValue::Column(std::move(column)));
      }
      return table;
    }
    for (const nlohmann::json& e : array) elements.push_back(JsonToMat(e));
    return MatValue::StructArray(std::move(elements));
  }
  for (const nlohmann::json& e : array) elements.push_back(JsonToMat(e));
  return MatValue::Cell(std::move(elements));
}

}  // namespace

MatValue JsonToMat(const nlohmann::json& j) {
  if (j.is_object()) {
    MatValue s = MatValue::Struct();
    for (const auto& [key, value] : j.items()) s.Set(ToMatName(key), JsonToMat(value));
    return s;
  }
  if (j.is_array()) return ArrayToMat(j);
  if (j.is_boolean()) return MatValue::Logical(j.get<bool>());
  if (j.is_number()) return MatValue::Scalar(j.get<double>());
  if (j.is_string()) return MatValue::Text(j.get<std::string>());
  return MatValue::Empty();
}

}  // namespace gyrocomp::matlab
