extends: base.yaml
generators:
  - {id: G2, p_mv: 120}
