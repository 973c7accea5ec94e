base: nothing.yaml
