# Modified IEEE 12-bus FACTS test system of Rai, Gokaraju & Faried, "Adaptive Control Using
# Constrained RLS and Dynamic Pole-Shift Technique for TCSCs", IEEE Trans. Power Delivery 28(3),
# 2013 [R], §V-B, Fig. 6, Tables IV and V. The system itself is that of Jiang, Annakkage & Gole,
# "A platform for validation of FACTS models", IEEE Trans. Power Delivery 21(1), 2006 [J]
# ([R]'s reference [21]).
#
# THIS SYSTEM IS A RECONSTRUCTION. [J]'s data tables are not available to us, and [R] prints
# only its one-line diagram (Fig. 6, not available either) and the facts below. What we have:
#   [R] §V-B: three areas, area 1 mainly generation, area 3 the load centre, area 2 one generator;
#       G1 (an infinite bus in [J]) replaced by a classical machine with H = 20 s; G2 and G3 hydro,
#       G4 thermal, 7th-order machines; a TCSC near bus 7 on line 7-8 giving 0.15 pu of the
#       line's impedance as series compensation in steady state; the 7-8 flow is the controller
#       input; three lightly damped inter-area modes, 1.12 Hz (3.30 %), 0.85 Hz (1.07 %),
#       0.75 Hz (7.17 %). [R] Appendix: the exciter (ST1A), steam governor/turbine, TCSC and
#       machine data of its three-area system, which we reuse where stated.
#   [P] a public PowerWorld rebuild of the system (a student N-1 study, repository
#       ckgardner25/12-Bus_N-1_Contingency-Correction_Study-PowerWorld, commit 318c213; its own
#       source a scribd copy of the 12-bus data, not retrievable): bus voltage levels, branch
#       list (which branches are lines, which transformers), the dispatch (G at bus 9 68.31 MW as
#       PowerWorld's slack, bus 10 585 MW, bus 11 250 MW, bus 12 474 MW), a 40 Mvar capacitor at
#       bus 5, the 500 MVA limit of transformer 6-12, and a base-case voltage profile read from a
#       screenshot (buses 1-8: 0.995, 0.989, 1.058, 1.110, 1.114, 0.994, 1.063, 1.081 pu; 9-12:
#       1.0). [P] is NOT [J]'s published data (its README quotes other voltages than its
#       screenshot: it holds several states of the student model).
# Reconstructed (our choices, each stated where it is made below): line lengths and per-km data,
# transformer reactances, the loads (buses, P, Q and dynamic model), machine ratings, machine
# data of the hydro units, the HYGOV data, the TCSC module's C and L.
# Bus numbering and generator placement follow [P]: G1 bus 9 (15.5 kV), G2 bus 10 (15.5 kV),
# G3 bus 11 (18 kV), G4 bus 12 (13.8 kV). Areas (our reading of [R] §V-B with [P]'s branches):
#   area 1 (generation): buses 1, 2, 7, 9, 10 - G1, G2;
#   area 2 (one generator): buses 3, 8, 11 - G3, joined to area 1 by the 345 kV line 7-8;
#   area 3 (load centre): buses 4, 5, 6, 12 - G4, joined to area 1 by 1-6 and 2-5 (230 kV) and
#   to area 2 by the two 345/230 kV transformers 3-4.
#
# Electromechanical modes of this file (tcsim eig; 4 machines, so 3 rotor modes) beside [R] §V-B:
#   [R] (no mode shapes given)   reconstruction (sigma 1/s, f Hz, zeta %)     led by (speed)
#   1.12 Hz  3.30 %              -0.3373  1.1195 Hz  4.79 %                    G3 (area 2) against the rest
#   0.85 Hz  1.07 %              -0.0855  0.8591 Hz  1.58 %                    G2 against G1 (area 1)
#   0.75 Hz  7.17 %              -0.0775  0.7480 Hz  1.65 %                    G4 (area 3) against G1
# Frequencies within 1 %; the 0.75 Hz mode is far less damped than [R]'s 7.17 % (no data [R]
# leaves open moved it much: it is G4's own mode, damped by its rotor windings and ST1A).
# How they were placed (tcsim eig sweeps, each change one physically plausible value):
#   line 1-2 100 -> 160 km moves the G2 mode 0.96 -> 0.86 Hz; G3 H 3.5 -> 4.0 s (the top of
#   Kundur's 2-4 s hydro range) and its step-up 0.15 -> 0.20 pu (the top of the usual 0.10-0.20)
#   move the G3 mode 1.23 -> 1.12 Hz; line 1-6 300 -> 200 km with G4 at 600 MVA gives 0.75 Hz.
#   G4 at 500 MVA (474 MW, 95 % of rating) loses synchronism in case B (200 ms bolted fault at
#   its high-voltage bus 6); at 600 MVA (0.79 of rating, the 0.85 power factor rating of a
#   thermal unit rounded up) case B rides through with a first swing of ~130° against G1.
#
# This file is the base case of A, B and C (Table IV), no disturbance: run alone it holds flat.
name: ieee12
description: >
  Modified IEEE 12-bus system (Jiang-Annakkage-Gole 2006, as used by Rai-Gokaraju-Faried 2013
  §V-B), RECONSTRUCTED: topology, voltage levels and dispatch of a public PowerWorld rebuild,
  G1 classical (H = 20 s), G2/G3 hydro, G4 thermal, TCSC at bus 7 on the 345 kV line 7-8;
  no disturbance.

