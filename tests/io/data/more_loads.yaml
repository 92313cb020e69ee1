loads:
  - {id: D2, bus: "2", p_mw: 10}
