#include "core/nn/gram.h"

#include <cassert>
#include <cstddef>
#include <cstring>

namespace gyrocomp {
namespace {

// Two doubles in one SSE2 register (GCC/Clang vector extension; on other
// targets the compiler lowers it to the equivalent scalar code).
typedef double Double2 __attribute__((vector_size(16)));

inline Double2 Load2(const double* p) {
  Double2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

constexpr int kTile = 3;

}  // namespace

void AddLowerGram(const double* j, int rows, int p, double* a) {
  assert(rows > 0 && rows % 2 == 0 && p >= 1);
  const auto column = [&](int c) {
    // Past the last column, repeat it: the extra products are discarded.
    return j + static_cast<std::ptrdiff_t>(c < p ? c : p - 1) * rows;
  };
  for (int r0 = 0; r0 < p; r0 += kTile) {
    const double* row_cols[kTile];
    for (int r = 0; r < kTile; ++r) row_cols[r] = column(r0 + r);
    const int c_end = r0 + kTile < p ? r0 + kTile : p;
    for (int c0 = 0; c0 < c_end; c0 += kTile) {
      const double* col_cols[kTile];
      for (int c = 0; c < kTile; ++c) col_cols[c] = column(c0 + c);
      Double2 acc[kTile][kTile] = {};
      for (int s = 0; s < rows; s += 2) {
        Double2 b[kTile];
        for (int c = 0; c < kTile; ++c) b[c] = Load2(col_cols[c] + s);
        for (int r = 0; r < kTile; ++r) {
          const Double2 x = Load2(row_cols[r] + s);
          for (int c = 0; c < kTile; ++c) acc[r][c] += x * b[c];
        }
      }
      for (int r = 0; r < kTile; ++r) {
        for (int c = 0; c < kTile; ++c) {
          const int row = r0 + r;
          const int col = c0 + c;
          if (row < p && col <= row) {
            a[row + static_cast<std::ptrdiff_t>(col) * p] += acc[r][c][0] + acc[r][c][1];
          }
        }
      }
    }
  }
}

}  // namespace gyrocomp
