// simulation.max_order: IDA's highest BDF order, 1..5, default 5 (docs/design.md, "EMT step
// size"); outside the range an error naming the file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "io/case_loader.hpp"

using namespace tcsim::io;

namespace {

const std::string kCase = R"(buses:
  - {id: A}
  - {id: B}
lines:
  - {id: L1, from: A, to: B, x_pu: 0.1}
generators:
  - {id: G1, bus: A, slack: true}
simulation:
  t_end: 1
)";

}  // namespace

TEST(SimulationMaxOrder, DefaultsToFiveAndTakesOneToFive) {
  EXPECT_EQ(load_case_text(kCase, "in.yaml").simulation.max_order, 5);
  for (int q = 1; q <= 5; ++q)
    EXPECT_EQ(load_case_text(kCase + "  max_order: " + std::to_string(q) + "\n", "in.yaml")
                  .simulation.max_order,
              q);
}

TEST(SimulationMaxOrder, OutsideOneToFiveNamesFileLineAndField) {
  for (const char* bad : {"0", "6"}) {
    try {
      load_case_text(kCase + "  max_order: " + bad + "\n", "in.yaml");
      ADD_FAILURE() << bad << ": no error";
    } catch (const InputError& e) {
      const std::string all = e.what();
      EXPECT_NE(all.find("in.yaml:10"), std::string::npos) << all;
      EXPECT_NE(all.find("max_order"), std::string::npos) << all;
    }
  }
}
