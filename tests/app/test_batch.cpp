// tcsim batch: the spec is read strictly, every run of the matrix is a row (failures included),
// the table and every run's files do not depend on the number of threads or MPI ranks, the
// metrics are those of the recorded signal, and unchanged runs are reused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/response_metrics.hpp"
#include "app/batch.hpp"
#include "app/run_case.hpp"
#include "cli_helpers.hpp"
#include "io/input_error.hpp"

using namespace tcsim;
using tcsim::test::fresh_dir;
using tcsim::test::read_csv_cells;
using tcsim::test::slurp;

namespace {

namespace fs = std::filesystem;

const std::string kSmall = std::string(TCSIM_SOURCE_DIR) + "/tests/app/data/batch_small.yaml";


// The table without its wall-time column, which is the one thing allowed to differ.
std::string without_wall_time(const std::string& path) {
  auto rows = read_csv_cells(path);
  std::string out;
  for (auto& r : rows) {
    EXPECT_GE(r.size(), 6u);
    r.erase(r.begin() + 5);
    for (const auto& c : r) out += c + ",";
    out += "\n";
  }
  return out;
}

std::map<std::string, std::string> row_of(const std::vector<std::vector<std::string>>& t,
                                          const std::string& c, const std::string& v,
                                          const std::string& f = "phasor") {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i][0] == c && t[i][1] == v && t[i][2] == f) {
      std::map<std::string, std::string> m;
      for (std::size_t j = 0; j < t[0].size() && j < t[i].size(); ++j) m[t[0][j]] = t[i][j];
      return m;
    }
  ADD_FAILURE() << "no row " << c << "/" << v << "/" << f;
  return {};
}

int batch(const std::string& spec, const std::string& out, int jobs, bool force = false) {
  app::BatchOptions o;
  o.spec_path = spec;
  o.out_dir = out;
  o.jobs = jobs;
  o.force = force;
  o.quiet = true;
  return app::batch_job(o);
}

std::string write_spec(const std::string& dir, const std::string& text) {
  fs::create_directories(dir);
  const std::string p = dir + "/spec.yaml";
  std::ofstream(p) << text;
  return p;
}

std::vector<std::string> load_errors(const std::string& path) {
  try {
    app::load_batch(path);
  } catch (const io::InputError& e) {
    return e.messages();
  }
  return {};
}

const std::vector<std::string> kRunDirs = {"A/none", "A/pole_shift", "E/none", "E/pole_shift"};

}  // namespace

TEST(BatchSpec, StrictWithFileLineField) {
  const std::string d = fresh_dir("batch_spec_errors");
  const std::string cases = std::string(TCSIM_SOURCE_DIR) + "/cases/three_area";
  auto errs = load_errors(write_spec(d, "cases: [" + cases +
                                            "/A.yaml]\n"
                                            "judge: {signals: [x], t0_s: 1, windw: 3}\n"));
  ASSERT_EQ(errs.size(), 1u);
  EXPECT_EQ(errs[0], d + "/spec.yaml:2:32: judge.windw: unknown key 'windw'; expected one of: "
                         "signals, t0_s, t1_s, control_effort");
  errs = load_errors(write_spec(d, "cases: [" + cases +
                                       "/A.yaml, nothere.yaml]\n"
                                       "variants:\n"
                                       "  - {name: a}\n"
                                       "  - {name: a, set: [controllers.pod.type]}\n"
                                       "formulations: [phasor, dq0]\n"
                                       "judge: {signals: [x]}\n"));
  ASSERT_EQ(errs.size(), 4u);
  EXPECT_EQ(errs[0], d + "/spec.yaml:1:" + std::to_string(cases.size() + 18) +
                         ": cases[1]: no case file '" + d + "/nothere.yaml'");
  EXPECT_EQ(errs[1], d + "/spec.yaml:4:5: variants[#1].name: two variants named 'a'");
  EXPECT_EQ(errs[2], d + "/spec.yaml:4:21: variants[#1].set[0]: expected path.to.key=value, got "
                         "'controllers.pod.type'");
  EXPECT_EQ(errs[3], d + "/spec.yaml:5:24: formulations[1]: must be one of phasor, emt, got 'dq0'");
  // No output is written for a bad spec.
  const std::string out = d + "/out";
  EXPECT_EQ(batch(d + "/spec.yaml", out, 1), app::kBadInput);
  EXPECT_FALSE(fs::exists(out));
}

