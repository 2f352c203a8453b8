name: stacks asked about as wholes, two-landmark questions, a typo and a colour nothing has; nothing moves
scene: scenes/two_towers.yaml
turns:
  - say: how many towers are there?
    expect: {unchanged: true, reply: "(?i)i see 2 stacks"}
  - say: what's on top of the stack of two?
    expect: {unchanged: true, reply: "(?i)on top of the stack of two is the white"}
  - say: what is between the tower of three and the tower of two?
    expect: {unchanged: true, reply: "(?i)nothing between"}
  - say: does the red block have the same colour as the blue block?
    expect: {unchanged: true, reply: "(?i)^no"}
  - say: what colr is the cup
    expect: {unchanged: true, reply: "(?i)read 'colr' as 'color'.*pink"}
  - say: what is on the brown block?
    expect: {unchanged: true, reply: "(?i)don't see a brown block"}
  - say: what object is in your gripper right now
    expect: {unchanged: true, reply: "(?i)nothing"}