base:
  s_mva: 100   # system base; Z_base 529 Ω at 230 kV, 1190.25 Ω at 345 kV
  f_hz: 60     # [J] is a North American (Manitoba HVDC Research Centre) system; [R] TCSC data at 60 Hz

buses:                       # nominal kV [P]; area as in the header
  - {id: "1",  v_kv: 230}    # area 1
  - {id: "2",  v_kv: 230}    # area 1, load
  - {id: "3",  v_kv: 345}    # area 2, load
  - {id: "4",  v_kv: 230}    # area 3, load
  - {id: "5",  v_kv: 230}    # area 3, load, 40 Mvar capacitor [P]
  - {id: "6",  v_kv: 230}    # area 3, load
  - {id: "7",  v_kv: 345}    # area 1, 345 kV side of 1-7; TCSC terminal
  - {id: "7a", v_kv: 345}    # TCSC - L7_8 junction (ours, as the three-area case's 7a)
  - {id: "8",  v_kv: 345}    # area 2
  - {id: "9",  v_kv: 15.5}   # G1 terminal
  - {id: "10", v_kv: 15.5}   # G2 terminal
  - {id: "11", v_kv: 18.0}   # G3 terminal
  - {id: "12", v_kv: 13.8}   # G4 terminal

# Line data (reconstruction): the typical overhead-line parameters of Kundur, Power System
# Stability and Control, 1994, Table 6.1 [K]:
#   230 kV: r 0.050 Ω/km, x 0.488 Ω/km, b 3.371 µS/km -> 9.4518e-5, 9.2250e-4, 1.7833e-3 pu/km
#   345 kV: r 0.037 Ω/km, x 0.367 Ω/km, b 4.518 µS/km -> 3.1086e-5, 3.0834e-4, 5.3776e-3 pu/km
# Lengths: not known to us ([J]'s tables); see each line. Nominal pi sections.
lines:
  - {id: L1_2, from: "1", to: "2", length_km: 160, r_pu_per_km: 9.4518e-5, x_pu_per_km: 9.2250e-4, b_pu_per_km: 1.7833e-3}
  - {id: L1_6, from: "1", to: "6", length_km: 200, r_pu_per_km: 9.4518e-5, x_pu_per_km: 9.2250e-4, b_pu_per_km: 1.7833e-3}
  - {id: L2_5, from: "2", to: "5", length_km: 300, r_pu_per_km: 9.4518e-5, x_pu_per_km: 9.2250e-4, b_pu_per_km: 1.7833e-3}
  # Line 4-5 must be longer than 100 km: [R] Table IV case C faults it 100 km from bus 4.
  - {id: L4_5, from: "4", to: "5", length_km: 300, r_pu_per_km: 9.4518e-5, x_pu_per_km: 9.2250e-4, b_pu_per_km: 1.7833e-3}
  - {id: L4_6, from: "4", to: "6", length_km: 300, r_pu_per_km: 9.4518e-5, x_pu_per_km: 9.2250e-4, b_pu_per_km: 1.7833e-3}
  # The 345 kV tie 7-8 (area 1 - area 2), from the TCSC's far terminal 7a.
  - {id: L7_8, from: "7a", to: "8", length_km: 400, r_pu_per_km: 3.1086e-5, x_pu_per_km: 3.0834e-4, b_pu_per_km: 5.3776e-3}

