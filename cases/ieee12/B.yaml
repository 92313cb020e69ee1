# RECONSTRUCTION: the modified IEEE 12-bus system of Rai, Gokaraju & Faried, IEEE Trans. Power
# Delivery 28(3), 2013 [R] §V-B (originally Jiang, Annakkage & Gole, IEEE Trans. Power Delivery
# 21(1), 2006 [J]), rebuilt without [J]'s data tables: voltage levels, branch list and dispatch of a
# public PowerWorld rebuild (repository ckgardner25/12-Bus_N-1_Contingency-Correction_Study-
# PowerWorld); line lengths and data, transformer reactances, loads, machine ratings, hydro machine
# and governor data and the TCSC C, L are our choices; see network.yaml for what and why.
# Case B [R] Table IV, §V-B: three-phase-to-ground faults at buses 3 and 6 together at t = 1 s,
# cleared after 200 ms, bolted, nothing tripped ("to excite the multi-mode oscillations").
extends: network.yaml
name: ieee12_B

disturbances:
  - {id: F3, type: bus_fault, bus: "3", phases: abcg, t_s: 1.0, duration_s: 0.2, r_pu: 0.0, x_pu: 0.0}
  - {id: F6, type: bus_fault, bus: "6", phases: abcg, t_s: 1.0, duration_s: 0.2, r_pu: 0.0, x_pu: 0.0}

simulation:
  t_end: 10   # s [R] §V-B
