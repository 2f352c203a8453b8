name: the wider referring language in a conversation (typos, the other one, the speaker's side, ordinals, counts)
scene: scenes/two_red.yaml
turns:
  - say: pick up the red blok on the left
    expect: {holding: r1, reply: "(?i)I read 'blok' as 'block'"}
  - say: put it in the white box
    expect: {in: [r1, b1], holding: null}
  - say: now grab the other red block
    expect: {holding: r2}
  - say: put it down in front of the green block nearest to me
    expect: {on_ground: r2, in_front_of: [r2, g2], holding: null, reply: "(?i)from your side"}
  - say: could you pick up the second green block from the left for me
    expect: {holding: g2}
  - say: put it on the floor on the left
    expect: {on_ground: g2, holding: null}
  - say: pick up the three red blocks
    expect: {unchanged: true, holding: null, reply: "(?i)only two"}
