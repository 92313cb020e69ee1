#include "app/batch.hpp"

#include <fmt/format.h>
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "analysis/response_metrics.hpp"
#include "app/batch_mpi.hpp"
#include "app/case_run.hpp"
#include "app/run_case.hpp"
#include "io/case_loader.hpp"
#include "io/timeseries.hpp"

namespace tcsim::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Files a run writes besides write_case_run's: its row and, last of all, its hash, so that a
// run interrupted half-way has no hash and is redone.
constexpr const char* kRowFile = "batch_row.txt";
constexpr const char* kHashFile = "batch.hash";

const char* status_name(int code) {
  switch (code) {
    case kOk:
      return "ok";
    case kBadInput:
      return "bad_input";
    case kSimulationFailed:
      return "failed";
    default:
      return "internal_error";
  }
}

// Rows are one line per field: no tabs or line breaks inside a value.
std::string one_line(const std::string& s) {
  std::string r;
  for (char c : s) r += (c == '\n' || c == '\t' || c == '\r') ? ' ' : c;
  return r;
}

void add_note(RunRow& row, const std::string& note) {
  row.message += (row.message.empty() ? "" : " | ") + one_line(note);
}

std::string join_lines(const std::vector<std::string>& lines) {
  RunRow r;
  for (const auto& l : lines) add_note(r, l);
  return r.message;
}

std::string num(double x) {
  return fmt::format("{:.8g}", x);
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The run's earlier row, if its hash matches and its outputs are all there.
std::optional<RunRow> stored_row(const std::string& dir, const std::string& hash) {
  std::error_code ec;
  for (const char* f : {kHashFile, kRowFile, "timeseries.csv", "summary.json"})
    if (!fs::is_regular_file(fs::path(dir) / f, ec)) return std::nullopt;
  if (read_text(dir + "/" + kHashFile) != hash + "\n") return std::nullopt;
  RunRow row = parse_row(read_text(dir + "/" + kRowFile));
  row.reused = true;
  return row;
}

// A run that is redone or cannot run leaves nothing of an earlier run behind.
void clear_run_dir(const std::string& dir) {
  std::error_code ec;
  for (const char* f :
       {kHashFile, kRowFile, "timeseries.csv", "summary.json", "case.resolved.yaml"})
    fs::remove(fs::path(dir) / f, ec);
}

std::vector<double> column(const io::TimeSeries& ts, int j) {
  std::vector<double> x;
  x.reserve(ts.rows.size());
  for (const auto& r : ts.rows) x.push_back(r[static_cast<std::size_t>(j)]);
  return x;
}

// The metric cells of one successful run.
void judge(const LoadedBatch& b, const io::TimeSeries& ts, RunRow& row) {
  const auto& opt = b.response;
  for (const auto& pattern : b.spec.judge.signals) {
    bool any = false;
    for (std::size_t j = 0; j < ts.names.size(); ++j) {
      const std::string& name = ts.names[j];
      if (fnmatch(pattern.c_str(), name.c_str(), 0) != 0) continue;
      any = true;
      analysis::ResponseMetrics m;
      try {
        m = analysis::response_metrics(ts.t, column(ts, static_cast<int>(j)), opt);
      } catch (const std::invalid_argument& e) {
        add_note(row, name + ": " + e.what());
        continue;
      }
      for (int k = 0; k < opt.n_modes; ++k) {
        const bool have = k < static_cast<int>(m.modes.size());
        const auto prefix = fmt::format("{}:mode{}_", name, k + 1);
        row.cells.emplace_back(prefix + "freq_hz", have ? num(m.modes[k].freq_hz) : "");
        row.cells.emplace_back(prefix + "damping_pct", have ? num(m.modes[k].damping_pct) : "");
      }
      row.cells.emplace_back(name + ":peak_dev", num(m.peak_deviation));
      row.cells.emplace_back(name + ":settling_s", num(m.settling_time_s));
      row.cells.emplace_back(name + ":itae", num(m.itae));
      if (!m.prony_error.empty()) add_note(row, name + ": Prony: " + m.prony_error);
    }
    if (!any) {
      row.status = status_name(kBadInput);
      add_note(row, "judge.signals: '" + pattern + "' matches no recorded signal");
    }
  }
  const std::string& u = b.spec.judge.control_effort;
  if (u.empty()) return;
  const int j = ts.column(u);
  if (j < 0) {
    // A variant without the controller records no output: no effort, said so, not a zero.
    add_note(row, "judge.control_effort: '" + u + "' not recorded");
    return;
  }
  const auto e = analysis::control_effort(ts.t, column(ts, j), opt.t0, opt.t1);
  row.cells.emplace_back(u + ":effort_iae", num(e.integral_abs));
  row.cells.emplace_back(u + ":effort_peak", num(e.peak));
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) r += c == '"' ? std::string("\"\"") : std::string(1, c);
  return r + "\"";
}

