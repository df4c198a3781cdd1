#pragma once
// Shared set-up of the link tests: a PicPeer (the real firmware logic) on a
// pty, a SerialPort on its slave side and a client with a short period.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "pic_peer.hpp"
#include "tsswarm/lb/link/epuck_link_client.hpp"
#include "tsswarm/lb/link/serial_port.hpp"

namespace tsswarm::lb::test {

inline constexpr std::uint16_t kTestPeriodMs = 25;
inline constexpr int kTestWaitMs = 4 * kTestPeriodMs;  // sense() wait per step
inline constexpr int kPeerTimeoutMs = 3000;            // bounded waits on the peer

inline LinkClientConfig test_client_config() {
  LinkClientConfig c;
  c.host_build_id = 0xC0FFEE01u;
  c.period_ms = kTestPeriodMs;
  c.watchdog_ms = 500;
  c.reply_timeout_ms = 150;
  c.attempts = 4;
  c.listen_steps = 0;  // proximity every period unless a test wants ircom
  return c;
}

struct PtyLink {
  explicit PtyLink(PicPeerConfig pc = {}, LinkClientConfig cc = test_client_config())
      : peer(std::move(pc)), port(SerialConfig{peer.device_path(), 115200, 200}), client(port, cc) {}
  // One loop step: sense, optional "controller", act.
  bool step(const std::function<void()>& controller = {}) {
    const bool fresh = client.sense(kTestWaitMs);
    if (controller) controller();
    client.act();
    return fresh;
  }
  // Steps until pred() or max_steps; true if pred() held.
  bool step_until(const std::function<bool()>& pred, int max_steps) {
    for (int i = 0; i < max_steps; ++i) {
      step();
      if (pred()) return true;
    }
    return false;
  }
  PicPeer peer;
  SerialPort port;
  EpuckLinkClient client;
};

}  // namespace tsswarm::lb::test
