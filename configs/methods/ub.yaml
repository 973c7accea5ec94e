description: "UB: the known scene, all task views up front"
base: full.yaml
tasks:
  backend: known_scene
