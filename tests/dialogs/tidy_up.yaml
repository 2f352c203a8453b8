name: tidy up defined as put away and then stack, read back, replayed, stopped at a failed step; refusals
scene: scenes/put_away_teach.yaml
turns:
  - say: put away the blocks
    expect: {reply: "(?i)what do you mean", unchanged: true}
  - say: put the red block in the brown box
    expect: {in: [r1, bx]}
  - say: put the yellow block in the brown box
    expect: {in: [y1, bx]}
  - say: done
    expect: {task_known: put away}
  - scene: scenes/stack_teach.yaml
  - say: stack the blocks
    expect: {reply: "(?i)what do you mean", unchanged: true}
  - say: put the yellow block on the blue block
    expect: {on: [y1, b1]}
  - say: done
    expect: {task_known: stack}
  - say: tidy up means put away the red blocks and then juggle the green blocks
    expect: {reply: "I don't know how to juggle yet.*I have not stored anything", task_unknown: tidy up, unchanged: true}
  - say: tidy up means put away the red blocks and then tidy up
    expect: {reply: "tidy up can't be a step of itself", task_unknown: tidy up, unchanged: true}
  - say: to tidy up, first put away the red blocks, then stack the green blocks
    expect: {reply: "^I see\\. To tidy up: first put away the red blocks, then stack the green blocks\\.$",
             task_known: tidy up, unchanged: true}
  - say: clean up means tidy up
    expect: {reply: "To clean up: tidy up", task_known: clean up, unchanged: true}
  - say: tidy up means put away the red blocks and then clean up
    expect: {reply: "tidy up can't contain itself: tidy up contains clean up contains tidy up", unchanged: true}
  - say: what does tidy up mean?
    expect: {reply: "^To tidy up: first put away the red blocks, then stack the green blocks\\.$", unchanged: true}
  - scene: scenes/tidy_up.yaml
  - say: tidy up
    expect: {reply: "^Done, tidy up in 2 steps: 1\\. put away the red blocks: .* 2\\. stack the green blocks: ",
             in: [[r1, wb], [r2, wb]], holding: null}
  - scene: scenes/tidy_up_short.yaml
  - say: tidy up
    expect: {reply: "^I stopped tidy up at step 2 of 2 \\(stack the green blocks\\): .*Step 1 \\(put away the red blocks\\) is done",
             in: [r1, wb], on_ground: g1, holding: null}
