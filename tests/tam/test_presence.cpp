// Light-barrier presence filter (firmware/tam-arduino/logic/presence.c).
#include <gtest/gtest.h>

#include "tam/presence.h"
#include "tam/tam_config.h"

namespace {

TEST(TamPresence, EightSamplesFrontClearBackBlockedMeanPresent) {
  tam_presence_t p;
  tam_presence_init(&p);
  for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES - 1; ++i) {
    EXPECT_FALSE(tam_presence_sample(&p, false, true)) << i;
    EXPECT_FALSE(p.present);
  }
  EXPECT_TRUE(tam_presence_sample(&p, false, true));
  EXPECT_TRUE(p.present);
  EXPECT_FALSE(tam_presence_sample(&p, false, true));  // no second change
}

TEST(TamPresence, EightSamplesBothClearMeanAbsent) {
  tam_presence_t p;
  tam_presence_init(&p);
  for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES; ++i) tam_presence_sample(&p, false, true);
  ASSERT_TRUE(p.present);
  for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES - 1; ++i) EXPECT_FALSE(tam_presence_sample(&p, false, false));
  EXPECT_TRUE(p.present);
  EXPECT_TRUE(tam_presence_sample(&p, false, false));
  EXPECT_FALSE(p.present);
}

TEST(TamPresence, AnInterruptedRunStartsOver) {
  tam_presence_t p;
  tam_presence_init(&p);
  for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES - 1; ++i) tam_presence_sample(&p, false, true);
  tam_presence_sample(&p, true, true);  // robot passing the entrance: neither pattern
  for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES - 1; ++i) tam_presence_sample(&p, false, true);
  EXPECT_FALSE(p.present);
  EXPECT_TRUE(tam_presence_sample(&p, false, true));
  // front blocked alone never changes the state
  for (unsigned i = 0; i < 3 * TAM_PRESENCE_SAMPLES; ++i) EXPECT_FALSE(tam_presence_sample(&p, true, false));
  EXPECT_TRUE(p.present);
}

TEST(TamPresence, BarrierBlockedByLitMinusAmbient) {
  EXPECT_FALSE(tam_barrier_blocked(100, 100 + TAM_BARRIER_MIN_DELTA));
  EXPECT_TRUE(tam_barrier_blocked(100, 100 + TAM_BARRIER_MIN_DELTA - 1));
  EXPECT_TRUE(tam_barrier_blocked(500, 400));  // darker when lit: blocked, no wrap-around
  EXPECT_TRUE(tam_barrier_blocked(0, 0));
}

}  // namespace