# TCSC [R] §V-B: "placed near bus 7 between line 7-8", steady-state compensation "0.15 p.u. of
# the total line impedance", read as 15 % of line 7-8's series reactance: X = 0.15 x 0.367 Ω/km
# x 400 km = 22.02 Ω at kB_ref = 1.75 ([R] Appendix, the three-area module's set-point), so
# X_C = 12.583 Ω. [R] gives C, L only for the three-area module (87.76 µF, 12.8 mH, X_C 30.23 Ω,
# λ = sqrt(X_C/X_L) = 2.503); we scale both by the same impedance factor 12.583/30.23 so that the
# module has the same λ, i.e. the same kB(α) curve and resonance (docs/tcsc.md):
# C = 87.76 µF / 0.41624 = 210.81 µF, L = 12.8 mH x 0.41624 = 5.3286 mH. PI Kp 10, Tc 0.05 s
# [R] Appendix; lags and limits the documented defaults.
tcscs:
  - {id: TCSC7, from: "7", to: "7a", c_uf: 210.81, l_mh: 5.3286, kb_ref: 1.75, control: {Kp: 10, Tc_s: 0.05}}

# Transformers [P]'s list; reactances on their own MVA base (reconstruction: [P] gives only 6-12's
# 500 MVA limit). Step-ups 0.15 pu on the unit's rating, as Kundur's two-area step-ups [K, Ex. 12.6];
# network transformers 0.10 pu, a typical autotransformer value. Windings (zero sequence, case A):
# step-ups delta on the generator side, grounded wye on the network side; the autotransformers
# 1-7, 3-4 and the 345/345 kV 8-3 (in [J] likely a phase-shifter or regulating transformer; here
# ratio 1, no shift) grounded wye on both sides. From = the side [P] names first.
transformers:
  - {id: T9_1,  from: "9",  to: "1",  s_mva: 1000, x_pu: 0.15, from_winding: d,  to_winding: yn}
  - {id: T2_10, from: "2",  to: "10", s_mva: 650,  x_pu: 0.15, from_winding: yn, to_winding: d}
  - {id: T3_11, from: "3",  to: "11", s_mva: 300,  x_pu: 0.20, from_winding: yn, to_winding: d}
  - {id: T6_12, from: "6",  to: "12", s_mva: 600,  x_pu: 0.15, from_winding: yn, to_winding: d}
  - {id: T1_7,  from: "1",  to: "7",  s_mva: 1000, x_pu: 0.10}
  - {id: T8_3,  from: "8",  to: "3",  s_mva: 1000, x_pu: 0.10}
  - {id: T3_4,  from: "3",  to: "4",  s_mva: 500,  x_pu: 0.10}   # [P] ckt 2
  - {id: T4_3,  from: "4",  to: "3",  s_mva: 500,  x_pu: 0.10}   # [P] ckt 1

shunts:
  - {id: C5, bus: "5", q_mvar: 40}   # [P] README: the existing 40 Mvar capacitor at bus 5

# Loads (reconstruction): [P] lists no loads. On the buses without generation, area 3 the load
# centre ([R] §V-B): 2 (area 1), 3 (area 2), 4, 5, 6 (area 3); sized so that with the scheduled
# G2, G3, G4 the slack G1 gives about [P]'s 68.31 MW (1359 MW in all).
# Dynamics: P constant current, Q constant impedance (Kundur's choice in Example 12.6 [K]).
# Q = 0.2 P (power factor 0.98): in a first trial with 0.9 (Q = 0.484 P) buses 3, 4, 5, 8 fall to 0.88-0.91 pu and
# G3 runs at 226 Mvar on 300 MVA. Resulting profile (tcsim powerflow) against [P]'s screenshot,
# buses 1-8: 1.009/0.995, 0.989/0.989, 0.974/1.058, 0.972/1.110, 1.026/1.114, 0.985/0.994,
# 1.018/1.063, 0.980/1.081 pu; slack G1 70.1 MW against [P]'s 68.31. Buses 1, 2, 6 agree within
# 0.015 pu; [P]'s 1.11 pu at buses 4, 5 is outside any normal operating band and we do not chase
# it (it would take a reactive surplus in area 3 that [P] does not document).
loads:
  - {id: LD2, bus: "2", p_mw: 276, q_mvar: 55.2, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD3, bus: "3", p_mw: 302, q_mvar: 60.4, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD4, bus: "4", p_mw: 302, q_mvar: 60.4, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD5, bus: "5", p_mw: 99, q_mvar: 19.8,  p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD6, bus: "6", p_mw: 380, q_mvar: 76.0, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}