// One progress line for the whole batch on a terminal's stderr.
class BatchProgress {
 public:
  BatchProgress(std::size_t total, bool enabled) : total_(total), on_(enabled && isatty(2)) {}
  void update(const RunRow& row) {
    ++done_;
    if (row.status != "ok") ++bad_;
    if (!on_) return;
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    fmt::print(stderr, "\rbatch: {}/{} runs done, {} not ok, {:.1f} s   ", done_, total_, bad_, s);
    shown_ = true;
  }
  ~BatchProgress() {
    if (shown_) fmt::print(stderr, "\r{}\r", std::string(60, ' '));
  }

 private:
  std::size_t total_, done_ = 0, bad_ = 0;
  bool on_, shown_ = false;
  Clock::time_point start_ = Clock::now();
};

}  // namespace

std::string run_hash(const std::string& resolved_yaml, const std::string& formulation,
                     const std::string& metric_text) {
  // The resolved case without its comment header (source path, --set list): the values alone
  // decide whether a run changed, not the path it was reached by.
  std::string body;
  std::istringstream in(resolved_yaml);
  for (std::string line; std::getline(in, line);)
    if (line.rfind('#', 0) != 0) body += line + "\n";
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  const std::string& text = body;
  for (const std::string* part : {&text, &formulation, &metric_text}) {
    for (unsigned char c : *part) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;  // part separator
  }
  return fmt::format("{:016x}", h);
}

std::string serialize_row(const RunRow& r) {
  std::string s = "status\t" + one_line(r.status) + "\nmessage\t" + one_line(r.message) +
                  fmt::format("\nwall_s\t{:.17g}\n", r.wall_s);
  if (r.reused) s += "reused\t1\n";
  for (const auto& [k, v] : r.cells) s += "cell\t" + one_line(k) + "\t" + one_line(v) + "\n";
  return s;
}

RunRow parse_row(const std::string& text) {
  RunRow r;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const std::string key = line.substr(0, tab), value = line.substr(tab + 1);
    if (key == "status")
      r.status = value;
    else if (key == "message")
      r.message = value;
    else if (key == "wall_s")
      r.wall_s = std::stod(value);
    else if (key == "reused")
      r.reused = value == "1";
    else if (key == "cell") {
      const auto t2 = value.find('\t');
      r.cells.emplace_back(value.substr(0, t2),
                           t2 == std::string::npos ? std::string() : value.substr(t2 + 1));
    }
  }
  return r;
}

RunRow execute_run(const LoadedBatch& b, const BatchRun& run, const std::string& out_dir,
                   bool force) {
  RunRow row;
  const std::string dir = (fs::path(out_dir) / run.dir).string();
  try {
    io::CaseSpec spec;
    try {
      spec = io::load_case(run.case_path, run.overrides);
    } catch (const io::InputError& e) {
      clear_run_dir(dir);
      row.status = status_name(kBadInput);
      row.message = join_lines(e.messages());
      return row;
    }
    const std::string hash = run_hash(spec.resolved_yaml, run.formulation, b.metric_text);
    if (!force)
      if (auto stored = stored_row(dir, hash)) return *stored;
    clear_run_dir(dir);
    CaseRun cr = simulate_case(spec, run.case_path);
    row.wall_s = cr.wall_s;
    row.status = status_name(cr.code);
    row.message = join_lines(cr.errors);
    if (!cr.integrated) return row;  // nothing to keep: the case could not be built
    write_case_run(spec, cr, dir);
    if (cr.code == kOk) judge(b, cr.series, row);
    io::write_file_atomic(dir + "/" + kRowFile, serialize_row(row));
    io::write_file_atomic(dir + "/" + kHashFile, hash + "\n");
  } catch (const std::exception& e) {
    row.status = status_name(kInternalError);
    add_note(row, e.what());
  }
  return row;
}

void run_on_threads(const LoadedBatch& b, const std::vector<std::size_t>& indices,
                    const std::string& out_dir, int jobs, bool force, std::vector<RunRow>& rows,
                    const std::function<void(std::size_t, const RunRow&)>& done) {
  std::atomic<std::size_t> next{0};
  std::mutex m;
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < indices.size();) {
      const std::size_t i = indices[k];
      RunRow r = execute_run(b, b.runs[i], out_dir, force);
      std::lock_guard<std::mutex> lock(m);
      rows[i] = std::move(r);
      if (done) done(i, rows[i]);
    }
  };
  const std::size_t n = std::min<std::size_t>(std::max(jobs, 1), indices.size());
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < n; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

