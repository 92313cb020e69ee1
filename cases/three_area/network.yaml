# Three-area, six-machine test system of Rai, Gokaraju & Faried, "Adaptive Control Using
# Constrained RLS and Dynamic Pole-Shift Technique for TCSCs", IEEE Trans. Power Delivery 28(3),
# 2013 [R]: Section III, Table I (modes), Tables II/III (cases A-E), Appendix (machine data).
#
# THIS SYSTEM IS A RECONSTRUCTION. The paper's one-line diagram (its Fig. 5) is not available to
# us; [R] gives the machine data, the dispatch, the loads and shunts of buses 7, 9 and 14, the line
# r and x per km, the 400 km 7-9 corridor with its 50 % compensation, and the resulting flows and
# modes, but not the topology of area 3, the other line lengths or the line charging.
# Reconstructed (our choices, each stated where it is made below):
#   - areas 1 and 2 are Kundur's two-area system (Kundur, Power System Stability and Control,
#     1994, Example 12.6) [K]: [R]'s generator data are Kundur's, and its line r, x per km are
#     Kundur's 0.0001/0.001 pu/km on 100 MVA, 230 kV written in ohms;
#   - Kundur's 220 km 7-8-9 tie becomes one 400 km double circuit 7-9 (bus 8 removed), [R] III;
#   - area 3 copies the layout of a Kundur area (two 20/230 kV step-ups, 25 km + 10 km lines to
#     its load bus 14, the 10 km 16-14 line doubled) and is joined to bus 7 by an 80 km
#     double-circuit tie. Area 2 is fed through 7-9 alone, which is what makes the 7-9 flows of
#     [R] Table II (415, 220, -180 MW) follow from the area-2 balance of Table III (1800, 1600,
#     1200 MW against G3 + G4 = 1420 MW, plus losses). The tie length was chosen to put the
#     area-1-vs-area-3 inter-area mode near [R] Table I's 0.78 Hz (see the note at the tie);
#   - the TCSC modules sit at bus 7 (7-7a, 7-7b), the fixed 25 % lumped in each line;
#   - line charging: Kundur's 0.00175 pu/km on every line (not given in [R]);
#   - loads P constant current, Q constant impedance in dynamics (Kundur's choice; [R] is silent);
#   - governor rate limits (not in [R]): opening 0.1 pu/s, closing -1 pu/s, typical values.
#
# Rotor-angle modes of this file (tcsim eig) beside [R] Table I (sigma 1/s, omega rad/s, f Hz, zeta %):
#   mode                 [R] Table I                     reconstruction            speed mode shape
#   local, area 3        -0.5840 7.6616 1.2194  7.60     -0.5350 7.5770 1.2059 7.04  G6 against G5
#   local, area 2        -0.5767 6.8333 1.0876  8.41     -0.5318 6.7813 1.0793 7.82  G4 against G3
#   local, area 1        -0.7099 6.6681 1.0613 10.59     -0.5303 6.6572 1.0595 7.94  G2 against G1
#   inter-area 1         -0.1730 4.9093 0.7813  3.52     -0.0948 4.9313 0.7848 1.92  G1, G2 against G5, G6
#   inter-area 2         -0.8353 2.9503 0.4696 27.24     -0.0530 3.1995 0.5092 1.66  G3, G4 (areas 1, 3 weak)
# Inter-area 2 differs in damping and shape: see the note at the loads.
#
# This file is the base loading of cases A, B and E (Table III first row), with the dynamic
# machine models, and no disturbance: run alone it must hold flat. A.yaml ... E.yaml extend it.
name: three_area
description: >
  Rai-Gokaraju-Faried (2013) three-area six-machine system, RECONSTRUCTED: Kundur areas 1 and 2
  with a 400 km 50 %-compensated (25 % fixed + 25 % TCSC) double-circuit 7-9 tie, area 3 (G5, G6,
  load bus 14) on bus 7's side; loading of cases A/B/E; no disturbance.

base:
  s_mva: 100   # system base, as Kundur [K]; Z_base = 230² / 100 = 529 Ω at 230 kV
  f_hz: 60     # [R] Appendix (TCSC data at 60 Hz)