// Bad overrides and what a formulation does not have (EMT: fault reactance) are rows of their
// own; the other runs go on.
TEST(Batch, FailedRunsAreRowsAndNeverStopTheOthers) {
  const std::string d = fresh_dir("batch_failures");
  const std::string spec =
      write_spec(d, "cases: [" + std::string(TCSIM_SOURCE_DIR) +
                        "/cases/three_area/A.yaml]\n"
                        "set: [simulation.t_end=1.5, disturbances.F7.x_pu=0.001]\n"
                        "variants:\n"
                        "  - {name: typo, set: [controllers.pod.type=lead_lagg]}\n"
                        "  - {name: none}\n"
                        "  - {name: stuck, set: [simulation.max_num_steps=3]}\n"
                        "formulations: [phasor, emt]\n"
                        "judge: {signals: [line.L7_9a.p_mw, line.nothere.*], t0_s: 1.0}\n");
  EXPECT_EQ(batch(spec, d + "/out", 2), app::kSimulationFailed);
  const auto t = read_csv_cells(d + "/out/comparison.csv");
  ASSERT_EQ(t.size(), 7u);  // header + 3 variants x 2 formulations, in spec order
  std::string order;
  for (std::size_t i = 1; i < t.size(); ++i) order += t[i][1] + "/" + t[i][2] + " ";
  EXPECT_EQ(order, "typo/phasor typo/emt none/phasor none/emt stuck/phasor stuck/emt ");
  for (const char* f : {"phasor", "emt"}) {
    auto typo = row_of(t, "A", "typo", f);
    EXPECT_EQ(typo["status"], "bad_input");
    EXPECT_NE(typo["message"].find("controllers[pod].type: must be one of"), std::string::npos)
        << typo["message"];
  }
  auto emt = row_of(t, "A", "none", "emt");
  EXPECT_EQ(emt["status"], "bad_input");
  // A fault with reactance has no EMT counterpart (resistive faults only): bad input in EMT.
  EXPECT_NE(emt["message"].find("disturbances[F7].x_pu: fault reactance is not available in EMT"), std::string::npos)
      << emt["message"];
  // The phasor run integrated and was judged; a judged pattern that matches nothing is said.
  auto ok = row_of(t, "A", "none", "phasor");
  EXPECT_EQ(ok["status"], "bad_input");
  EXPECT_NE(ok["message"].find("judge.signals: 'line.nothere.*' matches no recorded signal"),
            std::string::npos);
  EXPECT_FALSE(ok["line.L7_9a.p_mw:peak_dev"].empty());
  // A solver failure: its row says so, its results so far are kept, it is not judged.
  auto stuck = row_of(t, "A", "stuck");
  EXPECT_EQ(stuck["status"], "failed");
  EXPECT_NE(stuck["message"].find("simulation failed"), std::string::npos) << stuck["message"];
  EXPECT_EQ(stuck["line.L7_9a.p_mw:peak_dev"], "");
  EXPECT_TRUE(fs::exists(d + "/out/A/stuck/phasor/timeseries.csv"));
  // More than one formulation: one directory level more.
  EXPECT_TRUE(fs::exists(d + "/out/A/none/phasor/timeseries.csv"));
  EXPECT_FALSE(fs::exists(d + "/out/A/none/emt/timeseries.csv"));
}