std::string comparison_csv(const LoadedBatch& b, const std::vector<RunRow>& rows) {
  std::vector<std::string> columns;
  for (const auto& r : rows)
    for (const auto& c : r.cells)
      if (std::find(columns.begin(), columns.end(), c.first) == columns.end())
        columns.push_back(c.first);
  std::string csv = "case,variant,formulation,status,message,wall_s";
  for (const auto& c : columns) csv += "," + csv_cell(c);
  csv += "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& run = b.runs[i];
    const auto& r = rows[i];
    csv += fmt::format("{},{},{},{},{},{:.3f}", csv_cell(run.case_name), csv_cell(run.variant),
                       run.formulation, r.status, csv_cell(r.message), r.wall_s);
    for (const auto& c : columns) {
      auto it = std::find_if(r.cells.begin(), r.cells.end(), [&](auto& x) { return x.first == c; });
      csv += "," + (it == r.cells.end() ? std::string() : csv_cell(it->second));
    }
    csv += "\n";
  }
  return csv;
}

int batch_job(const BatchOptions& o) {
  std::unique_ptr<MpiWorld> started;
  try {
    started = std::make_unique<MpiWorld>();
  } catch (const std::runtime_error& e) {  // under mpirun without its MPI module
    fmt::print(stderr, "error: batch: {}\n", e.what());
    return kInternalError;
  }
  const MpiWorld& world = *started;
  const bool root = world.rank() == 0;
  LoadedBatch b;
  try {
    b = load_batch(o.spec_path);
  } catch (const io::InputError& e) {
    if (root)
      for (const auto& l : e.messages()) fmt::print(stderr, "error: {}\n", l);
    return kBadInput;
  }
  if (o.out_dir.empty()) {
    if (root) fmt::print(stderr, "error: batch: --out DIR is required\n");
    return kBadInput;
  }
  // Directories first, by one process, so that workers never race to create the same parent;
  // every rank learns whether that worked before it starts.
  int setup = kOk;
  if (root) {
    try {
      for (const auto& r : b.runs) fs::create_directories(fs::path(o.out_dir) / r.dir);
      io::write_file_atomic(o.out_dir + "/batch.resolved.yaml", b.metric_text + "\n");
    } catch (const std::exception& e) {
      fmt::print(stderr, "error: batch: {}: {}\n", o.out_dir, e.what());
      setup = kInternalError;
    }
  }
  if (world.max_all(setup) != kOk) return kInternalError;

  // Static round-robin over ranks; inside a rank, the threads take runs as they free up.
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(world.rank()); i < b.runs.size();
       i += static_cast<std::size_t>(world.size()))
    mine.push_back(i);
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<RunRow> rows(b.runs.size());
  const auto start = Clock::now();
  {
    BatchProgress progress(mine.size(), root && !o.quiet);
    run_on_threads(b, mine, o.out_dir, jobs, o.force, rows,
                   [&](std::size_t, const RunRow& r) { progress.update(r); });
  }
  std::string mine_text;
  for (std::size_t i : mine) mine_text += fmt::format("row\t{}\n", i) + serialize_row(rows[i]);
  const auto gathered = world.gather(mine_text);
  int code = kOk;
  if (root) {
    for (const auto& text : gathered) {
      std::istringstream in(text);
      std::string line, chunk;
      long index = -1;
      auto flush = [&] {
        if (index >= 0 && static_cast<std::size_t>(index) < rows.size())
          rows[index] = parse_row(chunk);
        chunk.clear();
      };
      while (std::getline(in, line)) {
        if (line.rfind("row\t", 0) == 0) {
          flush();
          index = std::stol(line.substr(4));
        } else {
          chunk += line + "\n";
        }
      }
      flush();
    }
    std::size_t ok = 0, reused = 0;
    for (const auto& r : rows) ok += r.status == "ok", reused += r.reused;
    const std::string csv_path = o.out_dir + "/comparison.csv";
    try {
      io::write_file_atomic(csv_path, comparison_csv(b, rows));
    } catch (const std::exception& e) {
      fmt::print(stderr, "error: writing {}: {}\n", csv_path, e.what());
      code = kInternalError;
    }
    if (code == kOk && ok != rows.size()) code = kSimulationFailed;
    if (!o.quiet)
      fmt::print(
          "{}: {} runs ({} ok, {} not ok, {} reused) on {} rank(s) x {} thread(s) in {:.1f} s -> "
          "{}\n",
          o.spec_path, rows.size(), ok, rows.size() - ok, reused, world.size(), jobs,
          std::chrono::duration<double>(Clock::now() - start).count(), csv_path);
  }
  return world.max_all(code);
}

}  // namespace tcsim::app
