# Three-bus test network for the loader tests.
name: base
base: {s_mva: 100, f_hz: 60}
buses:
  - {id: "1", v_kv: 20}
  - {id: "2", v_kv: 230}
  - {id: "3", v_kv: 230}
lines:
  - {id: L2_3, from: "2", to: "3", length_km: 100, r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.00175}
transformers:
  - {id: T1_2, from: "1", to: "2", x_pu: 0.15, s_mva: 900}
loads:
  - id: D3
    bus: "3"
    p_mw: 500
    q_mvar: 100
generators:
  - {id: G1, bus: "1", p_mw: 400, v_pu: 1.03, slack: true}
  - {id: G2, bus: "3", p_mw: 100}
simulation:
  t_end: 5
record:
  signals: [gen.G1.delta_deg]