// The same batch on one and on two threads: the same table (but wall times) and the same bits
// in every run's time series; the metrics are those of the run's recorded flow; a re-run reuses
// every run, --force redoes them, a changed metric spec redoes them.
TEST(Batch, ThreadsDoNotChangeResultsAndRerunsReuse) {
  const std::string d1 = fresh_dir("batch_j1"), d2 = fresh_dir("batch_j2");
  ASSERT_EQ(batch(kSmall, d1, 1), app::kOk) << slurp(d1 + "/comparison.csv");
  ASSERT_EQ(batch(kSmall, d2, 2), app::kOk);
  EXPECT_EQ(without_wall_time(d1 + "/comparison.csv"), without_wall_time(d2 + "/comparison.csv"));
  for (const auto& r : kRunDirs) {
    const std::string a = slurp(d1 + "/" + r + "/timeseries.csv");
    EXPECT_GT(a.size(), 1000u) << r;
    EXPECT_EQ(a, slurp(d2 + "/" + r + "/timeseries.csv")) << r;
  }

  const auto t = read_csv_cells(d1 + "/comparison.csv");
  ASSERT_EQ(t.size(), 5u);
  const std::string p = "line.L7_9a.p_mw";
  for (const auto& r : kRunDirs) {
    const auto slash = r.find('/');
    auto row = row_of(t, r.substr(0, slash), r.substr(slash + 1));
    EXPECT_EQ(row["status"], "ok") << row["message"];
    // The table's numbers are those of the recorded flow (the CSV keeps 10 digits).
    const auto ts = io::read_csv(d1 + "/" + r + "/timeseries.csv");
    std::vector<double> x;
    for (const auto& v : ts.rows) x.push_back(v[ts.column(p)]);
    analysis::ResponseOptions o;
    o.t0 = 1.0;
    o.prony_t0 = 1.2;
    const auto m = analysis::response_metrics(ts.t, x, o);
    EXPECT_NEAR(std::stod(row[p + ":peak_dev"]), m.peak_deviation, 1e-6 * m.peak_deviation) << r;
    EXPECT_NEAR(std::stod(row[p + ":itae"]), m.itae, 1e-6 * m.itae) << r;
    EXPECT_NEAR(std::stod(row[p + ":settling_s"]), m.settling_time_s, 1e-6) << r;
    ASSERT_FALSE(m.modes.empty()) << r;
    EXPECT_NEAR(std::stod(row[p + ":mode1_freq_hz"]), m.modes[0].freq_hz, 1e-3) << r;
    // The dominant mode of the tie flow is an electromechanical one, in the stated band.
    EXPECT_GT(std::stod(row[p + ":mode1_freq_hz"]), 0.1) << r;
    EXPECT_LT(std::stod(row[p + ":mode1_freq_hz"]), 2.0) << r;
    // Control effort: only where the controller exists (and acts); said, not zero, otherwise.
    if (r.find("none") != std::string::npos) {
      EXPECT_EQ(row["ctrl.pod.u:effort_iae"], "") << r;
      EXPECT_NE(row["message"].find("'ctrl.pod.u' not recorded"), std::string::npos) << r;
    } else {
      std::vector<double> u;
      for (const auto& v : ts.rows) u.push_back(v[ts.column("ctrl.pod.u")]);
      const auto e = analysis::control_effort(ts.t, u, 1.0, 0.0);
      EXPECT_GT(e.integral_abs, 0) << r;
      EXPECT_NEAR(std::stod(row["ctrl.pod.u:effort_iae"]), e.integral_abs, 1e-6 * e.integral_abs);
      EXPECT_NEAR(std::stod(row["ctrl.pod.u:effort_peak"]), e.peak, 1e-6 * e.peak);
      // The output is clamped to [u_min, u_max] = [-0.5, 0.5]: no excursion beyond their span.
      EXPECT_LE(e.peak, 1.0) << r;
    }
  }

  // Re-run: nothing is redone (the files keep their times), the table is the same.
  const auto stamp = [&](const std::string& dir) {
    std::vector<fs::file_time_type> s;
    for (const auto& r : kRunDirs)
      s.push_back(fs::last_write_time(dir + "/" + r + "/timeseries.csv"));
    return s;
  };
  const auto before = stamp(d1);
  const std::string table = slurp(d1 + "/comparison.csv");
  ASSERT_EQ(batch(kSmall, d1, 2), app::kOk);
  EXPECT_EQ(stamp(d1), before);
  EXPECT_EQ(slurp(d1 + "/comparison.csv"), table);  // wall times too: they are the stored ones
  ASSERT_EQ(batch(kSmall, d1, 2, /*force=*/true), app::kOk);
  const auto forced = stamp(d1);
  for (std::size_t i = 0; i < forced.size(); ++i) EXPECT_NE(forced[i], before[i]) << kRunDirs[i];
  EXPECT_EQ(without_wall_time(d1 + "/comparison.csv"), without_wall_time(d2 + "/comparison.csv"));
  // A changed metric spec changes every run's hash. (The spec extends the small one from
  // elsewhere: its cases stay relative to the file that names them.)
  const std::string moved = write_spec(fresh_dir("batch_t13"),
                                       "extends: " + kSmall + "\nmetrics: {prony: {t0_s: 1.3}}\n");
  ASSERT_EQ(batch(moved, d1, 2), app::kOk);
  const auto redone = stamp(d1);
  for (std::size_t i = 0; i < redone.size(); ++i) EXPECT_NE(redone[i], forced[i]) << kRunDirs[i];
}

