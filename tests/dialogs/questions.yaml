name: questions about the scene are answered from perception and move nothing
scene: scenes/two_red.yaml
turns:
  - say: how many red blocks are there?
    expect: {unchanged: true, reply: "(?i)\\b2 red blocks"}
  - say: how many things are in the white box?
    expect: {unchanged: true, reply: "(?i)no objects in the white box"}
  - say: where is the white box?
    expect: {unchanged: true, reply: "(?i)the white box is (behind|to the|next to|in front)"}
  - say: what are you holding?
    expect: {unchanged: true, reply: "(?i)nothing.*empty"}
  - say: what colour is the block in the front?
    expect: {unchanged: true, reply: "(?i)is green"}
  - say: is the red block on the left bigger than the white box?
    expect: {unchanged: true, reply: "(?i)^no"}
  - say: what is to the left of the green block in the front?
    expect: {unchanged: true, reply: "(?i)red block on the left"}
  - say: what can you see?
    expect: {unchanged: true, reply: "(?i)i see 5 objects"}
  - say: what colour is the block?
    expect: {unchanged: true, reply: "(?i)which block"}
  - say: the one at the front
    expect: {unchanged: true, reply: "(?i)green"}
  - say: pick up the red block on the right
    expect: {holding: r2}
  - say: what are you holding?
    expect: {unchanged: true, holding: r2, reply: "(?i)holding the (rightmost )?red block"}
  - say: are you holding the green block?
    expect: {unchanged: true, holding: r2, reply: "(?i)^no"}
  - say: put it in the white box
    expect: {in: [r2, b1], holding: null}
  - say: what is in the white box?
    expect: {unchanged: true, reply: "(?i)in the white box i see the red block"}
  - say: which box is the red block on the right in?
    expect: {unchanged: true, reply: "(?i)is in the white box"}
