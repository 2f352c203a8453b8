# Paraphrase set: every sentence of a group must parse to the same action frame (Command.summary())
# as the group's canonical sentence, and the canonical sentence to `expect`.
# Written for this project (not taken from the paper's dataset).
groups:
  - canonical: pick up the cup that is to the right of the leftmost block
    expect: pick target=cup(right(leftmost(block)))
    paraphrases:
      - Pick up the cup which is to the right of the leftmost block.
      - grab the cup to the right of the left-most block
      - take the cup that's right of the leftmost cube
      - please pick up the cup on the right of the block on the left
      - could you lift the cup that is on the right side of the block that is farthest to the left
      - get the cup right of the leftmost block
      - pick the cup to the right of the left most block up
      - can you grab the cup that sits to the right of the block on the far left?
      - robot, take the cup that is to the right of the leftmost block

  - canonical: pick up the red object
    expect: pick target=red(object)
    paraphrases:
      - Pick up the red object.
      - grab the red thing
      - take the red one
      - lift the red item
      - get the red object please
      - could you pick up the red thing?
      - pick the red one up
      - please grab the crimson object
      - fetch the red thing

  - canonical: put it down on the rightmost green block
    expect: put target=it dest=on(rightmost(green(block)))
    paraphrases:
      - Put it down to the rightmost green block.
      - put it on the rightmost green block
      - place it on top of the rightmost green block
      - set it down onto the green block on the right
      - put it on the green block that is on the far right
      - drop it on top of the rightmost green cube
      - put it down on the green block which is farthest to the right
      - place it onto the right-most green block
      - put that on the green brick on the right

  - canonical: put it down to the ground that is in front of the blue block
    expect: put target=it dest=ground:in_front_of(blue(block))
    paraphrases:
      - Put it down to the ground that is in front of the blue block.
      - put it on the ground in front of the blue block
      - place it on the floor in front of the blue block
      - put it down in front of the blue block
      - set it down on the floor which is in front of the blue cube
      - put it in front of the blue block
      - drop it onto the ground in front of the blue block
      - put it down on the table in front of the blue block

  - canonical: the leftmost and foremost object
    expect: answer target=leftmost(foremost(object))
    paraphrases:
      - the foremost and leftmost object
      - the leftmost, foremost thing
      - the object on the left and in the front
      - the thing at the front and on the left
      - the frontmost and leftmost one
      - the leftmost nearest object
      - the one on the left that is nearest to you
      - the thing which is on the left and closest to you

  - canonical: pick up the red block on the right
    expect: pick target=rightmost(red(block))
    paraphrases:
      - pick up the rightmost red block
      - grab the red block that is on the right
      - take the red cube on the right
      - pick up the red block which is farthest to the right
      - get the right red block
      - lift the red block on the right side
      - pick up the rightmost of the red blocks
      - grab the right-most red brick

  - canonical: pick up the block on the left of the cup
    expect: pick target=block(left(cup))
    paraphrases:
      - pick up the block to the left of the cup
      - grab the block that is left of the cup
      - take the cube on the left side of the cup
      - pick up the block which is to the left of the cup
      - get the block that's on the left of the cup
      - lift the brick left of the cup

  - canonical: move the red block on the right to the brown box
    expect: move target=rightmost(red(block)) dest=in(brown(box))
    paraphrases:
      - move the rightmost red block to the brown box
      - move the red block on the right into the brown box
      - carry the red block that is on the right to the brown box
      - bring the rightmost red cube into the brown box
      - take the red block on the right to the brown box
      - move the right red block inside the brown box
      - transfer the red block on the right into the brown cardboard box

  - canonical: put the green blocks in the white box
    expect: put target=green(block)[pl] dest=in(white(box))
    paraphrases:
      - Put the green blocks in the white box.
      - put the green blocks into the white box
      - place the green cubes in the white box
      - drop the green blocks inside the white box
      - put the green bricks into the white box please
      - could you put the green blocks in the white box

  - canonical: put it in the brown box
    expect: put target=it dest=in(brown(box))
    paraphrases:
      - put it into the brown box
      - place it in the brown box
      - drop it into the brown box
      - put that inside the brown box
      - put this one in the brown box
      - put it down in the brown box
      - put it to the brown box

  - canonical: put it to the left of the cup
    expect: put target=it dest=ground:left(cup)
    paraphrases:
      - put it on the left of the cup
      - place it left of the cup
      - put it down to the left of the cup
      - set it on the floor to the left of the cup
      - put it on the ground that is to the left of the cup
      - drop it on the left side of the cup

  - canonical: pick up the biggest block
    expect: pick target=largest(block)
    paraphrases:
      - pick up the largest block
      - grab the biggest cube
      - take the block that is the biggest
      - pick up the block which is the largest
      - lift the biggest of the blocks
      - get the largest one of the blocks

  - canonical: pick up the tallest bottle
    expect: pick target=highest(bottle)
    paraphrases:
      - grab the highest bottle
      - pick up the bottle that is the tallest
      - take the tallest of the bottles
      - get the bottle which is tallest

  - canonical: pick up the block at the back
    expect: pick target=backmost(block)
    paraphrases:
      - pick up the backmost block
      - grab the block in the back
      - take the farthest block
      - pick up the block farthest from you
      - get the block that is furthest away
      - lift the rearmost block
      - pick up the block at the rear

  - canonical: pick up the block nearest to you
    expect: pick target=foremost(block)
    paraphrases:
      - pick up the nearest block
      - grab the closest block
      - take the block closest to you
      - pick up the block in the front
      - get the frontmost block
      - pick up the foremost block
      - lift the block that is nearest to the robot
      - grab the front block

  - canonical: sort the blocks
    expect: task task=sort target=block[pl]
    paraphrases:
      - Sort the blocks.
      - please sort the blocks
      - sort the cubes
      - could you sort the blocks?
      - sort all the blocks
      - now sort the blocks

  - canonical: sort the blocks by shape
    expect: task task=sort by=shape target=block[pl]
    paraphrases:
      - Sort the blocks by shape.
      - sort the blocks by their shape
      - sort the blocks according to shape
      - sort the blocks according to their shapes
      - please sort the cubes by shape
      - sort the blocks based on their shape

  - canonical: sort the blocks by color
    expect: task task=sort by=color target=block[pl]
    paraphrases:
      - sort the blocks by colour
      - sort the blocks by their color
      - sort the cubes according to their colour

  - canonical: put away the fruit
    expect: task task=put away target=fruit
    paraphrases:
      - put the fruit away
      - please put away the fruit
      - put away the piece of fruit

  - canonical: now you achieve the sort action
    expect: teach_end task=sort
    paraphrases:
      - Now you achieve the sort action.
      - that's how you sort
      - that is how you sort the blocks
      - this is how you sort
      - now you know how to sort
      - now you complete the sort action

  - canonical: done
    expect: teach_end
    paraphrases:
      - Done.
      - i'm done
      - finished
      - that's it
      - all done

  - canonical: cancel
    expect: cancel
    paraphrases:
      - Cancel.
      - forget it
      - never mind
      - forget about it
      - abort

  - canonical: what does sort mean?
    expect: query_task task=sort
    paraphrases:
      - what does sort mean
      - What is sorting?
      - what do you mean by sort
      - how do you sort?
      - what does it mean to sort

  - canonical: the one on the left
    expect: answer target=leftmost(object)
    paraphrases:
      - the left one
      - left
      - the one on the left side
      - the leftmost one
      - the one that is on the left
      - on the left
      - that one on the left

  - canonical: the red one
    expect: answer target=red(object)
    paraphrases:
      - the red thing
      - red
      - the red object
      - the one that is red

  - canonical: pick up the cup which is behind the red block that is to the right of the leftmost bowl
    expect: pick target=cup(behind(red(block(right(leftmost(bowl))))))
    paraphrases:
      - grab the cup behind the red block to the right of the leftmost bowl
      - take the cup that is behind the red cube that is right of the bowl on the left
      - pick up the cup at the back of the red block which is on the right of the leftmost bowl

  - canonical: take the soda can
    expect: pick target=can
    paraphrases:
      - grab the coke
      - pick up the tin can
      - get the can
      - take the soda
      - pick up the coke can

  - canonical: pick it up
    expect: pick target=it
    paraphrases:
      - pick up it
      - grab it
      - take that one
      - pick that up

  - canonical: pick up the small wooden block in front of the glass jar
    expect: pick target=smallest(wood(block(in_front_of(glass(jar)))))
    paraphrases:
      - grab the smallest wooden block in front of the glass jar
      - pick up the little wood block that is in front of the glass jar
      - take the small wooden cube which is in front of the jar made of glass
