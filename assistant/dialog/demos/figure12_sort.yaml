name: paper figure 12 - teach sort, replay in a new setup, then sort by shape
scene: scene_figure12a.yaml
turns:
  - say: Sort the blocks.
    expect: {reply: "(?i)what do you mean by this sort", unchanged: true}
  - say: Move the red block on the right to the brown box.
    expect: {in: [r2, bb]}
  - say: Move the red block on the left to the brown box.
    expect: {in: [r1, bb]}
  - say: Put the green blocks in the white box.
    expect: {in: [[g1, wb], [g2, wb]]}
  - say: Now you achieve the sort action.
    expect: {task_known: sort}
  - say: What does sort mean?
    expect: {reply: "(?i)colou?r"}
  - scene: scene_figure12b.yaml
  - say: Sort the blocks.
    expect: {sorted_by: {name: block, attribute: color}}
  - scene: scene_figure12c.yaml
  - say: Sort the blocks by shape.
    expect: {sorted_by: {name: block, attribute: shape}}
