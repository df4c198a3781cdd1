// The coordinator's core against the scripted XBee and model TAMs on an
// in-memory pipe, with a fake clock: discovery, the experiment's commands and
// the robot dialogue, reboots, vanishing TAMs, transmit retries, corrupt
// frames, the time cap and the results.
#include <gtest/gtest.h>

#include <fstream>

#include "support/fake_rig.hpp"
#include "tsswarm/coordinator/results.hpp"
#include "tsswarm/protocol/tam_coord.h"

namespace tsswarm::coordinator::test {
namespace {

bool shows(const FakeTam& f, hal::Colour c) {
  const auto rgb = hal::colour_rgb(c);
  return f.r == rgb.r && f.g == rgb.g && f.b == rgb.b;
}

TEST(CoordCore, QueriesItsXbeeDiscoversTheTamsAndStartsWhenAllHaveReported) {
  Rig rig(test_config(test_dir()));
  EXPECT_FALSE(rig.open());
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  for (const char* cmd : {"AP", "NI", "SH", "SL", "ND"})
    EXPECT_NE(std::find(rig.xbee.at_commands.begin(), rig.xbee.at_commands.end(), cmd), rig.xbee.at_commands.end())
        << cmd;
  rig.run(1.0);
  const auto& rec = rig.c->experiment().record();
  ASSERT_EQ(rec.tam_colours.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(rig.c->tams().at(k).address.has_value());
    EXPECT_EQ(*rig.c->tams().at(k).address, tam_address(k));
    EXPECT_TRUE(shows(rig.tam(k), rec.tam_colours[static_cast<std::size_t>(k)])) << "TAM " << k;
    EXPECT_FALSE(rig.tam(k).ir_byte.has_value());
    EXPECT_FALSE(rig.tam(k).boot);
  }
  EXPECT_EQ(rig.events("tam_discovered").size(), 3u);
  const auto started = rig.events("experiment_started");
  ASSERT_EQ(started.size(), 1u);
  EXPECT_EQ(started[0]["seed"], 7);
  EXPECT_EQ(started[0]["hidden_sequence"].size(), 3u);
  const auto own = rig.events("xbee_address");
  ASSERT_EQ(own.size(), 1u);
  EXPECT_EQ(own[0]["address"], "0013a20040527e11");
}

TEST(CoordCore, ATamThatBootsLaterIsFoundByARepeatedDiscovery) {
  Rig rig(test_config(test_dir()));
  rig.xbee.nodes.pop_back();  // TAM3 is still off
  rig.tam(2).alive = false;
  rig.open();
  rig.run(8.0);
  EXPECT_FALSE(rig.started()) << "the experiment must wait for all its TAMs";
  EXPECT_GE(rig.xbee.nd_count, 2);
  rig.tam(2).alive = true;
  rig.xbee.nodes.push_back({rig.tam(2).address, rig.tam(2).ni});
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 10));
}

TEST(CoordCore, NodesOfOtherExperimentsAreIgnoredAndNoted) {
  Rig rig(test_config(test_dir()));
  rig.xbee.nodes.push_back({0x0013A2000000BEEFull, "TAM9"});
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto unknown = rig.events("unknown_node");
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0]["ni"], "TAM9");
  rig.xbee.receive_from(0x0013A2000000BEEFull, rig.tam(0).state());
  rig.run(0.1);
  EXPECT_EQ(rig.c->counters().unknown_sources, 1u);
}

TEST(CoordCore, ARobotDoingTheRightAndTheWrongTaskGetsTheRightFeedback) {
  Rig rig(test_config(test_dir()));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  EXPECT_EQ(rig.do_task(hidden[0], 42), TAM_ROBOT_RIGHT);
  EXPECT_EQ(rig.do_task(hidden[2], 42), TAM_ROBOT_WRONG);  // not the 2nd of the sequence
  EXPECT_EQ(rig.do_task(hidden[1], 42), TAM_ROBOT_RIGHT);
  EXPECT_EQ(rig.c->experiment().record().tasks_right, 2);
  EXPECT_EQ(rig.c->experiment().record().tasks_wrong, 1);
  EXPECT_EQ(rig.c->experiment().ledger().progress(42), 2);
  const auto done = rig.events("task_completed");
  ASSERT_EQ(done.size(), 3u);
  EXPECT_EQ(done[0]["verdict"], "right");
  EXPECT_EQ(done[0]["robot"], 42);
  EXPECT_EQ(done[1]["verdict"], "wrong");
  EXPECT_EQ(rig.events("robot_entered").size(), 3u);
  EXPECT_EQ(rig.events("robot_left").size(), 3u);
  EXPECT_FALSE(rig.events("robot_byte").empty());
}

