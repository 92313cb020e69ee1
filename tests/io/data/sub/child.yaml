extends: [../base.yaml, ../more_loads.yaml]
simulation: {formulation: emt}
