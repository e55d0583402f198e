// The client library and the core trainers link into one program (the
// gyrocomp CLI, the fleet bench, the installed SDK next to a program's own
// training code). Both live in namespace gyrocomp, so a type name defined in
// both is an ODR violation: the linker keeps one inline destructor for two
// layouts. The CLI's `fit` once destroyed the core trainers' result with the
// client TrainResult's destructor (ASan: stack-buffer-overflow in
// TrainMember). Including the headers of both in one file turns such a
// clash into a compile error.

#include <type_traits>

#include "client/train_types.h"
#include "core/train/train_result.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(TypeNamesTest, ClientAndTrainerResultsAreDistinctTypes) {
  static_assert(!std::is_same_v<TrainResult, TrainerResult>);
  TrainResult client_result;
  client_result.serial = "GYRO-1";
  client_result.layer_sizes = {3, 5, 1};
  const TrainerResult trainer_result{.network = Network::CreateRandom({3, 5, 1}, 1).value(),
                                     .epochs = 7};
  EXPECT_EQ(client_result.layer_sizes.size(), 3u);
  EXPECT_EQ(trainer_result.network.layer_sizes(), client_result.layer_sizes);
  EXPECT_EQ(trainer_result.epochs, 7);
}

}  // namespace
}  // namespace gyrocomp
