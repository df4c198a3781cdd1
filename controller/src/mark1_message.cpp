#include "tsswarm/controller/mark1_message.hpp"

#include <cstdio>
#include <string>

namespace tsswarm::controller::mark1 {

namespace {

constexpr std::uint8_t bit(bool b, unsigned pos) { return static_cast<std::uint8_t>((b ? 1u : 0u) << pos); }
constexpr bool test(std::uint8_t byte, unsigned pos) { return ((static_cast<unsigned>(byte) >> pos) & 1u) != 0; }
constexpr std::uint8_t field(std::uint8_t byte, unsigned lsb, unsigned mask) {
  return static_cast<std::uint8_t>((static_cast<unsigned>(byte) >> lsb) & mask);
}

void check(unsigned value, unsigned max, const char* name) {
  if (value > max) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "Mark I message: %s = %u does not fit (max %u)", name, value, max);
    throw FieldRangeError(buf);
  }
}

}  // namespace

namespace {

void reject(bool set, const char* what) {
  if (set) throw FieldRangeError(std::string("Mark II message: ") + what);
}

void check_mark2(unsigned value, unsigned max, const char* name) {
  if (value > max)
    throw FieldRangeError("Mark II message: " + std::string(name) + " = " + std::to_string(value) +
                          " does not fit (max " + std::to_string(max) + ")");
}

hal::RabPayload encode_mark2(const Message& m) {
  check_mark2(m.m4pi, kMaxM4pi, "M4PI");
  check_mark2(m.cnd_cnt, kMaxCnd, "CND/CNT");
  check_mark2(m.colour, kMaxColour, "COLOR");
  check_mark2(m.link_no, kMaxLinkNo, "LNK_NO");
  reject(m.conf, "CONF does not exist in Mark II");
  hal::RabPayload p{};
  p[0] = m.id;
  const Sender from = sender(m);
  const bool relay = from != Sender::runner;
  reject(!relay && (m.elect || m.solved || m.source_id != 0 || m.est || m.brn != 0),
         "a runner sends no ELECT, SOLVED, SOURCE_ID, EST or branch tag");
  reject(!relay && m.chain, "a runner sends no CHAIN");
  reject(relay && m.seq_ntf, "SEQ_NTF is a runner's field");
  reject(from == Sender::guardian && m.link_no != 0, "a guardian sends no LNK_NO");
  const bool bit5 = from == Sender::guardian || from == Sender::runner ? m.inh : (m.brn & 1u) != 0;
  if (from == Sender::link || from == Sender::tail) {
    check_mark2(m.brn, kMaxTag, "branch tag");
    reject(m.inh, "a link sends no INH");
    reject(m.cnd_cnt != 0 || m.colour != 0 || m.chain, "a link sends no CND, COLOR or CHAIN");
  }
  p[1] = static_cast<std::uint8_t>(bit(m.req_res, 0) | bit(m.dir_feed, 1) | bit(m.tail, 2) |
                                   static_cast<unsigned>(m.m4pi) << 3u | bit(bit5, 5) |
                                   bit(relay ? m.solved : m.seq_ntf, 6) | bit(m.elect, 7));
  switch (from) {
    case Sender::guardian:
      p[2] = static_cast<std::uint8_t>(m.cnd_cnt | static_cast<unsigned>(m.colour) << 3u | bit(m.est, 6) | bit(true, 7));
      p[3] = m.source_id;
      break;
    case Sender::link:
    case Sender::tail:
      p[2] = static_cast<std::uint8_t>(m.link_no | bit((m.brn & 2u) != 0, 5) | bit(m.est, 6));
      p[3] = m.source_id;
      break;
    case Sender::runner:
      p[3] = static_cast<std::uint8_t>(m.cnd_cnt | static_cast<unsigned>(m.colour) << 3u);
      break;
  }
  return p;
}

std::optional<Message> decode_mark2(const hal::RabPayload& p) {
  Message m;
  m.id = p[0];
  m.req_res = test(p[1], 0);
  m.dir_feed = test(p[1], 1);
  m.tail = test(p[1], 2);
  m.m4pi = field(p[1], 3, 0x3u);
  m.elect = test(p[1], 7);
  if (test(p[2], 7)) {  // guardian
    m.gua = true;
    m.inh = test(p[1], 5);
    m.solved = test(p[1], 6);
    m.cnd_cnt = field(p[2], 0, 0x7u);
    m.colour = field(p[2], 3, 0x7u);
    m.est = test(p[2], 6);
    m.source_id = p[3];
    m.chain = true;
    m.brn = static_cast<std::uint8_t>(m.colour > 0 ? (m.colour - 1u) & 0x3u : 0u);
    return m;
  }
  m.link_no = field(p[2], 0, 0x1Fu);
  if (m.link_no > 0) {  // link or tail
    m.brn = static_cast<std::uint8_t>((test(p[1], 5) ? 1u : 0u) | (test(p[2], 5) ? 2u : 0u));
    m.solved = test(p[1], 6);
    m.est = test(p[2], 6);
    m.source_id = p[3];
    return m;
  }
  // runner
  if (p[2] != 0 || m.elect || (p[3] & 0xC0u) != 0) return std::nullopt;
  m.inh = test(p[1], 5);
  m.seq_ntf = test(p[1], 6);
  m.cnd_cnt = field(p[3], 0, 0x7u);
  m.colour = field(p[3], 3, 0x7u);
  return m;
}

}  // namespace

