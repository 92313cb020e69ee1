#include "engine/system.hpp"

#include "engine/instant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace tcsim::engine {

// ---------------------------------------------------------------- Layout

int Layout::add(const std::string& name, VarType type, double abstol_scale) {
  vars_.push_back({name, type, abstol_scale, owner_});
  index_.emplace_back(name, static_cast<int>(vars_.size()) - 1);
  sorted_ = false;
  return static_cast<int>(vars_.size()) - 1;
}

void Layout::sort_index() const {
  if (sorted_) return;
  auto& idx = const_cast<std::vector<std::pair<std::string, int>>&>(index_);
  std::sort(idx.begin(), idx.end());
  for (size_t k = 1; k < idx.size(); ++k)
    if (idx[k].first == idx[k - 1].first)
      throw std::logic_error(fmt::format("variable '{}' declared twice", idx[k].first));
  sorted_ = true;
}

int Layout::find(const std::string& name) const {
  sort_index();
  auto it = std::lower_bound(index_.begin(), index_.end(), name,
                             [](const auto& p, const std::string& n) { return p.first < n; });
  return (it != index_.end() && it->first == name) ? it->second : -1;
}

int Layout::require(const std::string& name, const std::string& who) const {
  const int k = find(name);
  if (k < 0) throw std::runtime_error(fmt::format("{}: needs '{}', which no component declares", who, name));
  return k;
}

// ---------------------------------------------------------------- System

Component& System::add(std::unique_ptr<Component> c) {
  if (finalised_) throw std::logic_error("System::add after finalise");
  comps_.push_back(std::move(c));
  return *comps_.back();
}

Component* System::find_component(const std::string& name) const {
  for (const auto& c : comps_)
    if (c->name() == name) return c.get();
  return nullptr;
}

void System::finalise() {
  for (size_t c = 0; c < comps_.size(); ++c) {
    layout_.set_owner(static_cast<int>(c));
    const int before = layout_.size();
    comps_[c]->declare(layout_);
    comps_[c]->first_var_ = before;
    comps_[c]->num_vars_ = layout_.size() - before;
  }
  layout_.sort_index();
  for (auto& c : comps_) c->connect(layout_);

  // Pattern: union of every component's entries, sorted column-major and de-duplicated. The
  // diagonal is always present so a row nobody writes shows up as a singular pivot, not as a
  // missing structural entry.
  std::vector<std::vector<std::pair<int, int>>> per_comp(comps_.size());
  std::vector<long> keys;
  const long n = size();
  for (size_t c = 0; c < comps_.size(); ++c) {
    comps_[c]->pattern(per_comp[c]);
    for (auto [r, col] : per_comp[c]) keys.push_back(col * n + r);
  }
  for (long i = 0; i < n; ++i) keys.push_back(i * n + i);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  col_ptr_.assign(n + 1, 0);
  row_idx_.resize(keys.size());
  for (size_t k = 0; k < keys.size(); ++k) {
    row_idx_[k] = static_cast<int>(keys[k] % n);
    ++col_ptr_[keys[k] / n + 1];
  }
  slot_col_.resize(keys.size());
  for (size_t k = 0; k < keys.size(); ++k) slot_col_[k] = static_cast<int>(keys[k] / n);
  std::partial_sum(col_ptr_.begin(), col_ptr_.end(), col_ptr_.begin());
  for (size_t c = 0; c < comps_.size(); ++c) {
    std::vector<int> slots;
    slots.reserve(per_comp[c].size());
    for (auto [r, col] : per_comp[c]) {
      const long key = col * n + r;
      slots.push_back(static_cast<int>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin()));
    }
    comps_[c]->set_slots(std::move(slots));
  }

  root_offset_.clear();
  root_comps_.clear();
  num_roots_ = 0;
  signal_offset_.clear();
  signal_names_.clear();
  for (auto& c : comps_) {
    root_offset_.push_back(num_roots_);
    if (c->num_roots() > 0) root_comps_.push_back(static_cast<int>(root_offset_.size()) - 1);
    num_roots_ += c->num_roots();
    signal_offset_.push_back(static_cast<int>(signal_names_.size()));
    c->signal_names(signal_names_);
  }
  signal_offset_.push_back(static_cast<int>(signal_names_.size()));
  finalised_ = true;
}

