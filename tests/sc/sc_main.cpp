// libsystemc.so owns main() and calls sc_main: the tests run from here (gtest_main beside it
// could silently run nothing). Each test builds its own kernel context (rtl_model/sc/kernel.h).
#include <gtest/gtest.h>

#include <systemc>

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
