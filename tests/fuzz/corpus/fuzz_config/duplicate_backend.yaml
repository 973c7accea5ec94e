assignment:
  backend: gr
  backend: 