void System::initialise(std::vector<double>& y, std::vector<double>& yp, double t0) {
  y.assign(size(), 0.0);
  yp.assign(size(), 0.0);
  std::vector<size_t> order(comps_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return comps_[a]->init_rank() < comps_[b]->init_rank();
  });
  for (size_t c : order) {
    try {
      comps_[c]->initialise(t0, y.data(), yp.data());
    } catch (const std::runtime_error& e) {
      const std::string who = comps_[c]->name(), what = e.what();
      throw InitialisationError(what.rfind(who, 0) == 0 ? what : who + ": " + what);
    }
  }
}

void System::residual(double t, const double* y, const double* yp, double* F) const {
  std::fill(F, F + size(), 0.0);
  for (const auto& c : comps_) c->residual(t, y, yp, F);
}

void System::jacobian(double t, const double* y, const double* yp, double a, double b,
                      double* values) const {
  std::fill(values, values + nnz(), 0.0);
  for (const auto& c : comps_) c->jacobian(t, y, yp, a, b, values);
}

void System::jacobian_by_column(double t, const double* y, const double* yp, const double* a,
                                const double* b, double* values,
                                std::vector<double>& scratch) const {
  std::fill(values, values + nnz(), 0.0);
  scratch.resize(2 * static_cast<std::size_t>(nnz()));
  double* jy = scratch.data();
  double* jyp = jy + nnz();
  for (const auto& c : comps_) {
    if (c->jacobian_by_column(t, y, yp, a, b, values)) continue;
    // Its dF/dy and dF/dy' apart, at its own slots only (several may share one).
    for (int k : c->slots()) jy[k] = jyp[k] = 0.0;
    c->jacobian(t, y, yp, 1.0, 0.0, jy);
    c->jacobian(t, y, yp, 0.0, 1.0, jyp);
    for (int k : c->slots()) {
      const int j = slot_col_[k];
      values[k] += a[j] * jy[k] + b[j] * jyp[k];
      jy[k] = jyp[k] = 0.0;  // shared slots are added once
    }
  }
}

void System::roots(double t, const double* y, const double* yp, double* g) const {
  for (int c : root_comps_) comps_[c]->roots(t, y, yp, g + root_offset_[c]);
}

std::vector<int> System::root_directions() const {
  std::vector<int> d;
  for (const auto& c : comps_)
    for (int i = 0; i < c->num_roots(); ++i) d.push_back(c->root_direction(i));
  return d;
}

int System::root_owner(int i) const {
  // root_offset_ is non-decreasing: the owner is the last component starting at or before i.
  auto it = std::upper_bound(root_offset_.begin(), root_offset_.end(), i);
  int c = static_cast<int>(it - root_offset_.begin()) - 1;
  while (comps_[c]->num_roots() == 0) --c;  // skip root-less components sharing the offset
  return c;
}

bool System::on_root(int i, int direction, double t, double* y, double* yp) {
  const int c = root_owner(i);
  return comps_[c]->on_root(i - root_offset_[c], direction, t, y, yp);
}

bool System::root_keeps_consistency(int i) const {
  const int c = root_owner(i);
  return comps_[c]->root_keeps_consistency(i - root_offset_[c]);
}

bool System::settle_modes(double t, const double* y, const double* yp) {
  bool changed = false;
  for (auto& c : comps_) changed = c->settle_modes(t, y, yp) || changed;
  return changed;
}

bool System::settle_modes(double t, const double* y, const double* yp,
                          const std::vector<int>& owners) {
  bool changed = false;
  for (int c : owners) changed = comps_[c]->settle_modes(t, y, yp) || changed;
  return changed;
}

