# RECONSTRUCTION: the three-area system of Rai, Gokaraju & Faried, IEEE Trans. Power Delivery
# 28(3), 2013 [R], rebuilt without its one-line diagram (Fig. 5, not available): areas 1, 2 from
# Kundur Example 12.6, area 3 and its tie to bus 7, line charging and load models are our
# choices; see network.yaml for what is reconstructed and why.
# Case C [R] Table II: ~220 MW on 7-9; three-phase-to-ground fault at bus 7 at t = 1 s for
# 3 cycles ([R] V-A). Loading [R] Table III row C: L7 1400 + j100, C7 260; L9 1600 + j100,
# C9 350; L14 1450 + j100, C14 220 (MW, Mvar). Dispatch unchanged ([R] Appendix); G1 balances.
extends: network.yaml
name: three_area_C

loads:
  - {id: LD7,  p_mw: 1400, q_mvar: 100}
  - {id: LD9,  p_mw: 1600, q_mvar: 100}
  - {id: LD14, p_mw: 1450, q_mvar: 100}

shunts:
  - {id: C7,  q_mvar: 260}
  - {id: C9,  q_mvar: 350}
  - {id: C14, q_mvar: 220}

disturbances:
  - {id: F7, type: bus_fault, bus: "7", t_s: 1.0, duration_cycles: 3, r_pu: 0.0, x_pu: 0.0}

simulation:
  t_end: 20   # s [R] V-A
