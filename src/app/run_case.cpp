#include "app/run_case.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analysis/modal.hpp"
#include "analysis/prony.hpp"
#include "app/case_run.hpp"
#include "app/model_builder.hpp"
#include "engine/simulator.hpp"
#include "grid/power_flow.hpp"
#include "io/case_loader.hpp"
#include "io/timeseries.hpp"

namespace tcsim::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void print_errors(const std::vector<std::string>& lines) {
  for (const auto& l : lines) fmt::print(stderr, "error: {}\n", l);
}

// Builds the model; on failure prints why and returns the exit code.
int build(const JobOptions& o, const io::CaseSpec& spec, Model& model) {
  std::vector<std::string> errors;
  const int code = build_checked_model(spec, o.case_path, model, errors);
  print_errors(errors);
  return code;
}

// Runs f() and maps the errors a case can raise while its network, power flow and models are
// built to one printed report and the documented exit code: bad data is the user's (1), a power
// flow that cannot be solved is a failed computation (2).
template <class F>
int case_errors(const std::string& case_path, F&& f) {
  try {
    return f();
  } catch (const io::InputError& e) {
    print_errors(e.messages());
    return kBadInput;
  } catch (const grid::NetworkError& e) {
    print_errors({e.what()});
    return kBadInput;
  } catch (const grid::PowerFlowError& e) {
    fmt::print(stderr, "error: {}: power flow: {}\n", case_path, e.what());
    return kSimulationFailed;
  }
}

// Loads and validates; on bad input prints one line per problem and returns nullopt.
// A .raw case (with or without --dyr) is the in-memory case `extends: [FILE.raw, FILE.dyr]`, so
// --set overrides and everything after the load are those of any case. Import warnings are
// printed unless --quiet.
std::optional<io::CaseSpec> load(const JobOptions& o) {
  try {
    const std::string ext = fs::path(o.case_path).extension().string();
    const bool raw = ext == ".raw" || ext == ".RAW";
    if (!o.dyr_path.empty() && !raw) {
      print_errors({fmt::format("{}: --dyr goes with a PSS/E RAW file (.raw) as the case", o.case_path)});
      return std::nullopt;
    }
    io::CaseSpec spec;
    if (raw) {
      auto quoted = [](const std::string& p) {
        std::string q = "\"";
        for (char c : fs::absolute(p).lexically_normal().string()) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
        return q + "\"";
      };
      std::string text = "extends: [" + quoted(o.case_path);
      if (!o.dyr_path.empty()) text += ", " + quoted(o.dyr_path);
      spec = io::load_case_text(text + "]\n", o.case_path, o.overrides);
    } else {
      spec = io::load_case(o.case_path, o.overrides);
    }
    if (!o.quiet)
      for (const auto& w : spec.import_warnings) fmt::print(stderr, "warning: {}\n", w);
    return spec;
  } catch (const io::InputError& e) {
    print_errors(e.messages());
  }
  return std::nullopt;
}

// A progress bar on stderr, only for a terminal and only once a run has taken a second.
class Progress {
 public:
  Progress(double t0, double t1, bool enabled) : t0_(t0), t1_(t1), on_(enabled && isatty(2)) {}
  void update(double t) {
    if (!on_) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
      return;
    last_ = now;
    const double f = std::clamp((t - t0_) / (t1_ - t0_), 0.0, 1.0);
    const int n = static_cast<int>(f * 30);
    fmt::print(stderr, "\r[{}{}] {:3.0f}%  t = {:.3f} s", std::string(n, '#'),
               std::string(30 - n, ' '), 100 * f, t);
    shown_ = true;
  }
  ~Progress() {
    if (shown_) fmt::print(stderr, "\r{}\r", std::string(60, ' '));
  }

 private:
  double t0_, t1_;
  bool on_, shown_ = false;
  Clock::time_point start_ = Clock::now(), last_ = start_;
};

}  // namespace

int validate_job(const JobOptions& o) {
  auto spec = load(o);
  if (!spec) return kBadInput;
  if (spec->plant) {
    std::vector<std::string> errors;
    const bool ok = is_plant_case(*spec, errors);
    print_errors(errors);
    if (!ok) return kBadInput;
    fmt::print("{}: ok (plant case, 1 controller)\n", o.case_path);
    return kOk;
  }
  // A network without machine models is a power-flow case: check what `powerflow` needs.
  const bool dynamic =
      std::all_of(spec->generators.begin(), spec->generators.end(),
                  [](const io::GeneratorSpec& g) {
                    return g.machine || g.machine_classical || g.machine_genrou || g.machine_gensal || g.machine_gencls;
                  });
  if (!dynamic) {
    return case_errors(o.case_path, [&] {
      const auto net = grid::build_network(*spec);
      grid::solve_power_flow(net);
      fmt::print(
          "{}: ok (power-flow case: {} buses, {} branches, {} generators without machine models)\n",
          o.case_path, net.buses.size(), net.branches.size(), net.generators.size());
      return kOk;
    });
  }
  // Everything `run` checks before it integrates: network, power flow, every model's data,
  // disturbances, controllers and the consistency of the initial point.
  Model model;
  if (const int code = build(o, *spec, model); code != kOk) return code;
  fmt::print(
      "{}: ok ({} buses, {} branches, {} generators, {} loads, {} disturbances, {} controllers; {} "
      "variables)\n",
      o.case_path, model.net.buses.size(), model.net.branches.size(), model.net.generators.size(),
      model.net.loads.size(), spec->disturbances.size(), spec->controllers.size(),
      model.system->size());
  return kOk;
}