TEST(CoordCore, ARepeatedStateReportIsNoNewByte) {
  Rig rig(test_config(test_dir()));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  rig.robot_sends(0, 9);
  rig.run(0.1);
  ASSERT_EQ(rig.events("robot_byte").size(), 1u);
  for (int i = 0; i < 5; ++i) {
    rig.report(0);  // same count: the same byte
    rig.run(0.1);
  }
  EXPECT_EQ(rig.events("robot_byte").size(), 1u);
  rig.robot_sends(0, 9);  // the same value again, but a new word
  rig.run(0.1);
  const auto bytes = rig.events("robot_byte");
  ASSERT_EQ(bytes.size(), 2u);
  EXPECT_EQ(bytes[1]["byte"], 9);
  EXPECT_EQ(bytes[1]["count"], 2);
  EXPECT_EQ(rig.c->counters().missed_bytes, 0u);
  rig.tam(0).count = static_cast<std::uint8_t>(rig.tam(0).count + 3);  // two words no report carried
  rig.robot_sends(0, 9);
  rig.run(0.1);
  EXPECT_EQ(rig.c->counters().missed_bytes, 3u);
}

TEST(CoordCore, ATamThatRebootsGetsItsCommandedStateAgain) {
  Rig rig(test_config(test_dir()));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  const int k = hidden[0];
  rig.enter(k);
  ASSERT_TRUE(rig.run_until([&] { return rig.tam(k).ir_byte == TAM_ROBOT_HELLO; }, 5));
  const int before = rig.tam(k).set_leds;
  rig.tam(k).reboot();  // power glitch: LEDs off, silent, count 0, BOOT flag
  rig.tam(k).present = true;
  rig.report(k);
  ASSERT_TRUE(rig.run_until([&] { return rig.tam(k).ir_byte == TAM_ROBOT_HELLO; }, 5));
  EXPECT_GT(rig.tam(k).set_leds, before);
  EXPECT_TRUE(shows(rig.tam(k), rig.c->experiment().record().tam_colours[static_cast<std::size_t>(k)]));
  EXPECT_EQ(rig.c->counters().reboots, 1u);
  EXPECT_EQ(rig.events("tam_rebooted").size(), 1u);
  EXPECT_TRUE(rig.events("robot_byte").empty()) << "the count reset of a reboot is no robot byte";
  EXPECT_EQ(rig.events("robot_left").size(), 0u);
}

TEST(CoordCore, ATamThatVanishesIsReportedProbedAndRestoredWhenBack) {
  auto cfg = test_config(test_dir());
  cfg.report_period_s = 2.0;  // vanishes after 5 s of silence
  Rig rig(cfg);
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  rig.tam(1).alive = false;
  rig.run(7.0);
  EXPECT_FALSE(rig.c->tams().at(1).online);
  EXPECT_EQ(rig.c->counters().vanished, 1u);
  ASSERT_EQ(rig.events("tam_vanished").size(), 1u);
  EXPECT_EQ(rig.events("tam_vanished")[0]["tam"], 1);
  const auto sent_before = rig.xbee.transmits.size();
  rig.run(5.0);
  std::size_t probes = 0;
  for (std::size_t i = sent_before; i < rig.xbee.transmits.size(); ++i)
    probes += rig.xbee.transmits[i].dest == tam_address(1) ? 1 : 0;
  EXPECT_GE(probes, 1u) << "a missing TAM is asked again";
  EXPECT_GT(rig.c->counters().transmit_failures, 0u);
  // Back, after a reboot: LEDs off.
  rig.tam(1).alive = true;
  rig.tam(1).reboot();
  ASSERT_TRUE(rig.run_until([&] { return rig.c->tams().at(1).online; }, 10));
  rig.run(2.0);
  EXPECT_TRUE(shows(rig.tam(1), rig.c->experiment().record().tam_colours[1]));
  EXPECT_EQ(rig.events("tam_back").size(), 1u);
}

TEST(CoordCore, FailedDeliveriesAndMissingStatusesAreRetried) {
  Rig rig(test_config(test_dir(), 1));
  rig.xbee.fail_transmits = 2;  // SET_LEDS: NO_ACK twice, then delivered
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  rig.run(0.5);
  EXPECT_EQ(rig.c->link_counters().transmit_retries, 2u);
  EXPECT_EQ(rig.c->link_counters().transmit_failures, 0u);
  // No status at all: the client times out and sends again.
  rig.xbee.drop_statuses = 1;
  rig.enter(0);
  ASSERT_TRUE(rig.run_until([&] { return rig.tam(0).ir_byte == TAM_ROBOT_HELLO; }, 5));
  EXPECT_EQ(rig.c->link_counters().transmit_retries, 3u);
  // All tries fail: the coordinator notes it and tries again later.
  rig.xbee.fail_transmits = 3;  // first try + 2 retries
  rig.leave(0);
  ASSERT_TRUE(rig.run_until([&] { return !rig.tam(0).ir_byte.has_value(); }, 5));
  EXPECT_EQ(rig.c->link_counters().transmit_failures, 1u);
  ASSERT_EQ(rig.events("transmit_failed").size(), 1u);
  EXPECT_EQ(rig.events("transmit_failed")[0]["message"], "WRITE_ROBOT");
}

