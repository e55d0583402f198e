#ifndef GYROCOMP_CORE_DATA_FORMAT_DOUBLE_H_
#define GYROCOMP_CORE_DATA_FORMAT_DOUBLE_H_

#include <string>

namespace gyrocomp {

// Appends the shortest decimal text that reads back (std::from_chars) as
// exactly `value`: at most 17 significant digits, "nan", "inf" or "-inf" for
// non-finite values. Locale independent. Used by the CSV writer and in error
// messages, where six digits could make two different times look equal.
void AppendDouble(double value, std::string* out);
std::string FormatDouble(double value);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_FORMAT_DOUBLE_H_
