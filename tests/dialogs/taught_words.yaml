name: words taught by showing are used, read back and forgotten; known words are never re-taught
scene: scenes/two_red.yaml
turns:
  - say: the red block on the left is called a keystone
    expect: {unchanged: true, reply: "(?i)that is a keystone.*1 example"}
  - say: pick up the keystone
    expect: {unchanged: true, holding: null, reply: "(?i)which keystone"}
  - say: the one on the right
    expect: {holding: r2}
  - say: this is a keystone
    expect: {holding: r2, reply: "(?i)2 examples"}
  - say: put it down
    expect: {holding: null, on_ground: r2}
  - say: is the green block in the front a keystone?
    expect: {unchanged: true, reply: "(?i)^(no|maybe)\\b"}
  - say: is the red block on the left a keystone?
    expect: {unchanged: true, reply: "(?i)^yes"}
  - say: the white box is a block
    expect: {unchanged: true, reply: "(?i)already know 'block'"}
  - say: forget the word florp
    expect: {unchanged: true, reply: "(?i)don't know the word 'florp'.*nothing to forget"}
  - say: ruby means red
    expect: {unchanged: true, reply: "(?i)'ruby' means red"}
  - say: how many ruby blocks are there?
    expect: {unchanged: true, reply: "(?i)\\b2 red blocks"}
  - say: what is a keystone?
    expect: {unchanged: true, reply: "(?i)name you taught me on 2 objects.*red.*block"}
  - say: forget the word keystone
    expect: {unchanged: true, reply: "(?i)forgot the word 'keystone'"}
  - say: pick up the keystone
    expect: {unchanged: true, holding: null, reply: "(?i)don't know the word 'keystone'"}
