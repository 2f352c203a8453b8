# Calibrated speech confidence, written by `python -m assistant.speech.calibrate` (do not edit).
fitted_on: tuning.yaml, voices en-us-170,en-us-140,en+m3-170,en+f3-140,en-gb-170,kal-170,
  693 parsing hypotheses
l2: 1.0
weights:
  lattice_posterior: 0.7613
  lattice_posterior_sharp: 0.2996
  lattice_posterior_flat: 1.7581
  frame_margin: 0.301
  free_gap: -1.3089
  nbest_posterior: -1.3203
  nbest_agrees: 1.0857
  first_best: 0.3831
  length: -1.2403
intercept: -2.4806
tuning_trade_off:
  0.3:
    right: 506
    wrong: 115
    out_of_grammar: 4
  0.4:
    right: 500
    wrong: 99
    out_of_grammar: 4
  0.5:
    right: 489
    wrong: 79
    out_of_grammar: 3
  0.6:
    right: 477
    wrong: 68
    out_of_grammar: 1
  0.7:
    right: 438
    wrong: 50
    out_of_grammar: 1
  0.8:
    right: 391
    wrong: 34
    out_of_grammar: 1
  0.9:
    right: 256
    wrong: 13
    out_of_grammar: 0
