#include "app/run_case.hpp"

#include <fmt/format.h>
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/model_builder.hpp"
#include "analysis/modal.hpp"
#include "analysis/prony.hpp"
#include "app/recorder.hpp"
#include "control/third_order_plant.hpp"
#include "engine/simulator.hpp"
#include "grid/power_flow.hpp"
#include "io/case_loader.hpp"
#include "io/timeseries.hpp"

namespace tcsim::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string json_string(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    switch (c) {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\n': r += "\\n"; break;
      case '\t': r += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) r += fmt::format("\\u{:04x}", static_cast<int>(c));
        else r += c;
    }
  }
  return r + "\"";
}

std::string default_out_dir(const io::CaseSpec& spec, const std::string& case_path) {
  const std::string stem = spec.name.empty() ? fs::path(case_path).stem().string() : spec.name;
  return (fs::path("out") / stem).string();
}

void print_errors(const std::vector<std::string>& lines) {
  for (const auto& l : lines) fmt::print(stderr, "error: {}\n", l);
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
std::optional<io::CaseSpec> load(const JobOptions& o) {
  try {
    return io::load_case(o.case_path, o.overrides);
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
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double f = std::clamp((t - t0_) / (t1_ - t0_), 0.0, 1.0);
    const int n = static_cast<int>(f * 30);
    fmt::print(stderr, "\r[{}{}] {:3.0f}%  t = {:.3f} s", std::string(n, '#'), std::string(30 - n, ' '),
               100 * f, t);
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

std::string summary_json(const io::CaseSpec& spec, const engine::RunResult& r, double wall_s,
                         size_t n_signals, size_t n_rows) {
  const auto& s = r.stats;
  const double simulated = r.t_reached;
  return fmt::format(
      "{{\n"
      "  \"status\": \"{}\",\n"
      "  \"case\": {},\n"
      "  \"formulation\": \"{}\",\n"
      "  \"t_end\": {},\n"
      "  \"t_reached\": {:.9g},\n"
      "  \"wall_s\": {:.6f},\n"
      "  \"real_time_factor\": {:.6g},\n"
      "  \"steps\": {},\n"
      "  \"residual_evals\": {},\n"
      "  \"jacobian_evals\": {},\n"
      "  \"nonlinear_iters\": {},\n"
      "  \"error_test_fails\": {},\n"
      "  \"nonlinear_conv_fails\": {},\n"
      "  \"events\": {{\"timed\": {}, \"root\": {}, \"reinits\": {}}},\n"
      "  \"signals\": {},\n"
      "  \"rows\": {},\n"
      "  \"message\": {}\n"
      "}}\n",
      r.ok ? "ok" : "failed", json_string(spec.name), spec.simulation.formulation, spec.simulation.t_end,
      simulated, wall_s, wall_s > 0 ? simulated / wall_s : 0.0, s.steps, s.residual_evals, s.jacobian_evals,
      s.nonlinear_iters, s.error_test_fails, s.nonlinear_conv_fails, s.time_events, s.root_events, s.reinits,
      n_signals, n_rows, json_string(r.message));
}

// Residuals above this after the models' own initialisation mean a model's back-solve is wrong:
// refuse to run rather than let IDACalcIC silently move the operating point.
constexpr double kInitTolerance = 1e-8;

}  // namespace

static int build(const JobOptions& o, const io::CaseSpec& spec, Model& model);

// The plant bench of paper II-C: its one controller must be a pole-shift on plant.y -> plant.u.
// Returns the bench, or prints why not.
static std::optional<control::ThirdOrderPlantCase> plant_case(const io::CaseSpec& spec) {
  auto fail = [&](const io::SourceLoc& at, const std::string& field, const std::string& what) {
    io::SourceLoc w = at;
    if (!field.empty()) w.path += "." + field;
    print_errors({w.str() + ": " + what});
    return std::nullopt;
  };
  const io::SourceLoc top{spec.source_file, 0, 0, "controllers"};
  if (!spec.buses.empty() || !spec.generators.empty())
    return fail({spec.source_file, 0, 0, "plant"}, "", "a case has either a plant or a network, not both");
  if (spec.controllers.size() != 1) return fail(top, "", "the plant case takes exactly one controller");
  const auto& c = spec.controllers[0];
  if (c.type != "pole_shift") return fail(c.where, "type", "the plant case is a bench for the pole_shift controller");
  if (c.input != "plant.y") return fail(c.where, "input", "must be plant.y in the plant case");
  if (c.actuator != "plant.u") return fail(c.where, "actuator", "must be plant.u in the plant case");
  if (!c.pole_shift) return fail(c.where, "pole_shift", "the pole_shift parameter block is required");
  control::ThirdOrderPlantCase pc;
  pc.simulation = spec.simulation;
  pc.plant = *spec.plant;
  pc.controllers.push_back({c.id, *c.pole_shift});
  return pc;
}

static int run_plant(const JobOptions& o, const io::CaseSpec& spec) {
  auto pc = plant_case(spec);
  if (!pc) return kBadInput;
  io::TimeSeries full;
  const auto start = Clock::now();
  try {
    full = control::run_third_order_plant(*pc);
  } catch (const std::invalid_argument& e) {
    print_errors({fmt::format("{}: {}", o.case_path, e.what())});
    return kBadInput;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  // The record list selects columns as it does for a network case.
  io::TimeSeries ts;
  std::vector<int> pick;
  for (size_t j = 0; j < full.names.size(); ++j) {
    bool keep = spec.record.signals.empty();
    for (const auto& p : spec.record.signals) keep = keep || fnmatch(p.c_str(), full.names[j].c_str(), 0) == 0;
    if (keep) {
      pick.push_back(static_cast<int>(j));
      ts.names.push_back(full.names[j]);
    }
  }
  for (size_t k = 0; k < full.t.size(); ++k) {
    std::vector<double> row;
    for (int j : pick) row.push_back(full.rows[k][j]);
    ts.add_row(full.t[k], std::move(row));
  }
  engine::RunResult res;
  res.t_reached = full.t.empty() ? 0.0 : full.t.back();
  res.stats.steps = static_cast<long>(full.t.size());
  res.stats.time_events = static_cast<long>(full.t.size());
  const std::string out = o.out_dir.empty() ? default_out_dir(spec, o.case_path) : o.out_dir;
  fs::create_directories(out);
  io::write_csv(ts, out + "/timeseries.csv");
  io::write_file_atomic(out + "/case.resolved.yaml", spec.resolved_yaml);
  io::write_file_atomic(out + "/summary.json", summary_json(spec, res, wall, ts.names.size(), ts.t.size()));
  if (!o.quiet)
    fmt::print("{}: discrete plant, {} samples, wall {:.3f} s -> {}\n", spec.name, full.t.size(), wall, out);
  return kOk;
}

int validate_job(const JobOptions& o) {
  auto spec = load(o);
  if (!spec) return kBadInput;
  if (spec->plant) {
    if (!plant_case(*spec)) return kBadInput;
    fmt::print("{}: ok (plant case, 1 controller)\n", o.case_path);
    return kOk;
  }
  // A network without machine models is a power-flow case: check what `powerflow` needs.
  const bool dynamic = std::all_of(spec->generators.begin(), spec->generators.end(),
                                   [](const io::GeneratorSpec& g) { return g.machine || g.machine_classical; });
  if (!dynamic) {
    return case_errors(o.case_path, [&] {
      const auto net = grid::build_network(*spec);
      grid::solve_power_flow(net);
      fmt::print("{}: ok (power-flow case: {} buses, {} branches, {} generators without machine models)\n",
                 o.case_path, net.buses.size(), net.branches.size(), net.generators.size());
      return kOk;
    });
  }
  // Everything `run` checks before it integrates: network, power flow, every model's data,
  // disturbances, controllers and the consistency of the initial point.
  Model model;
  if (const int code = build(o, *spec, model); code != kOk) return code;
  fmt::print("{}: ok ({} buses, {} branches, {} generators, {} loads, {} disturbances, {} controllers; {} variables)\n",
             o.case_path, model.net.buses.size(), model.net.branches.size(), model.net.generators.size(),
             model.net.loads.size(), spec->disturbances.size(), spec->controllers.size(), model.system->size());
  return kOk;
}

int powerflow_job(const JobOptions& o) {
  auto spec = load(o);
  if (!spec) return kBadInput;
  grid::PowerFlowResult pf;
  if (const int code = case_errors(o.case_path, [&] {
        pf = grid::solve_power_flow(grid::build_network(*spec));
        return kOk;
      });
      code != kOk)
    return code;
  const std::string out = o.out_dir.empty() ? default_out_dir(*spec, o.case_path) : o.out_dir;
  fs::create_directories(out);
  grid::write_power_flow_csv(pf, out);
  if (!o.quiet) {
    fmt::print("{}", grid::format_power_flow(pf));
    fmt::print("wrote {}/buses.csv and {}/branches.csv\n", out, out);
  }
  return kOk;
}

// Builds and initialises the model; on failure prints why and returns the exit code.
static int build(const JobOptions& o, const io::CaseSpec& spec, Model& model) {
  if (const int code = case_errors(o.case_path, [&] {
        model = build_model(spec);
        return kOk;
      });
      code != kOk)
    return code;
  const auto init = model.system->residual_report(0.0, model.y0.data(), model.yp0.data(), 5);
  if (init.max_abs > kInitTolerance) {
    fmt::print(stderr, "error: {}: initialisation is not consistent (max |F| = {:.3e}); worst equations:\n{}\n",
               o.case_path, init.max_abs, init.str(5));
    return kSimulationFailed;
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
    fmt::print("{} states, linearised and solved in {:.3f} s -> {}/modes.csv, {}/states.csv\n", modes.states.size(),
               wall, out, out);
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
  std::string table = fmt::format("{} [{:.3f}, {:.3f}] s: {} exponentials, SNR {:.1f} dB\n", j.signal, j.t0, t1,
                                  fit.order, fit.snr_db);
  table += "   freq Hz   damp %    real 1/s   amplitude\n";
  for (const auto& m : fit.modes) {
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", m.freq_hz, m.damping_pct, m.real,
                       m.imag, m.amplitude, m.phase, m.energy);
    table += fmt::format("  {:8.4f} {:8.2f} {:11.4f} {:11.4g}\n", m.freq_hz, m.damping_pct, m.real, m.amplitude);
  }
  const std::string out = j.out.empty() ? (fs::path(j.csv).parent_path() / "prony.csv").string() : j.out;
  io::write_file_atomic(out, csv);
  fmt::print("{}-> {}\n", table, out);
  return kOk;
}

int run_job(const JobOptions& o) {
  auto spec = load(o);
  if (!spec) return kBadInput;
  if (spec->plant) return run_plant(o, *spec);
  Model model;
  if (const int code = build(o, *spec, model); code != kOk) return code;
  engine::System& sys = *model.system;

  std::unique_ptr<Recorder> rec;
  try {
    rec = std::make_unique<Recorder>(sys, spec->record.signals);
  } catch (const std::invalid_argument& e) {
    print_errors({fmt::format("{}: {}", o.case_path, e.what())});
    return kBadInput;
  }

  const auto& sim_spec = spec->simulation;
  engine::SolverOptions opt;
  opt.rtol = sim_spec.rtol;
  opt.atol = sim_spec.atol;
  opt.max_step = sim_spec.max_step;
  opt.max_num_steps = sim_spec.max_num_steps;
  opt.record_dt = spec->record.dt;
  engine::Simulator sim(sys, opt);
  engine::Observer obs = rec->observer();
  Progress progress(0.0, sim_spec.t_end, !o.quiet);
  obs.progress = [&](double t) { progress.update(t); };

  const auto start = Clock::now();
  engine::RunResult res = sim.run(0.0, sim_spec.t_end, model.y0, model.yp0, obs);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  const std::string out = o.out_dir.empty() ? default_out_dir(*spec, o.case_path) : o.out_dir;
  try {
    fs::create_directories(out);
    io::write_csv(rec->series(), out + "/timeseries.csv");
    io::write_file_atomic(out + "/case.resolved.yaml", spec->resolved_yaml);
    io::write_file_atomic(out + "/summary.json",
                          summary_json(*spec, res, wall, rec->series().names.size(), rec->series().t.size()));
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: writing results to {}: {}\n", out, e.what());
    return kInternalError;
  }
  if (!res.ok) {
    fmt::print(stderr, "error: {}: simulation failed: {}\nresults up to t = {:.6f} s are in {}\n", o.case_path,
               res.message, res.t_reached, out);
    return kSimulationFailed;
  }
  if (!o.quiet)
    fmt::print("{}: {} formulation, t_end = {} s, {} steps, wall {:.3f} s, {:.1f}x real time -> {}\n",
               spec->name.empty() ? o.case_path : spec->name, sim_spec.formulation, sim_spec.t_end,
               res.stats.steps, wall, wall > 0 ? res.t_reached / wall : 0.0, out);
  return kOk;
}

}  // namespace tcsim::app
