// Golden vectors for the Mark II message layout (thesis Fig 4.4 and the bit
// table in mark1_message.hpp). Each vector's bytes are written out by hand
// from the table, not computed with the codec.
#include <gtest/gtest.h>

#include "golden_message.hpp"
#include "tsswarm/controller/mark1_message.hpp"

namespace m1 = tsswarm::controller::mark1;
using m1::Layout;
using tsswarm::hal::RabPayload;

namespace {

using m1::testing::Golden;
using m1::testing::make;

// A guardian message as decode() returns it: in chain, BRN = its branch tag
// COLOR - 1 (neither is sent).
m1::Message guardian(auto&& f) {
  m1::Message m;
  m.gua = true;
  f(m);
  m.chain = true;
  m.brn = static_cast<std::uint8_t>(m.colour > 0 ? (m.colour - 1) & 3 : 0);
  return m;
}

const Golden kGolden[] = {
    // Guardian 0x2A in the election: ELECT, M4PI 0, SOURCE_ID = the largest
    // ID seen (0x31), green (2), branch established, CND 0.
    // DATA[1] = ELECT 0x80; DATA[2] = GUA 0x80 | EST 0x40 | COLOR 2<<3 = 0xD0.
    {"guardian election", guardian([](auto& m) { m.id = 0x2A; m.elect = true; m.source_id = 0x31; m.colour = 2; m.est = true; }),
     {0x2A, 0x80, 0xD0, 0x31}, m1::Sender::guardian},
    // Guardian 7 labelling: ELECT, M4PI 3, SOURCE_ID = its label 2, blue (3).
    // DATA[1] = 0x80 | 3<<3 = 0x98; DATA[2] = 0x80 | 0x40 | 3<<3 = 0xD8.
    {"guardian labelling", guardian([](auto& m) { m.id = 7; m.elect = true; m.m4pi = 3; m.source_id = 2; m.colour = 3; m.est = true; }),
     {0x07, 0x98, 0xD8, 0x02}, m1::Sender::guardian},
    // Guardian 0x15 searching: M4PI 2, CND 1, orange (4), EST, own ID as SOURCE_ID.
    // DATA[1] = 2<<3 = 0x10; DATA[2] = 0x80 | 0x40 | 4<<3 | 1 = 0xE1.
    {"guardian search", guardian([](auto& m) { m.id = 0x15; m.m4pi = 2; m.cnd_cnt = 1; m.colour = 4; m.est = true; m.source_id = 0x15; }),
     {0x15, 0x10, 0xE1, 0x15}, m1::Sender::guardian},
    // The same guardian solved: M4PI 1, SOLVED, CND 2, red (1).
    // DATA[1] = 0x40 | 1<<3 = 0x48; DATA[2] = 0x80 | 0x40 | 1<<3 | 2 = 0xCA.
    {"guardian solved", guardian([](auto& m) { m.id = 0x15; m.m4pi = 1; m.solved = true; m.cnd_cnt = 2; m.colour = 1; m.est = true; m.source_id = 0x15; }),
     {0x15, 0x48, 0xCA, 0x15}, m1::Sender::guardian},
    // Guardian's inhibition echo to runner 0x11: INH is DATA[1][5] now.
    // DATA[1] = INH 0x20 | M4PI 1<<3 = 0x28; DATA[2] = 0x80 | 0x40 | 1<<3 | 2 = 0xCA.
    {"guardian inhibition echo", guardian([](auto& m) { m.id = 0x11; m.inh = true; m.m4pi = 1; m.cnd_cnt = 2; m.colour = 1; m.est = true; m.source_id = 0x2A; }),
     {0x11, 0x28, 0xCA, 0x2A}, m1::Sender::guardian},
    // Guardian 3 as tail of its branch, T_DIR, in the election, green.
    // DATA[1] = ELECT 0x80 | TAIL 0x04 | T_DIR 0x02 = 0x86; DATA[2] = 0x80 | 2<<3 = 0x90.
    {"guardian as tail T_DIR", guardian([](auto& m) { m.id = 3; m.tail = true; m.dir_feed = true; m.elect = true; m.source_id = 3; m.colour = 2; }),
     {0x03, 0x86, 0x90, 0x03}, m1::Sender::guardian},
    // Guardian as tail answering runner 9 (T_RES), blue, candidate 0x44.
    // DATA[1] = 0x80 | 0x04 | T_RES 0x01 = 0x85; DATA[2] = 0x80 | 3<<3 = 0x98.
    {"guardian as tail T_RES", guardian([](auto& m) { m.id = 9; m.req_res = true; m.tail = true; m.elect = true; m.source_id = 0x44; m.colour = 3; }),
     {0x09, 0x85, 0x98, 0x44}, m1::Sender::guardian},
    // Link 17, branch tag 2 (bit 1 -> DATA[2][5]), EST, relaying guardian
    // 0x2A's election message (ELECT, M4PI 0).
    // DATA[1] = 0x80; DATA[2] = EST 0x40 | TAG1 0x20 | 17 = 0x71.
    {"link relaying election", make([](auto& m) { m.id = 0x80; m.link_no = 17; m.brn = 2; m.est = true; m.elect = true; m.source_id = 0x2A; }),
     {0x80, 0x80, 0x71, 0x2A}, m1::Sender::link},
    // Link 1, tag 1 (bit 0 -> DATA[1][5]), EST, relaying a solved search at M4PI 3.
    // DATA[1] = SOLVED 0x40 | TAG0 0x20 | 3<<3 = 0x78; DATA[2] = 0x40 | 1 = 0x41.
    {"link relaying solved", make([](auto& m) { m.id = 0x81; m.link_no = 1; m.brn = 1; m.est = true; m.m4pi = 3; m.solved = true; m.source_id = 7; }),
     {0x81, 0x78, 0x41, 0x07}, m1::Sender::link},
    // Link 31, tag 3 (both bits), not established, nothing heard yet (ELECT, M4PI 1).
    // DATA[1] = 0x80 | TAG0 0x20 | 1<<3 = 0xA8; DATA[2] = TAG1 0x20 | 31 = 0x3F.
    {"link both tag bits", make([](auto& m) { m.id = 0x90; m.link_no = 31; m.brn = 3; m.elect = true; m.m4pi = 1; }),
     {0x90, 0xA8, 0x3F, 0x00}, m1::Sender::link},
    // Link 5, tag 0, relaying the search at M4PI 2 from guardian 0x15.
    {"link relaying search", make([](auto& m) { m.id = 0x22; m.link_no = 5; m.est = true; m.m4pi = 2; m.source_id = 0x15; }),
     {0x22, 0x10, 0x45, 0x15}, m1::Sender::link},
    // Tail, link 4, tag 1, T_DIR, nothing heard yet.
    // DATA[1] = 0x80 | TAG0 0x20 | 1<<3 | TAIL 0x04 | T_DIR 0x02 = 0xAE.
    {"tail T_DIR", make([](auto& m) { m.id = 0x33; m.tail = true; m.dir_feed = true; m.link_no = 4; m.brn = 1; m.elect = true; m.m4pi = 1; }),
     {0x33, 0xAE, 0x04, 0x00}, m1::Sender::tail},
    // Tail outside the T_DIR sector: TAIL and tag only.
    {"tail", make([](auto& m) { m.id = 0x33; m.tail = true; m.link_no = 4; m.brn = 1; }),
     {0x33, 0x24, 0x04, 0x00}, m1::Sender::tail},
    // Tail link 6, tag 2, answering runner 9 (T_RES), relaying the election of 0x2A.
    // DATA[1] = 0x80 | 0x04 | 0x01 = 0x85; DATA[2] = TAG1 0x20 | 6 = 0x26.
    {"tail T_RES", make([](auto& m) { m.id = 9; m.req_res = true; m.tail = true; m.link_no = 6; m.brn = 2; m.elect = true; m.source_id = 0x2A; }),
     {0x09, 0x85, 0x26, 0x2A}, m1::Sender::tail},
    // Runner 9: T_REQ, T_ACK.
    {"runner T_REQ", make([](auto& m) { m.id = 9; m.req_res = true; }), {0x09, 0x01, 0x00, 0x00}, m1::Sender::runner},
    {"runner T_ACK", make([](auto& m) { m.id = 9; m.tail = true; }), {0x09, 0x04, 0x00, 0x00}, m1::Sender::runner},
    // Runner 0x40 inhibiting the guardian of blue (3): INH DATA[1][5], COLOR DATA[3][5:3].
    {"runner INH", make([](auto& m) { m.id = 0x40; m.inh = true; m.colour = 3; }),
     {0x40, 0x20, 0x00, 0x18}, m1::Sender::runner},
    // Runner 5: SEQ_NTF, FEED right, candidate M4PI 2, to green (2), CNT 3.
    // DATA[1] = SEQ_NTF 0x40 | 2<<3 | FEED 0x02 = 0x52; DATA[3] = 2<<3 | 3 = 0x13.
    {"runner SEQ_NTF right", make([](auto& m) { m.id = 5; m.seq_ntf = true; m.dir_feed = true; m.m4pi = 2; m.colour = 2; m.cnd_cnt = 3; }),
     {0x05, 0x52, 0x00, 0x13}, m1::Sender::runner},
    // Runner 0xFF: SEQ_NTF, FEED wrong, M4PI 3, to orange (4), CNT 2.
    // DATA[1] = 0x40 | 3<<3 = 0x58; DATA[3] = 4<<3 | 2 = 0x22.
    {"runner SEQ_NTF wrong", make([](auto& m) { m.id = 0xFF; m.seq_ntf = true; m.m4pi = 3; m.colour = 4; m.cnd_cnt = 2; }),
     {0xFF, 0x58, 0x00, 0x22}, m1::Sender::runner},
    // Every field of each sender type at its maximum.
    {"guardian all ones", guardian([](auto& m) { m.id = 0xFF; m.req_res = m.dir_feed = m.tail = m.inh = m.solved = m.elect = m.est = true; m.m4pi = 3; m.cnd_cnt = 7; m.colour = 7; m.source_id = 0xFF; }),
     {0xFF, 0xFF, 0xFF, 0xFF}, m1::Sender::guardian},
    {"link all ones", make([](auto& m) { m.id = 0xFF; m.req_res = m.dir_feed = m.solved = m.elect = m.est = true; m.m4pi = 3; m.brn = 3; m.link_no = 31; m.source_id = 0xFF; }),
     {0xFF, 0xFB, 0x7F, 0xFF}, m1::Sender::link},
    {"tail all ones", make([](auto& m) { m.id = 0xFF; m.req_res = m.dir_feed = m.tail = m.solved = m.elect = m.est = true; m.m4pi = 3; m.brn = 3; m.link_no = 31; m.source_id = 0xFF; }),
     {0xFF, 0xFF, 0x7F, 0xFF}, m1::Sender::tail},
    {"runner all ones", make([](auto& m) { m.id = 0xFF; m.req_res = m.dir_feed = m.tail = m.inh = m.seq_ntf = true; m.m4pi = 3; m.cnd_cnt = 7; m.colour = 7; }),
     {0xFF, 0x7F, 0x00, 0x3F}, m1::Sender::runner},
};

// Whether a payload is a Mark II message, straight from the table: only a
// runner's payload (DATA[2][7] = 0, LNK_NO = 0) can be invalid.
bool valid_mark2(const RabPayload& p) {
  const bool runner = (p[2] & 0x9F) == 0;
  return !runner || (p[2] == 0 && (p[1] & 0x80) == 0 && (p[3] & 0xC0) == 0);
}

}  // namespace

