#include "scripted_xbee.hpp"

#include <array>

namespace tsswarm::coordinator::test {

void ScriptedXbee::send_frame(const std::vector<std::uint8_t>& fd) {
  std::vector<std::uint8_t> wire(XB_ENCODED_MAX(XB_MAX_FRAME_DATA));
  const std::size_t n = xb_encode(wire.data(), wire.size(), fd.data(), static_cast<std::uint16_t>(fd.size()));
  wire.resize(n);
  link_.write(wire);
}

void ScriptedXbee::receive_from(std::uint64_t src, const std::vector<std::uint8_t>& payload) {
  std::array<std::uint8_t, XB_MAX_FRAME_DATA> buf{};
  const xb_addr64_t a = xb_addr64_from_u64(src);
  const auto n = xb_build_rx_packet(buf.data(), buf.size(), &a, 0x01, payload.data(),
                                    static_cast<std::uint8_t>(payload.size()));
  send_frame(std::vector<std::uint8_t>(buf.begin(), buf.begin() + n));
}

void ScriptedXbee::modem_status(std::uint8_t s) {
  std::array<std::uint8_t, XB_MS_LEN> buf{};
  const auto n = xb_build_modem_status(buf.data(), buf.size(), s);
  send_frame(std::vector<std::uint8_t>(buf.begin(), buf.begin() + n));
}

void ScriptedXbee::pump() {
  std::array<std::uint8_t, 512> buf{};
  for (;;) {
    const std::size_t n = link_.read(buf, std::chrono::milliseconds(0));
    if (n == 0) return;
    for (std::size_t i = 0; i < n; ++i)
      if (xb_decoder_push(&dec_, buf[i])) handle(dec_.buf, dec_.len);
  }
}

void ScriptedXbee::handle(const std::uint8_t* fd, std::uint16_t len) {
  xb_at_command_t at{};
  xb_tx_request_t tx{};
  if (xb_parse_at_command(fd, len, &at)) {
    const std::string cmd(at.cmd, 2);
    at_commands.push_back(cmd);
    if (!answer_at) return;
    std::vector<std::uint8_t> value;
    const auto respond = [&](std::uint8_t status, const std::vector<std::uint8_t>& v) {
      std::array<std::uint8_t, XB_MAX_FRAME_DATA> buf{};
      const auto n = xb_build_at_response(buf.data(), buf.size(), at.frame_id, at.cmd, status, v.data(),
                                          static_cast<std::uint8_t>(v.size()));
      send_frame(std::vector<std::uint8_t>(buf.begin(), buf.begin() + n));
    };
    if (cmd == "ND") {
      ++nd_count;
      for (const auto& node : nodes) {
        std::array<std::uint8_t, 64> buf{};
        const xb_addr64_t a = xb_addr64_from_u64(node.address);
        const auto n = xb_build_node(buf.data(), buf.size(), XB_DEST16_UNKNOWN, &a, node.ni.c_str(), 1);
        respond(XB_AT_STATUS_OK, std::vector<std::uint8_t>(buf.begin(), buf.begin() + n));
      }
      return;
    }
    if (cmd == "AP") value = {api_mode};
    else if (cmd == "NI") value.assign(own_ni.begin(), own_ni.end());
    else if (cmd == "SH") value = {0x00, 0x13, 0xA2, 0x00};
    else if (cmd == "SL") value = {0x40, 0x52, 0x7E, 0x11};
    else {
      respond(XB_AT_STATUS_BAD_COMMAND, {});
      return;
    }
    respond(XB_AT_STATUS_OK, value);
    return;
  }
  if (xb_parse_tx_request(fd, len, &tx)) {
    const std::uint64_t dest = xb_addr64_to_u64(&tx.dest);
    std::vector<std::uint8_t> payload(tx.data, tx.data + tx.data_len);
    transmits.push_back({tx.frame_id, dest, payload});
    if (drop_statuses > 0) {
      --drop_statuses;
      return;
    }
    bool ok;
    if (fail_transmits > 0) {
      --fail_transmits;
      ok = false;
    } else {
      ok = on_transmit ? on_transmit(dest, payload) : true;
    }
    std::array<std::uint8_t, XB_TXS_LEN> buf{};
    const auto n = xb_build_tx_status(buf.data(), buf.size(), tx.frame_id, ok ? 0 : 3,
                                      ok ? XB_DELIVERY_OK : XB_DELIVERY_NO_ACK, 0);
    if (tx.frame_id != 0) send_frame(std::vector<std::uint8_t>(buf.begin(), buf.begin() + n));
  }
}

}  // namespace tsswarm::coordinator::test
