#include "app/case_run.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "app/run_case.hpp"
#include "control/third_order_plant.hpp"
#include "grid/power_flow.hpp"
#include "io/case_loader.hpp"

namespace tcsim::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string json_string(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\t':
        r += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          r += fmt::format("\\u{:04x}", static_cast<int>(c));
        else
          r += c;
    }
  }
  return r + "\"";
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The plant bench of paper II-C: its one controller must be a pole-shift on plant.y -> plant.u.
// Returns the bench, or adds why not to `errors`.
std::optional<control::ThirdOrderPlantCase> plant_bench(const io::CaseSpec& spec,
                                                        std::vector<std::string>& errors) {
  auto fail = [&](const io::SourceLoc& at, const std::string& field, const std::string& what) {
    io::SourceLoc w = at;
    if (!field.empty()) w.path += "." + field;
    errors.push_back(w.str() + ": " + what);
    return std::nullopt;
  };
  const io::SourceLoc top{spec.source_file, 0, 0, "controllers"};
  if (!spec.buses.empty() || !spec.generators.empty())
    return fail({spec.source_file, 0, 0, "plant"}, "",
                "a case has either a plant or a network, not both");
  if (spec.controllers.size() != 1)
    return fail(top, "", "the plant case takes exactly one controller");
  const auto& c = spec.controllers[0];
  if (c.type != "pole_shift")
    return fail(c.where, "type", "the plant case is a bench for the pole_shift controller");
  if (c.input != "plant.y") return fail(c.where, "input", "must be plant.y in the plant case");
  if (c.transducer.type == "lag")
    return fail(c.where, "transducer.type", "the plant bench reads plant.y directly (no lag)");
  if (c.actuator != "plant.u")
    return fail(c.where, "actuator", "must be plant.u in the plant case");
  if (!c.pole_shift)
    return fail(c.where, "pole_shift", "the pole_shift parameter block is required");
  control::ThirdOrderPlantCase pc;
  pc.simulation = spec.simulation;
  pc.plant = *spec.plant;
  pc.controllers.push_back({c.id, *c.pole_shift});
  return pc;
}

CaseRun simulate_plant(const io::CaseSpec& spec, const std::string& case_path) {
  CaseRun run;
  run.plant = true;
  auto pc = plant_bench(spec, run.errors);
  if (!pc) {
    run.code = kBadInput;
    return run;
  }
  io::TimeSeries full;
  const auto start = Clock::now();
  try {
    full = control::run_third_order_plant(*pc);
  } catch (const std::invalid_argument& e) {
    run.errors.push_back(fmt::format("{}: {}", case_path, e.what()));
    run.code = kBadInput;
    return run;
  }
  run.wall_s = seconds_since(start);
  run.integrated = true;
  // The record list selects columns as it does for a network case.
  std::vector<int> pick;
  for (size_t j = 0; j < full.names.size(); ++j) {
    bool keep = spec.record.signals.empty();
    for (const auto& p : spec.record.signals)
      keep = keep || fnmatch(p.c_str(), full.names[j].c_str(), 0) == 0;
    if (keep) {
      pick.push_back(static_cast<int>(j));
      run.series.names.push_back(full.names[j]);
    }
  }
  for (size_t k = 0; k < full.t.size(); ++k) {
    std::vector<double> row;
    for (int j : pick) row.push_back(full.rows[k][j]);
    run.series.add_row(full.t[k], std::move(row));
  }
  run.rows = static_cast<long>(run.series.t.size());
  run.result.t_reached = full.t.empty() ? 0.0 : full.t.back();
  run.result.stats.steps = static_cast<long>(full.t.size());
  run.result.stats.time_events = static_cast<long>(full.t.size());
  return run;
}

}  // namespace