TEST(Mark2Message, GoldenVectorsEncode) {
  for (const auto& g : kGolden) {
    EXPECT_EQ(m1::sender(g.msg), g.sender) << g.what;
    EXPECT_EQ(m1::encode(g.msg, Layout::mark2), g.bytes) << g.what;
  }
}

TEST(Mark2Message, GoldenVectorsDecode) {
  for (const auto& g : kGolden) {
    const auto m = m1::decode(g.bytes, Layout::mark2);
    ASSERT_TRUE(m.has_value()) << g.what;
    EXPECT_EQ(*m, g.msg) << g.what << ": " << m1::to_string(*m);
    EXPECT_EQ(m1::sender(*m), g.sender) << g.what;
  }
}

TEST(Mark2Message, EveryValidPayloadRoundTrips) {
  // Every value of DATA[1] and DATA[2], a spread of DATA[3], a fixed ID.
  long valid = 0, invalid = 0;
  for (unsigned b1 = 0; b1 < 0x100; ++b1)
    for (unsigned b2 = 0; b2 < 0x100; ++b2)
      for (unsigned b3 = 0; b3 < 0x100; b3 += 5) {
        const RabPayload p{0xA5, static_cast<std::uint8_t>(b1), static_cast<std::uint8_t>(b2), static_cast<std::uint8_t>(b3)};
        const auto m = m1::decode(p, Layout::mark2);
        ASSERT_EQ(m.has_value(), valid_mark2(p)) << int(b1) << " " << int(b2) << " " << int(b3);
        if (!m) {
          ++invalid;
          continue;
        }
        ASSERT_EQ(m1::encode(*m, Layout::mark2), p) << m1::to_string(*m);
        ++valid;
      }
  EXPECT_GT(valid, 3000000);
  EXPECT_GT(invalid, 50000);
}

