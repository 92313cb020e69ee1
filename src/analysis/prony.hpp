// Prony analysis: fit x(t_k) ≈ Σ_i b_i z_i^k (z_i = e^{λ_i dt}) to a uniformly sampled signal,
// after Hauer, Demeure & Scharf, "Initial results in Prony analysis of power system response
// signals", IEEE Trans. Power Systems 5(1), 1990:
//   1. linear prediction x[k] = Σ_{j=1..L} a_j x[k-j] of order L ≥ M, solved by least squares
//      through the SVD of the data matrix truncated to rank M (Kumaresan & Tufts 1982), which
//      also selects the model order M (the number of exponentials) from the singular values;
//   2. roots z of z^L - a_1 z^{L-1} - ... - a_L; the M signal roots are the ones carrying the
//      most energy in a least-squares fit (the L - M extraneous roots carry almost none);
//   3. residues b_i by least squares on the Vandermonde matrix of the kept roots.
// The default root step is the matrix pencil instead (Hua & Sarkar, IEEE Trans. ASSP 38(5),
// 1990; same SVD, same order selection and step 3): on damped signals in noise it is markedly
// less sensitive to L. Two damped modes (0.5 Hz 5 %, 1.3 Hz 10 %, 1 % noise, 15 s at 20 Hz,
// 100 seeds), worst errors of the weaker mode: pencil 0.5 % in frequency and 0.4 points of
// damping for any L in N/10..N/3; linear prediction 8 % and 6.7 points at L = N/3, 0.7 % and
// 0.7 points at L = N/10.
// Order selection needs the window to end while the modes are still above the noise: a long
// noise-only tail raises the noise singular values (∝ sqrt(rows)) until a weak mode drowns.
// Also: resampling of a recorded series onto a uniform grid over a window.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "io/timeseries.hpp"

namespace tcsim::analysis {

struct UniformSignal {
  double t0 = 0, dt = 0;
  std::vector<double> x;  // x[k] at t0 + k dt
  double time(size_t k) const { return t0 + static_cast<double>(k) * dt; }
};

// Linear interpolation of (t, x) at t0, t0 + dt, ... ≤ t1 (+ round-off). t must be non-decreasing;
// repeated times (the recorder writes event instants twice, before and after the jump) are
// honoured: a grid point before the instant interpolates towards the pre-jump value, one at or
// after it starts from the post-jump value. dt ≤ 0 takes the median positive recorded step.
// Throws if the window is not inside the recording.
UniformSignal resample_uniform(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                               double dt = 0);
UniformSignal resample_uniform(const io::TimeSeries& ts, const std::string& column, double t0, double t1,
                               double dt = 0);

enum class PronyMethod {
  LinearPrediction,  // Hauer 1990 with the Kumaresan-Tufts rank-M least-squares predictor
  MatrixPencil,      // Hua & Sarkar 1990: roots from the shift invariance of the rank-M subspace
};

struct PronyOptions {
  PronyMethod method = PronyMethod::MatrixPencil;
  int order = 0;       // number of exponentials M; 0: choose from the singular values
  int max_order = 20;  // cap for the automatic choice
  // Automatic order: among the M ≤ max_order with σ_M > rel_tol σ_1, the one with the largest
  // gap σ_M / σ_{M+1} (the signal/noise edge of the data matrix spectrum).
  double rel_tol = 1e-4;
  // L (prediction order; pencil parameter: the Hankel matrix has L + 1 columns).
  // 0: N/3 capped at 100 for the pencil, N/10 (at least 2 max_order) for linear prediction.
  int prediction_order = 0;
};

struct PronyMode {
  double real = 0, imag = 0;  // λ = real + j imag (1/s, rad/s), imag ≥ 0 (one entry per pair)
  double freq_hz = 0;
  double damping_pct = 0;  // -100 real / |λ|
  // The mode's term is amplitude e^{real τ} cos(imag τ + phase) with τ = t - t0 (window start);
  // for a real mode phase is 0 or π.
  double amplitude = 0;
  double phase = 0;
  double energy = 0;  // Σ_k of the term squared over the window
};

struct PronyResult {
  std::vector<PronyMode> modes;  // by energy, largest first
  int order = 0;                 // number of exponentials kept (a pair counts 2)
  int prediction_order = 0;
  std::vector<double> singular_values;  // of the linear-prediction data matrix
  double snr_db = 0;                    // 20 log10(|x| / |x - fit|)
  double t0 = 0, dt = 0;
  std::vector<std::complex<double>> roots, residues;  // z_i and b_i
  double evaluate(double t) const;                    // the fitted model at time t
};

PronyResult prony(const std::vector<double>& x, double dt, const PronyOptions& opt = {}, double t0 = 0);
inline PronyResult prony(const UniformSignal& s, const PronyOptions& opt = {}) {
  return prony(s.x, s.dt, opt, s.t0);
}

}  // namespace tcsim::analysis