engine::SolverOptions solver_options(const io::CaseSpec& spec) {
  const auto& sim = spec.simulation;
  engine::SolverOptions opt;
  const bool emt = sim.formulation == "emt";
  opt.rtol = emt && sim.emt.rtol > 0 ? sim.emt.rtol : sim.rtol;
  opt.atol = emt && sim.emt.atol > 0 ? sim.emt.atol : sim.atol;
  opt.max_step = sim.max_step;
  opt.max_num_steps = sim.max_num_steps;
  opt.max_order = static_cast<int>(sim.max_order);
  // IDA's growth limit of 2 where the phasor cases were measured; 10 (CVODE's) in EMT, whose
  // step starts small at 31 valve restarts per cycle: three-area A, 3 s through the fault, 11 %
  // fewer steps, 4.4e-4 deg / 0.032 MW from the rtol 1e-7 run (2.7e-4 deg / 0.018 MW with 2).
  // In phasor it saved 8-10 % of the steps on Kundur and three-area A but doubled their
  // distance from the tight run (three-area A 0.0023 -> 0.0045 deg), so it stays IDA's there.
  opt.max_step_growth = sim.max_step_growth > 0 ? sim.max_step_growth : emt ? 10.0 : 2.0;
  opt.record_dt = spec.record.dt;
  // Warm restarts (simulator.cpp) in both formulations: on three-area A in EMT (2 s through the
  // fault) they take 21 % fewer steps and half the Jacobians of restarts at order 1, and end
  // 2.3e-4 deg from the rtol 1e-7 run against 1.7e-3 deg.
  opt.warm_restarts = true;
  return opt;
}

int build_checked_model(const io::CaseSpec& spec, const std::string& case_path, Model& model,
                        std::vector<std::string>& errors) {
  try {
    model = build_model(spec);
  } catch (const io::InputError& e) {
    errors.insert(errors.end(), e.messages().begin(), e.messages().end());
    return kBadInput;
  } catch (const grid::NetworkError& e) {
    errors.push_back(e.what());
    return kBadInput;
  } catch (const grid::PowerFlowError& e) {
    errors.push_back(fmt::format("{}: power flow: {}", case_path, e.what()));
    return kSimulationFailed;
  } catch (const engine::InitialisationError& e) {
    // The models' data do not admit the power-flow operating point (e.g. an exciter ceiling
    // below the field voltage the point needs): the case must change, so it is bad input.
    errors.push_back(fmt::format("{}: initialisation from the power flow: {}", case_path, e.what()));
    return kBadInput;
  }
  // Residuals above this after the models' own initialisation mean a model's back-solve is
  // wrong: refuse to run rather than let IDACalcIC silently move the operating point.
  constexpr double kInitTolerance = 1e-8;
  const auto init = model.system->residual_report(0.0, model.y0.data(), model.yp0.data(), 5);
  if (init.max_abs > kInitTolerance) {
    errors.push_back(
        fmt::format("{}: initialisation is not consistent (max |F| = {:.3e}); worst equations:\n{}",
                    case_path, init.max_abs, init.str(5)));
    return kSimulationFailed;
  }
  return kOk;
}

bool is_plant_case(const io::CaseSpec& spec, std::vector<std::string>& errors) {
  return spec.plant && plant_bench(spec, errors).has_value();
}

