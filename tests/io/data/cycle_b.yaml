extends: cycle_a.yaml
name: b
