// Encoder -> decoder round trips, corrupted, truncated and overlapping frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>

#include "rab_test_util.hpp"

using rabtest::encode_chips;
using rabtest::feed;
using rabtest::feed_one;
using rabtest::Rng;

namespace {

const uint8_t kSizes[] = {8, 16, 24, 32};

rab_rx_t make_rx(uint8_t bits) {
  rab_rx_t rx;
  rab_rx_init(&rx);
  rab_rx_set_bits(&rx, bits);
  return rx;
}

// Outcome of feeding one corrupted frame: 0 = nothing, 1 = right data, 2 = wrong data (a miss).
int outcome(uint8_t bits, uint32_t data, const std::vector<uint8_t>& chips) {
  rab_rx_t rx = make_rx(bits);
  auto got = feed_one(rx, 0, chips);
  int worst = 0;
  for (const auto& m : got) worst = std::max(worst, m.data == rab_air_mask(data, bits) ? 1 : 2);
  return worst;
}

}  // namespace

TEST(RabCodec, RoundTripEverySizeEveryReceiver) {
  Rng rng(1);
  for (uint8_t bits : kSizes) {
    for (unsigned r = 0; r < RAB_AIR_RECEIVERS; ++r) {
      for (int n = 0; n < 20; ++n) {
        uint32_t data = rng.next();
        rab_rx_t rx = make_rx(bits);
        auto got = feed_one(rx, r, encode_chips(data, bits, static_cast<uint8_t>(r)));
        ASSERT_EQ(got.size(), 1u) << "bits " << int(bits) << " receiver " << r;
        EXPECT_EQ(got[0].data, rab_air_mask(data, bits));
        EXPECT_EQ(got[0].bits, bits);
        EXPECT_EQ(got[0].mask, 1u << r);
        EXPECT_EQ(got[0].peak[r], rabtest::kHigh);
        EXPECT_EQ(rx.rx_ok, 1u);
        EXPECT_EQ(rx.rx_bad, 0u);
      }
    }
  }
}

TEST(RabCodec, SameFrameOnSeveralReceiversIsOneMessage) {
  rab_rx_t rx = make_rx(16);
  auto chips = encode_chips(0xBEEF, 16, 0);
  std::vector<std::vector<uint8_t>> s(RAB_AIR_RECEIVERS);
  for (unsigned r : {2u, 3u, 4u}) s[r] = chips;
  s[4].insert(s[4].begin(), 0);  // one slot late: still inside the group window
  auto got = feed(rx, s);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].mask, 0x1Cu);
}

TEST(RabCodec, DifferentFramesOnDifferentReceiversAtOnce) {
  rab_rx_t rx = make_rx(24);
  std::vector<std::vector<uint8_t>> s(RAB_AIR_RECEIVERS);
  s[0] = encode_chips(0x111111, 24, 0);
  s[6] = encode_chips(0x222222, 24, 0);
  auto got = feed(rx, s);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].data ^ got[1].data, 0x111111u ^ 0x222222u);
}

TEST(RabCodec, BackToBackFramesFromTheEncoder) {
  rab_tx_t tx;
  rab_tx_init(&tx);
  std::vector<uint8_t> chips;
  for (uint32_t d : {0x0000u, 0xFFFFu, 0x1234u}) {  // last chip of 0xFFFF's check is "on"
    rab_tx_queue(&tx, 1u, d, 16);
    for (uint16_t m : rabtest::encode_masks(tx)) chips.push_back(static_cast<uint8_t>(m & 1u));
  }
  rab_rx_t rx = make_rx(16);
  auto got = feed_one(rx, 5, chips);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].data, 0x0000u);
  EXPECT_EQ(got[1].data, 0xFFFFu);
  EXPECT_EQ(got[2].data, 0x1234u);
}

// Every single chip flip of a frame (and of the idle chips around it) is
// rejected or harmless: Manchester turns a flipped data/check chip into
// (on, on) or (off, off), a flipped header chip breaks the 6-chip header.
TEST(RabCodec, EverySingleChipFlipIsCaught) {
  Rng rng(2);
  for (uint8_t bits : kSizes) {
    long misses = 0, rejected = 0, total = 0;
    for (int n = 0; n < 25; ++n) {
      uint32_t data = rng.next();
      auto chips = encode_chips(data, bits, 0);
      chips.push_back(0);
      for (std::size_t k = 0; k < chips.size(); ++k) {
        auto c = chips;
        c[k] ^= 1u;
        int o = outcome(bits, data, c);
        misses += o == 2;
        rejected += o == 0;
        ++total;
      }
    }
    EXPECT_EQ(misses, 0) << "bits " << int(bits);
    std::printf("[rab] single chip flips, %2d bits: %ld cases, %ld rejected, %ld wrong accepted\n", bits, total,
                rejected, misses);
  }
}