TEST(Mark2Message, InvalidRunnerPayloadsAreRejected) {
  EXPECT_TRUE(m1::decode({1, 0x7F, 0x00, 0x3F}, Layout::mark2).has_value());
  EXPECT_FALSE(m1::decode({1, 0x80, 0x00, 0x00}, Layout::mark2).has_value());  // ELECT from a runner
  EXPECT_FALSE(m1::decode({1, 0x00, 0x20, 0x00}, Layout::mark2).has_value());  // DATA[2][5] with LNK_NO 0
  EXPECT_FALSE(m1::decode({1, 0x00, 0x40, 0x00}, Layout::mark2).has_value());  // EST from a runner
  EXPECT_FALSE(m1::decode({1, 0x00, 0x00, 0x40}, Layout::mark2).has_value());  // DATA[3][6]
  EXPECT_FALSE(m1::decode({1, 0x00, 0x00, 0x80}, Layout::mark2).has_value());  // DATA[3][7]
  // The same bits are fields of a guardian or a link.
  EXPECT_TRUE(m1::decode({1, 0x80, 0x80, 0xC0}, Layout::mark2).has_value());
  EXPECT_TRUE(m1::decode({1, 0x80, 0x61, 0xC0}, Layout::mark2).has_value());
}

TEST(Mark2Message, GuardianBranchTagAndChainAreDerivedNotSent) {
  auto m = make([](auto& g) { g.id = 4; g.gua = true; g.colour = 3; g.m4pi = 1; });
  const RabPayload bytes{0x04, 0x08, 0x98, 0x00};
  EXPECT_EQ(m1::encode(m, Layout::mark2), bytes);
  m.brn = 2;
  m.chain = true;
  EXPECT_EQ(m1::encode(m, Layout::mark2), bytes);
  EXPECT_EQ(m1::decode(bytes, Layout::mark2), m);
}