CaseRun simulate_case(const io::CaseSpec& spec, const std::string& case_path,
                      const std::function<void(double)>& progress, const std::string& stream_csv) {
  if (spec.plant) return simulate_plant(spec, case_path);
  CaseRun run;
  Model model;
  const auto setup_start = Clock::now();
  if ((run.code = build_checked_model(spec, case_path, model, run.errors)) != kOk) return run;
  engine::System& sys = *model.system;

  std::unique_ptr<Recorder> rec;
  try {
    rec = std::make_unique<Recorder>(sys, spec.record.signals);
  } catch (const std::invalid_argument& e) {
    run.errors.push_back(fmt::format("{}: {}", case_path, e.what()));
    run.code = kBadInput;
    return run;
  }

  std::unique_ptr<io::CsvStream> stream;
  if (!stream_csv.empty()) {
    try {
      if (const fs::path dir = fs::path(stream_csv).parent_path(); !dir.empty()) fs::create_directories(dir);
      stream = std::make_unique<io::CsvStream>(stream_csv, rec->series().names);
    } catch (const std::exception& e) {
      run.errors.push_back(fmt::format("writing results: {}", e.what()));
      run.code = kInternalError;
      return run;
    }
    rec->stream_to(stream.get());
    run.streamed = true;
  }

  const auto& sim_spec = spec.simulation;
  const engine::SolverOptions opt = solver_options(spec);
  engine::Simulator sim(sys, opt);
  engine::Observer obs = rec->observer();
  if (progress) obs.progress = progress;

  const auto start = Clock::now();
  run.setup_wall_s = std::chrono::duration<double>(start - setup_start).count();
  run.result = sim.run(0.0, sim_spec.t_end, model.y0, model.yp0, obs);
  run.wall_s = seconds_since(start);
  run.integrated = true;
  run.series = rec->series();
  run.rows = rec->rows();
  if (stream) {
    try {
      stream->commit();  // a failed run keeps what it computed
    } catch (const std::exception& e) {
      run.errors.push_back(fmt::format("writing results: {}", e.what()));
      run.code = kInternalError;
      return run;
    }
  }
  if (!run.result.ok) {
    run.code = kSimulationFailed;
    run.errors.push_back(fmt::format("{}: simulation failed: {}", case_path, run.result.message));
  }
  return run;
}

std::string summary_json(const io::CaseSpec& spec, const CaseRun& run) {
  const auto& r = run.result;
  const auto& s = r.stats;
  const double simulated = r.t_reached, wall_s = run.wall_s;
  return fmt::format(
      "{{\n"
      "  \"status\": \"{}\",\n"
      "  \"case\": {},\n"
      "  \"formulation\": \"{}\",\n"
      "  \"t_end\": {},\n"
      "  \"t_reached\": {:.9g},\n"
      "  \"wall_s\": {:.6f},\n"
      "  \"real_time_factor\": {:.6g},\n"
      "  \"setup_wall_s\": {:.6f},\n"
      "  \"steps\": {},\n"
      "  \"residual_evals\": {},\n"
      "  \"jacobian_evals\": {},\n"
      "  \"nonlinear_iters\": {},\n"
      "  \"error_test_fails\": {},\n"
      "  \"nonlinear_conv_fails\": {},\n"
      "  \"events\": {{\"timed\": {}, \"root\": {}, \"reinits\": {}, \"consistency_solves\": {}, "
      "\"cheap_restarts\": {}, \"warm_restarts\": {}, \"consistency_fallbacks\": {}}},\n"
      "  \"signals\": {},\n"
      "  \"rows\": {},\n"
      "  \"message\": {}\n"
      "}}\n",
      r.ok ? "ok" : "failed", json_string(spec.name), spec.simulation.formulation,
      spec.simulation.t_end, simulated, wall_s, wall_s > 0 ? simulated / wall_s : 0.0,
      run.setup_wall_s, s.steps,
      s.residual_evals, s.jacobian_evals, s.nonlinear_iters, s.error_test_fails,
      s.nonlinear_conv_fails, s.time_events, s.root_events, s.reinits, s.consistency_solves,
      s.cheap_restarts, s.warm_restarts, s.consistency_fallbacks, run.series.names.size(),
      run.rows, json_string(r.message));
}

void write_case_run(const io::CaseSpec& spec, const CaseRun& run, const std::string& dir) {
  fs::create_directories(dir);
  if (!run.streamed) io::write_csv(run.series, dir + "/timeseries.csv");
  io::write_file_atomic(dir + "/case.resolved.yaml", spec.resolved_yaml);
  io::write_file_atomic(dir + "/summary.json", summary_json(spec, run));
}

std::string default_out_dir(const io::CaseSpec& spec, const std::string& case_path) {
  const std::string stem = spec.name.empty() ? fs::path(case_path).stem().string() : spec.name;
  return (fs::path("out") / stem).string();
}

}  // namespace tcsim::app
