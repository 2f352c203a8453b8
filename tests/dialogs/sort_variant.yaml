name: sort taught in other words and places, replayed on three of one colour, then by shape
scene: scenes/sort_teach_b.yaml
turns:
  - say: sort the blocks
    expect: {reply: "(?i)what do you mean", unchanged: true}
  - say: put the leftmost red block in the brown box
    expect: {in: [r1, bb]}
  - say: move the rightmost red block to the brown box
    expect: {in: [r2, bb]}
  - say: put the green blocks into the white box
    expect: {in: [[g1, wb], [g2, wb]]}
  - say: that's how you sort
    expect: {task_known: sort}
  - scene: scenes/sort_new_b.yaml
  - say: sort the blocks
    expect: {sorted_by: {name: block, attribute: color}}
  - scene: scenes/sort_shape_b.yaml
  - say: sort the blocks by shape
    expect: {sorted_by: {name: block, attribute: shape}}
