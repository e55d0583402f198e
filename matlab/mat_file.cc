#include "matlab/mat_file.h"

#include <matio.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace gyrocomp::matlab {
namespace {

struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

struct MatClose {
  void operator()(mat_t* m) const { Mat_Close(m); }
};

// The first name in `value` (at `where`) that is not a MATLAB name, as
// "where.name"; empty when all are.
std::string BadName(const MatValue& value, const std::string& where) {
  if (value.kind == MatValue::Kind::kStruct) {
    for (const auto& [name, field] : value.fields) {
      const std::string path = where.empty() ? name : where + "." + name;
      if (!IsMatName(name)) return path;
      if (std::string bad = BadName(field, path); !bad.empty()) return bad;
    }
  }
  for (std::size_t i = 0; i < value.elements.size(); ++i) {
    const std::string path = where + "(" + std::to_string(i + 1) + ")";
    if (std::string bad = BadName(value.elements[i], path); !bad.empty()) return bad;
  }
  return {};
}

// The struct's field names, null-terminated, for Mat_VarCreateStruct2.
std::vector<const char*> FieldNames(const MatValue& s) {
  std::vector<const char*> names;
  for (const auto& [name, field] : s.fields) names.push_back(name.c_str());
  names.push_back(nullptr);
  return names;
}

// The matio variable for `value` (null when matio cannot allocate one).
Var ToVar(const std::string& name, const MatValue& value) {
  using K = MatValue::Kind;
  switch (value.kind) {
    case K::kDouble: {
      std::size_t dims[2] = {value.rows, value.cols};
      return Var(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                               const_cast<double*>(value.numbers.data()), 0));
    }
    case K::kLogical: {
      std::size_t dims[2] = {1, 1};
      std::uint8_t b = value.numbers.empty() || value.numbers[0] == 0.0 ? 0 : 1;
      return Var(Mat_VarCreate(name.c_str(), MAT_C_UINT8, MAT_T_UINT8, 2, dims, &b, MAT_F_LOGICAL));
    }
    case K::kText: {
      std::size_t dims[2] = {value.text.empty() ? 0u : 1u, value.text.size()};
      return Var(Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                               const_cast<char*>(value.text.data()), 0));
    }
    case K::kStruct:
    case K::kStructs: {
      const bool array = value.kind == K::kStructs;
      const MatValue empty = MatValue::Struct();
      const MatValue& shape = array ? (value.elements.empty() ? empty : value.elements[0]) : value;
      std::vector<const char*> names = FieldNames(shape);
      std::size_t dims[2] = {array ? value.elements.size() : 1u, 1};
      Var var(Mat_VarCreateStruct2(name.c_str(), 2, dims, names.data()));
      if (var == nullptr) return nullptr;
      for (std::size_t i = 0; i < dims[0]; ++i) {
        const MatValue& element = array ? value.elements[i] : value;
        for (const auto& [field_name, field] : element.fields) {
          Var child = ToVar(field_name, field);
          if (child == nullptr) return nullptr;
          // The struct owns the field from here on.
          Mat_VarSetStructFieldByName(var.get(), field_name.c_str(), i, child.release());
        }
      }
      return var;
    }
    case K::kCell: {
      std::size_t dims[2] = {value.elements.size(), 1};
      Var var(Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
      if (var == nullptr) return nullptr;
      for (std::size_t i = 0; i < value.elements.size(); ++i) {
        Var child = ToVar("", value.elements[i]);
        if (child == nullptr) return nullptr;
        Mat_VarSetCell(var.get(), static_cast<int>(i), child.release());
      }
      return var;
    }
  }
  return nullptr;
}

absl::Status Write(const std::string& tmp, const std::string& path, const MatValue& variables) {
  std::unique_ptr<mat_t, MatClose> mat(
      Mat_CreateVer(tmp.c_str(), "MATLAB 5.0 MAT-file, written by gyrocomp", MAT_FT_MAT5));
  if (mat == nullptr) {
    return absl::PermissionDeniedError("cannot create '" + path + "': " + std::strerror(errno));
  }
  for (const auto& [name, value] : variables.fields) {
    Var var = ToVar(name, value);
    if (var == nullptr || Mat_VarWrite(mat.get(), var.get(), MAT_COMPRESSION_NONE) != 0) {
      return absl::ResourceExhaustedError("cannot write variable '" + name + "' to '" + path + "'");
    }
  }
  if (Mat_Close(mat.release()) != 0) {
    return absl::ResourceExhaustedError("cannot finish writing '" + path + "'");
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status WriteMatFile(const std::string& path, const MatValue& variables) {
  if (variables.kind != MatValue::Kind::kStruct) {
    return absl::InvalidArgumentError("'" + path + "': the variables must be a struct");
  }
  if (const std::string bad = BadName(variables, ""); !bad.empty()) {
    return absl::InvalidArgumentError("'" + path + "': '" + bad + "' is not a MATLAB name");
  }
  const std::string tmp = path + ".tmp";
  absl::Status s = Write(tmp, path, variables);
  if (s.ok() && std::rename(tmp.c_str(), path.c_str()) != 0) {
    s = absl::PermissionDeniedError("cannot rename '" + tmp + "' to '" + path +
                                    "': " + std::strerror(errno));
  }
  if (!s.ok()) std::remove(tmp.c_str());
  return s;
}

}  // namespace gyrocomp::matlab
