name: x
extends: does_not_exist.yaml