# Bus numbers 1-11 (without 8) are Kundur's [K]; 14 is [R]'s area-3 load bus. 12, 13 (G5, G6
# terminals), 15, 16 (area-3 230 kV buses) and 7a, 7b (between each TCSC module and its line)
# are our numbering (reconstruction).
buses:
  - {id: "1",  v_kv: 20}     # G1 terminal  (area 1) [K]
  - {id: "2",  v_kv: 20}     # G2 terminal  (area 1) [K]
  - {id: "3",  v_kv: 20}     # G3 terminal  (area 2) [K]
  - {id: "4",  v_kv: 20}     # G4 terminal  (area 2) [K]
  - {id: "5",  v_kv: 230}
  - {id: "6",  v_kv: 230}
  - {id: "7",  v_kv: 230}    # area-1 load bus; 7-9 corridor sending end
  - {id: "7a", v_kv: 230}    # TCSC_a - L7_9a junction (reconstruction: the TCSC sits at bus 7)
  - {id: "7b", v_kv: 230}    # TCSC_b - L7_9b junction
  - {id: "9",  v_kv: 230}    # area-2 load bus
  - {id: "10", v_kv: 230}
  - {id: "11", v_kv: 230}
  - {id: "12", v_kv: 20}     # G5 terminal  (area 3) reconstruction
  - {id: "13", v_kv: 20}     # G6 terminal  (area 3) reconstruction
  - {id: "14", v_kv: 230}    # area-3 load bus [R]
  - {id: "15", v_kv: 230}    # reconstruction (G5 high side, as Kundur's bus 5)
  - {id: "16", v_kv: 230}    # reconstruction (G6 high side, as Kundur's bus 6)

# Line data [R] Appendix: r = 0.053 Ω/km, x = 0.53 Ω/km at 230 kV. On 100 MVA:
#   r = 0.053 / 529 = 1.001890e-4 pu/km,  x = 0.53 / 529 = 1.001890e-3 pu/km
# (Kundur's 0.0001 / 0.001 pu/km [K], rounded in ohms by [R]). Charging is not in [R]: we take
# Kundur's b = 0.00175 pu/km (total, 3.31 µS/km) [K] on every line, the same conductor type.
# Nominal pi sections (no long-line correction, as [K]).
lines:
  # Area 1, Kundur [K] (lengths of Kundur's Fig. E12.8)
  - {id: L5_6,   from: "5",  to: "6",  length_km: 25, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1}
  - {id: L6_7,   from: "6",  to: "7",  length_km: 10, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1}
  # Area 2, Kundur [K]
  - {id: L9_10,  from: "9",  to: "10", length_km: 10, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1}
  - {id: L10_11, from: "10", to: "11", length_km: 25, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1}
  # The 7-9 corridor [R] III, V-A: 400 km, two circuits, each compensated 50 % of its 400 × 0.53 =
  # 212 Ω: 25 % (53 Ω) fixed capacitor lumped in the line (series_capacitor_pct) and 25 % by one
  # TCSC module at bus 7 (53 Ω ≈ kB_ref X_C = 1.75 × 30.23 Ω = 52.90 Ω, [R] Appendix: C = 87.76 µF,
  # X_C = 1 / (2π 60 × 87.76 µF)). Per circuit: x = 0.400756 pu, with the fixed capacitor
  # 0.300567 pu; with the TCSC 0.200562 pu. Flows at bus 7: line.L7_9a.p_mw + line.L7_9b.p_mw.
  # Power flow (tcsim powerflow): A/B/E 460 MW leave bus 7 and 413 MW reach bus 9; C 225/213;
  # D -180/-187. Table II's 415/220/-180 MW match the flow received at bus 9 (the area-2 balance);
  # at bus 7 the corridor's series loss (r = 0.053 Ω/km [R], ~47 MW at 415 MW) comes on top.
  - {id: L7_9a,  from: "7a", to: "9",  length_km: 400, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1, series_capacitor_pct: 25}
  - {id: L7_9b,  from: "7b", to: "9",  length_km: 400, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1, series_capacitor_pct: 25}
  # Area 3 (reconstruction): Kundur's area layout, 15-16 25 km, 16-14 10 km, but 16-14 is a
  # double circuit: it carries both machines' 1580 MW to bus 14, and as one circuit its reactive
  # loss (~240 Mvar) leaves bus 14 at 0.962 pu with Table III's C14 = 220 Mvar, outside [R]'s
  # 1 ± 0.03 pu; with two, 0.984 pu.
  - {id: L15_16, from: "15", to: "16", length_km: 25, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 1}
  - {id: L16_14, from: "16", to: "14", length_km: 10, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 2}
  # Area 3 - area 1 tie (reconstruction): 14-7, double circuit, 80 km. [R] gives no length. Area 3
  # must join on bus 7's side (see the header); the tie's length sets the area-1-vs-area-3 mode
  # (tcsim eig: 40 km 0.86 Hz, 60 km 0.82 Hz, 80 km 0.785 Hz, 100 km 0.75 Hz) and we chose 80 km
  # for [R] Table I's 0.7813 Hz inter-area mode 1; area 2 against areas 1 + 3 stays the slow
  # mode (Table I's 0.47 Hz mode 2) whatever the length.
  - {id: L14_7,  from: "14", to: "7",  length_km: 80, r_pu_per_km: 1.001890e-4, x_pu_per_km: 1.001890e-3, b_pu_per_km: 0.00175, circuits: 2}

