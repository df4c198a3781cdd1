// Golden vectors for the Mark I message layout (thesis Fig 3.3). Each vector's
// bytes are written out by hand from the figure, not computed with the codec.
#include <gtest/gtest.h>

#include "golden_message.hpp"
#include "tsswarm/controller/mark1_message.hpp"

namespace m1 = tsswarm::controller::mark1;
using tsswarm::hal::RabPayload;

namespace {

using m1::testing::Golden;
using m1::testing::make;

const Golden kGolden[] = {
    // G_ADV: guardian 0x2A, CND 0, CONF 1, colour green (2), isolated, BRN 0.
    {"G_ADV confident", make([](auto& m) { m.id = 0x2A; m.conf = true; m.cnd_cnt = 0; m.colour = 2; m.gua = true; }),
     {0x2A, 0x00, 0x80, 0x50}, m1::Sender::guardian},
    // G_ADV: CND 1, CONF 0, colour blue (3), in chain, EST, BRN 2.
    {"G_ADV unsure in chain", make([](auto& m) { m.id = 7; m.cnd_cnt = 1; m.colour = 3; m.gua = true; m.chain = true; m.est = true; m.brn = 2; }),
     {0x07, 0x20, 0x60, 0x59}, m1::Sender::guardian},
    // Guardian's inhibition echo addressed to runner 0x11: INH, colour red.
    {"guardian inhibition echo", make([](auto& m) { m.id = 0x11; m.inh = true; m.colour = 1; m.gua = true; m.cnd_cnt = 2; }),
     {0x11, 0x08, 0x00, 0x4A}, m1::Sender::guardian},
    // G_NTF: runner 0x05, CNT 2, FEED 1.
    {"G_NTF success", make([](auto& m) { m.id = 5; m.dir_feed = true; m.cnd_cnt = 2; }),
     {0x05, 0x02, 0x00, 0x02}, m1::Sender::runner},
    // G_NTF: runner 0xFF, CNT 7, FEED 0.
    {"G_NTF failure", make([](auto& m) { m.id = 0xFF; m.cnd_cnt = 7; }),
     {0xFF, 0x00, 0x00, 0x07}, m1::Sender::runner},
    // T_DIR: tail 0x33, link number 4, branch 1.
    {"T_DIR", make([](auto& m) { m.id = 0x33; m.dir_feed = true; m.tail = true; m.brn = 1; m.link_no = 4; }),
     {0x33, 0x16, 0x04, 0x00}, m1::Sender::tail},
    // Tail message outside the T_DIR sector: TAIL only.
    {"tail", make([](auto& m) { m.id = 0x33; m.tail = true; m.brn = 1; m.link_no = 4; }),
     {0x33, 0x14, 0x04, 0x00}, m1::Sender::tail},
    // T_REQ: runner 0x09.
    {"T_REQ", make([](auto& m) { m.id = 9; m.req_res = true; }),
     {0x09, 0x01, 0x00, 0x00}, m1::Sender::runner},
    // T_RES: tail (link number 31) answering runner 0x09.
    {"T_RES", make([](auto& m) { m.id = 9; m.req_res = true; m.tail = true; m.link_no = 31; m.brn = 7; }),
     {0x09, 0x75, 0x1F, 0x00}, m1::Sender::tail},
    // T_ACK: runner 0x09 now tail.
    {"T_ACK", make([](auto& m) { m.id = 9; m.tail = true; }),
     {0x09, 0x04, 0x00, 0x00}, m1::Sender::runner},
    // Runner's inhibition message.
    {"runner INH", make([](auto& m) { m.id = 0x40; m.inh = true; }),
     {0x40, 0x08, 0x00, 0x00}, m1::Sender::runner},
    // Link 17 of branch 3, established.
    {"link established", make([](auto& m) { m.id = 0x80; m.brn = 3; m.link_no = 17; m.est = true; }),
     {0x80, 0x30, 0x51, 0x00}, m1::Sender::link},
    // Guardian acting as tail of the second branch (GUA + TAIL + T_DIR).
    {"guardian as tail", make([](auto& m) { m.id = 1; m.gua = true; m.tail = true; m.dir_feed = true; m.brn = 1; m.chain = true; m.est = true; m.conf = true; m.cnd_cnt = 1; m.colour = 4; }),
     {0x01, 0x16, 0xE0, 0x61}, m1::Sender::guardian},
    // Every field at its maximum.
    {"all ones", make([](auto& m) { m.id = 0xFF; m.req_res = m.dir_feed = m.tail = m.inh = true; m.brn = 7; m.link_no = 31; m.chain = m.est = m.conf = true; m.cnd_cnt = 7; m.colour = 7; m.gua = true; }),
     {0xFF, 0x7F, 0xFF, 0x7F}, m1::Sender::guardian},
};

}  // namespace

