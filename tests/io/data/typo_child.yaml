extends: typo_base.yaml
name: child of typo
