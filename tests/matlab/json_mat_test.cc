#include "matlab/json_mat.h"

#include <cmath>

#include "gtest/gtest.h"

namespace gyrocomp::matlab {
namespace {

using K = MatValue::Kind;

TEST(JsonMatTest, ScalarsTextAndNull) {
  const MatValue v = JsonToMat(nlohmann::json::parse(
      R"({"ratio": 0.25, "ok": true, "name": "G-1", "sf": null, "bad-key": 1})"));
  ASSERT_EQ(v.kind, K::kStruct);
  EXPECT_EQ(v.Find("ratio")->numbers, std::vector<double>{0.25});
  EXPECT_EQ(v.Find("ok")->kind, K::kLogical);
  EXPECT_EQ(v.Find("name")->text, "G-1");
  EXPECT_EQ(v.Find("sf")->rows, 0u);  // []
  EXPECT_NE(v.Find("bad_key"), nullptr);
}

TEST(JsonMatTest, ATableOfNumbersBecomesColumns) {
  const MatValue v = JsonToMat(
      nlohmann::json::parse(R"([{"tau_s": 1, "adev_hz": 0.5}, {"tau_s": 2, "adev_hz": null}])"));
  ASSERT_EQ(v.kind, K::kStruct);
  const MatValue* tau = v.Find("tau_s");
  ASSERT_NE(tau, nullptr);
  EXPECT_EQ(tau->rows, 2u);
  EXPECT_EQ(tau->cols, 1u);
  EXPECT_EQ(tau->numbers, (std::vector<double>{1, 2}));
  EXPECT_TRUE(std::isnan(v.Find("adev_hz")->numbers[1]));
}

TEST(JsonMatTest, OtherObjectArraysBecomeStructArrays) {
  const MatValue v =
      JsonToMat(nlohmann::json::parse(R"([{"name": "a", "n": 1}, {"name": "b", "m": 2}])"));
  ASSERT_EQ(v.kind, K::kStructs);
  ASSERT_EQ(v.elements.size(), 2u);
  // Every element has every key; the missing ones are [].
  ASSERT_EQ(v.elements[0].fields.size(), 3u);
  EXPECT_EQ(v.elements[0].Find("m")->rows, 0u);
  EXPECT_EQ(v.elements[1].Find("name")->text, "b");
}

TEST(JsonMatTest, ArraysOfNumbersAndMixedArrays) {
  const MatValue column = JsonToMat(nlohmann::json::parse("[1, 2.5, null]"));
  EXPECT_EQ(column.kind, K::kDouble);
  EXPECT_EQ(column.rows, 3u);
  const MatValue mixed = JsonToMat(nlohmann::json::parse(R"(["a", 1])"));
  EXPECT_EQ(mixed.kind, K::kCell);
  EXPECT_EQ(JsonToMat(nlohmann::json::array()).rows, 0u);
}

}  // namespace
}  // namespace gyrocomp::matlab