// mpirun -n 2: the runs are spread over two ranks, rank 0 writes the one table, which is the
// threaded one.
TEST(Batch, MpiRanksGiveTheThreadedTable) {
#ifndef TCSIM_MPIEXEC
  GTEST_SKIP() << "built without MPI (TCSIM_WITH_MPI=OFF)";
#else
  const std::string dt = fresh_dir("batch_mpi_threads"), dm = fresh_dir("batch_mpi_ranks");
  ASSERT_EQ(batch(kSmall, dt, 2), app::kOk);
  // As root OpenMPI refuses to start without these; --oversubscribe: 2 ranks on few cores.
  const std::string cmd =
      std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + TCSIM_MPIEXEC +
      " -n 2 --oversubscribe " + TCSIM_BIN + " batch " + kSmall + " -j 1 --out " + dm + " >" + dm +
      ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dm + ".log");
  EXPECT_NE(slurp(dm + ".log").find("4 runs (4 ok, 0 not ok, 0 reused) on 2 rank(s) x 1 thread(s)"),
            std::string::npos)
      << slurp(dm + ".log");
  EXPECT_EQ(without_wall_time(dm + "/comparison.csv"), without_wall_time(dt + "/comparison.csv"));
  for (const auto& run : kRunDirs)
    EXPECT_EQ(slurp(dm + "/" + run + "/timeseries.csv"), slurp(dt + "/" + run + "/timeseries.csv"))
        << run;
#endif
}

// Open MPI is loaded only by `tcsim batch` under mpirun, from the module beside tcsim: the
// executable links no MPI library (its start does not pay for one), the module does.
TEST(Batch, OnlyTheMpiModuleLinksMpi) {
#ifndef TCSIM_MPIEXEC
  GTEST_SKIP() << "built without MPI (TCSIM_WITH_MPI=OFF)";
#else
  const std::string d = fresh_dir("batch_mpi_libs");
  fs::create_directories(d);
  const std::string module = fs::path(TCSIM_BIN).parent_path() / "tcsim_mpi.so";
  ASSERT_TRUE(fs::exists(module)) << module;
  // What the dynamic loader maps at start (ldd's own mechanism), for each.
  ASSERT_EQ(std::system(("LD_TRACE_LOADED_OBJECTS=1 " + std::string(TCSIM_BIN) + " >" + d + "/exe.txt").c_str()), 0);
  ASSERT_EQ(std::system(("ldd " + module + " >" + d + "/module.txt").c_str()), 0);
  EXPECT_EQ(slurp(d + "/exe.txt").find("libmpi"), std::string::npos) << slurp(d + "/exe.txt");
  EXPECT_NE(slurp(d + "/module.txt").find("libmpi"), std::string::npos) << slurp(d + "/module.txt");
#endif
}

// Started by an MPI launcher but without the module: a clear error naming it, no runs.
TEST(Batch, UnderMpirunWithoutItsModuleIsAClearError) {
#ifndef TCSIM_MPIEXEC
  GTEST_SKIP() << "built without MPI (TCSIM_WITH_MPI=OFF)";
#else
  const std::string d = fresh_dir("batch_mpi_no_module");
  fs::create_directories(d);
  const std::string cmd = "OMPI_COMM_WORLD_SIZE=1 TCSIM_MPI_MODULE=" + d + "/missing/tcsim_mpi.so " +
                          TCSIM_BIN + " batch " + kSmall + " --out " + d + "/out >" + d + "/log 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), app::kInternalError);
  const std::string log = slurp(d + "/log");
  EXPECT_NE(log.find("error: batch: running over MPI (started by mpirun) needs the MPI module " + d +
                     "/missing/tcsim_mpi.so: "),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(d + "/out/comparison.csv"));
#endif
}

// A row survives its text form (run dirs, MPI messages) exactly, and the table quotes per
// RFC 4180 and aligns metric columns across rows that have different ones.
TEST(Batch, RowsRoundTripAndTableColumnsAlign) {
  app::RunRow r;
  r.status = "failed";
  r.message = "a.yaml:3:4: x: \"bad\", very";
  r.wall_s = 0.12345678901234567;
  r.reused = true;
  r.cells = {{"s:peak_dev", "1.5"}, {"s:mode1_freq_hz", ""}};
  const auto p = app::parse_row(app::serialize_row(r));
  EXPECT_EQ(p.status, r.status);
  EXPECT_EQ(p.message, r.message);
  EXPECT_EQ(p.wall_s, r.wall_s);
  EXPECT_TRUE(p.reused);
  EXPECT_EQ(p.cells, r.cells);

  app::LoadedBatch b;
  b.runs = {{"A", "a.yaml", "v1", "phasor", {}, "A/v1"}, {"B", "b.yaml", "v,2", "emt", {}, "B/v2"}};
  app::RunRow q;
  q.cells = {{"u:effort_iae", "2"}, {"s:peak_dev", "3"}};
  EXPECT_EQ(
      app::comparison_csv(b, {r, q}),
      "case,variant,formulation,status,message,wall_s,s:peak_dev,s:mode1_freq_hz,u:effort_iae\n"
      "A,v1,phasor,failed,\"a.yaml:3:4: x: \"\"bad\"\", very\",0.123,1.5,,\n"
      "B,\"v,2\",emt,ok,,0.000,3,,2\n");
}
