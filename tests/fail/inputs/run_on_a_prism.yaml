mesofrac:
  Job: run
  Specimen:
    Type: Prism
    Depth: 0.04
