// End-to-end: the tcsim binary on real case files, checking outputs and exit codes.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/batch_spec.hpp"
#include "app/case_run.hpp"
#include "io/case_loader.hpp"
#include "cli_helpers.hpp"
#include "io/input_error.hpp"
#include "io/timeseries.hpp"

using namespace tcsim::test;
namespace fs = std::filesystem;

namespace {

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::string write_case(const std::string& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Cli, PowerflowWritesBusAndBranchTables) {
  const std::string out = fresh_dir("pf_kundur");
  auto r = run_cli("powerflow cases/kundur_two_area/network.yaml --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string buses = slurp(out + "/buses.csv");
  EXPECT_EQ(buses.substr(0, buses.find('\n')), "bus,v_pu,angle_deg,p_gen_mw,q_gen_mvar,p_load_mw,q_load_mvar");
  EXPECT_EQ(count_lines(buses), 12);  // header + 11 buses
  const std::string br = slurp(out + "/branches.csv");
  EXPECT_EQ(br.substr(0, br.find('\n')), "id,from,to,p_from_mw,q_from_mvar,p_to_mw,q_to_mvar");
  EXPECT_FALSE(fs::exists(out + "/buses.csv.tmp"));
}

TEST(Cli, ValidateAcceptsShippedCases) {
  for (const auto& e : fs::recursive_directory_iterator(fs::path(TCSIM_SOURCE_DIR) / "cases")) {
    if (e.path().extension() != ".yaml") continue;
    if (e.path().filename().string().rfind("tune_", 0) == 0) continue;  // tune specs: test_tune
    const std::string rel = fs::relative(e.path(), TCSIM_SOURCE_DIR).string();
    // Batch specs (compare.yaml) live beside their cases: a top-level `cases:` list.
    if (("\n" + slurp(e.path().string())).find("\ncases:") != std::string::npos) {
      try {
        EXPECT_FALSE(tcsim::app::load_batch(e.path().string()).runs.empty()) << rel;
      } catch (const tcsim::io::InputError& err) {
        ADD_FAILURE() << rel << ": " << err.what();
      }
      continue;
    }
    auto r = run_cli("validate " + rel);
    EXPECT_EQ(r.code, 0) << rel << ": " << r.err;
  }
}

TEST(Cli, BadInputGivesOneLineAndExitOne) {
  const std::string dir = fresh_dir("bad_input");
  const std::string p = write_case(dir, "typo.yaml",
                                   "extends: " + std::string(TCSIM_SOURCE_DIR) +
                                       "/cases/kundur_two_area/network.yaml\n"
                                       "simulation:\n  t_edn: 5\n");
  auto r = run_cli("run " + p + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("typo.yaml:3:3: simulation.t_edn:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("t_end"), std::string::npos) << r.err;  // did-you-mean
  EXPECT_FALSE(fs::exists(dir + "/out"));  // nothing half-written
}

TEST(Cli, MissingFileAndBadOverride) {
  auto r = run_cli("validate cases/does_not_exist.yaml");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("does_not_exist.yaml"), std::string::npos) << r.err;
  r = run_cli("validate cases/kundur_two_area/network.yaml --set simulation.t_end=-3");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("simulation.t_end"), std::string::npos) << r.err;
}

TEST(Cli, UsageErrorsExitOne) {
  EXPECT_EQ(run_cli("").code, 1);
  EXPECT_EQ(run_cli("frobnicate x.yaml").code, 1);
  EXPECT_EQ(run_cli("run").code, 1);
  EXPECT_EQ(run_cli("--help").code, 0);
}

TEST(Cli, PronyOfTheFaultResponseFindsTheInterAreaMode) {
  const std::string out = fresh_dir("prony_fault");
  ASSERT_EQ(run_cli("run cases/kundur_two_area/fault.yaml --quiet --out " + out).code, 0);
  auto r = run_cli("prony " + out + "/timeseries.csv --signal line.L7_8.p_mw --t0 1.5 --dt 0.05");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto modes = tcsim::io::read_csv(out + "/prony.csv");  // first column freq_hz
  bool found = false;
  for (size_t k = 0; k < modes.t.size(); ++k)
    // The linearisation of st1a.yaml (the book's torque input and classical parameters) puts the
    // inter-area mode at 0.611 Hz, -0.48 % damping: slightly unstable, as in Kundur Example 12.6.
    found = found || (std::fabs(modes.t[k] - 0.611) < 0.01 && std::fabs(modes.rows[k][0] - (-0.48)) < 0.3);
  EXPECT_TRUE(found) << slurp(out + "/prony.csv");
  EXPECT_EQ(run_cli("prony " + out + "/timeseries.csv --signal no.such.column").code, 1);
}

TEST(Cli, ValidateChecksWhatRunChecks) {
  const std::string dir = fresh_dir("validate_deep");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/nodur.yaml") << "extends: " << TCSIM_SOURCE_DIR << "/cases/kundur_two_area/st1a.yaml\n"
                                     << "disturbances:\n  - {id: F, type: bus_fault, bus: \"8\", t_s: 1}\n";
  auto r = run_cli("validate " + dir + "/nodur.yaml");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("nodur.yaml:3:5: disturbances[F].duration_s"), std::string::npos) << r.err;
}

TEST(Cli, AnOperatingPointOutsideAModelsLimitsIsBadInputNamingTheComponent) {
  // G1's field voltage at the power-flow point is about 2.0 pu (Kundur's loading): a ceiling of
  // 1 pu cannot hold it, which the exciter finds when it back-solves from Efd0.
  const std::string dir = fresh_dir("init_limit");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/low_ceiling.yaml")
      << "extends: " << TCSIM_SOURCE_DIR << "/cases/kundur_two_area/st1a.yaml\n"
      << "generators:\n  - {id: G1, exciter_st1a: {KA: 200, VRmax_pu: 1.0, VRmin_pu: -1.0}}\n";
  const auto r = run_cli("run " + dir + "/low_ceiling.yaml --quiet --out " + dir + "/out");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("low_ceiling.yaml: initialisation from the power flow: exciter.G1: cannot initialise"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/timeseries.csv"));
}

TEST(Cli, SameCaseSameBits) {
  const std::string a = fresh_dir("det_a"), b = fresh_dir("det_b");
  ASSERT_EQ(run_cli("run cases/kundur_two_area/fault_pss.yaml --quiet --out " + a).code, 0);
  ASSERT_EQ(run_cli("run cases/kundur_two_area/fault_pss.yaml --quiet --out " + b).code, 0);
  EXPECT_EQ(slurp(a + "/timeseries.csv"), slurp(b + "/timeseries.csv"));
  EXPECT_EQ(slurp(a + "/case.resolved.yaml"), slurp(b + "/case.resolved.yaml"));
}

// `tcsim run` streams its rows to disk (io::CsvStream) as they are computed; the file is the
// one the in-memory path writes, byte for byte, and a failed build leaves no file.
TEST(Cli, StreamedRowsAreTheInMemoryRunsBytes) {
  const std::string a = fresh_dir("stream_a"), b = fresh_dir("stream_b");
  ASSERT_EQ(run_cli("run cases/kundur_two_area/fault.yaml --quiet --out " + a).code, 0);
  const auto spec = tcsim::io::load_case("cases/kundur_two_area/fault.yaml");
  const auto run = tcsim::app::simulate_case(spec, "fault.yaml");
  ASSERT_EQ(run.code, 0);
  EXPECT_FALSE(run.streamed);
  fs::create_directories(b);
  tcsim::io::write_csv(run.series, b + "/timeseries.csv");
  EXPECT_EQ(slurp(a + "/timeseries.csv"), slurp(b + "/timeseries.csv"));
  EXPECT_FALSE(fs::exists(a + "/timeseries.csv.tmp"));
  EXPECT_NE(slurp(a + "/summary.json").find(fmt::format("\"rows\": {},", run.series.t.size())), std::string::npos);
}

// summary.json times the integration (wall_s, real_time_factor = t_reached / wall_s) and, apart,
// what came before it (setup_wall_s: loading, build, power flow, initialisation).
TEST(Cli, SummaryTimesTheIntegrationAndTheSetupApart) {
  const std::string a = fresh_dir("summary_times");
  ASSERT_EQ(run_cli("run cases/psse/kundur_fault.yaml --quiet --out " + a).code, 0);
  const std::string s = slurp(a + "/summary.json");
  auto number = [&](const std::string& key) {
    const auto at = s.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key << "\n" << s;
    return at == std::string::npos ? -1.0 : std::stod(s.substr(at + key.size() + 4));
  };
  const double wall = number("wall_s"), setup = number("setup_wall_s");
  EXPECT_GT(wall, 0);
  EXPECT_GT(setup, 0);
  // wall_s is printed to 1e-6 s, the factor to 6 digits.
  const double factor = number("real_time_factor");
  EXPECT_NEAR(factor, number("t_reached") / wall, factor * (0.5e-6 / wall + 1e-5));
}

TEST(Cli, EmtRefusesWhatItDoesNotHaveClearly) {
  // Fault reactance has no EMT counterpart (resistive faults only): one line naming the field.
  auto r = run_cli("run cases/kundur_two_area/fault.yaml --set simulation.formulation=emt "
                   "--set disturbances.F8.x_pu=0.01 --out " +
                   fresh_dir("emt"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("disturbances[F8].x_pu: fault reactance is not available in EMT"), std::string::npos)
      << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}

TEST(Cli, EmtRefusesAPhasorOnlyModelNamingItsBlock) {
  // The PSS/E machines (RMS models by definition) have no EMT implementation: the message names
  // the generator's block and says which field asked for EMT, before the network is looked at.
  auto r = run_cli("run cases/psse/kundur_fault.yaml -q --set simulation.formulation=emt --out " +
                   fresh_dir("emt_genrou"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(".machine_genrou: this model has no EMT implementation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulation.formulation is 'emt'"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}
