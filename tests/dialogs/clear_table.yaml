name: clear the table, taught once on a table, replayed on another table with other objects
scene: scenes/clear_table_teach.yaml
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
  - scene: scenes/clear_table_new.yaml
  - say: clear the table
    expect: {in: [[y1, wb], [c1, wb], [n1, wb]], holding: null, reply: "^Done"}
