#ifndef GYROCOMP_MATLAB_MAT_VALUE_H_
#define GYROCOMP_MATLAB_MAT_VALUE_H_

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gyrocomp::matlab {

// One MATLAB value, as a .mat file holds it (matlab/mat_file.h writes it):
//   kDouble   a real double matrix, rows x cols, column-major ([] is 0 x 0);
//   kLogical  a logical scalar;
//   kText     a char row vector (ASCII; other bytes are stored as they are);
//   kStruct   a 1 x 1 struct, fields in the order they were set;
//   kStructs  an n x 1 struct array, every element a kStruct with the same
//             field names in the same order (StructArray makes them so);
//   kCell     an n x 1 cell array.
// A plain value type: copy, move and compare it freely.
struct MatField;

struct MatValue {
  enum class Kind { kDouble, kLogical, kText, kStruct, kStructs, kCell };

  Kind kind = Kind::kDouble;
  std::size_t rows = 0;            // kDouble
  std::size_t cols = 0;            // kDouble
  std::vector<double> numbers;     // kDouble: rows * cols values; kLogical: one, 0 or 1
  std::string text;                // kText
  std::vector<MatField> fields;    // kStruct, in the order they were set
  std::vector<MatValue> elements;  // kStructs, kCell

  static MatValue Matrix(std::vector<double> column_major, std::size_t rows, std::size_t cols);
  static MatValue Column(std::vector<double> values);  // n x 1
  static MatValue Scalar(double value);
  static MatValue Empty();  // []
  static MatValue Logical(bool value);
  static MatValue Text(std::string text);
  static MatValue Struct();
  // Elements that lack a field another one has get it as [] (in the order
  // the fields were first seen). REQUIRES: every element is a kStruct.
  static MatValue StructArray(std::vector<MatValue> elements);
  static MatValue Cell(std::vector<MatValue> elements);

  // kStruct: sets field `name` (replacing one of that name) and returns
  // *this, so fields chain: MatValue::Struct().Set("t_s", ...).Set(...).
  MatValue& Set(const std::string& name, MatValue value);
  // kStruct: the field, or null.
  const MatValue* Find(const std::string& name) const;
};

// One field of a kStruct. (A struct of its own rather than a std::pair, so
// that MatValue can hold them while it is still incomplete.)
struct MatField {
  std::string name;
  MatValue value;
};

// Whether `name` is a valid MATLAB variable or field name: a letter, then up
// to 62 letters, digits or underscores.
bool IsMatName(const std::string& name);

// `name` made valid: other bytes become '_', a name not starting with a
// letter gets the prefix "x", and it is cut to 63 characters.
std::string ToMatName(const std::string& name);

}  // namespace gyrocomp::matlab

#endif  // GYROCOMP_MATLAB_MAT_VALUE_H_
