// Input-capture edges -> 0.1 ms samples -> the e-puck's ircom decoder
// (firmware/tam-arduino/logic/ir_sampler.c with firmware/pic's ircom).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "pic/ircom_encoder.h"
#include "tam/ir_sampler.h"
#include "tam/tam_config.h"

namespace {

struct Edge {
  uint32_t t;
  uint8_t level;
};

// The encoder's LED levels for `bytes`, as edges in capture counts starting at t0.
std::vector<Edge> waveform(const std::vector<uint8_t>& bytes, uint32_t t0, uint32_t jitter_seed = 0) {
  ircom_enc_t e;
  ircom_enc_init(&e);
  std::vector<Edge> edges;
  uint8_t prev = 0;
  uint32_t tick = 2 * IRCOM_QUIET_TICKS;  // the receiver saw darkness before
  size_t next = 0;
  uint32_t rng = jitter_seed;
  while (next < bytes.size() || ircom_enc_busy(&e)) {
    if (!ircom_enc_busy(&e) && next < bytes.size()) ircom_enc_push(&e, bytes[next++]);
    uint8_t lv = ircom_enc_tick(&e);
    if (lv != prev) {
      int32_t j = 0;
      if (jitter_seed) {
        rng = rng * 1103515245u + 12345u;
        j = static_cast<int32_t>((rng >> 16) % 41) - 20;  // +-10 us
      }
      edges.push_back({t0 + tick * TAM_ICP_COUNTS_PER_SAMPLE + static_cast<uint32_t>(j), lv});
      prev = lv;
    }
    ++tick;
  }
  return edges;
}

std::vector<uint8_t> run(const std::vector<Edge>& edges, uint32_t t0, uint32_t batch_counts) {
  tam_ir_sampler_t s;
  ircom_dec_t d;
  ircom_dec_init(&d);
  tam_ir_sampler_init(&s, t0);
  std::vector<uint8_t> out;
  size_t i = 0;
  uint32_t now = t0;
  const uint32_t end = edges.back().t + 100000u;
  while (static_cast<int32_t>(end - now) > 0) {
    now += batch_counts;
    while (i < edges.size() && static_cast<int32_t>(now - edges[i].t) > 0) {
      tam_ir_sampler_edge(&s, &d, edges[i].t, edges[i].level);
      ++i;
    }
    tam_ir_sampler_advance(&s, &d, now);
    uint8_t b;
    if (tam_ir_sampler_take(&s, &b)) out.push_back(b);
  }
  EXPECT_EQ(s.lost, 0u);
  return out;
}

TEST(TamIrSampler, DecodesEveryByteFromCaptureEdges) {
  std::vector<uint8_t> all;
  for (int b = 0; b < 256; ++b) all.push_back(static_cast<uint8_t>(b));
  const uint32_t t0 = 12345;  // not on the 0.1 ms grid
  EXPECT_EQ(run(waveform(all, t0), t0, 1000), all);
}

TEST(TamIrSampler, ToleratesEdgeJitterAndALateMainLoop) {
  std::vector<uint8_t> bytes{0x10, 0x80, 0x7F, 0x70, 0x00, 0xFF, 0x55, 0xAA};
  const uint32_t t0 = 777;
  // the main loop comes by every 0.5 ms, or only every 8 ms (a TWI write, ADC reads)
  EXPECT_EQ(run(waveform(bytes, t0, 42), t0, 1000), bytes);
  EXPECT_EQ(run(waveform(bytes, t0, 7), t0, 16000), bytes);
}

TEST(TamIrSampler, SurvivesTheCaptureClockWrapping) {
  std::vector<uint8_t> bytes{0x21, 0x42, 0x84};
  const uint32_t t0 = 0xFFFFF000u;  // wraps during the first word
  EXPECT_EQ(run(waveform(bytes, t0), t0, 1000), bytes);
}

TEST(TamIrSampler, LongSilenceCostsBoundedWork) {
  tam_ir_sampler_t s;
  ircom_dec_t d;
  ircom_dec_init(&d);
  tam_ir_sampler_init(&s, 0);
  // 100 s without an edge: fed as a bounded number of samples, then skipped
  tam_ir_sampler_advance(&s, &d, 200000000u);
  EXPECT_LE(200000000u - s.next, TAM_ICP_COUNTS_PER_SAMPLE);
  // and a word after it still decodes
  auto edges = waveform({0x3C}, 200000050u);
  for (const auto& e : edges) tam_ir_sampler_edge(&s, &d, e.t, e.level);
  tam_ir_sampler_advance(&s, &d, edges.back().t + 20000u);
  uint8_t b = 0;
  ASSERT_TRUE(tam_ir_sampler_take(&s, &b));
  EXPECT_EQ(b, 0x3C);
  EXPECT_FALSE(tam_ir_sampler_take(&s, &b));
}

TEST(TamIrSampler, AWordCutShortIsRejectedAndCounted) {
  auto edges = waveform({0x99}, 0);
  edges.resize(edges.size() / 2);  // the robot left in the middle of the word
  tam_ir_sampler_t s;
  ircom_dec_t d;
  ircom_dec_init(&d);
  tam_ir_sampler_init(&s, 0);
  for (const auto& e : edges) tam_ir_sampler_edge(&s, &d, e.t, e.level);
  tam_ir_sampler_edge(&s, &d, edges.back().t + 100, 0);
  tam_ir_sampler_advance(&s, &d, edges.back().t + 200000u);
  uint8_t b;
  EXPECT_FALSE(tam_ir_sampler_take(&s, &b));
  EXPECT_EQ(d.errors, 1u);
  EXPECT_EQ(d.words, 0u);
}

}  // namespace
