# Kundur two-area system with detailed machines and constant field voltage (manual excitation),
# constant mechanical power, loads P constant-current and Q constant-impedance; no disturbance.
# Kundur (1994) Example 12.6. Machine data [C][D] (docs/data-sources.md): all
# four machines on 900 MVA, 20 kV; H = 6.5 s (G1, G2) and 6.175 s (G3, G4); saturation Asat 0.015,
# Bsat 9.6, psiT1 0.9; KD = 0. The area-2 block differs only in H_s.
# The book's modelling choices for this example (tcsim's defaults are power / exact):
#   mechanical_input: torque        - Kundur §12.5: the small-signal model of Example 12.6 holds the
#                                     mechanical torque constant (ΔT_m = 0), not the power;
#   parameter_conversion: classical - Kundur §4.2 eqs. 4.16-4.23: the book derives the fundamental
#                                     parameters of its examples with the classical approximations
#                                     (L_fd = 0.1067 here; the exact conversion gives 0.1123).
extends: network.yaml
name: kundur_manual_excitation

generators:
  - id: G1
    machine: &area1 {S_mva: 900, V_kv: 20, H_s: 6.5, D_pu: 0, Ra_pu: 0.0025,
                     Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
                     Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
                     Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0.015, Bsat: 9.6, psiT1_pu: 0.9,
                     mechanical_input: torque, parameter_conversion: classical}
  - id: G2
    machine: *area1
  - id: G3
    machine: &area2 {S_mva: 900, V_kv: 20, H_s: 6.175, D_pu: 0, Ra_pu: 0.0025,
                     Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3, Xq_p_pu: 0.55,
                     Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4,
                     Td0_pp_s: 0.03, Tq0_pp_s: 0.05, Asat: 0.015, Bsat: 9.6, psiT1_pu: 0.9,
                     mechanical_input: torque, parameter_conversion: classical}
  - id: G4
    machine: *area2

# Book dynamics: P constant current, Q constant impedance (Kundur Example 12.6).
loads:
  - {id: LD7, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}
  - {id: LD9, p_model: {i: 1, p: 0}, q_model: {z: 1, p: 0}}

simulation:
  t_end: 20
  rtol: 1.0e-6
  atol: 1.0e-8

record:
  dt: 0.01