# TCSC modules [R] Appendix: C = 87.76 µF, L = 12.8 mH, kB_ref = 1.75 (X = 1.75 × 30.23 Ω =
# 52.9 Ω = 25 % of a circuit's 212 Ω), PI Kp = 10, Tc = 0.05 s. One module per circuit at bus 7
# (reconstruction: [R] does not say at which end). Lags, firing-angle and dkB limits: the
# documented defaults (docs/tcsc.md), as [R] gives none.
tcscs:
  - {id: TCSC_a, from: "7", to: "7a", c_uf: 87.76, l_mh: 12.8, kb_ref: 1.75, control: {Kp: 10, Tc_s: 0.05}}
  - {id: TCSC_b, from: "7", to: "7b", c_uf: 87.76, l_mh: 12.8, kb_ref: 1.75, control: {Kp: 10, Tc_s: 0.05}}

# Step-up transformers 20/230 kV, 0 + j0.15 pu on 900 MVA, ratio 1.0 [K]; the same for G5, G6
# (reconstruction: [R] gives all six machines the same 900 MVA, 20 kV rating). From = generator side.
# Windings (for the unbalanced fault of case B; not in [R]): delta on the generator side, grounded
# wye on the 230 kV side, the usual step-up connection; machine X2, X0 and the lines' zero-sequence
# data take the documented defaults (X2 = (X''d + X''q)/2, X0 = Xl; R0, X0 = 3 R1, 3 X1, B0 = 0.6 B1).
transformers:
  - {id: T1_5,   from: "1",  to: "5",  s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T2_6,   from: "2",  to: "6",  s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T3_11,  from: "3",  to: "11", s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T4_10,  from: "4",  to: "10", s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T12_15, from: "12", to: "15", s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T13_16, from: "13", to: "16", s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}

# Shunt capacitors, Mvar at 1 pu: [R] Table III, cases A, B, E (C7, C9, C14 = -j350, -j500, -j220).
shunts:
  - {id: C7,  bus: "7",  q_mvar: 350}
  - {id: C9,  bus: "9",  q_mvar: 500}
  - {id: C14, bus: "14", q_mvar: 220}

# Loads [R] Table III, cases A, B, E. Dynamics: P constant current, Q constant impedance, as
# Kundur [K] (reconstruction: [R] does not say). The choice matters for inter-area mode 2:
# with these loads tcsim eig finds it at 0.51 Hz, 1.7 %, led by G3 and G4 with areas 1 and 3
# taking part only weakly (area 2 swings mostly against its own voltage-dependent load at bus 9);
# with constant-power P it becomes area 2 against areas 1 + 3 at 0.48 Hz, 37 % damping, close to
# [R] Table I's 0.4696 Hz, 27.24 %, but then the bolted 3-cycle fault of case A drives bus 9
# below 0.7 pu and G1 out of step. We keep Kundur's loads, with which all five cases ride through.
loads:
  - {id: LD7,  bus: "7",  p_mw: 1400, q_mvar: 100, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD9,  bus: "9",  p_mw: 1800, q_mvar: 100, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD14, bus: "14", p_mw: 1200, q_mvar: 100, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}

