"""Language (paper §4.4): lexicon, spaCy tokens + domain grammar -> action frame, annotation, Alg. 3 chain.

Public API:
  parser.parse(text, lexicon=None, config=None) -> command.Command      (LanguageError names unknown words)
  parser.parse_sequence(text) -> list[Command]   "pick up X and then put it on Y"
  parser.parse_reference(text) -> command.Reference
  chain.build_chain(annotation, lexicon=None) -> chain.ReferenceChain   (Algorithm 3)
  lexicon.load_lexicon(config) -> lexicon.Lexicon  (kind_of, canonical, label_weights, vocabulary, is_container)
Debug: ``python -m assistant.language "pick up the cup that is to the right of the leftmost block"``.
"""
