name: a taught name that fits only weakly is asked about ("is the green block also a keystone?"); no moves nothing, yes teaches and acts
scene: scenes/two_red.yaml
turns:
  - say: the red block on the left is called a keystone
    expect: {unchanged: true, reply: "(?i)that is a keystone.*1 example"}
  - say: the red block on the right is a keystone
    expect: {unchanged: true, reply: "(?i)2 examples"}
  - say: pick up the keystone
    expect: {unchanged: true, holding: null, reply: "(?i)which keystone"}
  - say: cancel
    expect: {unchanged: true}
  - scene: scenes/keystone_unsure.yaml
    say: pick up the keystone
    expect: {unchanged: true, holding: null, reply: "(?i)^is the green block.* also a keystone\\?$"}
  - say: "no"
    expect: {unchanged: true, holding: null, reply: "(?i)not a keystone.*leave it where it is.*learn nothing new"}
  - say: pick up the keystone
    expect: {unchanged: true, holding: null, reply: "(?i)^is the green block.* also a keystone\\?$"}
  - say: "yes"
    expect: {holding: g1, reply: "(?i)keystone too.*3 examples.*picked up the keystone"}
  - say: put it down
    expect: {holding: null, on_ground: g1}
  - say: is the green block a keystone?
    expect: {unchanged: true, reply: "(?i)^yes\\b"}
  - say: pick up the keystone
    expect: {holding: g1, reply: "(?i)^ok, i picked up the keystone"}
