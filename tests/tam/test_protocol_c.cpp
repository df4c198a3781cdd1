// The C99 / C11 builds of protocol_c_check.c (the headers as the firmware sees them).
#include <gtest/gtest.h>

extern "C" int tam_protocol_c99_check(void);
extern "C" int tam_protocol_c11_check(void);

TEST(TamProtocolC, C99BuildRoundTrips) { EXPECT_EQ(tam_protocol_c99_check(), 0); }
TEST(TamProtocolC, C11BuildRoundTrips) { EXPECT_EQ(tam_protocol_c11_check(), 0); }
