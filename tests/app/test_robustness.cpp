// Engine robustness at the case level (issue 8): machine kV against bus kV, the exciter on the
// machine's base, a bus isolated by a trip reported by name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"

using namespace tcsim;

namespace {

// A case that extends the shipped ST1A case with `body` appended.
std::string write_case(const std::string& name, const std::string& body) {
  const auto dir = std::filesystem::path(TCSIM_BINARY_DIR) / "test_out" / "robustness";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".yaml");
  std::ofstream(path) << "extends: " << TCSIM_SOURCE_DIR << "/cases/kundur_two_area/st1a.yaml\n"
                      << "name: " << name << "\n" << body;
  return path.string();
}

std::string build_error(const std::string& path) {
  try {
    app::build_model(io::load_case(path));
  } catch (const io::InputError& e) {
    std::string all;
    for (const auto& m : e.messages()) all += m + "\n";
    return all;
  }
  return "no error";
}

}  // namespace

TEST(Robustness, MachineKvFarFromItsBusKvIsRejected) {
  // A 20 kV machine on bus 1 declared at 230 kV would run at about 11.5 pu of its own base.
  const auto path = write_case("kv_mismatch", "buses:\n  - {id: \"1\", v_kv: 230}\n");
  const std::string err = build_error(path);
  EXPECT_NE(err.find("generators[G1].machine.V_kv"), std::string::npos) << err;
  EXPECT_NE(err.find("230"), std::string::npos) << err;
  EXPECT_NE(err.find("bus '1'"), std::string::npos) << err;
}

TEST(Robustness, ExciterMeasuresTheTerminalVoltageOnTheMachineBase) {
  // A 21 kV machine on a 20 kV bus (a plausible 5 %): the exciter's voltage transducer reads the
  // terminal voltage in machine per unit, the quantity its set-point and gain are defined on.
  const auto path = write_case("kv_21", "generators:\n  - {id: G1, machine: {V_kv: 21}}\n");
  auto spec = io::load_case(path, {"simulation.t_end=0.1"});
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, {"gen.G1.vt_pu", "exciter.G1.vc_pu"});
  engine::Simulator sim(*m.system, {.rtol = 1e-6, .atol = 1e-8, .record_dt = 0.01});
  const auto res = sim.run(0.0, 0.1, m.y0, m.yp0, rec.observer());
  ASSERT_TRUE(res.ok) << res.message;
  const auto& ts = rec.series();
  const double vt = ts.rows.front()[ts.column("gen.G1.vt_pu")];
  EXPECT_NEAR(vt, 1.03 * 20.0 / 21.0, 1e-9);  // power-flow 1.03 pu of 20 kV, on 21 kV
  EXPECT_NEAR(ts.rows.front()[ts.column("exciter.G1.vc_pu")], vt, 1e-9);
}

TEST(Robustness, BusIsolatedByATripIsReportedByName) {
  // Opening both circuits on either side of bus 8 leaves it with no device at all: the restart
  // has a singular network matrix. The report names the bus, not a KLU failure.
  auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/st1a.yaml",
                            {"disturbances=[{id: A, type: branch_trip, branch: L7_8, t_s: 0.5}, "
                             "{id: B, type: branch_trip, branch: L8_9, t_s: 0.5}]",
                             "simulation.t_end=1"});
  auto m = app::build_model(spec);
  engine::Simulator sim(*m.system, {.rtol = 1e-6, .atol = 1e-8, .record_dt = 0.01});
  const auto res = sim.run(0.0, 1.0, m.y0, m.yp0, {});
  ASSERT_FALSE(res.ok);
  EXPECT_NEAR(res.t_reached, 0.5, 1e-9);
  EXPECT_NE(res.message.find("bus.8"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("isolated"), std::string::npos) << res.message;
}