TEST(Mark2Message, OutOfRangeFieldsAreRejectedNotTruncated) {
  for (const auto& base : {make([](auto& m) { m.gua = true; }), make([](auto& m) { m.link_no = 3; }),
                           make([](auto& m) { m.link_no = 3; m.tail = true; }), m1::Message{}}) {
    const std::string who = m1::to_string(base);
    auto m = base;
    EXPECT_NO_THROW(m1::encode(m, Layout::mark2)) << who;
    m.m4pi = 4;
    EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError) << who;
    m = base;
    m.conf = true;
    EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError) << who;
  }
  auto m = make([](auto& g) { g.gua = true; g.cnd_cnt = 8; });
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  m = make([](auto& g) { g.gua = true; g.colour = 8; });
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  m = make([](auto& r) { r.cnd_cnt = 8; });
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  m = make([](auto& r) { r.colour = 8; });
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  m = make([](auto& l) { l.link_no = 32; });
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  m = make([](auto& l) { l.link_no = 3; l.brn = 4; });  // the branch tag has 2 bits
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  m = make([](auto& l) { l.link_no = 3; l.tail = true; l.brn = 4; });
  EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError);
  // The error names the layout, the field and the limit.
  m = make([](auto& g) { g.gua = true; g.m4pi = 5; });
  try {
    m1::encode(m, Layout::mark2);
    ADD_FAILURE() << "M4PI 5 encoded";
  } catch (const m1::FieldRangeError& e) {
    EXPECT_STREQ(e.what(), "Mark II message: M4PI = 5 does not fit (max 3)");
  }
}