TEST(CoordCore, CorruptFramesAndMessagesAreCountedAndDoNotDisturbTheRun) {
  Rig rig(test_config(test_dir(), 1));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto good = rig.tam(0).state();
  // A frame with a wrong checksum, a truncated one, line noise, a bad escape.
  rig.xbee.send_raw({0x7E, 0x00, 0x02, 0x8A, 0x00, 0x00});
  rig.xbee.send_raw({0x7E, 0x00, 0x10, 0x90, 0x00, 0x13});
  rig.xbee.send_raw({0x55, 0xAA, 0x00});
  rig.xbee.send_raw({0x7E, 0x00, 0x7D, 0x01});
  // A well-framed TAM message of the wrong length, one of an unknown type.
  rig.xbee.receive_from(tam_address(0), std::vector<std::uint8_t>(good.begin(), good.begin() + 5));
  rig.xbee.receive_from(tam_address(0), {0x42, 1, 2});
  rig.run(0.1);
  const auto& lc = rig.c->link_counters();
  EXPECT_EQ(lc.checksum_errors, 1u);
  EXPECT_GE(lc.framing_errors, 2u);
  EXPECT_EQ(rig.c->counters().corrupt_messages, 2u);
  const auto bad = rig.events("corrupt_message");
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_NE(bad[0]["error"].get<std::string>().find("length"), std::string::npos);
  EXPECT_NE(bad[1]["error"].get<std::string>().find("unknown type"), std::string::npos);
  rig.enter(0);
  ASSERT_TRUE(rig.run_until([&] { return rig.tam(0).ir_byte == TAM_ROBOT_HELLO; }, 5));
}

TEST(CoordCore, AFullRunWritesTheResultsInTheFormatOfSimulatedRuns) {
  Rig rig(test_config(test_dir()));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  for (int s = 0; s < 2; ++s)
    for (const int k : hidden) ASSERT_EQ(rig.do_task(k, 5), TAM_ROBOT_RIGHT);
  rig.run(0.1);
  ASSERT_TRUE(rig.c->done());
  EXPECT_EQ(rig.c->status(), "finished");
  std::ifstream in(rig.cfg.results);
  const auto r = nlohmann::json::parse(in);
  const auto& ts = r.at("task_sequencing");
  EXPECT_EQ(ts["sequences"], 2);
  EXPECT_EQ(ts["success"], true);
  EXPECT_TRUE(ts["time_to_1_s"].is_number());
  EXPECT_TRUE(ts["time_to_10_s"].is_null());
  EXPECT_EQ(ts["sequence_times_s"].size(), 2u);
  EXPECT_LT(ts["time_to_1_s"].get<double>(), r["experiment_time_s"].get<double>() + 1e-9);
  const auto seq = rig.events("sequence_completed");
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_DOUBLE_EQ(seq[0]["t_s"].get<double>(), ts["time_to_1_s"].get<double>());
  EXPECT_EQ(rig.events("experiment_finished").size(), 1u);
  // The batch-format record.
  const auto runs = Notebook::read(rig.cfg.batch_results);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0]["kind"], "header");
  EXPECT_EQ(runs[0]["format"], "tsswarm-batch");
  EXPECT_EQ(runs[1]["kind"], "run");
  EXPECT_EQ(runs[1]["run"], 0);
  EXPECT_EQ(runs[1]["time_to_1_s"], ts["time_to_1_s"]);
  EXPECT_EQ(runs[1]["success"], true);
}

TEST(CoordCore, TheTimeCapEndsARunUnsuccessfully) {
  auto cfg = test_config(test_dir());
  cfg.duration_s = 3.0;
  Rig rig(cfg);
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  ASSERT_TRUE(rig.run_until([&] { return rig.c->done(); }, 4));
  EXPECT_EQ(rig.c->status(), "time cap");
  const auto r = rig.c->results();
  EXPECT_EQ(r["task_sequencing"]["success"], false);
  EXPECT_EQ(r["task_sequencing"]["failure_cause"], "target not reached");
  EXPECT_NEAR(r["experiment_time_s"].get<double>(), 3.0, 0.011);
}

TEST(CoordCore, AnXbeeThatDoesNotAnswerIsAClearError) {
  Rig rig(test_config(test_dir()));
  rig.xbee.answer_at = false;
  rig.open();
  rig.run(4.0);
  EXPECT_NE(rig.c->xbee_error().find("does not answer AT commands"), std::string::npos) << rig.c->xbee_error();
  EXPECT_NE(rig.c->xbee_error().find("API mode 2"), std::string::npos);
  EXPECT_EQ(rig.c->link_counters().at_timeouts, 12u) << "AP, NI, SH, SL: 3 tries each";
}

TEST(CoordCore, AnXbeeInTransparentModeIsNamed) {
  Rig rig(test_config(test_dir()));
  rig.xbee.api_mode = 1;
  rig.open();
  rig.run(0.5);
  EXPECT_NE(rig.c->xbee_error().find("API mode 1, not 2"), std::string::npos) << rig.c->xbee_error();
}

}  // namespace
}  // namespace tsswarm::coordinator::test
