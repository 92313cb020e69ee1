# Kundur two-area system with ST1A exciters and PSS (st1a_pss.yaml) and steam governors on all four machines,
# with the paper's governor/turbine data (Rai et al. 2013, Appendix): GE mechanical-hydraulic
# controls R = 0.04 pu, speed relay T1 = 0.1 s, gate servo T3 = 0.25 s; IEEE type 2 turbine
# K1 = 0, K2 = 0.25, K3 = 0.25, K4 = 0.5, K5..K8 = 0, T4 = 0.42 s, T5 = 4.25 s, T6 = 0.72 s.
# Rate limits are not given in the paper: opening 0.1 pu/s, closing 1 pu/s (typical values).
# A 100 MW load step at bus 7 at t = 1 s; the frequency settles at the droop line. (Without the
# PSS the governors push the inter-area mode unstable: tcsim eig finds -1.3 % damping.)
# The governors model turbine POWER, so this case (not one of the book's examples) keeps
# mechanical_input: power; the data conversion stays the book's (classical).
extends: st1a_pss.yaml
name: kundur_load_step_governors

generators:
  - {id: G1, machine: {mechanical_input: power}, governor_steam: &gov {R_pu: 0.04, T1_s: 0.1, T2_s: 0, T3_s: 0.25, Uo_pu_s: 0.1, Uc_pu_s: -1.0,
                                   Pmax_pu: 1.0, Pmin_pu: 0.0, T4_s: 0.42, T5_s: 4.25, T6_s: 0.72, T7_s: 0,
                                   K1: 0.0, K2: 0.25, K3: 0.25, K4: 0.5, K5: 0, K6: 0, K7: 0, K8: 0}}
  - {id: G2, machine: {mechanical_input: power}, governor_steam: *gov}
  - {id: G3, machine: {mechanical_input: power}, governor_steam: *gov}
  - {id: G4, machine: {mechanical_input: power}, governor_steam: *gov}

disturbances:
  - {id: LS7, type: load_step, load: LD7, t_s: 1.0, dp_mw: 100}

simulation:
  t_end: 60
