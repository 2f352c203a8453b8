# Calibrated speech confidence, written by `python -m assistant.speech.calibrate` (do not edit).
fitted_on: tuning.yaml, voices en-us-170,en-us-140,en+m3-170,en+f3-140,en-gb-170,kal-170,
  688 parsing hypotheses, cmn session
l2: 1.0
weights:
  lattice_posterior: 1.4959
  lattice_posterior_sharp: 1.0673
  lattice_posterior_flat: 1.6176
  frame_margin: 0.1939
  free_gap: -1.821
  nbest_posterior: -1.1319
  nbest_agrees: 1.3179
  first_best: 0.3342
  length: -2.1972
intercept: -3.6193
tuning_trade_off:
  0.3:
    right: 501
    wrong: 91
    out_of_grammar: 1
  0.4:
    right: 496
    wrong: 79
    out_of_grammar: 0
  0.5:
    right: 489
    wrong: 64
    out_of_grammar: 0
  0.6:
    right: 473
    wrong: 54
    out_of_grammar: 0
  0.7:
    right: 458
    wrong: 40
    out_of_grammar: 0
  0.8:
    right: 406
    wrong: 29
    out_of_grammar: 0
  0.9:
    right: 300
    wrong: 13
    out_of_grammar: 0
