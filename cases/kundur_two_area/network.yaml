# Kundur two-area, four-machine system: network and load-flow dispatch.
# Kundur, Power System Stability and Control (1994), Example 12.6, Fig. E12.8.
# The book's numbers as reproduced by (full citations and a table in docs/data-sources.md)
#   [C] CRESYM/colib0.github.io pages/testCases/kundur_two_area_system/index.md (commit d56206b6)
#   [D] dynawo TwoAreas Network/Kundur1 Modelica
#   [O] OpenIPSL Examples/TwoAreas/Two_Areas_PSSE_AVR.mo
# Published load flows to compare with: [C] Tables 9/10 (Dynawo) and [O] (PSS/E initial values);
# tests/grid/test_kundur.cpp holds them and checks ours against them.
name: kundur_two_area
description: >
  Kundur Example 12.6 two-area system, 11 buses, 4 generators on 20/230 kV step-up transformers;
  area 1 (G1, G2) exports about 400 MW to area 2 (G3, G4) over the 220 km 7-8-9 double circuit.

base:
  s_mva: 100   # grid per-unit base [C]
  f_hz: 60     # [C][D]

buses:                   # generator terminals at 20 kV, network at 230 kV [C][D]
  - {id: "1",  v_kv: 20}
  - {id: "2",  v_kv: 20}
  - {id: "3",  v_kv: 20}
  - {id: "4",  v_kv: 20}
  - {id: "5",  v_kv: 230}
  - {id: "6",  v_kv: 230}
  - {id: "7",  v_kv: 230}
  - {id: "8",  v_kv: 230}
  - {id: "9",  v_kv: 230}
  - {id: "10", v_kv: 230}
  - {id: "11", v_kv: 230}

# Per km on 100 MVA, 230 kV: r = 0.0001, x = 0.001, b = 0.00175 pu/km (b = total charging) [C][D].
# Lengths from [D] Network.mo; 7-8 and 8-9 are double circuits [D][O] (the book's 220 km 7-9
# corridor with bus 8 at its middle).
lines:
  - {id: L5_6,   from: "5",  to: "6",  length_km: 25,  r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175, circuits: 1}
  - {id: L6_7,   from: "6",  to: "7",  length_km: 10,  r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175, circuits: 1}
  - {id: L7_8,   from: "7",  to: "8",  length_km: 110, r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175, circuits: 2}
  - {id: L8_9,   from: "8",  to: "9",  length_km: 110, r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175, circuits: 2}
  - {id: L9_10,  from: "9",  to: "10", length_km: 10,  r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175, circuits: 1}
  - {id: L10_11, from: "10", to: "11", length_km: 25,  r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175, circuits: 1}

# Step-up transformers: 0 + j0.15 pu on 900 MVA (20/230 kV), off-nominal ratio 1.0 [C][D];
# connections G1 1-5, G2 2-6, G3 3-11, G4 4-10 [D]. The tap side (from) is the generator side.
# Windings (zero sequence only; the sources give none): the usual generator step-up connection,
# delta on the generator side, grounded wye on the 230 kV side.
transformers:
  - {id: T1_5,  from: "1", to: "5",  s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T2_6,  from: "2", to: "6",  s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T3_11, from: "3", to: "11", s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}
  - {id: T4_10, from: "4", to: "10", s_mva: 900, r_pu: 0.0, x_pu: 0.15, tap_pu: 1.0, from_winding: d, to_winding: yn}

shunts:                  # capacitor banks, Mvar at 1 pu [C] Table 8 (Qc)
  - {id: C7, bus: "7", q_mvar: 200}
  - {id: C9, bus: "9", q_mvar: 350}

# Book loads: P constant current, Q constant impedance in dynamics; the book's load flow holds
# them at constant PQ with constant-Z capacitors [C]. The dynamic cases set p_model/q_model.
loads:
  - {id: LD7, bus: "7", p_mw: 967,  q_mvar: 100}   # [C] Table 8
  - {id: LD9, bus: "9", p_mw: 1767, q_mvar: 100}   # [C] Table 8

# Dispatch [C] Table 10 "Kundur reference" (the book's Example 12.6 values): G1, G2, G4 at
# 700 MW; G3 balances (book: 719 MW) at 1.03∠-6.8°, the angle reference of the book's table.
generators:
  - {id: G1, bus: "1", p_mw: 700, v_pu: 1.03}                              # book: Q 185, 1.03∠20.2
  - {id: G2, bus: "2", p_mw: 700, v_pu: 1.01}                              # book: Q 235, 1.01∠10.5
  - {id: G3, bus: "3", p_mw: 719, v_pu: 1.03, slack: true, angle_deg: -6.8} # book: Q 176; p_mw unused at the slack
  - {id: G4, bus: "4", p_mw: 700, v_pu: 1.01}                              # book: Q 202, 1.01∠-17.0

simulation:
  t_end: 10          # s; the network file alone runs only the power flow
  formulation: phasor

record:
  dt: 0.01           # s
