# Kundur two-area system with ST1A exciters (st1a.yaml): a solid three-phase fault at bus 8, the
# midpoint of the 7-9 tie, at t = 1 s, cleared after 5 cycles without tripping a line; 20 s.
# The disturbance excites the 0.5-0.6 Hz inter-area mode (G1, G2 against G3, G4) and the two
# ~1 Hz local modes.
extends: st1a.yaml
name: kundur_fault

disturbances:
  - {id: F8, type: bus_fault, bus: "8", t_s: 1.0, duration_cycles: 5, r_pu: 0.0, x_pu: 0.0}

simulation:
  t_end: 20
