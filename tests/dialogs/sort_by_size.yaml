name: a colour sort taught once, replayed by size; by size with one size refused
scene: scenes/sort_teach_b.yaml
turns:
  - say: sort the blocks
    expect: {reply: "(?i)what do you mean", unchanged: true}
  - say: put the red blocks in the brown box
    expect: {in: [[r1, bb], [r2, bb]]}
  - say: put the green blocks into the white box
    expect: {in: [[g1, wb], [g2, wb]]}
  - say: that's how you sort
    expect: {task_known: sort, reply: "each container holds one color"}
  - scene: scenes/sort_size.yaml
  - say: sort the blocks by size
    expect: {sorted_by: {name: block, attribute: size}, holding: null,
             reply: "^Put the blocks into containers so that each container holds one size\\. .*sorted by size"}
  - scene: scenes/sort_one_size.yaml
  - say: sort the blocks by size
    expect: {unchanged: true, holding: null, reply: "I can't sort the blocks by size: they are all about the same size"}
