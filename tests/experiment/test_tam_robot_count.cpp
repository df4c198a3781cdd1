// The Mark II count byte of protocol/tam_robot.h: (id + 1 + cnt) mod 256,
// never the ID itself, and decoded back exactly for every ID.
#include <gtest/gtest.h>

#include <set>

#include "tsswarm/protocol/tam_robot.h"

namespace {

TEST(TamRobotCountByte, RoundTripsForEveryIdAndCount) {
  for (int id = 0; id <= 255; ++id)
    for (int cnt = 0; cnt <= 6; ++cnt) {
      const auto i = static_cast<std::uint8_t>(id), c = static_cast<std::uint8_t>(cnt);
      const std::uint8_t b = tam_robot_count_byte(i, c);
      EXPECT_NE(b, i) << "id " << id << " cnt " << cnt;
      EXPECT_EQ(b, static_cast<std::uint8_t>((id + 1 + cnt) % 256)) << "id " << id << " cnt " << cnt;
      EXPECT_EQ(tam_robot_count_from_byte(i, b), cnt) << "id " << id << " cnt " << cnt;
    }
}

TEST(TamRobotCountByte, TheIdItselfIsNoCount) {
  for (int id = 0; id <= 255; ++id) {
    const auto i = static_cast<std::uint8_t>(id);
    EXPECT_EQ(tam_robot_count_from_byte(i, i), -1) << "id " << id;
  }
}

TEST(TamRobotCountByte, EveryOtherByteDecodesToADistinctCountBelow255) {
  for (const int id : {0, 1, 17, 128, 254, 255}) {
    const auto i = static_cast<std::uint8_t>(id);
    std::set<int> counts;
    for (int b = 0; b <= 255; ++b) {
      if (b == id) continue;
      const int c = tam_robot_count_from_byte(i, static_cast<std::uint8_t>(b));
      ASSERT_GE(c, 0) << "id " << id << " byte " << b;
      ASSERT_LE(c, 254) << "id " << id << " byte " << b;
      EXPECT_EQ(tam_robot_count_byte(i, static_cast<std::uint8_t>(c)), b) << "id " << id << " byte " << b;
      counts.insert(c);
    }
    EXPECT_EQ(counts.size(), 255u) << "id " << id;
  }
}

TEST(TamRobotCountByte, WrapsAroundAtTheTopIds) {
  EXPECT_EQ(tam_robot_count_byte(255, 0), 0);
  EXPECT_EQ(tam_robot_count_byte(254, 3), 2);
  EXPECT_EQ(tam_robot_count_from_byte(255, 0), 0);
  EXPECT_EQ(tam_robot_count_from_byte(3, 2), 254);  // the byte just below the ID carries the largest count
}

}  // namespace
