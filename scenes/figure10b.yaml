# Paper Fig. 10b / 11 (Bao et al. 2016, section 5.4): block manipulation.
# Ids follow the paper's Obj_k numbering of Fig. 11: o1 the red block on top of the stack,
# o2 the rightmost green block, o3 the yellow block, o4 the red block under o1 (the leftmost
# red block once o1 has moved), o5 the blue block, partly hidden behind the yellow one.
# o6 is a second green block so that "the rightmost green block" has something to rule out.
# Script of the paper: pick up the red object (o1); put it down to the rightmost green block
# (on o2); pick up the yellow block (o3); put it down to the ground in front of the blue block
# (o5); pick up the blue block (o5); put it down to the leftmost red block (on o4).
surface: ground
objects:
  - {id: o4, name: block, color: red, at: [-0.20, 0.70]}
  - {id: o1, name: block, color: red, on: o4}
  - {id: o2, name: block, color: green, at: [0.22, 0.74]}
  - {id: o6, name: block, color: green, at: [0.09, 0.82]}
  - {id: o5, name: block, color: blue, at: [-0.03, 0.74]}
  - {id: o3, name: block, color: yellow, at: [-0.03, 0.655]}
