#include "engine/simulator.hpp"

#include "engine/instant.hpp"
#include "engine/serial_vector_ops.hpp"

#include <fmt/format.h>
#include <ida/ida.h>
#include <sundials/sundials_config.h>
#if SUNDIALS_VERSION_MAJOR == 6
#include <ida/ida_impl.h>  // IDA's history, for warm restarts
#endif
#include <klu.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tcsim::engine {

namespace {

std::string flag_name(int flag) {
  char* s = IDAGetReturnFlagName(flag);
  std::string r = s ? s : fmt::format("flag {}", flag);
  free(s);
  return r;
}

}  // namespace

struct Simulator::Impl {
  System& sys;
  SolverOptions opt;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr, yp = nullptr, abstol = nullptr, id = nullptr;
  N_Vector y_rec = nullptr, yp_rec = nullptr;  // record instants inside a step (interpolated)
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  std::string last_error;  // IDA's own message for the last failure
  bool initialised = false;
  RunStats stats;

  Impl(System& s, SolverOptions o) : sys(s), opt(o) {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
    const sunindextype n = sys.size();
    y = N_VNew_Serial(n, ctx);
    yp = N_VNew_Serial(n, ctx);
    abstol = N_VNew_Serial(n, ctx);
    id = N_VNew_Serial(n, ctx);
    work = N_VNew_Serial(n, ctx);
    y_rec = N_VNew_Serial(n, ctx);
    yp_rec = N_VNew_Serial(n, ctx);
    for (N_Vector v : {y, yp, abstol, id, work, y_rec, yp_rec})
      if (v) use_compiled_vector_ops(v);
    for (N_Vector& v : hist) {
      v = N_VNew_Serial(n, ctx);
      if (!v) throw std::runtime_error("IDA allocation failed");
      use_compiled_vector_ops(v);
    }
    written.assign(n, 0);
    id_v = sys.id_vector();
    alg_v.resize(n);
    for (int i = 0; i < n; ++i) alg_v[i] = 1.0 - id_v[i];
    klu_defaults(&klu_c);
    klu_c.ordering = 0;  // AMD, as for IDA's KLU
    A = SUNSparseMatrix(n, n, sys.nnz(), CSC_MAT, ctx);
    jac_full.assign(sys.nnz(), 0.0);
    in_pattern.assign(sys.nnz(), 0);
    for (int c = 0; c < n; ++c)
      for (int k = sys.col_ptr()[c]; k < sys.col_ptr()[c + 1]; ++k)
        if (sys.row_idx()[k] == c) in_pattern[k] = 1;
    if (A) use_compiled_matrix_zero(A);
    LS = SUNLinSol_KLU(y, A, ctx);
    // AMD rather than SUNDIALS' default COLAMD: the DAE's pattern is nearly symmetric (networks,
    // machine-network couplings), AMD's home ground. Three-area A in EMT: L + U 2 822 against
    // 3 082 entries, 5.4 % fewer instructions; NPCC phasor 2 %; results move by rounding only.
    if (LS) SUNLinSol_KLUSetOrdering(LS, 0);
    // SUNLinSolInitialize_KLU, which IDA calls after every IDAReInit, discards KLU's symbolic
    // analysis (ordering) and numeric factors, so every restart paid a fresh COLAMD + factor.
    // The pattern only changes where jac_fn says so (SUNLinSol_KLUReInit), so initialisation
    // keeps them; KLU still refactors with new values and falls back to a full factorisation
    // if the old pivot order gives a small pivot ratio (SUNLinSolSetup_KLU's rcond test).
    if (LS) LS->ops->initialize = [](SUNLinearSolver) { return static_cast<int>(SUNLS_SUCCESS); };
    mem = IDACreate(ctx);
    if (!y || !yp || !work || !y_rec || !yp_rec || !A || !LS || !mem) throw std::runtime_error("IDA allocation failed");
  }
  ~Impl() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    for (N_Vector v : {y, yp, abstol, id, work, y_rec, yp_rec})
      if (v) N_VDestroy(v);
    for (N_Vector v : hist)
      if (v) N_VDestroy(v);
    if (klu_n) klu_free_numeric(&klu_n, &klu_c);
    if (klu_s) klu_free_symbolic(&klu_s, &klu_c);
    if (ctx) SUNContext_Free(&ctx);
  }

  static int res_fn(realtype t, N_Vector yy, N_Vector ypv, N_Vector rr, void* ud) {
    const auto* self = static_cast<Impl*>(ud);
    self->sys.residual(t, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv), N_VGetArrayPointer(rr));
    // A non-finite residual is recoverable: IDA cuts the step instead of diverging on NaNs.
    const double* r = N_VGetArrayPointer(rr);
    for (int i = 0, n = self->sys.size(); i < n; ++i)
      if (!std::isfinite(r[i])) return 1;
    return 0;
  }

  // The factorised pattern: the entries of the system's pattern that have been nonzero in some
  // Jacobian so far (and the diagonal). A component declares every entry it may ever touch, in
  // any mode (a machine block its whole 13 x 15 local matrix), but most are structurally zero:
  // on the Kundur case 364 of 1084 were ever nonzero. KLU's fill, refactorisation and solves
  // scale with the stored pattern, so only exact zeros are left out: the factorised matrix is
  // the Jacobian itself, entry for entry. An entry that turns nonzero later (e.g. a term
  // proportional to a speed deviation, zero at the flat start) grows the pattern, and KLU
  // re-analyses it at that factorisation.
  std::vector<double> jac_full;  // values on the system's pattern
  std::vector<char> in_pattern;  // per entry of the system's pattern
  std::vector<sunindextype> pat_col, pat_row;
  std::vector<int> pat_src;       // entry of the system's pattern for each stored one
  bool pattern_analysed = false;  // KLU has factorised the current pattern

  void rebuild_pattern() {
    const int n = sys.size();
    pat_col.assign(n + 1, 0);
    pat_row.clear();
    pat_src.clear();
    for (int c = 0; c < n; ++c) {
      for (int k = sys.col_ptr()[c]; k < sys.col_ptr()[c + 1]; ++k)
        if (in_pattern[k]) {
          pat_row.push_back(sys.row_idx()[k]);
          pat_src.push_back(k);
        }
      pat_col[c + 1] = static_cast<sunindextype>(pat_row.size());
    }
  }

  static int jac_fn(realtype t, realtype cj, N_Vector yy, N_Vector ypv, N_Vector, SUNMatrix J,
                    void* ud, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(ud);
    const System& s = self->sys;
    s.jacobian(t, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv), 1.0, cj, self->jac_full.data());
    bool grew = false;
    for (int k = 0; k < s.nnz(); ++k)
      if (!self->in_pattern[k] && self->jac_full[k] != 0.0) {
        self->in_pattern[k] = 1;
        grew = true;
      }
    if (grew || self->pat_src.empty()) {
      self->rebuild_pattern();
      // The next factorisation starts with a fresh symbolic analysis of the new pattern.
      if (self->pattern_analysed &&
          SUNLinSol_KLUReInit(self->LS, J, s.nnz(), SUNKLU_REINIT_PARTIAL) != 0)
        return -1;
    }
    self->pattern_analysed = true;
    std::copy(self->pat_col.begin(), self->pat_col.end(), SUNSparseMatrix_IndexPointers(J));
    std::copy(self->pat_row.begin(), self->pat_row.end(), SUNSparseMatrix_IndexValues(J));
    double* values = SUNSparseMatrix_Data(J);
    for (size_t j = 0; j < self->pat_src.size(); ++j) values[j] = self->jac_full[self->pat_src[j]];
    return 0;
  }

  static int root_fn(realtype t, N_Vector yy, N_Vector ypv, realtype* g, void* ud) {
    static_cast<Impl*>(ud)->sys.roots(t, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv), g);
    return 0;
  }

  static void err_fn(int, const char* module, const char* function, char* msg, void* ud) {
    static_cast<Impl*>(ud)->last_error = fmt::format("{}/{}: {}", module, function, msg);
  }

  void load(const std::vector<double>& yv, const std::vector<double>& ypv) {
    std::copy(yv.begin(), yv.end(), N_VGetArrayPointer(y));
    std::copy(ypv.begin(), ypv.end(), N_VGetArrayPointer(yp));
  }
  void store(std::vector<double>& yv, std::vector<double>& ypv) const {
    const double* a = N_VGetArrayPointer(y);
    const double* b = N_VGetArrayPointer(yp);
    std::copy(a, a + sys.size(), yv.begin());
    std::copy(b, b + sys.size(), ypv.begin());
  }

  void check(int flag, const char* what) {
    if (flag < 0)
      throw std::runtime_error(fmt::format("{} failed: {} {}", what, flag_name(flag), last_error));
  }

  void init_ida(double t0) {
    nst_warm = -1;  // IDAReInit counts steps from 0 again
    if (!initialised) {
      check(IDAInit(mem, res_fn, t0, y, yp), "IDAInit");
      check(IDASetUserData(mem, this), "IDASetUserData");
      check(IDASetErrHandlerFn(mem, err_fn, this), "IDASetErrHandlerFn");
      const auto at = sys.abstol_vector(opt.atol);
      std::copy(at.begin(), at.end(), N_VGetArrayPointer(abstol));
      check(IDASVtolerances(mem, opt.rtol, abstol), "IDASVtolerances");
      std::copy(id_v.begin(), id_v.end(), N_VGetArrayPointer(id));
      check(IDASetId(mem, id), "IDASetId");
      check(IDASetLinearSolver(mem, LS, A), "IDASetLinearSolver");
      check(IDASetJacFn(mem, jac_fn), "IDASetJacFn");
      if (opt.max_step > 0) check(IDASetMaxStep(mem, opt.max_step), "IDASetMaxStep");
      check(IDASetMaxOrd(mem, opt.max_order), "IDASetMaxOrd");
      check(IDASetEtaMax(mem, opt.max_step_growth), "IDASetEtaMax");
      check(IDASetMaxNumSteps(mem, opt.max_num_steps), "IDASetMaxNumSteps");
      // A switching event can move the network solution far (a line trip that islands an area):
      // give the consistent-initialisation Newton more room than IDA's defaults (10/4/5).
      check(IDASetMaxNumItersIC(mem, 50), "IDASetMaxNumItersIC");
      check(IDASetMaxNumJacsIC(mem, 20), "IDASetMaxNumJacsIC");
      if (sys.num_roots() > 0) check(IDARootInit(mem, sys.num_roots(), root_fn), "IDARootInit");
      initialised = true;
    } else {
      collect_stats();
      check(IDAReInit(mem, t0, y, yp), "IDAReInit");
      check(IDASetInitStep(mem, 0.0), "IDASetInitStep");  // IDA's own estimate unless told
      ++stats.reinits;
    }
    // Crossing directions depend on the modes (a conducting valve watches for a falling current,
    // a blocked one for a rising voltage), so they are refreshed at every (re)start.
    if (sys.num_roots() > 0) {
      root_dirs = sys.root_directions();
      check(IDASetRootDirection(mem, root_dirs.data()), "IDASetRootDirection");
    }
  }

  // IDACalcIC from the current (y, yp): algebraic y and differential y' are recomputed.
  // first_try: one pseudo-step size instead of 20, for the first attempt after an event, which
  // the staged recovery follows if it fails. A point with no solution (a bolted fault at a
  // constant-power load's bus) fails in the line search at each of IDA's ten-fold cuts of the
  // pseudo-step: on the NPCC fault case that failure cost 8 664 residuals and 8 419 backtracks,
  // 45 % of the run's instructions; with one step it costs 149 residuals. Every solve that
  // succeeded in that run did so at its first step. The retry has the full budget.
  std::string calc_ic(double t, double t_next, bool first_try = false) {
    const double dt = std::max(1e-6, std::min(1e-3, t_next - t));
    ++stats.consistency_solves;
    check(IDASetMaxNumStepsIC(mem, first_try ? 1 : 20), "IDASetMaxNumStepsIC");
    const int flag = IDACalcIC(mem, IDA_YA_YDP_INIT, t + dt);
    if (flag < 0) return fmt::format("{} {}", flag_name(flag), last_error);
    IDAGetConsistentIC(mem, y, yp);
    return {};
  }

  // Equations that lost every term (all Jacobian entries of the row zero), e.g. the current
  // balance of a bus that a trip left with no device: KLU would only say "singular". Returns the
  // report naming them, or an empty string. Once per restart; never in the hot loop.
  std::vector<double> jac_vals;
  std::string empty_equations(double t) {
    jac_vals.assign(sys.nnz(), 0.0);
    sys.jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), 1.0, 1.0, jac_vals.data());
    std::vector<char> nonzero(sys.size(), 0);
    for (int k = 0; k < sys.nnz(); ++k)
      if (jac_vals[k] != 0.0) nonzero[sys.row_idx()[k]] = 1;
    std::string owners, vars;
    std::vector<int> seen;
    for (int i = 0; i < sys.size(); ++i) {
      if (nonzero[i]) continue;
      const auto& v = sys.variables()[i];
      vars += (vars.empty() ? "" : ", ") + v.name;
      if (std::find(seen.begin(), seen.end(), v.owner) == seen.end()) {
        seen.push_back(v.owner);
        owners += (owners.empty() ? "" : ", ") +
                  (v.owner >= 0 ? sys.components()[v.owner]->name() : std::string("?"));
      }
    }
    if (vars.empty()) return {};
    return fmt::format("after the event at t = {:.6f} s nothing is connected to {} any more: it is "
                       "isolated (its equations {} have no terms left), and an isolated node has no "
                       "solution. Keep one of its connections closed, or give it a device of its own (a load or a "
                       "shunt) so that its voltage is defined.",
                       t, owners, vars);
  }

  // Continuous mode changes. Most root events switch a limiter where its two modes agree (a
  // rate limit engages where the rate equals the limit, a saturation curve changes branch where
  // both branches meet): the equations change, the solution keeps y and y' continuous, but
  // IDAReInit restarts at order 1 with IDA's first-step heuristic h = 0.5 / ||y'||, ~1e-7 s
  // here, and a dozen doubling steps (a Jacobian at nearly each) follow before the step size is
  // back. So the residual is compared before and after the event; if no row moved by more than
  // a thousandth of its variable's tolerance, the first step is chosen from the second
  // derivative before the event instead, for the order-1 step IDA restarts with (local error
  // h^2/2 ||y''|| = 1/4 of the tolerance), never above the last step taken.
  //
  // Cheap restarts. The interpolated point at a root is not consistent to the tolerance (its
  // residual reached 2e3 tolerances on the IEEE 12-bus case), so after a general event the
  // consistent initialisation runs. But where every component whose mode changed declares the
  // change consistent (Component::root_keeps_consistency: y continuous, y' jump written), and no
  // residual row is further from zero after the event than IDA's own solution had it before,
  // IDA restarts from that point without IDACalcIC: it is as consistent as the solution IDA
  // accepted, and IDA's first corrector removes what is left. A claim the residual contradicts
  // falls back to IDACalcIC and is counted (RunStats::consistency_fallbacks). Such a restart
  // also takes the first step from y'' before the event (y is continuous by the claim), even
  // where the switch brought a row closer to zero: on the valve bench that saved 1 800 of
  // 15 300 steps and 720 of 2 180 Jacobians, on the NPCC fault case 210 steps and 150
  // Jacobians; the error test cuts it where the new mode's y'' is larger.
  std::vector<double> f_before, f_after;
  N_Vector work = nullptr;  // weights, then y''

  void residual_before_event(double t) {
    f_before.resize(sys.size());
    sys.residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), f_before.data());
    if (!opt.warm_restarts) return;
    y_before.assign(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + sys.size());
    yp_before.assign(N_VGetArrayPointer(yp), N_VGetArrayPointer(yp) + sys.size());
  }
  std::vector<double> y_before, yp_before;  // the point at the root before the owners' jumps

  // After the event: unmoved = no row of the residual moved by more than a thousandth of its
  // variable's tolerance; no_worse = no row got further from zero than that (an event may bring a
  // row back to zero, e.g. a reactor current blocked at its zero, whose interpolated derivative
  // had left the conducting equation 2e-5 off).
  //
  // "No worse" is relative to the interpolated point at the root, which is not a solution IDA
  // accepted. A differential row's residual there is an error in y', which IDA's first step
  // removes in proportion to h; an algebraic row's is an error in y itself, which the corrector
  // removes whatever h, so the error test can fail down to h_min. That happens in EMT, where
  // the node without capacitance (a generator terminal) has its voltage from the balance of its
  // inductive currents over the stray conductance, v = -sum i / g (grid/emt_bus.hpp): the
  // interpolated currents' error of 1e-9 pu puts v 1e-5 pu off, and through the terminal-voltage
  // meter an exciter's limited output 63 tolerances off (Kundur, a line trip). No cheap test of
  // the point tells such an error from a harmless one (a diagonal estimate |F_i / J_ii| fails
  // every phasor network row, whose real-part balance has only G_ii on its diagonal), so a cheap
  // restart is speculative: if IDA fails before its first step after it, the restart is done
  // again from the same point with the solve (Simulator::run, counted as a fallback).
  struct AfterEvent {
    bool unmoved = true, no_worse = true;
  };
  AfterEvent compare_residual(double t) {
    f_after.resize(sys.size());
    sys.residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), f_after.data());
    const double* yv = N_VGetArrayPointer(y);
    const double* atol = N_VGetArrayPointer(abstol);
    AfterEvent a;
    for (int i = 0; i < sys.size(); ++i) {
      const double tol = 1e-3 * (opt.rtol * std::fabs(yv[i]) + atol[i]);
      if (!(std::fabs(f_after[i] - f_before[i]) <= tol)) a.unmoved = false;
      if (!(std::fabs(f_after[i]) <= std::fabs(f_before[i]) + tol)) {
        a.no_worse = false;
        break;
      }
    }
    return a;
  }

  // The variables with the largest estimated local error against their tolerance, after an
  // error-test failure: what the step could not resolve.
  std::string largest_local_errors(int count) {
    if (!error_weights()) return {};
    const std::vector<double>& w = w_buf;
    if (IDAGetEstLocalErrors(mem, work) != IDA_SUCCESS) return {};
    const double* err = N_VGetArrayPointer(work);
    std::vector<std::pair<double, int>> e(sys.size());
    for (int i = 0; i < sys.size(); ++i) e[i] = {std::fabs(err[i] * w[i]), i};
    count = std::min(count, sys.size());
    std::partial_sort(e.begin(), e.begin() + count, e.end(), std::greater<>());
    std::string out;
    for (int k = 0; k < count; ++k)
      out += fmt::format("  {} = {:.6g}: local error {:.3g} tolerances ({})\n",
                         sys.variables()[e[k].second].name, N_VGetArrayPointer(y)[e[k].second],
                         e[k].first,
                         N_VGetArrayPointer(id)[e[k].second] > 0.5 ? "differential" : "algebraic");
    return out;
  }

  // IDA's error weights into w_buf (kept between calls: no allocation per event), so that
  // `work` is free for the quantity they weigh.
  std::vector<double> w_buf;
  bool error_weights() {
    if (IDAGetErrWeights(mem, work) != IDA_SUCCESS) return false;
    w_buf.assign(N_VGetArrayPointer(work), N_VGetArrayPointer(work) + sys.size());
    return true;
  }

  // Warm restarts. IDAReInit restarts BDF at order 1, where a smooth solution needs much shorter
  // steps than at the order 3-5 IDA was using (three-area EMT: 0.6 us against 30 us), and a
  // dozen steps with a Jacobian at nearly each to climb back. After a cheap restart IDA's
  // history is rebuilt at the event instant te instead, for the new modes: for a constant step
  // h at order q, the modified divided differences phi_j are the backward differences
  // nabla^j P(te) of a polynomial P through the solution (Brenan, Campbell & Petzold,
  // "Numerical Solution of Initial-Value Problems in DAEs", 1996, sec. 5.2.2), here at te,
  // te - h, ..., te - q h. P is IDA's old interpolating polynomial P_old, which still describes
  // the smooth part of the motion, with its low derivatives at te replaced by the new mode's
  // (mode_derivatives below): P = P_old + sum_k (u_k - P_old^(k)(te)) (t - te)^k / k!, k = 1..3
  // for differential variables, 1..2 for algebraic ones. A variable the event's owners wrote
  // (a valve's reactor current at its firing or its blocking) gets the Taylor polynomial of its
  // new mode alone; a held one is then exactly constant. Without the new mode's second
  // derivatives, the kink an event puts into the variables around its owner (a firing's
  // capacitor voltage, the TCSC line current's slope) failed the error test at every EMT valve
  // event, and a static clamp's changed algebraic equation left no sign in y or y'.
  // h is half the step IDA had planned. IDA then steps on at order q from a fresh Jacobian; its
  // error test judges the first step as any other.
  // IDA has no interface for this: the fields are set in its memory (ida_impl.h, SUNDIALS 6).
  std::array<N_Vector, 6> hist{};  // P(te - i h), i = 0..q, then nabla^i P(te)
  std::vector<double> g_plus;      // root functions just after te
  std::vector<char> written;       // per variable: written by the event's owners
  long nst_warm = -1;              // IDA's step count at the last warm restart
  double h_warm = 0;               // and its step

  // The new mode's derivatives at te+, u_1..u_3 (u[k][i], k-th derivative of variable i), from
  // the differentiated DAE. Along the curve Y(s) = y + s u1 + s^2/2 u2 + s^3/6 u3 (Y' its
  // derivative) G(s) = F(te + s, Y(s), Y'(s)) must vanish with all its derivatives. G'(0) =
  // F_t + F_y u1 + F_y' u2 is linear in (u2 of the differential variables, u1 of the algebraic
  // ones) with the matrix M = [dF/dy' on differential columns | dF/dy on algebraic columns], the
  // matrix of a consistent initialisation, nonsingular for an index-1 DAE; G''(0) in (u3
  // differential, u2 algebraic) with the same M. Each is evaluated by central differences along
  // the curve from the old polynomial's derivatives, and one solve with M corrects them (exact
  // but for the difference's O(eps^2)). Differential u1 are the y' the cheap restart already has
  // (the owners wrote theirs). Cost: one Jacobian (by column), a (re)factorisation, five
  // residuals.
  std::vector<double> jy_m, jac_scratch, m_val, rhs_m, g_m, g_p, g_0, y_c, yp_c;
  std::vector<double> alg_v;  // 1 - id: the weight of dF/dy per column in M
  std::vector<char> m_in;     // entries of the system's pattern in M (ever nonzero)
  std::vector<int> m_col, m_row, m_src;
  std::array<std::vector<double>, 4> u, d_old;  // new mode's / old polynomial's k-th derivatives
  std::vector<double> id_v;
  klu_common klu_c{};
  klu_symbolic* klu_s = nullptr;
  klu_numeric* klu_n = nullptr;
  double m_rcond = 0;  // of the last full factorisation of M

  bool factor_mode_matrix(double te, const double* yv, const double* u1) {
    const int n = sys.size(), nnz = sys.nnz();
    jy_m.resize(nnz);
    sys.jacobian_by_column(te, yv, u1, alg_v.data(), id_v.data(), jy_m.data(), jac_scratch);
    if (m_in.empty()) {
      m_in.assign(nnz, 0);
      for (int c = 0; c < n; ++c)
        for (int k = sys.col_ptr()[c]; k < sys.col_ptr()[c + 1]; ++k)
          if (sys.row_idx()[k] == c) m_in[k] = 1;
    }
    bool grew = !klu_s;
    for (int k = 0; k < nnz; ++k)
      if (!m_in[k] && jy_m[k] != 0.0) m_in[k] = 1, grew = true;
    if (grew) {
      m_col.assign(n + 1, 0);
      m_row.clear();
      m_src.clear();
      for (int c = 0; c < n; ++c) {
        for (int k = sys.col_ptr()[c]; k < sys.col_ptr()[c + 1]; ++k)
          if (m_in[k]) m_row.push_back(sys.row_idx()[k]), m_src.push_back(k);
        m_col[c + 1] = static_cast<int>(m_row.size());
      }
      if (klu_n) klu_free_numeric(&klu_n, &klu_c);
      if (klu_s) klu_free_symbolic(&klu_s, &klu_c);
      klu_s = klu_analyze(n, m_col.data(), m_row.data(), &klu_c);
      if (!klu_s) return false;
    }
    m_val.resize(m_src.size());
    for (std::size_t j = 0; j < m_src.size(); ++j) m_val[j] = jy_m[m_src[j]];
    // Same pattern: the last factorisation's pivot order, unless its pivots have shrunk (KLU's
    // rcond, min / max |U_ii|, a thousand times below that of the last full factorisation);
    // a full factorisation with pivoting otherwise.
    if (klu_n && !grew &&
        klu_refactor(m_col.data(), m_row.data(), m_val.data(), klu_s, klu_n, &klu_c) &&
        klu_rcond(klu_s, klu_n, &klu_c) && klu_c.rcond > 1e-3 * m_rcond)
      return true;
    if (klu_n) klu_free_numeric(&klu_n, &klu_c);
    klu_n = klu_factor(m_col.data(), m_row.data(), m_val.data(), klu_s, &klu_c);
    if (!klu_n || klu_c.status != KLU_OK || !klu_rcond(klu_s, klu_n, &klu_c)) return false;
    m_rcond = klu_c.rcond;
    return true;
  }

  // G(s) along the Taylor curve of u into out.
  void curve_residual(double te, double s, double* out) {
    const int n = sys.size();
    y_c.resize(n);
    yp_c.resize(n);
    const double* yv = N_VGetArrayPointer(y);
    for (int i = 0; i < n; ++i) {
      y_c[i] = yv[i] + s * (u[1][i] + s / 2 * (u[2][i] + s / 3 * u[3][i]));
      yp_c[i] = u[1][i] + s * (u[2][i] + s / 2 * u[3][i]);
    }
    sys.residual(te + s, y_c.data(), yp_c.data(), out);
  }

  bool mode_derivatives(double te, double eps) {
    const int n = sys.size();
    for (auto* v : {&rhs_m, &g_m, &g_p, &g_0}) v->resize(n);
    for (int k = 1; k <= 3; ++k) u[k] = d_old[k];
    const double* ypv = N_VGetArrayPointer(yp);
    for (int i = 0; i < n; ++i)
      if (id_v[i] > 0.5) u[1][i] = ypv[i];
    if (!factor_mode_matrix(te, N_VGetArrayPointer(y), u[1].data())) return false;
    for (int level = 1; level <= 2; ++level) {
      curve_residual(te, eps, g_p.data());
      curve_residual(te, -eps, g_m.data());
      if (level == 1) {
        for (int i = 0; i < n; ++i) rhs_m[i] = -(g_p[i] - g_m[i]) / (2 * eps);
      } else {
        curve_residual(te, 0.0, g_0.data());
        for (int i = 0; i < n; ++i) rhs_m[i] = -(g_p[i] - 2 * g_0[i] + g_m[i]) / (eps * eps);
      }
      if (!klu_solve(klu_s, klu_n, n, 1, rhs_m.data(), &klu_c)) return false;
      for (int i = 0; i < n; ++i) {
        if (!std::isfinite(rhs_m[i])) return false;
        (id_v[i] > 0.5 ? u[level + 1][i] : u[level][i]) += rhs_m[i];
      }
    }
    return true;
  }

  bool warm_restart(double te, const std::vector<int>& owners) {
#if SUNDIALS_VERSION_MAJOR == 6
    auto* M = static_cast<IDAMem>(mem);
    const int q_old = M->ida_kused;
    const int q = std::min(std::max(q_old, 3), opt.max_order);
    // A second event within the first step after a warm restart (the two TCSCs of the
    // three-area system fire within 200 ns of each other) restarts with that restart's step.
    const bool again = M->ida_nst <= nst_warm + 1;
    const double h = again ? h_warm : 0.5 * std::min(std::fabs(M->ida_hh), std::fabs(M->ida_hused));
    if (M->ida_nst < 1 || q_old < 1 || q_old > 5 || !(h > 0)) return false;
    const int n = sys.size();
    const double* yv = N_VGetArrayPointer(y);
    const double* ypv = N_VGetArrayPointer(yp);
    for (int i = 0; i < n; ++i) {
      written[i] = yv[i] != y_before[i] || ypv[i] != yp_before[i];
      if (written[i] &&
          std::find(owners.begin(), owners.end(), sys.variables()[i].owner) == owners.end())
        return false;  // moved by someone else than the event's owners
    }
    // The old polynomial's derivatives at te (zero beyond its order).
    for (int k = 1; k <= 3; ++k) {
      d_old[k].assign(n, 0.0);
      if (k > q_old) continue;
      if (IDAGetDky(mem, te, k, work) != IDA_SUCCESS) return false;
      std::copy(N_VGetArrayPointer(work), N_VGetArrayPointer(work) + n, d_old[k].begin());
    }
    if (!mode_derivatives(te, 0.05 * h)) return false;
    // P_old at te - i h, in IDAGetSolution's Newton form about tn (ida.c), then the corrections.
    for (int i = 0; i <= q; ++i) {
      const double delt = te - i * h - M->ida_tn;
      double c = 1.0, gam = delt / M->ida_psi[0];
      double cv[6] = {1.0};
      for (int j = 1; j <= q_old; ++j) {
        c *= gam;
        gam = (delt + M->ida_psi[j - 1]) / M->ida_psi[j];
        cv[j] = c;
      }
      N_VLinearCombination(q_old + 1, cv, M->ida_phi, hist[i]);
      double* p = N_VGetArrayPointer(hist[i]);
      const double s = -i * h;
      for (int v = 0; v < n; ++v) {
        const bool diff = id_v[v] > 0.5;
        const double u3 = diff ? u[3][v] : d_old[3][v];
        if (written[v]) {
          p[v] = yv[v] + s * (u[1][v] + s / 2 * (u[2][v] + s / 3 * u3));
        } else {
          p[v] += s * ((u[1][v] - d_old[1][v]) +
                       s / 2 * ((u[2][v] - d_old[2][v]) + s / 3 * (u3 - d_old[3][v])));
        }
      }
    }
    for (int j = 1; j <= q; ++j)  // after pass j, hist[j] = nabla^j P(te)
      for (int i = q; i >= j; --i) N_VLinearSum(1.0, hist[i - 1], -1.0, hist[i], hist[i]);
    N_VScale(1.0, y, M->ida_phi[0]);
    for (int j = 1; j <= q; ++j) N_VScale(1.0, hist[j], M->ida_phi[j]);
    // The step state of a constant-step history (IDASetCoeffs recomputes the coefficients from
    // psi, since ns = 0), out of IDA's initial doubling phase.
    M->ida_tn = te;
    M->ida_tretlast = te;
    M->ida_hh = M->ida_hused = h;
    nst_warm = M->ida_nst;
    h_warm = h;
    M->ida_kk = M->ida_knew = M->ida_kused = q;
    M->ida_phase = 1;
    M->ida_ns = 0;
    for (int j = 0; j <= q; ++j) M->ida_psi[j] = (j + 1) * h;
    // A Jacobian for the new modes at the first step: IDANls sets up the linear solver when cj
    // has moved by more than IDASetDeltaCjLSetup's band since the last setup.
    double alphas = 0;
    for (int i = 0; i < q; ++i) alphas -= 1.0 / (i + 1);
    M->ida_cjold = 1e-3 * (-alphas / h);
    // The root search restarts at te with the new modes' functions, as IDARcheck1 does at a
    // start: a function exactly zero there (the one that fired) is inactive until it moves.
    if (sys.num_roots() > 0) {
      root_dirs = sys.root_directions();
      check(IDASetRootDirection(mem, root_dirs.data()), "IDASetRootDirection");
      M->ida_irfnd = 0;
      M->ida_tlo = te;
      M->ida_ttol = (std::fabs(te) + h) * M->ida_uround * 100.0;
      sys.roots(te, yv, ypv, M->ida_glo);
      ++M->ida_nge;
      // A crossing within the instant tolerance after te was fired at te (gather_roots): the
      // search starts from its far side.
      roots_ahead(te, instant_tolerance(te));
      ++M->ida_nge;
      for (int i = 0; i < sys.num_roots(); ++i)
        if (M->ida_glo[i] * g_plus[i] < 0.0) M->ida_glo[i] = g_plus[i];
      bool zero = false;
      for (int i = 0; i < sys.num_roots(); ++i) {
        M->ida_gactive[i] = M->ida_glo[i] != 0.0;
        zero = zero || M->ida_glo[i] == 0.0;
      }
      if (zero) {
        roots_ahead(te, std::max(M->ida_ttol / h, 0.1) * h);
        ++M->ida_nge;
        for (int i = 0; i < sys.num_roots(); ++i)
          if (!M->ida_gactive[i] && g_plus[i] != 0.0) {
            M->ida_gactive[i] = SUNTRUE;
            M->ida_glo[i] = g_plus[i];
          }
      }
    }
    ++stats.warm_restarts;
    return true;
#else
    (void)te, (void)owners;
    return false;
#endif
  }

  // Roots that fall within the instant tolerance after the one IDA returned are the same
  // instant (engine/instant.hpp) and are fired with it, in one restart: the two identical TCSCs
  // of the three-area system cross their firing and turn-off functions within 1e-11 s of each
  // other, which IDA reports as two roots and two restarts. A function crosses there when its
  // sign at te + tolerance (y extrapolated along y') differs from its sign at te, in a
  // direction its component watches for. found[i] gets the crossing's direction.
  std::vector<double> g_at;    // root functions at te
  std::vector<int> root_dirs;  // the directions IDA watches (init_ida, warm_restart)
  void gather_roots(double te, std::vector<int>& found) {
    const int nr = sys.num_roots();
    if (nr == 0) return;
    g_at.resize(nr);
    sys.roots(te, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g_at.data());
    roots_ahead(te, instant_tolerance(te));
    for (int i = 0; i < nr; ++i) {
      if (found[i] != 0 || !(g_at[i] * g_plus[i] < 0.0)) continue;
      const int dir = g_plus[i] > g_at[i] ? 1 : -1;
      if (root_dirs[i] == 0 || root_dirs[i] == dir) found[i] = dir;
    }
  }

  // The root functions at te + s along y' (y + s y', in `work`) into g_plus.
  void roots_ahead(double te, double s) {
    g_plus.resize(sys.num_roots());
    N_VLinearSum(1.0, y, s, yp, work);
    sys.roots(te + s, N_VGetArrayPointer(work), N_VGetArrayPointer(yp), g_plus.data());
  }

  // Before the event's re-initialisation (IDA's history still describes the solution up to t).
  double first_order_step(double t) {
    double h_last = 0;
    if (IDAGetLastStep(mem, &h_last) != IDA_SUCCESS || !error_weights()) return 0;
    const std::vector<double>& w = w_buf;
    // At order 1 there is no y'' to go by. Within the first steps after a restart, though, the
    // step IDA took is the one chosen here for the restart, and it passed the error test: it is
    // the step to restart with again. That is the case when a second root falls within the first
    // step after a restart (the two identical TCSCs of the three-area system fire within a
    // nanosecond of each other): IDA's own first-step heuristic gave 3e-11 s there, then twenty
    // doubling steps with a Jacobian at nearly each. Later at order 1 (a solution with y'' = 0),
    // the step says nothing about the new mode, and IDA's heuristic starts it.
    if (IDAGetDky(mem, t, 2, work) != IDA_SUCCESS) {
      long steps = 0;
      return IDAGetNumSteps(mem, &steps) == IDA_SUCCESS && steps <= 2 ? std::fabs(h_last) : 0.0;
    }
    const double* d2 = N_VGetArrayPointer(work);
    double sum = 0;
    for (int i = 0; i < sys.size(); ++i) sum += (d2[i] * w[i]) * (d2[i] * w[i]);
    const double ypp = std::sqrt(sum / sys.size());
    const double h = ypp > 0 ? std::sqrt(0.5 / ypp) : h_last;  // h^2/2 ypp = 1/4
    return std::min(h, std::fabs(h_last));
  }

  std::string residual_summary(double t) const {
    auto rep = sys.residual_report(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), 5);
    return rep.str(5);
  }

  // IDAReInit zeroes IDA's counters, so they are banked before every re-initialisation.
  void collect_stats() {
    long v = 0;
    IDAGetNumSteps(mem, &v);
    stats.steps += v;
    IDAGetNumResEvals(mem, &v);
    stats.residual_evals += v;
    IDAGetNumJacEvals(mem, &v);
    stats.jacobian_evals += v;
    IDAGetNumLinSolvSetups(mem, &v);
    stats.linear_setups += v;
    IDAGetNumNonlinSolvIters(mem, &v);
    stats.nonlinear_iters += v;
    IDAGetNumErrTestFails(mem, &v);
    stats.error_test_fails += v;
    IDAGetNumNonlinSolvConvFails(mem, &v);
    stats.nonlinear_conv_fails += v;
  }
};

