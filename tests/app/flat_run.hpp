// "An undisturbed run holds flat": the case from its power flow, integrated for t_end, every
// recorded signal within a band (angles 0.01 deg, powers 0.01 MW, the rest 1e-6 pu).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "io/case_spec.hpp"

namespace tcsim::test {

inline void expect_holds_flat(const io::CaseSpec& spec, const std::vector<std::string>& signals, double t_end) {
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, signals);
  engine::Simulator sim(*m.system, {.rtol = spec.simulation.rtol, .atol = spec.simulation.atol, .record_dt = 0.05});
  const auto res = sim.run(0.0, t_end, m.y0, m.yp0, rec.observer());
  ASSERT_TRUE(res.ok) << res.message;
  const auto ts = rec.series();
  EXPECT_DOUBLE_EQ(ts.t.back(), t_end);
  for (size_t j = 0; j < ts.names.size(); ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : ts.rows) lo = std::min(lo, row[j]), hi = std::max(hi, row[j]);
    const std::string& n = ts.names[j];
    const double tol = n.find("delta") != std::string::npos ? 0.01   // deg
                       : n.find("p_mw") != std::string::npos ? 0.01  // MW
                                                              : 1e-6;  // pu
    EXPECT_LT(hi - lo, tol) << n;
  }
}

}  // namespace tcsim::test
