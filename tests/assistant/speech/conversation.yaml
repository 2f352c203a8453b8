# Spoken conversation test set (python -m assistant.speech.evaluate_turns, docs/SPEECH.md "Conversation"):
# questions, first contact, history / undo / corrections, compound commands and word teaching.
# taught: the user words the recogniser is given first (as if taught typed earlier in the session).
taught:
  names: [keystone]
  colors: [amber]
  synonyms: {ruby: [color, red]}
sentences:
  - what is in the brown box
  - how many red blocks are there
  - where is the cup
  - what are you holding
  - what colour is the cup
  - is the red block bigger than the blue one
  - what can you see
  - what is to the left of the bowl
  - is there anything in the box
  - is the box empty
  - what is on top of the green block
  - which box is the apple in
  - could you tell me where the mug is
  - are you holding the red block
  - hello
  - thank you
  - what can you do
  - what do you know
  - what did you do
  - undo
  - undo that
  - undo the last two moves
  - put it back
  - no the other one
  - no the left one
  - i meant the green block
  - do it again
  - again with the blue block
  - pick up the red block and put it on the green block
  - pick up the cup then put it in the box
  - put the red block and the blue block in the box
  - pick up the apple and then put it down
  - this is a keystone
  - the block on the left is called a keystone
  - what is a keystone
  - forget the word keystone
  - pick up the keystone
  - how many ruby blocks are there
  - call this colour amber
  - is the amber cup bigger than the keystone
