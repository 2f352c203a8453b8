"""Speech input: recognisers over a grammar generated from the lexicon (pocketsphinx, Vosk)."""