# Dispatch [P]: G2 585 MW, G3 250 MW, G4 474 MW; G1 the slack (68.31 MW in [P]); terminal
# voltages 1.0 pu ([P]'s profile for buses 9-12).
# Exciters [R] Appendix (its only exciter data): ST1A, TR 0.01 s, TC 1 s, TB 10 s, KA 50,
# VMAX/VMIN ±9 pu (VA and VR; TA not given: 0), on G2, G3, G4.
# Steam governor/turbine [R] Appendix (its only governor data), on G4.
# HYGOV (G2, G3; [R] gives no hydro data): the documented defaults (docs/case-format.md), the
# typical values of the PSS/E / PowerWorld HYGOV model (R 0.04, r 0.3, Tr 5 s, Tf 0.05 s, Tg 0.5 s,
# Tw 1 s, At 1.2, Dturb 0.5, qNL 0.08).
generators:
  # G1: [J]'s infinite bus, a classical machine with H = 20 s in [R] §V-B. Rating (not given):
  # 1000 MVA, X'd 0.3 pu on it, D = 0; no governor (constant Pm).
  - id: G1
    bus: "9"
    p_mw: 68.31        # [P]; not used at the slack
    v_pu: 1.0
    slack: true
    angle_deg: 0
    machine_classical: {S_mva: 1000, V_kv: 15.5, H_s: 20, D_pu: 0, Xd_p_pu: 0.3, Ra_pu: 0}
  # G2, G3 hydro ([R] §V-B): salient-pole data (reconstruction) inside the ranges of Kundur's
  # table of typical standard parameters for hydraulic units [K, §4.3]: Xd 1.0, Xq 0.65, Xl 0.15,
  # X'd 0.3, X''d 0.25, X''q 0.25, T'd0 5 s, T''d0 0.04 s, T''q0 0.05 s; the 7th-order model has
  # two q windings where a salient pole has one damper: X'q 0.6 (close to Xq) with T'q0 0.2 s
  # makes the first nearly inert. Ra 0.0025. H 3.5 s on the rating (Kundur's range for hydro
  # units, 2-4 s); saturation not modelled (Asat 0), salient (saturate_q false). Ratings: the
  # output at 0.9 power factor, rounded: G2 650 MVA, G3 300 MVA.
  - id: G2
    bus: "10"
    p_mw: 585          # [P]
    v_pu: 1.0
    machine: {S_mva: 650, V_kv: 15.5, H_s: 3.5, D_pu: 0, Ra_pu: 0.0025,
              Xd_pu: 1.0, Xq_pu: 0.65, Xl_pu: 0.15, Xd_p_pu: 0.3, Xq_p_pu: 0.6,
              Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 5.0, Tq0_p_s: 0.2,
              Td0_pp_s: 0.04, Tq0_pp_s: 0.05, Asat: 0, saturate_q: false}
    exciter_st1a: &st1a {KA: 50, TR_s: 0.01, TA_s: 0, TC_s: 1, TB_s: 10,
                         VAmax_pu: 9, VAmin_pu: -9, VRmax_pu: 9, VRmin_pu: -9}
    governor_hydro: &hygov {R_pu: 0.04, r_pu: 0.3, Tr_s: 5.0, Tf_s: 0.05, Tg_s: 0.5, VELM_pu_s: 0.2,
                            Gmax_pu: 1.0, Gmin_pu: 0.0, Tw_s: 1.0, At_pu: 1.2, Dturb_pu: 0.5,
                            qNL_pu: 0.08, Hdam_pu: 1.0}
  - id: G3
    bus: "11"
    p_mw: 250          # [P]
    v_pu: 1.0
    machine: {S_mva: 300, V_kv: 18.0, H_s: 4.0, D_pu: 0, Ra_pu: 0.0025,
              Xd_pu: 1.0, Xq_pu: 0.65, Xl_pu: 0.15, Xd_p_pu: 0.3, Xq_p_pu: 0.6,
              Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 5.0, Tq0_p_s: 0.2,
              Td0_pp_s: 0.04, Tq0_pp_s: 0.05, Asat: 0, saturate_q: false}
    exciter_st1a: *st1a
    governor_hydro: *hygov
  # G4 thermal ([R] §V-B): [R] Appendix machine data (its three-area units, Kundur's round-rotor
  # set): ra 0.0025, xl 0.2, xd 1.8, xq 1.7, x'd 0.3, x'q 0.55, x''d = x''q = 0.25, T'd0 8 s,
  # T''d0 0.03 s, T'q0 0.4 s, T''q0 0.05 s, H 6.175 s (its G3, G4); no saturation. Rating 500 MVA
  # ([P]'s 500 MVA limit of its step-up 6-12), 13.8 kV [P].
  - id: G4
    bus: "12"
    p_mw: 474          # [P]
    v_pu: 1.0
    machine: {S_mva: 600, V_kv: 13.8, H_s: 6.175, D_pu: 0, Ra_pu: 0.0025,
              Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
              Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
              Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0}
    exciter_st1a: *st1a
    # [R] Appendix: GE mechanical-hydraulic, R 0.04, T1 0.1 s, T3 0.25 s; IEEE type 2 turbine K1 0,
    # K2 0.25, K3 0.25, K4 0.5, K5..K8 0, T4 0.42 s, T5 4.25 s, T6 0.72 s. Rate limits (typical,
    # not in [R]): opening 0.1 pu/s, closing -1 pu/s.
    governor_steam: {R_pu: 0.04, T1_s: 0.1, T2_s: 0, T3_s: 0.25, Uo_pu_s: 0.1, Uc_pu_s: -1.0,
                     Pmax_pu: 1.0, Pmin_pu: 0.0, T4_s: 0.42, T5_s: 4.25, T6_s: 0.72, T7_s: 0,
                     K1: 0.0, K2: 0.25, K3: 0.25, K4: 0.5, K5: 0, K6: 0, K7: 0, K8: 0}

