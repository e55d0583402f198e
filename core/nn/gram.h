#ifndef GYROCOMP_CORE_NN_GRAM_H_
#define GYROCOMP_CORE_NN_GRAM_H_

namespace gyrocomp {

// Lower triangle of a += j' j, the Gram matrix of the columns of j: for
// row >= col, a(row, col) += sum_s j(s, row) j(s, col). This is the
// Levenberg-Marquardt J'J accumulation (core/nn/derivatives.h), the hot loop
// of trainlm: for a 3x5x1 network it is ~350 multiply-adds per sample.
//
// j is rows x p column-major, a is p x p column-major; the strict upper
// triangle of a is left untouched. REQUIRES: rows even (> 0), p >= 1.
//
// Written for small p (tens): 3x3 tiles of a are held in registers while
// the rows stream through in pairs, which is about 1.6x faster than Eigen's
// general symmetric rank update at these sizes with SSE2. Each entry is the
// sum of its even-row and odd-row partial sums, accumulated in row order:
// the result does not depend on the CPU beyond IEEE-754 double arithmetic.
//
// Thread safety: pure function of its arguments.
void AddLowerGram(const double* j, int rows, int p, double* a);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_GRAM_H_
