# Nonlinear third-order discrete plant of Rai, Gokaraju & Faried 2013, §II-C (Fig. 2–4):
# the first bench of the adaptive pole-shift controller (src/control). Run: tcsim run <this file>.
#
#   A(z^-1) y(t) = B(z^-1) u_act(t) + e(t),  Ts = 0.1 s
#   A = (1 + 0.8 z^-1)(1 - 1.4 z^-1 + 1.13 z^-2) = 1 - 0.6 z^-1 + 0.01 z^-2 + 0.904 z^-3
#       open-loop poles -0.8 and 0.7 +- j0.8 (|0.7 +- j0.8| = 1.063: unstable)
#   B = 2.0 z^-1 + 1.2 z^-2 + 0.4 z^-3  -- OUR CHOICE: the paper only draws B in Fig. 2.
#       Zeros -0.3 +- j0.332 (minimum phase). DC gain B(1)/A(1) = 3.6/1.314 = 2.74, well above
#       1/0.55 = 1.82, so y = +-1 is held with u = +-0.365, inside the +-0.55 saturation.
#   u_act = slew-limit(saturate(u, +-0.55), 0.8 units/s); e white Gaussian, 1 % (sigma 0.01)
#   reference: square wave +-1, period 20 s.
name: third_order_plant
description: Rai et al. 2013 II-C nonlinear third-order plant under adaptive pole-shift control
simulation:
  t_end: 120
  seed: 1
plant:
  Ts_s: 0.1
  a: [-0.6, 0.01, 0.904]
  b: [2.0, 1.2, 0.4]
  u_sat: 0.55
  slew_per_s: 0.8
  noise_std: 0.01
  ref_amplitude: 1.0
  ref_period_s: 20
controllers:
  - id: ps
    type: pole_shift
    input: plant.y
    actuator: plant.u
    pole_shift:
      Ts_s: 0.1
      rls:                      # ARMA(3, 3, 2), nd = 1, constrained extended RLS (eq. 2-8)
        na: 3
        nb: 3
        nc: 2
        nd: 1
        p0: 1000
        forgetting: fixed
        lambda: 0.98
        constrained: true
        beta0: 0.10
      alpha_search: exact       # or nelder_mead (the paper's)
      mu: 0.3
      alpha_ss: 0.6
      stability_margin: 0.02
      u_min: -0.55              # the controller knows the actuator's limits ...
      u_max: 0.55
      du_max_per_s: 0.8         # ... including its slew rate
      dither: 0.01              # PRBS amplitude
      warmup_s: 2.0             # identification only before closing the loop
      reference_mode: servo     # F u = -G y + T(alpha) y_r, T = A(alpha)/B(1)

record:
  signals: [plant.*, ctrl.ps.alpha, ctrl.ps.a*, ctrl.ps.b*, ctrl.ps.u, ctrl.ps.y_hat]