Simulator::Simulator(System& system, SolverOptions options)
    : impl_(std::make_unique<Impl>(system, options)) {}
Simulator::~Simulator() = default;

std::string Simulator::make_consistent(double t, std::vector<double>& y, std::vector<double>& yp) {
  auto& m = *impl_;
  m.load(y, yp);
  try {
    m.init_ida(t);
  } catch (const std::exception& e) {
    return e.what();
  }
  std::string err = m.calc_ic(t, t + 1e-3);
  if (err.empty()) m.store(y, yp);
  return err;
}

RunResult Simulator::run(double t0, double t_end, std::vector<double>& yv, std::vector<double>& ypv,
                         const Observer& obs) {
  auto& m = *impl_;
  RunResult res;
  m.load(yv, ypv);
  try {
    m.init_ida(t0);
  } catch (const std::exception& e) {
    res.ok = false;
    res.message = e.what();
    return res;
  }
  m.stats = {};  // this run's counters only (IDA's are current since the (re)initialisation above)
  const double dt = m.opt.record_dt;
  const long n_rec = static_cast<long>(std::floor((t_end - t0) / dt + 1e-9));
  long k_rec = 1;
  auto record = [&](double t) {
    if (obs.record) obs.record(t, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp));
  };
  double t = t0;
  // One notion of "the same instant" for the record grid, timed events and roots: same_instant
  // (engine/instant.hpp). Timed events of all components within it are fired together.
  if (m.sys.settle_modes(t, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp))) {
    m.init_ida(t);
    const std::string err = m.calc_ic(t, t + 1e-3);
    if (!err.empty()) {
      res.ok = false;
      res.message = fmt::format("consistent initialisation at t = {:.6f} s failed: {}", t, err);
      return res;
    }
  }
  record(t0);
  double t_event = m.sys.next_event_time(t);
  std::vector<int> rootsfound(std::max(1, m.sys.num_roots()));
  // Per root function: the instant and direction it last fired (gather_roots).
  std::vector<double> fired_t(rootsfound.size(), std::nan(""));
  std::vector<int> fired_dir(rootsfound.size(), 0);
  std::vector<int> root_owners;  // components whose roots fired at this root return

  // After an event changed the equations: re-initialise, make consistent, re-check modes.
  std::vector<double> y_event(yv.size()), yp_event(ypv.size());
  // h_smooth: the first step for a continuous mode change (0: none, or not a root event).
  // claims_consistent: every changed component declared its mode change consistent
  // (Component::root_keeps_consistency); owners: the components whose roots fired.
  // A cheap restart, pending until IDA's first step after it succeeds. Its point needs no copy:
  // nothing restarts between it and that step, so y_event and root_owners still hold it.
  struct Speculative {
    bool pending = false;
    double te = 0, h_smooth = 0;
  } spec;
  auto restart = [&](double te, double h_smooth, bool claims_consistent,
                     const std::vector<int>* owners, bool allow_cheap = true) -> bool {
    bool relaxed = false, relaxed_kept = false;
    m.store(y_event, yp_event);
    double t_next = std::min({t_end, m.sys.next_event_time(te), t0 + (k_rec)*dt});
    if (t_next <= te) t_next = te + 1e-3;
    // An event whose every mode change is declared consistent (a valve, a limiter) leaves every
    // equation in place; the check evaluates a whole Jacobian, which at the three-area EMT case's
    // 1 300 valve events per second was a fifth as many Jacobians again as IDA's own.
    if (std::string iso = claims_consistent ? std::string() : m.empty_equations(te); !iso.empty()) {
      res.ok = false;
      res.t_reached = te;
      res.message = iso;
      return false;
    }
    // The consistent initialisation again from the pre-event point (after relaxing), full budget.
    auto solve_from_event = [&] {
      m.load(y_event, yp_event);
      m.init_ida(te);
      return m.calc_ic(te, t_next);
    };
    for (int pass = 0; pass < m.opt.max_mode_iterations; ++pass) {
      Impl::AfterEvent after{false, false};
      if (pass == 0 && (h_smooth > 0 || claims_consistent)) after = m.compare_residual(te);
      const bool unmoved = after.unmoved;
      const bool cheap = allow_cheap && m.opt.cheap_restarts && claims_consistent && after.no_worse;
      if (pass == 0 && claims_consistent && m.opt.cheap_restarts && allow_cheap)
        ++(cheap ? m.stats.cheap_restarts : m.stats.consistency_fallbacks);
      if (cheap) spec = {true, te, h_smooth};
      const bool warm = cheap && m.opt.warm_restarts && owners && m.warm_restart(te, *owners);
      if (!warm) m.init_ida(te);
      std::string err = cheap ? std::string() : m.calc_ic(te, t_next, pass == 0);
      // The first step from y'' before the event wherever y stayed continuous (the claim), with
      // or without the solve: IDACalcIC moves only algebraic y and differential y'.
      if (!warm && err.empty() && (unmoved || claims_consistent) && h_smooth > 0)
        m.check(IDASetInitStep(m.mem, h_smooth), "IDASetInitStep");
      // Staged recovery (after Dynawo): once, retry from the pre-event point with every
      // component in its most solvable mode, e.g. loads at constant impedance, and the full
      // budget (also when nothing relaxes: the first try had one pseudo-step only). The retry
      // starts from the pre-event point, as the first try at pass 0 did.
      if (!err.empty() && !relaxed) {
        relaxed = true;
        m.sys.relax_for_consistency(te, y_event.data(), yp_event.data());
        err = solve_from_event();
      }
      // Second stage: the relaxed point was found, but the modes its solution settled to (a load
      // back at constant power above Vth + hysteresis) have none. Relax again and keep that
      // point, its other modes as settled; the components leave the relaxed mode at the next
      // restart where their normal mode has a solution (Kundur PSS/E case, bolted faults at
      // buses 5 and 9: a load at 0.725 / 0.815 pu in the relaxed solution, none at constant P).
      if (!err.empty() && relaxed && pass > 0 && !relaxed_kept) {
        relaxed_kept = true;
        if (m.sys.relax_for_consistency(te, y_event.data(), yp_event.data())) {
          err = solve_from_event();
          if (err.empty()) return true;
        }
      }
      if (!err.empty()) {
        res.ok = false;
        res.t_reached = te;
        res.message =
            fmt::format("consistent initialisation after the event at t = {:.6f} s failed: {}\n{}",
                        te, err, m.residual_summary(te));
        return false;
      }
      // After a restart without the solve, y is where it was and only the owners' y' moved: no
      // other component's mode can have changed.
      const double* yy = N_VGetArrayPointer(m.y);
      const double* yyp = N_VGetArrayPointer(m.yp);
      const bool moved = cheap && owners ? m.sys.settle_modes(te, yy, yyp, *owners)
                                         : m.sys.settle_modes(te, yy, yyp);
      if (!moved) return true;
    }
    res.ok = false;
    res.t_reached = te;
    res.message = fmt::format("modes did not settle after the event at t = {:.6f} s ({} passes)",
                              te, m.opt.max_mode_iterations);
    return false;
  };

  // IDA runs one step per call (IDA_ONE_STEP) and the record instants inside a step are
  // interpolated here (IDAGetDky). In IDA_NORMAL mode every record instant inside a step split
  // IDA's root search over that step in two, each with an interpolation and a root-function
  // evaluation: on the Kundur fault case, where the steps are about the record interval, that was
  // a fifth of the run. The steps taken are the same (the first step after a (re)start still
  // goes by the next output, tout); IDA's own limit of steps between outputs, which counts per
  // call, is kept here.
  long steps_since_output = 0;
  auto interpolate_records = [&](double upto) {
    while (k_rec <= n_rec + 1) {
      const double t_rec = k_rec <= n_rec ? t0 + k_rec * dt : t_end;
      if (t_rec > upto || same_instant(t_rec, upto)) return;
      m.check(IDAGetDky(m.mem, t_rec, 0, m.y_rec), "IDAGetDky");
      m.check(IDAGetDky(m.mem, t_rec, 1, m.yp_rec), "IDAGetDky");
      if (obs.record) obs.record(t_rec, N_VGetArrayPointer(m.y_rec), N_VGetArrayPointer(m.yp_rec));
      if (obs.progress) obs.progress(t_rec);
      ++k_rec;
      steps_since_output = 0;
    }
  };

  try {
    while (t < t_end - 1e-12 * std::max(1.0, std::fabs(t_end))) {
      const double t_rec = k_rec <= n_rec ? t0 + k_rec * dt : t_end;
      const double t_stop = std::min(t_event, t_end);
      IDASetStopTime(m.mem, t_stop);
      const double tout = std::min(t_rec, t_stop);
      double tret = t;
      const int flag = IDASolve(m.mem, tout, &tret, m.y, m.yp, IDA_ONE_STEP);
      if (flag >= 0) {
        spec.pending = false;
        int order = 0;
        if (IDAGetLastOrder(m.mem, &order) == IDA_SUCCESS && order >= 0 && order <= 5)
          ++m.stats.steps_at_order[order];
        interpolate_records(tret);
      }
      if (flag == IDA_SUCCESS && ++steps_since_output >= m.opt.max_num_steps &&
          !same_instant(tret, k_rec <= n_rec ? t0 + k_rec * dt : t_end)) {
        res.ok = false;
        res.t_reached = tret;
        res.message = fmt::format(
            "IDA failed at t = {:.6f} s: IDA_TOO_MUCH_WORK, {} internal steps (max_num_steps) taken "
            "without reaching the next output at t = {:.6f} s{}; raise max_num_steps "
            "(simulation.max_num_steps in a case) or the step limit, or record less often; if the "
            "solution is running away instead, see the worst residual equations:\n{}",
            tret, m.opt.max_num_steps, std::min(k_rec <= n_rec ? t0 + k_rec * dt : t_end, t_stop),
            m.opt.max_step > 0 ? fmt::format(" with max_step = {:g} s", m.opt.max_step) : "",
            m.residual_summary(tret));
        break;
      }
      if (flag < 0 && spec.pending) {
        // The cheap restart did not hold: again from its point, with the solve.
        spec.pending = false;
        --m.stats.cheap_restarts;
        ++m.stats.consistency_fallbacks;
        m.load(y_event, yp_event);
        t = spec.te;
        if (!restart(spec.te, spec.h_smooth, true, &root_owners, false)) break;
        continue;
      }
      if (flag < 0) {
        res.ok = false;
        res.t_reached = tret;
        const std::string local =
            flag == IDA_ERR_FAIL ? m.largest_local_errors(5) : std::string();
        res.message =
            fmt::format("IDA failed at t = {:.6f} s: {}{}\nworst residual equations:\n{}{}", tret,
                        flag_name(flag), m.last_error.empty() ? "" : " (" + m.last_error + ")",
                        m.residual_summary(tret),
                        local.empty() ? "" : "largest estimated local errors:\n" + local);
        break;
      }
      t = tret;
      const double t_rec_now = k_rec <= n_rec ? t0 + k_rec * dt : t_end;
      if (flag == IDA_ROOT_RETURN) {
        steps_since_output = 0;
        IDAGetRootInfo(m.mem, rootsfound.data());
        // A crossing gathered into the previous event (the same instant) is not fired twice:
        // IDA finds it again when its search restarts on the near side (a cold restart).
        bool fresh = false;
        for (size_t i = 0; i < rootsfound.size(); ++i) {
          if (rootsfound[i] != 0 && rootsfound[i] == fired_dir[i] && same_instant(t, fired_t[i]))
            rootsfound[i] = 0;
          fresh = fresh || rootsfound[i] != 0;
        }
        if (!fresh) continue;
        if (m.opt.warm_restarts) m.gather_roots(t, rootsfound);
        for (size_t i = 0; i < rootsfound.size(); ++i)
          if (rootsfound[i] != 0) fired_t[i] = t, fired_dir[i] = rootsfound[i];
        record(t);  // the state just before the jump
        m.residual_before_event(t);
        const double h_smooth = m.first_order_step(t);
        bool changed = false, consistent = true;
        root_owners.clear();
        for (int i = 0; i < m.sys.num_roots(); ++i)
          if (rootsfound[i] != 0) {
            const int owner = m.sys.root_owner(i);
            if (std::find(root_owners.begin(), root_owners.end(), owner) == root_owners.end())
              root_owners.push_back(owner);
            if (m.sys.on_root(i, rootsfound[i], t, N_VGetArrayPointer(m.y),
                              N_VGetArrayPointer(m.yp))) {
              changed = true;
              consistent = consistent && m.sys.root_keeps_consistency(i);
            }
          }
        ++m.stats.root_events;
        // A mode change may schedule a timed action (e.g. a valve firing a set delay later).
        t_event = m.sys.next_event_time(t);
        if (changed) {
          if (!restart(t, h_smooth, consistent, &root_owners)) break;
          record(t);
        }
        if (same_instant(t, t_rec_now)) ++k_rec;
        continue;
      }
      const bool at_rec = same_instant(t, t_rec_now);
      const bool at_event = same_instant(t, t_event);
      // At an event, stamp everything with the event instant exactly, so its rows are not smeared
      // by rounding of the record grid.
      if (at_event) t = t_event;
      if (at_rec) {
        record(t);
        if (obs.progress) obs.progress(t);
        ++k_rec;
        steps_since_output = 0;
      }
      if (at_event) {
        steps_since_output = 0;
        if (!at_rec) record(t);
        ++m.stats.time_events;
        const bool changed =
            m.sys.on_time_event(t, N_VGetArrayPointer(m.y), N_VGetArrayPointer(m.yp));
        t_event = m.sys.next_event_time(t);
        if (changed) {
          if (!restart(t, 0.0, false, nullptr)) break;
          record(t);
        }
      }
    }
  } catch (const std::exception& e) {
    // IDA refusing a re-initialisation is a solver failure like any other: report, keep results.
    res.ok = false;
    res.t_reached = t;
    res.message = fmt::format("solver failure at t = {:.6f} s: {}", t, e.what());
  }
  if (res.ok) res.t_reached = t;
  m.collect_stats();
  m.stats.factorised_entries = static_cast<long>(m.pat_src.size());
  m.stats.pattern_entries = m.sys.nnz();
  res.stats = m.stats;
  m.store(yv, ypv);
  return res;
}

}  // namespace tcsim::engine
