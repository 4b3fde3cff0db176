# The D beams' deterministic runs of seeds 1-3 with the default attempt rule (base_*_notch.yaml), run
# side by side with the other rule (one rank each, at the same time) to measure what giving up failed
# tangent attempts sooner saves and what it changes (doc/validation.md, "Giving up failed tangent
# attempts sooner"):
#   cd studies/attempt_rule/default && mesofrac study study.yaml &
#   cd studies/attempt_rule/quick && mesofrac study study.yaml
mesofrac:
  Job: study
  Study:
    Base Input: ../../base_deep_notch.yaml
    Shallow Base Input: ../../base_shallow_notch.yaml
    Geometries: [Da, Dc, Dd, De]
    Seeds: [1, 2, 3]
    Directory: results
