name: paper figure 11 block sequence
scene: scene_figure11.yaml
turns:
  - say: Pick up the red object.
    expect: {holding: o1, grounded: o1}
  - say: Put it down to the rightmost green block.
    expect: {on: [o1, o2], holding: null, reply: "(?i)done|ok"}
  - say: Pick up the yellow block.
    expect: {holding: o3, grounded: o3}
  - say: Put it down to the ground that is in front of the blue block.
    expect: {in_front_of: [o3, o5], on_ground: o3, holding: null}
  - say: Pick up the blue block.
    expect: {holding: o5, grounded: o5}
  - say: Put it down to the leftmost red block.
    expect: {on: [o5, o4], holding: null}
