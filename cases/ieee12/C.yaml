# RECONSTRUCTION: the modified IEEE 12-bus system of Rai, Gokaraju & Faried, IEEE Trans. Power
# Delivery 28(3), 2013 [R] §V-B (originally Jiang, Annakkage & Gole, IEEE Trans. Power Delivery
# 21(1), 2006 [J]), rebuilt without [J]'s data tables: voltage levels, branch list and dispatch of a
# public PowerWorld rebuild (repository ckgardner25/12-Bus_N-1_Contingency-Correction_Study-
# PowerWorld); line lengths and data, transformer reactances, loads, machine ratings, hydro machine
# and governor data and the TCSC C, L are our choices; see network.yaml for what and why.
# Case C [R] Table IV: three-phase-to-ground fault 100 km from bus 4 on line 4-5 at t = 1 s,
# cleared by opening line 4-5 after 9 cycles ("delayed breaker operation", [R] §V-B): the fault
# lasts 9/60 s = 0.15 s and the line trips at that instant (both ends; the line stays open).
extends: network.yaml
name: ieee12_C

disturbances:
  - {id: F45, type: line_fault, branch: L4_5, distance_km: 100, phases: abcg, t_s: 1.0, duration_cycles: 9, r_pu: 0.0, x_pu: 0.0}
  - {id: T45, type: branch_trip, branch: L4_5, t_s: 1.15}

simulation:
  t_end: 10   # s [R] §V-B