// Where the check is blind: two Manchester symbols inverted (each looks like a
// valid bit, so only the popcount check can see it). Measured exhaustively
// over all pairs for 20 random payloads per size; the rate goes to the docs.
TEST(RabCodec, MissRateOfTwoInvertedSymbolsIsMeasured) {
  Rng rng(3);
  for (uint8_t bits : kSizes) {
    long misses = 0, total = 0, single_misses = 0;
    const unsigned symbols = bits + RAB_AIR_CHECK_BITS;
    for (int n = 0; n < 20; ++n) {
      uint32_t data = rng.next();
      auto chips = encode_chips(data, bits, 0);
      auto invert = [&](std::vector<uint8_t>& c, unsigned s) {
        c[RAB_AIR_HEADER_CHIPS + 2 * s] ^= 1u;
        c[RAB_AIR_HEADER_CHIPS + 2 * s + 1] ^= 1u;
      };
      for (unsigned a = 0; a < symbols; ++a) {
        auto c1 = chips;
        invert(c1, a);
        single_misses += outcome(bits, data, c1) == 2;
        for (unsigned b = a + 1; b < symbols; ++b) {
          auto c2 = c1;
          invert(c2, b);
          misses += outcome(bits, data, c2) == 2;
          ++total;
        }
      }
    }
    EXPECT_EQ(single_misses, 0) << "one inverted symbol always changes popcount + check";
    double rate = static_cast<double>(misses) / static_cast<double>(total);
    EXPECT_GT(rate, 0.2);  // blind spot exists: opposite flips keep the popcount
    EXPECT_LT(rate, 0.6);
    std::printf("[rab] two inverted symbols, %2d bits: %ld cases, %ld wrong accepted (%.1f %%)\n", bits, total,
                misses, 100.0 * rate);
  }
}

// Random chip noise: of the frames still accepted, how many carry wrong data.
TEST(RabCodec, RandomChipNoiseMissRateIsMeasured) {
  Rng rng(4);
  for (unsigned per_mille : {10u, 50u}) {
    long accepted = 0, wrong = 0, total = 0;
    for (int n = 0; n < 4000; ++n) {
      uint32_t data = rng.next();
      auto chips = encode_chips(data, 16, 0);
      for (auto& c : chips) c ^= static_cast<uint8_t>(rng.next() % 1000u < per_mille);
      int o = outcome(16, data, chips);
      accepted += o != 0;
      wrong += o == 2;
      ++total;
    }
    EXPECT_LE(wrong * 100, accepted + 1);  // < ~1 % of the accepted frames
    std::printf("[rab] chip error rate %.1f %%, 16 bits: %ld frames, %ld accepted, %ld wrong accepted\n",
                per_mille / 10.0, total, accepted, wrong);
  }
}

TEST(RabCodec, TruncatedFramesAreRejected) {
  Rng rng(5);
  for (uint8_t bits : kSizes) {
    uint32_t data = rng.next();
    auto chips = encode_chips(data, bits, 0);
    for (std::size_t len = 1; len < chips.size(); ++len) {
      rab_rx_t rx = make_rx(bits);
      std::vector<uint8_t> c(chips.begin(), chips.begin() + static_cast<long>(len));
      // Cutting only trailing off-chips leaves the same light on the air.
      bool same_light = std::all_of(chips.begin() + static_cast<long>(len), chips.end(), [](uint8_t x) { return x == 0; });
      auto got = feed_one(rx, 0, c);
      EXPECT_EQ(got.size(), same_light ? 1u : 0u) << "bits " << int(bits) << " len " << len;
      // ... and a frame right after the cut is never decoded as something else.
      rab_rx_t rx2 = make_rx(bits);
      c.insert(c.end(), chips.begin(), chips.end());
      for (const auto& m : feed_one(rx2, 0, c)) EXPECT_EQ(m.data, rab_air_mask(data, bits));
    }
  }
}

// Two robots' frames overlapping on one receiver (IR adds up: on if either is
// on): rejected, or one of the two payloads, for every offset.
TEST(RabCodec, OverlappingFramesOnOneReceiver) {
  Rng rng(6);
  long wrong = 0, decoded = 0, cases = 0;
  for (int n = 0; n < 30; ++n) {
    uint32_t a = rng.next() & 0xFFFFu, b = rng.next() & 0xFFFFu;
    auto ca = encode_chips(a, 16, 0), cb = encode_chips(b, 16, 0);
    for (std::size_t off = 1; off < ca.size(); ++off) {
      std::vector<uint8_t> c(off + cb.size(), 0);
      for (std::size_t k = 0; k < ca.size(); ++k) c[k] = ca[k];
      for (std::size_t k = 0; k < cb.size(); ++k) c[off + k] |= cb[k];
      rab_rx_t rx = make_rx(16);
      for (const auto& m : feed_one(rx, 0, c)) {
        ++decoded;
        wrong += m.data != a && m.data != b;
      }
      ++cases;
    }
  }
  EXPECT_EQ(wrong, 0);
  std::printf("[rab] overlapping 16-bit frames: %ld cases, %ld decoded, %ld wrong\n", cases, decoded, wrong);
}