bool System::relax_for_consistency(double t, const double* y, const double* yp) {
  bool changed = false;
  for (auto& c : comps_) changed = c->relax_for_consistency(t, y, yp) || changed;
  return changed;
}

double System::next_event_time(double t) const {
  double next = kNever;
  for (const auto& c : comps_) {
    // An instant within the tolerance of t is t itself (fired with it): step over it.
    double e = c->next_event_time(t);
    while (e != kNever && same_instant(e, t)) e = c->next_event_time(e);
    next = std::min(next, e);
  }
  return next;
}

bool System::on_time_event(double t, double* y, double* yp) {
  // Gather: every component whose next event (from just before t) falls within the instant
  // tolerance of t acts now, each called with its own instant so that it recognises it.
  const double before = std::nextafter(t - instant_tolerance(t), -kNever);
  bool changed = false;
  for (auto& c : comps_) {
    const double e = c->next_event_time(before);
    if (e != kNever && same_instant(e, t)) changed = c->on_time_event(e, y, yp) || changed;
  }
  return changed;
}

std::vector<double> System::id_vector() const {
  std::vector<double> id(size());
  for (int i = 0; i < size(); ++i) id[i] = variables()[i].type == VarType::Differential ? 1.0 : 0.0;
  return id;
}

std::vector<double> System::abstol_vector(double atol) const {
  std::vector<double> v(size());
  for (int i = 0; i < size(); ++i) v[i] = atol * variables()[i].abstol_scale;
  return v;
}

ResidualReport System::residual_report(double t, const double* y, const double* yp, int n) const {
  std::vector<double> F(size());
  residual(t, y, yp, F.data());
  std::vector<int> idx(size());
  std::iota(idx.begin(), idx.end(), 0);
  const int m = std::min(n, size());
  // NaN ranks first: a NaN residual is the worst news there is.
  auto key = [&](int i) { return std::isnan(F[i]) ? INFINITY : std::fabs(F[i]); };
  std::partial_sort(idx.begin(), idx.begin() + m, idx.end(),
                    [&](int a, int b) { return key(a) > key(b); });
  ResidualReport rep;
  for (int k = 0; k < m; ++k) {
    const int i = idx[k];
    const int owner = variables()[i].owner;
    rep.worst.push_back({i, variables()[i].name, owner >= 0 ? comps_[owner]->name() : "?", F[i]});
  }
  rep.max_abs = m > 0 ? key(idx[0]) : 0.0;
  return rep;
}

std::string ResidualReport::str(int max_lines) const {
  std::string s;
  for (int k = 0; k < std::min<int>(max_lines, static_cast<int>(worst.size())); ++k)
    s += fmt::format("{}  {} = {:.3e} (in {})", k ? "\n" : "", worst[k].variable, worst[k].value,
                     worst[k].component);
  return s;
}

void System::signals(double t, const double* y, const double* yp, double* out, const std::vector<int>& owners,
                     const std::vector<char>& picked) const {
  for (int c : owners)
    comps_[c]->picked_signals(t, y, yp, picked.data() + signal_offset_[c], out + signal_offset_[c]);
}

int System::signal_owner(int signal) const {
  // signal_offset_ is non-decreasing: the owner is the last component starting at or before it
  // with any signals.
  auto it = std::upper_bound(signal_offset_.begin(), signal_offset_.end() - 1, signal);
  int c = static_cast<int>(it - signal_offset_.begin()) - 1;
  while (signal_offset_[c + 1] == signal_offset_[c]) --c;
  return c;
}

void System::signals(double t, const double* y, const double* yp, double* out) const {
  for (size_t c = 0; c < comps_.size(); ++c)
    if (signal_offset_[c + 1] > signal_offset_[c]) comps_[c]->signals(t, y, yp, out + signal_offset_[c]);
}

}  // namespace tcsim::engine
