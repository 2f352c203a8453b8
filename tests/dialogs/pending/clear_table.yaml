# NOT collected by tests/dialogs/test_dialogs.py (it globs tests/dialogs/*.yaml): at 515f5d1 the replay
# fails in pybullet with full perception. Teaching, the inferred goal and the read-back pass; in the new
# scene the block and the cup go into the box, then the block in the box reads as loose ('the yellow block
# at x=-0.12 m is not in a container') and the robot tries to pick it out of the box ('I can't reach the
# yellow block'). Run: robot-assistant dialog --tasks /tmp/t.yaml tests/dialogs/pending/clear_table.yaml
name: clear the table, taught once on a table, replayed on another table with other objects
scene: ../scenes/clear_table_teach.yaml
turns:
  - say: clear the table
    expect: {reply: "(?i)what do you mean", unchanged: true}
  - say: put the red block in the brown box
    expect: {in: [r1, bx]}
  - say: put the apple in the brown box
    expect: {in: [a1, bx]}
  - say: that is how you clear the table
    expect: {task_known: clear, reply: "Put all the objects into one container"}
  - say: what does clear the table mean?
    expect: {reply: "^To clear: put all the objects into one container", unchanged: true}
  - scene: ../scenes/clear_table_new.yaml
  - say: clear the table
    expect: {in: [[y1, wb], [c1, wb], [n1, wb]], holding: null, reply: "^Done"}
