# RECONSTRUCTION: the three-area system of Rai, Gokaraju & Faried, IEEE Trans. Power Delivery
# 28(3), 2013 [R], rebuilt without its one-line diagram (Fig. 5, not available): areas 1, 2 from
# Kundur Example 12.6, area 3 and its tie to bus 7, line charging and load models are our
# choices; see network.yaml for what is reconstructed and why.
# Case B [R] Table II: ~415 MW on 7-9; two-phase-to-ground fault (phases a, b to ground) at bus 7
# at t = 1 s for 3 cycles ([R] V-A). Loading [R] Table III row A, B, E = network.yaml.
extends: network.yaml
name: three_area_B

disturbances:
  # Phases a and b to ground, bolted, through the equivalent fault shunt of the negative- and
  # zero-sequence networks at bus 7 (docs/case-format.md, disturbances.phases).
  - {id: F7, type: bus_fault, bus: "7", phases: abg, t_s: 1.0, duration_cycles: 3, r_pu: 0.0, x_pu: 0.0}

simulation:
  t_end: 20   # s [R] V-A
