"""The RBT-SCENE-sim / NL-INST-sim benchmark (paper §5.1-5.3), run by `robot-assistant bench`.

words (how people word labels) -> truth (crisp semantics over the true scene) -> describe (Dale &
Reiter generation) -> writers (12 styles) -> dataset (stored scenes + instructions) -> evaluate
(one scene, four conditions) + failures (classes) -> runner (processes, timing rows) -> report, plots.
Imports everything; imported by nothing but the CLI.
"""
