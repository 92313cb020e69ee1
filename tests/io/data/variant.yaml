extends: base.yaml
name: variant
generators:
  - {id: G2, p_mw: 150}           # merged into base G2 by id
  - {id: G3, bus: "2", p_mw: 50}  # new id: appended
record:
  signals: [bus.3.v_pu]           # list without ids: replaced
