// Signals computed only where recorded (engine::Component::picked_signals): every signal of every
// component, asked for alone, is bit for bit the value the full evaluation gives, in both
// formulations, at a point inside a fault (faulted buses and lines, limits engaged), and a
// recorder picking a few signals records exactly those columns of a recorder picking all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

struct Point {
  app::Model model;
  double t = 0;
};

// The case integrated from its power flow to t (into its first disturbance).
Point run_to(const std::string& file, double t, const std::vector<std::string>& overrides = {}) {
  const io::CaseSpec spec =
      io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/" + file, overrides);
  Point p{app::build_model(spec), t};
  engine::Simulator sim(*p.model.system, {.rtol = spec.simulation.rtol,
                                          .atol = spec.simulation.atol,
                                          .max_step = spec.simulation.max_step,
                                          .record_dt = t});
  const auto r = sim.run(0.0, t, p.model.y0, p.model.yp0, {});
  EXPECT_TRUE(r.ok) << file << ": " << r.message;
  return p;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_each_alone_as_all(const std::string& file, double t,
                              const std::vector<std::string>& overrides = {}) {
  const Point p = run_to(file, t, overrides);
  const engine::System& sys = *p.model.system;
  const double* y = p.model.y0.data();
  const double* yp = p.model.yp0.data();
  const std::size_t n = sys.signal_names().size();
  ASSERT_GT(n, 0u);
  std::vector<double> all(n);
  sys.signals(p.t, y, yp, all.data());
  std::vector<char> picked(n, 0);
  std::vector<double> one(n);
  int nonzero = 0;
  for (std::size_t j = 0; j < n; ++j) {
    picked.assign(n, 0);
    picked[j] = 1;
    one.assign(n, std::numeric_limits<double>::quiet_NaN());
    sys.signals(p.t, y, yp, one.data(), {sys.signal_owner(static_cast<int>(j))}, picked);
    EXPECT_TRUE(same_bits(one[j], all[j]))
        << file << ": " << sys.signal_names()[j] << " alone " << one[j] << ", with all " << all[j];
    nonzero += all[j] != 0;
  }
  EXPECT_GT(nonzero, static_cast<int>(n) / 2) << file;  // a point where the signals say something
}

}  // namespace

TEST(PickedSignals, EachAloneIsItsValueAmongAllPhasor) {
  expect_each_alone_as_all("psse/npcc_fault.yaml", 1.05);  // GENROU, GENCLS, IEEEX1, TGOV1
  expect_each_alone_as_all("three_area/A.yaml", 1.02);     // SyncMachine, TCSC, controllers
  expect_each_alone_as_all("ieee12/C.yaml", 1.05);         // a line faulted along its length
  expect_each_alone_as_all("kundur_two_area/st1a_pss.yaml", 1.02);  // exciter and PSS
}

TEST(PickedSignals, EachAloneIsItsValueAmongAllEmt) {
  expect_each_alone_as_all("three_area/A.yaml", 0.05, {"simulation.formulation=emt"});
  expect_each_alone_as_all("examples/machine_short_circuit.yaml",
                           0.12);  // during the short circuit
}

// A recorder of a few signals records, bit for bit, those columns of a recorder of all.
TEST(PickedSignals, RecorderOfAFewRecordsTheirColumnsOfAll) {
  const io::CaseSpec spec =
      io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/A.yaml");
  auto m = app::build_model(spec);
  app::Recorder everything(*m.system, {"*"});
  app::Recorder few(*m.system, {"line.*.p_mw", "gen.*.omega_pu", "bus.7.v_pu"});
  const engine::Observer a = everything.observer(), b = few.observer();
  engine::Observer both;
  both.record = [&](double t, const double* y, const double* yp) {
    a.record(t, y, yp);
    b.record(t, y, yp);
  };
  engine::Simulator sim(
      *m.system, {.rtol = spec.simulation.rtol, .atol = spec.simulation.atol, .record_dt = 0.01});
  ASSERT_TRUE(sim.run(0.0, 1.5, m.y0, m.yp0, both).ok);
  const io::TimeSeries &all = everything.series(), &some = few.series();
  ASSERT_EQ(all.t.size(), some.t.size());
  ASSERT_GT(some.names.size(), 3u);
  for (std::size_t k = 0; k < some.names.size(); ++k) {
    const int j = all.column(some.names[k]);
    ASSERT_GE(j, 0) << some.names[k];
    for (std::size_t r = 0; r < all.t.size(); ++r)
      ASSERT_TRUE(same_bits(some.rows[r][k], all.rows[r][j]))
          << some.names[k] << " at t = " << all.t[r];
  }
}