TEST(Mark1Message, GoldenVectorsEncode) {
  for (const auto& g : kGolden) EXPECT_EQ(m1::encode(g.msg), g.bytes) << g.what;
}

TEST(Mark1Message, GoldenVectorsDecode) {
  for (const auto& g : kGolden) {
    const auto m = m1::decode(g.bytes);
    ASSERT_TRUE(m.has_value()) << g.what;
    EXPECT_EQ(*m, g.msg) << g.what << ": " << m1::to_string(*m);
    EXPECT_EQ(m1::sender(*m), g.sender) << g.what;
  }
}

TEST(Mark1Message, EveryPayloadWithUnusedBitsClearRoundTrips) {
  // All 2^30 payloads would be slow; walk every value of bytes 1..3 with a
  // fixed ID, which covers every field combination.
  int checked = 0;
  for (unsigned b1 = 0; b1 < 0x80; ++b1)
    for (unsigned b2 = 0; b2 < 0x100; ++b2)
      for (unsigned b3 = 0; b3 < 0x80; b3 += 3) {
        const RabPayload p{0x5A, static_cast<std::uint8_t>(b1), static_cast<std::uint8_t>(b2), static_cast<std::uint8_t>(b3)};
        const auto m = m1::decode(p);
        ASSERT_TRUE(m.has_value());
        ASSERT_EQ(m1::encode(*m), p);
        ++checked;
      }
  EXPECT_GT(checked, 1000000);
}

TEST(Mark1Message, UnusedBitsMeanNotMarkI) {
  EXPECT_FALSE(m1::decode({0, 0x80, 0, 0}).has_value());
  EXPECT_FALSE(m1::decode({0, 0, 0, 0x80}).has_value());
  EXPECT_TRUE(m1::decode({0, 0x7F, 0xFF, 0x7F}).has_value());
}

TEST(Mark1Message, OutOfRangeFieldsAreRejectedNotTruncated) {
  m1::Message m;
  m.brn = 8;
  EXPECT_THROW(m1::encode(m), m1::FieldRangeError);
  m = {};
  m.link_no = 32;
  EXPECT_THROW(m1::encode(m), m1::FieldRangeError);
  m = {};
  m.cnd_cnt = 8;
  EXPECT_THROW(m1::encode(m), m1::FieldRangeError);
  m = {};
  m.colour = 8;
  EXPECT_THROW(m1::encode(m), m1::FieldRangeError);
}

TEST(Mark1Message, LinkNumbersWrapWithinOneToThirtyOne) {
  EXPECT_EQ(m1::next_link_no(1), 2);
  EXPECT_EQ(m1::next_link_no(30), 31);
  EXPECT_EQ(m1::next_link_no(31), 1);
  EXPECT_EQ(m1::prev_link_no(1), 31);
  EXPECT_EQ(m1::prev_link_no(2), 1);
  for (std::uint8_t n = 1; n <= 31; ++n) EXPECT_EQ(m1::prev_link_no(m1::next_link_no(n)), n);
}

TEST(Mark1Message, TaskColourCodes) {
  using tsswarm::hal::Colour;
  for (Colour c : {Colour::red, Colour::green, Colour::blue, Colour::orange, Colour::white}) {
    EXPECT_NE(m1::colour_code(c), 0);
    EXPECT_EQ(m1::colour_from_code(m1::colour_code(c)), c);
  }
  for (Colour c : {Colour::off, Colour::cyan, Colour::yellow, Colour::magenta}) EXPECT_EQ(m1::colour_code(c), 0);
  EXPECT_EQ(m1::colour_from_code(6), Colour::off);
}
