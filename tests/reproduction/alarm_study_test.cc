// The drift alarms' detection study (reproduction/alarm_study.h) on gyros
// and records the monitor's options were not chosen on: those were tuned on
// serials AGEING-0001..0020, seeds 901 on; this runs FLEET-0001.. on seeds
// 5001 on. GYROCOMP_ALARM_STUDY_GYROS sets the number of gyros (6 here; the
// 20-gyro figures in docs/RELIABILITY.md "Drift alarms" come from 20).
// GYROCOMP_ALARM_STUDY_TUNING=1 runs the tuning gyros instead (AGEING-,
// seeds 901 on), for choosing options without reading the held-out ones.

#include "reproduction/alarm_study.h"

#include <cstdlib>
#include <iostream>
#include <string>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(AlarmStudyTest, AgedGyrosAlarmWithinHalfAnHourAndHealthyDaysStayQuiet) {
  AlarmStudyOptions options;
  const bool tuning = std::getenv("GYROCOMP_ALARM_STUDY_TUNING") != nullptr;
  options.serial_prefix = tuning ? "AGEING-" : "FLEET-";
  options.first_seed = tuning ? 901 : 5001;
  const char* gyros = std::getenv("GYROCOMP_ALARM_STUDY_GYROS");
  options.gyros = gyros != nullptr ? std::atoi(gyros) : 6;
  const auto study =
      RunAlarmStudy(options, [](const std::string& line) { std::cout << line << "\n"; });
  ASSERT_TRUE(study.ok()) << study.status();
  std::cout << "healthy: " << study->healthy_alarms << " alarms in " << study->healthy_hours
            << " h; aged (coupling +30 %): " << study->aged_detected << " of "
            << study->aged_streams << " streams alarmed within 30 min (start-up "
            << study->aged_detected_by_scenario[0] << ", mode hops "
            << study->aged_detected_by_scenario[1] << ", current steps "
            << study->aged_detected_by_scenario[2] << " of " << options.gyros << ")\n";
  // At most one false alarm per 24 h of healthy stream.
  EXPECT_LE(study->healthy_alarms, static_cast<int>(study->healthy_hours / 24.0));
  // Streams that start at switch-on: all but one alarmed within 30 min
  // (20 gyros: 19 of 20; the one left alarms at 35 min).
  EXPECT_GE(study->aged_detected_by_scenario[0], options.gyros - 1);
  // Warm streams depend on when their events come: 80 % over all (20 gyros:
  // 53 of 60, most of the rest between 30 and 40 min).
  EXPECT_GE(study->aged_detected, (8 * study->aged_streams + 9) / 10);
}

}  // namespace
}  // namespace gyrocomp
