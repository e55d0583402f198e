#ifndef GYROCOMP_CORE_TRAIN_RECORD_SPLIT_H_
#define GYROCOMP_CORE_TRAIN_RECORD_SPLIT_H_

#include <cstddef>
#include <vector>

#include "core/data/record.h"

namespace gyrocomp {

// Training records split in time: the head of each record trains, the tail
// (validation_fraction of it) is held out for early stopping and model
// selection. A tail shorter than kMinHeldOutSamples, or one that would leave
// a head shorter than that, is not held out (the record trains whole).
inline constexpr std::size_t kMinHeldOutSamples = 30;

struct RecordSplit {
  std::vector<Record> train;
  std::vector<Record> held_out;
};

RecordSplit SplitRecords(const std::vector<Record>& records, double validation_fraction);

// Samples [begin, end) of a record, optional channels included.
Record SliceRecord(const Record& record, std::size_t begin, std::size_t end);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_RECORD_SPLIT_H_