TEST(RabCodec, LengthMismatchShorterFrameIsRejected) {
  rab_rx_t rx = make_rx(16);
  EXPECT_TRUE(feed_one(rx, 0, encode_chips(0x5A, 8, 0)).empty());
  EXPECT_EQ(rx.rx_bad, 1u);
}

TEST(RabCodec, AmbientMeasurementRaisesTheThreshold) {
  rab_rx_t rx = make_rx(16);
  rab_rx_ambient_start(&rx);
  uint16_t s[RAB_AIR_RECEIVERS];
  for (auto& v : s) v = 500;
  for (unsigned k = 0; k < RAB_RX_AMBIENT_SLOTS; ++k) {
    EXPECT_TRUE(rab_rx_ambient_busy(&rx));
    rab_rx_slot(&rx, s);
  }
  // The slot interrupt only adds; the means and thresholds are the main loop's.
  EXPECT_TRUE(rab_rx_ambient_busy(&rx));
  EXPECT_EQ(rx.thr[7], RAB_RX_MARGIN_DEFAULT);
  rab_rx_commit(&rx);
  EXPECT_FALSE(rab_rx_ambient_busy(&rx));
  EXPECT_EQ(rx.ambient[7], 500u);
  EXPECT_EQ(rx.thr[7], 500u + RAB_RX_MARGIN_DEFAULT);
  // A frame well above the new threshold (3000 > 564) still decodes.
  EXPECT_EQ(feed_one(rx, 7, encode_chips(0x77, 16, 0)).size(), 1u);
}

TEST(RabCodec, AmbientIsThePerReceiverMeanOfItsOwnSamples) {
  // Receiver i sees 100 * i + a ripple: each receiver is sampled in its own
  // slots (one per slot, in turn), and its mean must be exactly its own.
  rab_rx_t rx = make_rx(16);
  rab_rx_commit(&rx);  // nothing to finish: no change
  EXPECT_EQ(rx.ambient[3], 0u);
  rab_rx_ambient_start(&rx);
  uint16_t s[RAB_AIR_RECEIVERS];
  std::array<uint32_t, RAB_AIR_RECEIVERS> sum{};
  std::array<uint32_t, RAB_AIR_RECEIVERS> n{};
  for (unsigned k = 0; k < RAB_RX_AMBIENT_SLOTS; ++k) {
    for (unsigned i = 0; i < RAB_AIR_RECEIVERS; ++i) s[i] = static_cast<uint16_t>(100 * i + (k * 7 + i) % 11);
    const unsigned i = k % RAB_AIR_RECEIVERS;  // the receiver this slot samples, as documented
    sum[i] += s[i];
    ++n[i];
    rab_rx_slot(&rx, s);
  }
  rab_rx_commit(&rx);
  for (unsigned i = 0; i < RAB_AIR_RECEIVERS; ++i) {
    EXPECT_EQ(n[i], 1u << RAB_RX_AMBIENT_SAMPLES_LOG2) << i;
    EXPECT_EQ(rx.ambient[i], sum[i] / n[i]) << i;
    EXPECT_EQ(rx.thr[i], sum[i] / n[i] + RAB_RX_MARGIN_DEFAULT) << i;
  }
}

TEST(RabCodec, AmbientRestartedBeforeTheMainLoopFinishesIt) {
  // Register 16 written again between the last slot and rab_rx_commit: the
  // old sums are dropped, the new measurement runs its whole length.
  rab_rx_t rx = make_rx(16);
  uint16_t s[RAB_AIR_RECEIVERS];
  for (auto& v : s) v = 900;
  rab_rx_ambient_start(&rx);
  for (unsigned k = 0; k < RAB_RX_AMBIENT_SLOTS; ++k) rab_rx_slot(&rx, s);
  rab_rx_ambient_start(&rx);
  rab_rx_commit(&rx);
  EXPECT_TRUE(rab_rx_ambient_busy(&rx));
  EXPECT_EQ(rx.ambient[0], 0u);
  for (auto& v : s) v = 200;
  for (unsigned k = 0; k < RAB_RX_AMBIENT_SLOTS; ++k) rab_rx_slot(&rx, s);
  rab_rx_commit(&rx);
  EXPECT_FALSE(rab_rx_ambient_busy(&rx));
  EXPECT_EQ(rx.ambient[0], 200u);
  EXPECT_EQ(rx.ambient[11], 200u);
}