int powerflow_job(const JobOptions& o) {
  auto spec = load(o);
  if (!spec) return kBadInput;
  grid::PowerFlowResult pf;
  if (const int code = case_errors(o.case_path,
                                   [&] {
                                     pf = grid::solve_power_flow(grid::build_network(*spec));
                                     return kOk;
                                   });
      code != kOk)
    return code;
  const std::string out = o.out_dir.empty() ? default_out_dir(*spec, o.case_path) : o.out_dir;
  fs::create_directories(out);
  io::write_file_atomic((fs::path(out) / "buses.csv").string(), grid::buses_csv(pf));
  io::write_file_atomic((fs::path(out) / "branches.csv").string(), grid::branches_csv(pf));
  if (!o.quiet) {
    fmt::print("{}", grid::format_power_flow(pf));
    fmt::print("wrote {}/buses.csv and {}/branches.csv\n", out, out);
  }
  return kOk;
}

int eig_job(const JobOptions& o) {
  auto spec = load(o);
  if (!spec) return kBadInput;
  Model model;
  if (const int code = build(o, *spec, model); code != kOk) return code;
  const auto start = Clock::now();
  analysis::ModalResult modes;
  try {
    const auto lin = analysis::linearise(*model.system, 0.0, model.y0);
    modes = analysis::modal_analysis(lin);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}: linearisation failed: {}\n", o.case_path, e.what());
    return kSimulationFailed;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const std::string out = o.out_dir.empty() ? default_out_dir(*spec, o.case_path) : o.out_dir;
  fs::create_directories(out);
  analysis::write_modal_results(modes, out);
  if (!o.quiet) {
    fmt::print("{}", analysis::mode_summary(modes, {.max_freq_hz = 5.0}));
    fmt::print("{} states, linearised and solved in {:.3f} s -> {}/modes.csv, {}/states.csv\n",
               modes.states.size(), wall, out, out);
  }
  return kOk;
}

int prony_job(const PronyJob& j) {
  io::TimeSeries ts;
  try {
    ts = io::read_csv(j.csv);
  } catch (const std::exception& e) {
    print_errors({e.what()});
    return kBadInput;
  }
  if (ts.column(j.signal) < 0) {
    print_errors({fmt::format("{}: no column '{}'", j.csv, j.signal)});
    return kBadInput;
  }
  if (ts.t.size() < 8) {
    print_errors({fmt::format("{}: too few rows for a Prony fit", j.csv)});
    return kBadInput;
  }
  const double t1 = j.t1 > j.t0 ? j.t1 : ts.t.back();
  analysis::PronyResult fit;
  try {
    const auto sig = analysis::resample_uniform(ts, j.signal, j.t0, t1, j.dt);
    fit = analysis::prony(sig, {.order = j.order});
  } catch (const std::exception& e) {
    print_errors({fmt::format("{}: {}: {}", j.csv, j.signal, e.what())});
    return kBadInput;
  }
  std::string csv = "freq_hz,damping_pct,real,imag,amplitude,phase_rad,energy\n";
  std::string table = fmt::format("{} [{:.3f}, {:.3f}] s: {} exponentials, SNR {:.1f} dB\n",
                                  j.signal, j.t0, t1, fit.order, fit.snr_db);
  table += "   freq Hz   damp %    real 1/s   amplitude\n";
  for (const auto& m : fit.modes) {
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", m.freq_hz,
                       m.damping_pct, m.real, m.imag, m.amplitude, m.phase, m.energy);
    table += fmt::format("  {:8.4f} {:8.2f} {:11.4f} {:11.4g}\n", m.freq_hz, m.damping_pct, m.real,
                         m.amplitude);
  }
  const std::string out =
      j.out.empty() ? (fs::path(j.csv).parent_path() / "prony.csv").string() : j.out;
  io::write_file_atomic(out, csv);
  fmt::print("{}-> {}\n", table, out);
  return kOk;
}

int run_job(const JobOptions& o) {
  const auto load_start = Clock::now();
  auto spec = load(o);
  if (!spec) return kBadInput;
  const double load_s = std::chrono::duration<double>(Clock::now() - load_start).count();
  CaseRun run;
  const std::string out = o.out_dir.empty() ? default_out_dir(*spec, o.case_path) : o.out_dir;
  {
    // The rows stream to disk as they are computed (an EMT run records every 1e-4 s).
    Progress progress(0.0, spec->simulation.t_end, !o.quiet);
    run = simulate_case(*spec, o.case_path, [&](double t) { progress.update(t); },
                        (fs::path(out) / "timeseries.csv").string());
  }
  run.setup_wall_s += load_s;
  // Nothing to write when the case could not be built; a failed integration keeps its results.
  if (!run.integrated) {
    print_errors(run.errors);
    return run.code;
  }
  try {
    write_case_run(*spec, run, out);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: writing results to {}: {}\n", out, e.what());
    return kInternalError;
  }
  if (run.code != kOk) {
    print_errors(run.errors);
    fmt::print(stderr, "results up to t = {:.6f} s are in {}\n", run.result.t_reached, out);
    return run.code;
  }
  if (!o.quiet) {
    if (run.plant)
      fmt::print("{}: discrete plant, {} samples, wall {:.3f} s -> {}\n", spec->name,
                 run.rows, run.wall_s, out);
    else
      fmt::print(
          "{}: {} formulation, t_end = {} s, {} steps, wall {:.3f} s, {:.1f}x real time "
          "(before it: {:.3f} s loading and setup) -> {}\n",
          spec->name.empty() ? o.case_path : spec->name, spec->simulation.formulation,
          spec->simulation.t_end, run.result.stats.steps, run.wall_s,
          run.wall_s > 0 ? run.result.t_reached / run.wall_s : 0.0, run.setup_wall_s, out);
  }
  return kOk;
}

}  // namespace tcsim::app