# Dispatch [R] Appendix "Generator Steady-State Data": G1 1.03∠0° (slack), G2 700 MW 1.01,
# G3 720 MW 1.01, G4 700 MW 1.01, G5 800 MW 1.02, G6 780 MW 1.01.
# Machines [R] Appendix: 900 MVA, 20 kV, ra 0.0025, xl 0.2, xd 1.8, xq 1.7, x'd 0.3, x'q 0.55,
# x''d = x''q = 0.25, T'd0 8 s, T''d0 0.03 s, T'q0 0.4 s, T''q0 0.05 s; H = 6.5 s (G1, G2),
# 6.175 s (G3, G4), 5.5 s (G5), 5 s (G6). [R] gives no saturation and no damping: Asat = 0, D = 0.
# Exciter [R] Appendix: IEEE ST1A, TR 0.01 s, TC 1 s, TB 10 s, KA 50, VMAX/VMIN ±9 pu (applied to
# both the regulator output VA and the field voltage VR; TA not given: 0).
# Governor [R] Appendix: GE mechanical-hydraulic, R 0.04, T1 0.1 s, T3 0.25 s; IEEE type 2 turbine
# K1 0, K2 0.25, K3 0.25, K4 0.5, K5..K8 0, T4 0.42 s, T5 4.25 s, T6 0.72 s. Rate limits
# (reconstruction, typical): opening 0.1 pu/s, closing -1 pu/s; valve 0..1 pu of 900 MVA.
# All six machines are steam units: [R] gives one governor/turbine and one exciter for all.
generators:
  - id: G1
    bus: "1"
    p_mw: 700          # not used at the slack
    v_pu: 1.03
    slack: true
    angle_deg: 0
    machine: &mach {S_mva: 900, V_kv: 20, H_s: 6.5, D_pu: 0, Ra_pu: 0.0025,
                    Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
                    Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
                    Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0}
    exciter_st1a: &st1a {KA: 50, TR_s: 0.01, TA_s: 0, TC_s: 1, TB_s: 10,
                         VAmax_pu: 9, VAmin_pu: -9, VRmax_pu: 9, VRmin_pu: -9}
    governor_steam: &gov {R_pu: 0.04, T1_s: 0.1, T2_s: 0, T3_s: 0.25, Uo_pu_s: 0.1, Uc_pu_s: -1.0,
                          Pmax_pu: 1.0, Pmin_pu: 0.0, T4_s: 0.42, T5_s: 4.25, T6_s: 0.72, T7_s: 0,
                          K1: 0.0, K2: 0.25, K3: 0.25, K4: 0.5, K5: 0, K6: 0, K7: 0, K8: 0}
  - id: G2
    bus: "2"
    p_mw: 700
    v_pu: 1.01
    machine: *mach
    exciter_st1a: *st1a
    governor_steam: *gov
  - id: G3
    bus: "3"
    p_mw: 720
    v_pu: 1.01
    machine: &mach2 {S_mva: 900, V_kv: 20, H_s: 6.175, D_pu: 0, Ra_pu: 0.0025,
                     Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
                     Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
                     Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0}
    exciter_st1a: *st1a
    governor_steam: *gov
  - id: G4
    bus: "4"
    p_mw: 700
    v_pu: 1.01
    machine: *mach2
    exciter_st1a: *st1a
    governor_steam: *gov
  - id: G5
    bus: "12"
    p_mw: 800
    v_pu: 1.02
    machine: {S_mva: 900, V_kv: 20, H_s: 5.5, D_pu: 0, Ra_pu: 0.0025,
              Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
              Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
              Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0}
    exciter_st1a: *st1a
    governor_steam: *gov
  - id: G6
    bus: "13"
    p_mw: 780
    v_pu: 1.01
    machine: {S_mva: 900, V_kv: 20, H_s: 5.0, D_pu: 0, Ra_pu: 0.0025,
              Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
              Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
              Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0}
    exciter_st1a: *st1a
    governor_steam: *gov