hal::RabPayload encode(const Message& m, Layout layout) {
  if (layout == Layout::mark2) return encode_mark2(m);
  if (m.elect || m.m4pi != 0 || m.seq_ntf || m.solved || m.source_id != 0)
    throw FieldRangeError("Mark I message: ELECT, M4PI, SEQ_NTF, SOLVED and SOURCE_ID are Mark II fields");
  check(m.brn, kMaxBrn, "BRN");
  check(m.link_no, kMaxLinkNo, "LNK_NO");
  check(m.cnd_cnt, kMaxCnd, "CND/CNT");
  check(m.colour, kMaxColour, "COLOR");
  hal::RabPayload p{};
  p[0] = m.id;
  p[1] = static_cast<std::uint8_t>(bit(m.req_res, 0) | bit(m.dir_feed, 1) | bit(m.tail, 2) | bit(m.inh, 3) |
                                   static_cast<unsigned>(m.brn) << 4u);
  p[2] = static_cast<std::uint8_t>(m.link_no | bit(m.chain, 5) | bit(m.est, 6) | bit(m.conf, 7));
  p[3] = static_cast<std::uint8_t>(m.cnd_cnt | static_cast<unsigned>(m.colour) << 3u | bit(m.gua, 6));
  return p;
}

std::optional<Message> decode(const hal::RabPayload& p, Layout layout) {
  if (layout == Layout::mark2) return decode_mark2(p);
  if (test(p[1], 7) || test(p[3], 7)) return std::nullopt;
  Message m;
  m.id = p[0];
  m.req_res = test(p[1], 0);
  m.dir_feed = test(p[1], 1);
  m.tail = test(p[1], 2);
  m.inh = test(p[1], 3);
  m.brn = field(p[1], 4, 0x7u);
  m.link_no = field(p[2], 0, 0x1Fu);
  m.chain = test(p[2], 5);
  m.est = test(p[2], 6);
  m.conf = test(p[2], 7);
  m.cnd_cnt = field(p[3], 0, 0x7u);
  m.colour = field(p[3], 3, 0x7u);
  m.gua = test(p[3], 6);
  return m;
}

std::uint8_t colour_code(hal::Colour c) {
  switch (c) {
    case hal::Colour::red: return 1;
    case hal::Colour::green: return 2;
    case hal::Colour::blue: return 3;
    case hal::Colour::orange: return 4;
    case hal::Colour::white: return 5;
    default: return 0;
  }
}

hal::Colour colour_from_code(std::uint8_t code) {
  switch (code) {
    case 1: return hal::Colour::red;
    case 2: return hal::Colour::green;
    case 3: return hal::Colour::blue;
    case 4: return hal::Colour::orange;
    case 5: return hal::Colour::white;
    default: return hal::Colour::off;
  }
}

Sender sender(const Message& m) {
  if (m.gua) return Sender::guardian;
  if (m.link_no > 0) return m.tail ? Sender::tail : Sender::link;
  return Sender::runner;
}

std::uint8_t next_link_no(std::uint8_t n) { return static_cast<std::uint8_t>(n >= kMaxLinkNo ? 1 : n + 1); }
std::uint8_t prev_link_no(std::uint8_t n) { return static_cast<std::uint8_t>(n <= 1 ? kMaxLinkNo : n - 1); }

std::string to_string(const Message& m) {
  static constexpr const char* kSender[] = {"runner", "guardian", "link", "tail"};
  char buf[280];
  std::snprintf(buf, sizeof buf,
                "%s id=%u req_res=%d dir_feed=%d tail=%d inh=%d brn=%u link_no=%u chain=%d est=%d conf=%d "
                "cnd_cnt=%u colour=%u gua=%d elect=%d m4pi=%u seq_ntf=%d solved=%d source_id=%u",
                kSender[static_cast<int>(sender(m))], m.id, m.req_res, m.dir_feed, m.tail, m.inh, m.brn, m.link_no,
                m.chain, m.est, m.conf, m.cnd_cnt, m.colour, m.gua, m.elect, m.m4pi, m.seq_ntf, m.solved, m.source_id);
  return buf;
}

}  // namespace tsswarm::controller::mark1