# Supplementary damping controller `pod` on the TCSC ([R] §IV, §V-B): input the 7-8 flow
# (line.L7_8.p, at the TCSC side 7a), output dkB added to the module's boost reference. The type
# defaults to none; choose with --set controllers.pod.type=lead_lag|pole_shift. Units as the
# three-area case (assumed; [R] does not state them): input in MW (input_scale 100 turns the
# engine's pu on 100 MVA into MW), output dkB in per unit of boost, limited to ±0.5.
controllers:
  - id: pod
    type: none
    input: line.L7_8.p
    input_scale: 100
    actuator: tcsc.*.dkb
    # [R] gives lead-lag data only for the three-area system (its Appendix, simplex-optimised for
    # that system's case A: Tw 1 s, T1 = T3 = 0.17072 s, T2 = T4 = 3.2925 s, K 0.057) and says the
    # 12-bus lead-lag was tuned for disturbance B. Ours, tuned for case B by a coarse search
    # (tcsim run B.yaml over K in {±0.01 ... 0.1} and T1/T2 in {0.1/0.1, 0.17/3.29, 0.3/0.1,
    # 0.5/0.05}, the RMS of the 7-8 flow's oscillation over 4-10 s as the measure): Tw 1 s,
    # T1 = T3 = 0.5 s, T2 = T4 = 0.05 s, K 0.05 (RMS 40.6 MW against 43.3 MW uncontrolled; the
    # paper's three-area values give 43.7 MW). The module's authority is small here: 22 Ω of a
    # 147 Ω line, ±0.5 dkB = ±6.3 Ω, so no setting does much better.
    lead_lag: {K: 0.05, Tw_s: 1.0, T1_s: 0.5, T2_s: 0.05, T3_s: 0.5, T4_s: 0.05,
               u_min: -0.5, u_max: 0.5}
    # As the three-area case ([R] §II, §V-A): 10 Hz sampling, na = nb = 3, nc = 2, nd = 1,
    # constrained extended RLS (beta0 = 0.10), pole shift with minimum-variance alpha, PRBS dither,
    # y_r = 0.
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
  t_end: 10          # s, [R] §V-B (0-10 s window)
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
  # capacitance, whose voltages carry 0.1 atol / stray_g_pu (emt_bus.cpp). Remove both for the
  # undamped network at the phasor tolerances.
  emt:
    damping_r_over_x: 300
    rtol: 1.0e-5

record:
  dt: 0.01           # s