# Supplementary damping controller `pod` on both TCSC modules ([R] IV, V-A): input the 7-9 flow
# (both circuits, at bus 7), output dkB added to each module's boost reference. The type defaults
# to none (the uncontrolled system); choose with --set controllers.pod.type=lead_lag|pole_shift.
# Units (assumed; [R] does not state them): input in MW (input_scale 100 turns the engine's pu on
# 100 MVA into MW), output dkB in per unit of boost, limited to +-0.5 (the modules' own dkB clamp).
controllers:
  - id: pod
    type: none
    input: line.L7_9a.p + line.L7_9b.p
    input_scale: 100
    actuator: tcsc.*.dkb
    # [R] Appendix, "simplex-optimised" for disturbance A: Tw 1 s, T1 = T3 = 0.17072 s,
    # T2 = T4 = 3.2925 s, K 0.057.
    lead_lag: {K: 0.057, Tw_s: 1.0, T1_s: 0.17072, T2_s: 3.2925, T3_s: 0.17072, T4_s: 3.2925,
               u_min: -0.5, u_max: 0.5}
    # [R] II, V-A: 10 Hz sampling, na = nb = 3, nc = 2, nd = 1, constrained extended RLS
    # (beta0 = 0.10), pole shift with minimum-variance alpha (exact minimiser; the paper's
    # Nelder-Mead with alpha_search: nelder_mead), PRBS dither to keep the identifier excited,
    # y_r = 0 ([R] V-A: "the reference in (18) is set to zero").
    pole_shift:
      Ts_s: 0.1
      rls: {na: 3, nb: 3, nc: 2, nd: 1, p0: 1000, forgetting: fixed, lambda: 0.98, constrained: true, beta0: 0.10}
      alpha_search: exact
      mu: 0.01
      alpha_ss: 0.6
      u_min: -0.5
      u_max: 0.5
      dither: 0.005
      warmup_s: 1.0
      reference_mode: none

simulation:
  t_end: 20          # s, [R] V-A
  formulation: phasor
  rtol: 1.0e-6
  atol: 1.0e-8
  # With --set simulation.formulation=emt (our choices, not [R]'s: the paper's PSCAD network
  # data are not published). Damping resistors R_p = 300 X across every line section and
  # transformer leakage stand for the kHz losses the constant-parameter network lacks (their
  # fundamental-frequency loss is 1/300 of each branch's reactive power, less than a real
  # step-up's X/R of 40-60 would lose); EMT's own relative tolerance: on three-area A (3 s
  # through the fault) rtol 1e-5 stays within 8e-4 deg and 0.036 MW of rtol 1e-7 (docs/design.md,
  # "EMT step size"); 1e-4 (0.011 deg, 0.33 MW) puts up to 1e-3 pu of integration noise on the
  # 12-bus machines' terminal voltages. atol stays 1e-8: the terminals are nodes without
  # capacitance, whose voltages carry 0.1 atol / stray_g_pu (emt_bus.cpp). RC snubbers
  # R_s = 300 X (corner 10 f0) across every line section double the lines' damping above 600 Hz
  # at 1 % of R_s's loss at the fundamental: 14 % fewer steps, the start within 0.05 deg and
  # 0.3 MW and the fault's first 3 s within 0.06 deg, 0.94 MW and 0.0034 in kB of the run
  # without; stronger snubbers (R_s <= 100 X) change the TCSC's response to the fault (its kB
  # measured inductive after the clearing, then a 148-180 deg limit cycle), so they are not used
  # (docs/design.md, "Line snubbers"). Remove the three for the undamped network at the phasor
  # tolerances.
  emt:
    damping_r_over_x: 300
    snubber_r_over_x: 300
    rtol: 1.0e-5

record:
  dt: 0.01           # s
