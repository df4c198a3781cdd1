#include "tsswarm/coordinator/xbee_client.hpp"

#include <array>

namespace tsswarm::coordinator {

XbeeClient::XbeeClient(ByteStream& link, XbeeOptions o) : link_(link), o_(o) {}

const XbeeCounters& XbeeClient::counters() const {
  counters_.checksum_errors = decoder_.checksum_errors();
  counters_.framing_errors = decoder_.framing_errors();
  return counters_;
}

std::uint8_t XbeeClient::next_id() {
  // Frame IDs 1..255 (0 asks for no answer), skipping those still waiting.
  for (int i = 0; i < 255; ++i) {
    last_id_ = static_cast<std::uint8_t>(last_id_ == 255 ? 1 : last_id_ + 1);
    if (!at_.count(last_id_) && !tx_.count(last_id_) && last_id_ != nd_id_) return last_id_;
  }
  throw DeviceError(link_.name() + ": 255 XBee requests waiting for an answer (is the XBee in API mode 2?)");
}

void XbeeClient::send(const std::vector<std::uint8_t>& frame_data) {
  const auto bytes = xbee::encode(frame_data);
  link_.write(bytes);
  ++counters_.frames_out;
}

void XbeeClient::at(const std::string& cmd, std::vector<std::uint8_t> param, AtDone done) {
  const std::uint8_t id = next_id();
  send(xbee::at_command(id, cmd, param));
  at_[id] = PendingAt{cmd, std::move(param), std::move(done), now_ + o_.at_timeout_s, o_.at_retries};
}

void XbeeClient::discover(std::function<void()> done) {
  if (nd_id_ != 0) return;  // one discovery at a time
  nd_id_ = next_id();
  nd_end_s_ = now_ + o_.nd_window_s;
  nd_done_ = std::move(done);
  send(xbee::at_command(nd_id_, "ND"));
}

void XbeeClient::send_tx(std::uint8_t id, const PendingTx& p) { send(xbee::transmit_request(id, p.dest, p.data)); }

void XbeeClient::transmit(std::uint64_t dest, std::vector<std::uint8_t> data, TxDone done) {
  const std::uint8_t id = next_id();
  PendingTx p{dest, std::move(data), std::move(done), now_ + o_.transmit_timeout_s, o_.transmit_retries};
  send_tx(id, p);
  tx_[id] = std::move(p);
}

void XbeeClient::handle(const std::vector<std::uint8_t>& f) {
  ++counters_.frames_in;
  switch (f[0]) {
    case xbee::kAtResponse: {
      const auto r = xbee::parse_at_response(f);
      if (!r) break;
      if (r->frame_id != 0 && r->frame_id == nd_id_) {
        ++counters_.at_responses;
        // An empty OK answer ends some firmwares' ND; the window still decides.
        if (r->status == 0 && !r->value.empty()) {
          if (const auto n = xbee::parse_node_info(r->value)) {
            if (on_node) on_node(*n);
          } else {
            ++counters_.unparsable_frames;
          }
        }
        return;
      }
      const auto it = at_.find(r->frame_id);
      if (it == at_.end()) {
        ++counters_.unmatched_responses;
        return;
      }
      ++counters_.at_responses;
      auto done = std::move(it->second.done);
      at_.erase(it);
      if (done) done(*r);
      return;
    }
    case xbee::kTransmitStatus: {
      const auto s = xbee::parse_transmit_status(f);
      if (!s) break;
      const auto it = tx_.find(s->frame_id);
      if (it == tx_.end()) {
        ++counters_.unmatched_responses;
        return;
      }
      PendingTx p = std::move(it->second);
      tx_.erase(it);
      if (s->delivery == 0) {
        if (p.done) p.done(true, 0);
      } else if (p.tries_left > 0) {
        --p.tries_left;
        ++counters_.transmit_retries;
        p.deadline_s = now_ + o_.transmit_timeout_s;
        const std::uint8_t id = next_id();
        send_tx(id, p);
        tx_[id] = std::move(p);
      } else {
        ++counters_.transmit_failures;
        if (p.done) p.done(false, s->delivery);
      }
      return;
    }
    case xbee::kReceivePacket: {
      const auto r = xbee::parse_receive_packet(f);
      if (!r) break;
      if (on_receive) on_receive(*r);
      return;
    }
    case xbee::kModemStatus: {
      const auto m = xbee::parse_modem_status(f);
      if (!m) break;
      if (on_modem_status) on_modem_status(m->status);
      return;
    }
    default:
      break;
  }
  ++counters_.unparsable_frames;
}

void XbeeClient::poll(double now_s) {
  now_ = now_s;
  std::array<std::uint8_t, 256> buf{};
  for (;;) {
    const std::size_t n = link_.read(buf, std::chrono::milliseconds(0));
    if (n == 0) break;
    for (std::size_t i = 0; i < n; ++i)
      if (auto f = decoder_.feed(buf[i]); f && !f->empty()) handle(*f);
  }
  // Expire what is overdue (collect first: callbacks may issue new requests).
  std::vector<std::uint8_t> late;
  for (const auto& [id, p] : at_)
    if (now_ >= p.deadline_s) late.push_back(id);
  for (const std::uint8_t id : late) {
    PendingAt p = std::move(at_.at(id));
    at_.erase(id);
    ++counters_.at_timeouts;
    if (p.tries_left > 0) {
      const std::uint8_t nid = next_id();
      send(xbee::at_command(nid, p.cmd, p.param));
      p.deadline_s = now_ + o_.at_timeout_s;
      --p.tries_left;
      at_[nid] = std::move(p);
    } else if (p.done) {
      p.done(std::nullopt);
    }
  }
  late.clear();
  for (const auto& [id, p] : tx_)
    if (now_ >= p.deadline_s) late.push_back(id);
  for (const std::uint8_t id : late) {
    PendingTx p = std::move(tx_.at(id));
    tx_.erase(id);
    if (p.tries_left > 0) {
      --p.tries_left;
      ++counters_.transmit_retries;
      p.deadline_s = now_ + o_.transmit_timeout_s;
      const std::uint8_t nid = next_id();
      send_tx(nid, p);
      tx_[nid] = std::move(p);
    } else {
      ++counters_.transmit_failures;
      if (p.done) p.done(false, 0xFF);
    }
  }
  if (nd_id_ != 0 && now_ >= nd_end_s_) {
    nd_id_ = 0;
    if (auto d = std::move(nd_done_)) d();
  }
}

}  // namespace tsswarm::coordinator