TEST(Mark2Message, FieldsASenderDoesNotCarryAreRejected) {
  const auto expect_reject = [](const m1::Message& m) {
    EXPECT_THROW(m1::encode(m, Layout::mark2), m1::FieldRangeError) << m1::to_string(m);
  };
  // Runner: no ELECT, SOLVED, SOURCE_ID, EST, branch tag, CHAIN.
  expect_reject(make([](auto& r) { r.elect = true; }));
  expect_reject(make([](auto& r) { r.solved = true; }));
  expect_reject(make([](auto& r) { r.source_id = 1; }));
  expect_reject(make([](auto& r) { r.est = true; }));
  expect_reject(make([](auto& r) { r.brn = 1; }));
  expect_reject(make([](auto& r) { r.chain = true; }));
  // Guardian: no SEQ_NTF, no LNK_NO.
  expect_reject(make([](auto& g) { g.gua = true; g.seq_ntf = true; }));
  expect_reject(make([](auto& g) { g.gua = true; g.link_no = 1; }));
  // Link and tail: no SEQ_NTF, INH, CND, COLOR, CHAIN.
  for (bool tail : {false, true}) {
    expect_reject(make([&](auto& l) { l.link_no = 2; l.tail = tail; l.seq_ntf = true; }));
    expect_reject(make([&](auto& l) { l.link_no = 2; l.tail = tail; l.inh = true; }));
    expect_reject(make([&](auto& l) { l.link_no = 2; l.tail = tail; l.cnd_cnt = 1; }));
    expect_reject(make([&](auto& l) { l.link_no = 2; l.tail = tail; l.colour = 1; }));
    expect_reject(make([&](auto& l) { l.link_no = 2; l.tail = tail; l.chain = true; }));
  }
}

TEST(Mark2Message, MarkIRejectsMarkIIFields) {
  EXPECT_NO_THROW(m1::encode(m1::Message{}, Layout::mark1));
  EXPECT_THROW(m1::encode(make([](auto& m) { m.elect = true; }), Layout::mark1), m1::FieldRangeError);
  EXPECT_THROW(m1::encode(make([](auto& m) { m.m4pi = 1; }), Layout::mark1), m1::FieldRangeError);
  EXPECT_THROW(m1::encode(make([](auto& m) { m.seq_ntf = true; }), Layout::mark1), m1::FieldRangeError);
  EXPECT_THROW(m1::encode(make([](auto& m) { m.gua = true; m.solved = true; }), Layout::mark1), m1::FieldRangeError);
  EXPECT_THROW(m1::encode(make([](auto& m) { m.gua = true; m.source_id = 9; }), Layout::mark1), m1::FieldRangeError);
  // The default layout is Mark I.
  EXPECT_THROW(m1::encode(make([](auto& m) { m.m4pi = 2; })), m1::FieldRangeError);
}
