"""Language: lexicon, spaCy parse + domain grammar -> action frame (Command), annotation, Alg. 3 chain."""
