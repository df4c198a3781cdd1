#pragma once
// The Mark I range-and-bearing message (thesis Fig 3.3): 4 bytes DATA[0..3],
// bit 7 = MSB. This file and mark1_message.cpp are the only code that does bit
// arithmetic on Mark I payloads; everything else uses the named fields.
//
//   field          bits           sent by
//   ID             DATA[0][7:0]   all (the addressed runner in T_RES and in a
//                                 guardian's inhibition echo)
//   T_REQ / T_RES  DATA[1][0]     runner / tail
//   T_DIR / FEED   DATA[1][1]     tail / runner (feedback in G_NTF)
//   TAIL           DATA[1][2]     tail; runner in T_ACK
//   INH            DATA[1][3]     runner, guardian
//   BRN            DATA[1][6:4]   guardian, links
//   LNK_NO         DATA[2][4:0]   link (0 for runners and guardians)
//   CHAIN          DATA[2][5]     guardian
//   EST            DATA[2][6]     guardian, links
//   CONF           DATA[2][7]     guardian
//   CND / CNT      DATA[3][2:0]   guardian / runner (G_NTF)
//   COLOR          DATA[3][5:3]   guardian
//   GUA            DATA[3][6]     guardian
// DATA[1][7] and DATA[3][7] are unused in Mark I and must be 0.
//
// The Mark II layout (thesis Fig 4.4) is the same codec with Layout::mark2.
// Fig 4.4 moves GUA to DATA[2][7], adds ELECT DATA[1][7], M4PI DATA[1][4:3],
// CND DATA[2][2:0], the runner's sequence notification SEQ_NTF DATA[1][6]
// (feedback in FEED DATA[1][1]) and SOURCE_ID DATA[3][7:0]; "all other fields
// as in Mark I". Where those collide with Mark I fields, the sender type
// decides (docs/controller-mark2.md, "Message layout"):
//
//   field          bits                        sent by
//   ID             DATA[0][7:0]                all (relays overwrite it)
//   T_REQ / T_RES  DATA[1][0]                  runner / tail, guardian as tail
//   T_DIR / FEED   DATA[1][1]                  tail, guardian as tail / runner
//   TAIL           DATA[1][2]                  tail, guardian as tail; runner T_ACK
//   M4PI           DATA[1][4:3]                guardian, links (relay); runner
//                                              in SEQ_NTF: the candidate tested
//   INH            DATA[1][5]                  runner, guardian (Mark I's bit 3
//                                              is M4PI's now)
//   TAG bit 0      DATA[1][5]                  links: branch tag (origin's COLOR-1)
//   SEQ_NTF        DATA[1][6]                  runner
//   SOLVED         DATA[1][6]                  guardian, links (relay): the
//                                              search has found the sequence
//   ELECT          DATA[1][7]                  guardian, links (relay)
//   CND            DATA[2][2:0]                guardian
//   COLOR          DATA[2][5:3]                guardian (Mark I's CHAIN bit:
//                                              every Mark II guardian is in chain)
//   LNK_NO         DATA[2][4:0]                links
//   TAG bit 1      DATA[2][5]                  links
//   EST            DATA[2][6]                  guardian, links
//   GUA            DATA[2][7]                  guardian
//   SOURCE_ID      DATA[3][7:0]                guardian, links (relay)
//   CNT / COLOR    DATA[3][2:0] / DATA[3][5:3] runner (as in Mark I)
//
// A Mark II guardian has no BRN and no CONF; decode() sets its `brn` to its
// branch tag (COLOR - 1) and `chain` to 1, so that the chain code reads
// branches alike in both variants.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "tsswarm/hal/colour.hpp"
#include "tsswarm/hal/rab.hpp"

namespace tsswarm::controller::mark1 {

inline constexpr int kMaxBrn = 7;      // 3 bits
inline constexpr int kMaxLinkNo = 31;  // 5 bits
inline constexpr int kMaxCnd = 7;      // 3 bits (m <= 7)
inline constexpr int kMaxColour = 7;   // 3 bits
inline constexpr int kMaxM4pi = 3;     // 2 bits (Mark II)
inline constexpr int kMaxTag = 3;      // 2 bits (Mark II branch tag)

enum class Layout : std::uint8_t { mark1, mark2 };

struct Message {
  std::uint8_t id = 0;
  bool req_res = false;    // T_REQ (runner) / T_RES (tail)
  bool dir_feed = false;   // T_DIR (tail) / FEED (runner's G_NTF)
  bool tail = false;       // tail message; runner's T_ACK
  bool inh = false;        // inhibition
  std::uint8_t brn = 0;    // established branches, 0..7
  std::uint8_t link_no = 0;  // position in the branch, 0..31
  bool chain = false;      // guardian: in chain (1) or isolated (0)
  bool est = false;        // branch established
  bool conf = false;       // guardian: confident about CND
  std::uint8_t cnd_cnt = 0;  // guardian's CND / runner's CNT, 0..7
  std::uint8_t colour = 0;   // guardian: task colour code, 0..7 (colour_code())
  bool gua = false;        // guardian message
  // Mark II only (0 / false in Mark I)
  bool elect = false;          // ELECT: leader election / labelling message
  std::uint8_t m4pi = 0;       // M4PI, 0..3
  bool seq_ntf = false;        // runner: sequence notification (FEED = right)
  bool solved = false;         // guardian, links: the search is over
  std::uint8_t source_id = 0;  // SOURCE_ID: originating guardian (relayed)

  friend bool operator==(const Message&, const Message&) = default;
};

// Thrown by encode() for a field outside its bit width: never truncated.
class FieldRangeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Packs the fields. Throws FieldRangeError if brn > 7, link_no > 31,
// cnd_cnt > 7 or colour > 7; with Layout::mark2 also if m4pi > 3, a link's
// brn (branch tag) > 3, or a field is set that the sender type does not
// carry in Mark II (a Mark I field such as BRN or CONF, ELECT from a runner).
hal::RabPayload encode(const Message& m, Layout layout = Layout::mark1);
// Unpacks a payload; nullopt if it is not a message of `layout`: Mark I, a
// bit unused in Mark I (DATA[1][7], DATA[3][7]) is set; Mark II, a runner
// message with DATA[2] != 0, ELECT set, or DATA[3][7:6] set.
std::optional<Message> decode(const hal::RabPayload& p, Layout layout = Layout::mark1);

// Task colours as 3-bit codes: red 1, green 2, blue 3, orange 4, white 5;
// 0 = none (off, and the role colours cyan, yellow, magenta, which no task
// shows); 6 and 7 are unassigned and decode to off.
std::uint8_t colour_code(hal::Colour c);
hal::Colour colour_from_code(std::uint8_t code);

// Who sent a message, from its flags (Fig 3.3 caption): GUA set -> guardian;
// TAIL set with LNK_NO > 0 -> tail; LNK_NO > 0 -> link; otherwise runner
// (a runner's T_ACK carries TAIL with LNK_NO 0).
enum class Sender : std::uint8_t { runner, guardian, link, tail };
Sender sender(const Message& m);

// Link numbers run 1..31 and then wrap to 1 again, so that a branch longer
// than 31 members still tells neighbours apart (they are only ever compared
// with the next and the previous number).
std::uint8_t next_link_no(std::uint8_t n);
std::uint8_t prev_link_no(std::uint8_t n);

// Human-readable fields, for logs and test failures.
std::string to_string(const Message& m);

}  // namespace tsswarm::controller::mark1
