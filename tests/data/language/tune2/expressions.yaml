# Tuning corpus tune2: referring expressions over the scenes in scenes/. See README.md.
- id: t2_0001
  scene: grid.yaml
  construction: ordinal
  say: Grab the block second from the left along the back row.
  target: ga8
- id: t2_0002
  scene: grid.yaml
  construction: typos
  say: Pick up the thrid block in the front row counting from the rihgt.
  target: ga1
- id: t2_0003
  scene: grid.yaml
  construction: ordinal
  say: get me the first block on the left of the middle row
  target: ga4
- id: t2_0004
  scene: grid.yaml
  construction: ordinal
  say: "fetch the last block of the back row, the one on your right"
  target: ga9
- id: t2_0005
  scene: grid.yaml
  construction: ordinal
  say: go and get the fourth block in the front row
  refuse: true
- id: t2_0006
  scene: grid.yaml
  construction: ordinal
  say: "second block from the front in the right-hand column"
  target: ga6
- id: t2_0007
  scene: grid.yaml
  construction: ordinal
  say: pick up the leftmost of the red blocks
  target: ga1
- id: t2_0008
  scene: grid.yaml
  construction: ordinal
  say: the rightmost red block
  target: ga9
- id: t2_0009
  scene: grid.yaml
  construction: polite
  say: "Could I please have the frontmost yellow block?"
  target: ga4
- id: t2_0010
  scene: grid.yaml
  construction: middle
  say: grab the block in the very middle of the grid
  target: ga5
- id: t2_0011
  scene: grid.yaml
  construction: middle
  say: the middle block of the front row
  target: ga2
- id: t2_0012
  scene: grid.yaml
  construction: middle
  say: hand me the centre block of the left column
  target: ga4
- id: t2_0013
  scene: grid.yaml
  construction: middle
  say: lift the middle one in the back row
  target: ga8
- id: t2_0014
  scene: grid.yaml
  construction: middle
  say: pick up the block in the middle of the right column
  target: ga6
- id: t2_0015
  scene: grid.yaml
  construction: middle
  say: grab the middle one of the three red blocks
  target: ga5
- id: t2_0016
  scene: grid.yaml
  construction: middle
  say: The block right in the centre of the middle row.
  target: ga5
- id: t2_0017
  scene: grid.yaml
  construction: groups
  say: fetch me the middle row of blocks
  targets: [ga4, ga5, ga6]
- id: t2_0018
  scene: grid.yaml
  construction: middle
  say: "Could you take the middle block of the column next to the mug?"
  target: ga6
- id: t2_0019
  scene: grid.yaml
  construction: between
  say: The block between the yellow block and the blue block in the middle row.
  target: ga5
- id: t2_0020
  scene: grid.yaml
  construction: between
  say: get the block that sits between the two green blocks
  target: ga5
- id: t2_0021
  scene: grid.yaml
  construction: between
  say: "what's between the red block at the front and the green one at the front"
  target: ga2
- id: t2_0022
  scene: grid.yaml
  construction: between
  say: hand me the block between the blue block in the middle row and the mug
  refuse: true
- id: t2_0023
  scene: grid.yaml
  construction: between
  say: Take the block between the red one at the front and the green one at the back of the left column.
  target: ga4
- id: t2_0024
  scene: grid.yaml
  construction: negation
  say: "the red blocks that aren't in the front row"
  targets: [ga5, ga9]
- id: t2_0025
  scene: grid.yaml
  construction: negation
  say: "grab a block from the back row that isn't red"
  any_of: [ga7, ga8]
  count: 1
- id: t2_0026
  scene: grid.yaml
  construction: negation
  say: "Go get the front-row block that is neither red nor green."
  target: ga2
- id: t2_0027
  scene: grid.yaml
  construction: negation
  say: "not the blue one at the front, the other blue block"
  target: ga6
  previous: ga2
- id: t2_0028
  scene: grid.yaml
  construction: negation
  say: pick up every block except the red ones
  targets: [ga2, ga3, ga4, ga6, ga7, ga8]
- id: t2_0029
  scene: grid.yaml
  construction: groups
  say: Pick up the whole left column.
  targets: [ga1, ga4, ga7]
- id: t2_0030
  scene: grid.yaml
  construction: groups
  say: Grab all the blocks in the back row.
  targets: [ga7, ga8, ga9]
- id: t2_0031
  scene: grid.yaml
  construction: groups
  say: lift the blue block in the right column
  target: ga6
- id: t2_0032
  scene: grid.yaml
  construction: groups
  say: Get me the green block from the left column.
  target: ga7
- id: t2_0033
  scene: grid.yaml
  construction: groups
  say: grab the four corner blocks of the grid
  targets: [ga1, ga3, ga7, ga9]
- id: t2_0034
  scene: grid.yaml
  construction: viewpoint
  say: the block farthest to my left in the row closest to me
  target: ga9
- id: t2_0035
  scene: grid.yaml
  construction: viewpoint
  say: "from my side, the leftmost block of the middle row"
  target: ga6
- id: t2_0036
  scene: grid.yaml
  construction: viewpoint
  say: "Could you grab the block on your left in the back row?"
  target: ga7
- id: t2_0037
  scene: grid.yaml
  construction: viewpoint
  say: "from where I'm standing, go get the second block from the right in the row nearest you"
  target: ga2
- id: t2_0038
  scene: grid.yaml
  construction: viewpoint
  say: give me the yellow block closest to me
  target: ga8
- id: t2_0039
  scene: grid.yaml
  construction: distance
  say: fetch the block nearest the mug
  target: ga6
- id: t2_0040
  scene: grid.yaml
  construction: distance
  say: whichever block is farthest from the mug
  ambiguous: [ga1, ga7]
- id: t2_0041
  scene: grid.yaml
  construction: distance
  say: "next, take the red block closest to you"
  target: ga1
- id: t2_0042
  scene: grid.yaml
  construction: distance
  say: fetch the blue block closest to the yellow block at the back
  target: ga6
- id: t2_0043
  scene: grid.yaml
  construction: counting
  say: take the three red blocks
  targets: [ga1, ga5, ga9]
- id: t2_0044
  scene: grid.yaml
  construction: counting
  say: pick up both blue blocks
  targets: [ga2, ga6]
- id: t2_0045
  scene: grid.yaml
  construction: counting
  say: pick up the three green blocks
  refuse: true
- id: t2_0046
  scene: grid.yaml
  construction: counting
  say: two yellow blocks
  targets: [ga4, ga8]
- id: t2_0047
  scene: grid.yaml
  construction: counting
  say: grab any two blocks from the front row
  any_of: [ga1, ga2, ga3]
  count: 2
- id: t2_0048
  scene: grid.yaml
  construction: typos
  say: "Could you grab the yelow block in the bakc row?"
  target: ga8
- id: t2_0049
  scene: grid.yaml
  construction: typos
  say: Grab the blcok in the midle of the front row.
  target: ga2
- id: t2_0050
  scene: grid.yaml
  construction: typos
  say: the secnod red block from the left
  target: ga5
- id: t2_0051
  scene: grid.yaml
  construction: typos
  say: the whtie mug
  target: ga10
- id: t2_0052
  scene: grid.yaml
  construction: polite
  say: could you please pass me the green block at the back
  target: ga7
- id: t2_0053
  scene: grid.yaml
  construction: polite
  say: would you mind picking up the white mug
  target: ga10
- id: t2_0054
  scene: grid.yaml
  construction: polite
  say: "please hand me the blue block in the front row, thanks"
  target: ga2
- id: t2_0055
  scene: grid.yaml
  construction: polite
  say: "I'd appreciate it if you grabbed the red block in the centre"
  target: ga5
- id: t2_0056
  scene: lshape.yaml
  construction: ordinal
  say: pick up the third block from the left in the front row
  target: lb3
- id: t2_0057
  scene: lshape.yaml
  construction: typos
  say: Pick up the secnd block from the rigth along the front.
  target: lb4
- id: t2_0058
  scene: lshape.yaml
  construction: ordinal
  say: grab the block at the far end of the column
  target: lb8
- id: t2_0059
  scene: lshape.yaml
  construction: ordinal
  say: The second block from the back of the column.
  target: lb7
- id: t2_0060
  scene: lshape.yaml
  construction: ordinal
  say: Pick up the sixth block in the front row.
  refuse: true
- id: t2_0061
  scene: lshape.yaml
  construction: ordinal
  say: pick up the third one from the back in the column
  target: lb6
- id: t2_0062
  scene: lshape.yaml
  construction: ordinal
  say: the leftmost red block
  target: lb2
- id: t2_0063
  scene: lshape.yaml
  construction: polite
  say: would you please fetch the rightmost block at the front
  target: lb5
- id: t2_0064
  scene: lshape.yaml
  construction: middle
  say: hand me the middle one of the five blocks along the front
  target: lb3
- id: t2_0065
  scene: lshape.yaml
  construction: middle
  say: the middle block of the three going back from the corner
  target: lb7
- id: t2_0066
  scene: lshape.yaml
  construction: middle
  say: pick up the block in the middle of the long side of the L
  target: lb3
- id: t2_0067
  scene: lshape.yaml
  construction: between
  say: the blocks between the two red ones at the front
  targets: [lb3, lb4]
- id: t2_0068
  scene: lshape.yaml
  construction: between
  say: grab the block between the yellow and the purple block in the column
  target: lb7
- id: t2_0069
  scene: lshape.yaml
  construction: between
  say: The block between the blue block and the yellow one in the front row.
  target: lb2
- id: t2_0070
  scene: lshape.yaml
  construction: between
  say: "What is between the green block in the column and the purple one?"
  refuse: true
- id: t2_0071
  scene: lshape.yaml
  construction: between
  say: Fetch the block between the corner block and the green one behind it.
  target: lb6
- id: t2_0072
  scene: lshape.yaml
  construction: negation
  say: "lift the red block that's not in the bowl and not at the end of the row"
  target: lb2
- id: t2_0073
  scene: lshape.yaml
  construction: negation
  say: "A block from the front row that isn't red."
  any_of: [lb1, lb3, lb4]
  count: 1
- id: t2_0074
  scene: lshape.yaml
  construction: negation
  say: "I want a red block, but not the one in the bowl"
  any_of: [lb2, lb5]
  count: 1
- id: t2_0075
  scene: lshape.yaml
  construction: negation
  say: Get the yellow block that is not in the front row.
  target: lb6
- id: t2_0076
  scene: lshape.yaml
  construction: negation
  say: "not that green block, the other one"
  target: lb7
  previous: lb4
- id: t2_0077
  scene: lshape.yaml
  construction: groups
  say: "next, take the three blocks going back from the corner"
  targets: [lb6, lb7, lb8]
- id: t2_0078
  scene: lshape.yaml
  construction: groups
  say: pick up the whole front row
  targets: [lb1, lb2, lb3, lb4, lb5]
- id: t2_0079
  scene: lshape.yaml
  construction: groups
  say: go and get the red block in the front row
  ambiguous: [lb2, lb5]
- id: t2_0080
  scene: lshape.yaml
  construction: groups
  say: "next, take the green block in the column"
  target: lb7
- id: t2_0081
  scene: lshape.yaml
  construction: viewpoint
  say: Hand me the block on my far left in the front row.
  target: lb5
- id: t2_0082
  scene: lshape.yaml
  construction: viewpoint
  say: the second block from my right in the row nearest the robot
  target: lb2
- id: t2_0083
  scene: lshape.yaml
  construction: viewpoint
  say: the block of the column closest to me
  target: lb8
- id: t2_0084
  scene: lshape.yaml
  construction: viewpoint
  say: "from your point of view, can you get the rightmost block in the front row"
  target: lb5
- id: t2_0085
  scene: lshape.yaml
  construction: viewpoint
  say: give me the green block on my right
  target: lb7
- id: t2_0086
  scene: lshape.yaml
  construction: distance
  say: can you get the block on the floor closest to the bowl
  ambiguous: [lb4, lb5]
- id: t2_0087
  scene: lshape.yaml
  construction: distance
  say: Get the block farthest from you.
  target: lb8
- id: t2_0088
  scene: lshape.yaml
  construction: distance
  say: "next, take the yellow block nearest the purple one"
  target: lb6
- id: t2_0089
  scene: lshape.yaml
  construction: support
  say: the block in the bowl
  target: lb10
- id: t2_0090
  scene: lshape.yaml
  construction: support
  say: grab the red block sitting in the white bowl
  target: lb10
- id: t2_0091
  scene: lshape.yaml
  construction: support
  say: the bowl with the block in it
  target: lb9
- id: t2_0092
  scene: lshape.yaml
  construction: support
  say: the green block in the bowl
  refuse: true
- id: t2_0093
  scene: lshape.yaml
  construction: support
  say: take the red block out of the bowl
  target: lb10
- id: t2_0094
  scene: lshape.yaml
  construction: counting
  say: The three red blocks.
  targets: [lb2, lb5, lb10]
- id: t2_0095
  scene: lshape.yaml
  construction: counting
  say: Two yellow blocks.
  targets: [lb3, lb6]
- id: t2_0096
  scene: lshape.yaml
  construction: counting
  say: "ok, grab the four blocks in the front row"
  refuse: true
- id: t2_0097
  scene: lshape.yaml
  construction: counting
  say: pick up two of the red blocks on the floor
  targets: [lb2, lb5]
- id: t2_0098
  scene: lshape.yaml
  construction: typos
  say: get the purpel block at the back
  target: lb8
- id: t2_0099
  scene: lshape.yaml
  construction: typos
  say: the thrid block from the left in the frnt row
  target: lb3
- id: t2_0100
  scene: lshape.yaml
  construction: typos
  say: grab the blok in the bowel
  target: lb10
- id: t2_0101
  scene: lshape.yaml
  construction: typos
  say: the yellow block in the colum
  target: lb6
- id: t2_0102
  scene: lshape.yaml
  construction: polite
  say: "Would you be so kind as to fetch the purple block?"
  target: lb8
- id: t2_0103
  scene: lshape.yaml
  construction: polite
  say: please could you grab me the blue block in the corner
  target: lb1
- id: t2_0104
  scene: lshape.yaml
  construction: polite
  say: "I'd like the yellow block in the front row, please"
  target: lb3
- id: t2_0105
  scene: diagonal.yaml
  construction: ordinal
  say: find the third thing on the diagonal counting from the front
  target: dc3
- id: t2_0106
  scene: diagonal.yaml
  construction: ordinal
  say: pick up the second object from the back end of the line
  target: dc5
- id: t2_0107
  scene: diagonal.yaml
  construction: ordinal
  say: "the first item of the diagonal, the one nearest you"
  target: dc1
- id: t2_0108
  scene: diagonal.yaml
  construction: ordinal
  say: grab the seventh thing along the diagonal
  refuse: true
- id: t2_0109
  scene: diagonal.yaml
  construction: ordinal
  say: Go and get the frontmost cup.
  target: dc2
- id: t2_0110
  scene: diagonal.yaml
  construction: ordinal
  say: bring me the rightmost block
  target: dc7
- id: t2_0111
  scene: diagonal.yaml
  construction: polite
  say: could you be a dear and fetch the fifth object on the line from the left
  target: dc5
- id: t2_0112
  scene: diagonal.yaml
  construction: middle
  say: go and get the thing halfway along the line
  ambiguous: [dc3, dc4]
- id: t2_0113
  scene: diagonal.yaml
  construction: middle
  say: The middle one of the three things at the back end of the line.
  target: dc5
- id: t2_0114
  scene: diagonal.yaml
  construction: middle
  say: hand me the middle one of the first three things on the diagonal
  target: dc2
- id: t2_0115
  scene: diagonal.yaml
  construction: between
  say: the object between the cup and the can on the diagonal
  target: dc3
- id: t2_0116
  scene: diagonal.yaml
  construction: between
  say: grab whatever is between the apple and the mug
  target: dc4
- id: t2_0117
  scene: diagonal.yaml
  construction: between
  say: the thing between the red block and the apple
  target: dc2
- id: t2_0118
  scene: diagonal.yaml
  construction: between
  say: "What's between the mug and the bottle?"
  refuse: true
- id: t2_0119
  scene: diagonal.yaml
  construction: between
  say: give me the things between the red block and the can
  targets: [dc2, dc3]
- id: t2_0120
  scene: diagonal.yaml
  construction: negation
  say: "The cup that isn't pink."
  target: dc2
- id: t2_0121
  scene: diagonal.yaml
  construction: negation
  say: the red thing that is not a block
  target: dc3
- id: t2_0122
  scene: diagonal.yaml
  construction: negation
  say: pick up the block that is not on the diagonal
  target: dc7
- id: t2_0123
  scene: diagonal.yaml
  construction: negation
  say: Pass me everything on the line except the cup and the mug.
  targets: [dc1, dc3, dc4, dc6]
- id: t2_0124
  scene: diagonal.yaml
  construction: negation
  say: "Not the blue cup, the other cup."
  target: dc8
  previous: dc2
- id: t2_0125
  scene: diagonal.yaml
  construction: groups
  say: all the things on the diagonal
  targets: [dc1, dc2, dc3, dc4, dc5, dc6]
- id: t2_0126
  scene: diagonal.yaml
  construction: groups
  say: "next, take the two things off the line"
  targets: [dc7, dc8]
- id: t2_0127
  scene: diagonal.yaml
  construction: groups
  say: Get me the cup on the diagonal.
  target: dc2
- id: t2_0128
  scene: diagonal.yaml
  construction: viewpoint
  say: grab the block on my left
  target: dc7
- id: t2_0129
  scene: diagonal.yaml
  construction: viewpoint
  say: I need the thing on the line closest to me
  target: dc6
- id: t2_0130
  scene: diagonal.yaml
  construction: viewpoint
  say: the second item from my end of the diagonal
  target: dc5
- id: t2_0131
  scene: diagonal.yaml
  construction: viewpoint
  say: Find the object at the end of the line on your left.
  target: dc1
- id: t2_0132
  scene: diagonal.yaml
  construction: viewpoint
  say: "from my side, lift the cup that is farther away"
  target: dc2
- id: t2_0133
  scene: diagonal.yaml
  construction: distance
  say: the object nearest the pink cup
  ambiguous: [dc2, dc3]
- id: t2_0134
  scene: diagonal.yaml
  construction: distance
  say: grab the thing farthest from you
  target: dc6
- id: t2_0135
  scene: diagonal.yaml
  construction: distance
  say: the thing nearest the robot
  target: dc1
- id: t2_0136
  scene: diagonal.yaml
  construction: distance
  say: now pick up whichever cup is closer to the red block
  target: dc2
- id: t2_0137
  scene: diagonal.yaml
  construction: size
  say: take the tallest thing on the diagonal
  target: dc6
- id: t2_0138
  scene: diagonal.yaml
  construction: counting
  say: fetch both cups
  targets: [dc2, dc8]
- id: t2_0139
  scene: diagonal.yaml
  construction: counting
  say: the three blocks
  refuse: true
- id: t2_0140
  scene: diagonal.yaml
  construction: counting
  say: the two red things
  targets: [dc1, dc3]
- id: t2_0141
  scene: diagonal.yaml
  construction: counting
  say: grab two things from the line
  any_of: [dc1, dc2, dc3, dc4, dc5, dc6]
  count: 2
- id: t2_0142
  scene: diagonal.yaml
  construction: typos
  say: Grab the botle at the end of the diagnal.
  target: dc6
- id: t2_0143
  scene: diagonal.yaml
  construction: typos
  say: the blu cup
  target: dc2
- id: t2_0144
  scene: diagonal.yaml
  construction: typos
  say: the thign bettween the apple and the mug
  target: dc4
- id: t2_0145
  scene: diagonal.yaml
  construction: typos
  say: Pick up the slver can.
  target: dc4
- id: t2_0146
  scene: diagonal.yaml
  construction: polite
  say: could you kindly pass me the silver can
  target: dc4
- id: t2_0147
  scene: diagonal.yaml
  construction: polite
  say: please get me the pink cup
  target: dc8
- id: t2_0148
  scene: diagonal.yaml
  construction: polite
  say: would you pick up the white mug for me please
  target: dc5
- id: t2_0149
  scene: two_boxes.yaml
  construction: support
  say: pass me the red block in the brown box
  target: tb2
- id: t2_0150
  scene: two_boxes.yaml
  construction: support
  say: "grab the red block that's in the white box"
  target: tb6
- id: t2_0151
  scene: two_boxes.yaml
  construction: support
  say: Grab the red block on the floor.
  target: tb7
- id: t2_0152
  scene: two_boxes.yaml
  construction: support
  say: The blocks in the white box.
  targets: [tb5, tb6]
- id: t2_0153
  scene: two_boxes.yaml
  construction: support
  say: everything in the brown box
  targets: [tb2, tb3]
- id: t2_0154
  scene: two_boxes.yaml
  construction: support
  say: "Could you hand me the box with the green block in it?"
  target: tb4
- id: t2_0155
  scene: two_boxes.yaml
  construction: support
  say: go and get the yellow block in the box
  refuse: true
- id: t2_0156
  scene: two_boxes.yaml
  construction: support
  say: fetch the box holding a blue block
  target: tb1
- id: t2_0157
  scene: two_boxes.yaml
  construction: support
  say: The green block on the ground.
  target: tb8
- id: t2_0158
  scene: two_boxes.yaml
  construction: support
  say: "I'm looking for the blue block inside a box"
  target: tb3
- id: t2_0159
  scene: two_boxes.yaml
  construction: support
  say: take the green block out of the white box
  target: tb5
- id: t2_0160
  scene: two_boxes.yaml
  construction: support
  say: "Take the white box's red block."
  target: tb6
- id: t2_0161
  scene: two_boxes.yaml
  construction: negation
  say: "the blue block that isn't in a box"
  target: tb9
- id: t2_0162
  scene: two_boxes.yaml
  construction: typos
  say: "Bring me the red block that is'nt in a box."
  target: tb7
- id: t2_0163
  scene: two_boxes.yaml
  construction: negation
  say: "the blocks on the floor that aren't red"
  targets: [tb8, tb9, tb10]
- id: t2_0164
  scene: two_boxes.yaml
  construction: negation
  say: "not the green block in the box, the other green one"
  target: tb8
  previous: tb5
- id: t2_0165
  scene: two_boxes.yaml
  construction: negation
  say: "the box that doesn't have a red block in it"
  refuse: true
- id: t2_0166
  scene: two_boxes.yaml
  construction: ordinal
  say: The leftmost block on the floor.
  target: tb7
- id: t2_0167
  scene: two_boxes.yaml
  construction: ordinal
  say: the second block from the right in the front row
  target: tb8
- id: t2_0168
  scene: two_boxes.yaml
  construction: middle
  say: now pick up the middle block of the front row
  target: tb8
- id: t2_0169
  scene: two_boxes.yaml
  construction: middle
  say: pick up the thing in the middle at the back
  target: tb10
- id: t2_0170
  scene: two_boxes.yaml
  construction: between
  say: Grab the block lying loose between the two boxes.
  target: tb10
- id: t2_0171
  scene: two_boxes.yaml
  construction: between
  say: grab the block between the red and the blue block at the front
  target: tb8
- id: t2_0172
  scene: two_boxes.yaml
  construction: between
  say: "What's between the brown box and the red block at the front?"
  refuse: true
- id: t2_0173
  scene: two_boxes.yaml
  construction: groups
  say: pick up the front row
  targets: [tb7, tb8, tb9]
- id: t2_0174
  scene: two_boxes.yaml
  construction: groups
  say: pick up both boxes
  targets: [tb1, tb4]
- id: t2_0175
  scene: two_boxes.yaml
  construction: viewpoint
  say: grab the box on my left
  target: tb4
- id: t2_0176
  scene: two_boxes.yaml
  construction: viewpoint
  say: "can you pick up the loose block farthest to my right at the front?"
  target: tb7
- id: t2_0177
  scene: two_boxes.yaml
  construction: viewpoint
  say: get the box on your right
  target: tb4
- id: t2_0178
  scene: two_boxes.yaml
  construction: viewpoint
  say: The red block in the box on my right.
  target: tb2
- id: t2_0179
  scene: two_boxes.yaml
  construction: distance
  say: The loose block closest to the white box.
  target: tb10
- id: t2_0180
  scene: two_boxes.yaml
  construction: distance
  say: find the floor block farthest from you
  target: tb10
- id: t2_0181
  scene: two_boxes.yaml
  construction: counting
  say: Give me the three red blocks.
  targets: [tb2, tb6, tb7]
- id: t2_0182
  scene: two_boxes.yaml
  construction: counting
  say: the two green blocks
  targets: [tb5, tb8]
- id: t2_0183
  scene: two_boxes.yaml
  construction: counting
  say: grab the three blue blocks
  refuse: true
- id: t2_0184
  scene: two_boxes.yaml
  construction: counting
  say: two blocks from the brown box
  targets: [tb2, tb3]
- id: t2_0185
  scene: two_boxes.yaml
  construction: counting
  say: "I'm looking for a red block"
  any_of: [tb2, tb6, tb7]
  count: 1
- id: t2_0186
  scene: two_boxes.yaml
  construction: typos
  say: The yelow blcok.
  target: tb10
- id: t2_0187
  scene: two_boxes.yaml
  construction: typos
  say: Lift the red block in the whit box.
  target: tb6
- id: t2_0188
  scene: two_boxes.yaml
  construction: typos
  say: grab the bleu block in the brwon box
  target: tb3
- id: t2_0189
  scene: two_boxes.yaml
  construction: polite
  say: "Could you please take the blue block out of the brown box?"
  target: tb3
- id: t2_0190
  scene: two_boxes.yaml
  construction: polite
  say: "I need the green block from the front, please"
  target: tb8
- id: t2_0191
  scene: two_boxes.yaml
  construction: polite
  say: would you kindly hand me the white box
  target: tb4
- id: t2_0192
  scene: stack_row.yaml
  construction: support
  say: grab the block on top of the red block
  target: sr3
- id: t2_0193
  scene: stack_row.yaml
  construction: support
  say: "ok, grab the block under the green one on the right stack"
  target: sr4
- id: t2_0194
  scene: stack_row.yaml
  construction: support
  say: grab the top block of the tall stack
  target: sr3
- id: t2_0195
  scene: stack_row.yaml
  construction: support
  say: Now pick up the block at the bottom of the left stack.
  target: sr1
- id: t2_0196
  scene: stack_row.yaml
  construction: support
  say: The block on top of the yellow block.
  target: sr5
- id: t2_0197
  scene: stack_row.yaml
  construction: support
  say: the block underneath the blue block
  target: sr2
- id: t2_0198
  scene: stack_row.yaml
  construction: support
  say: the block that the green block on the right stack sits on
  target: sr4
- id: t2_0199
  scene: stack_row.yaml
  construction: support
  say: the block on top of the cup
  refuse: true
- id: t2_0200
  scene: stack_row.yaml
  construction: support
  say: Lift the red block sitting on the green one.
  target: sr2
- id: t2_0201
  scene: stack_row.yaml
  construction: ordinal
  say: get the second block from the left in the front row
  target: sr8
- id: t2_0202
  scene: stack_row.yaml
  construction: ordinal
  say: the last block of the front row on the right
  target: sr10
- id: t2_0203
  scene: stack_row.yaml
  construction: ordinal
  say: can you get the fifth block in the front row
  refuse: true
- id: t2_0204
  scene: stack_row.yaml
  construction: ordinal
  say: the second block from the top of the tall stack
  target: sr2
- id: t2_0205
  scene: stack_row.yaml
  construction: middle
  say: "grab the middle block of the three-block stack"
  target: sr2
- id: t2_0206
  scene: stack_row.yaml
  construction: middle
  say: "Next, take the middle of the front row."
  ambiguous: [sr8, sr9]
- id: t2_0207
  scene: stack_row.yaml
  construction: middle
  say: get the thing in the middle at the back
  target: sr6
- id: t2_0208
  scene: stack_row.yaml
  construction: middle
  say: the block halfway up the tall stack
  target: sr2
- id: t2_0209
  scene: stack_row.yaml
  construction: between
  say: grab the thing between the two stacks
  target: sr6
- id: t2_0210
  scene: stack_row.yaml
  construction: between
  say: The block between the blue and the green block in the front row.
  target: sr9
- id: t2_0211
  scene: stack_row.yaml
  construction: between
  say: grab the block between the red block and the yellow block at the front
  target: sr8
- id: t2_0212
  scene: stack_row.yaml
  construction: negation
  say: "The green block that isn't part of a stack."
  target: sr10
- id: t2_0213
  scene: stack_row.yaml
  construction: negation
  say: "A front-row block that is not blue."
  any_of: [sr7, sr9, sr10]
  count: 1
- id: t2_0214
  scene: stack_row.yaml
  construction: negation
  say: "not the red block in the stack, the other red one"
  target: sr7
  previous: sr2
- id: t2_0215
  scene: stack_row.yaml
  construction: negation
  say: "can you get every block in the front row except the yellow one?"
  targets: [sr7, sr8, sr10]
- id: t2_0216
  scene: stack_row.yaml
  construction: groups
  say: the left stack
  targets: [sr1, sr2, sr3]
- id: t2_0217
  scene: stack_row.yaml
  construction: groups
  say: The front row.
  targets: [sr7, sr8, sr9, sr10]
- id: t2_0218
  scene: stack_row.yaml
  construction: groups
  say: pick up the blue block in the front row
  target: sr8
- id: t2_0219
  scene: stack_row.yaml
  construction: viewpoint
  say: the top block of the stack on my left
  target: sr5
- id: t2_0220
  scene: stack_row.yaml
  construction: viewpoint
  say: I need the block farthest to my right in the front row
  target: sr7
- id: t2_0221
  scene: stack_row.yaml
  construction: viewpoint
  say: The second block from my left in the front row.
  target: sr9
- id: t2_0222
  scene: stack_row.yaml
  construction: distance
  say: "the front-row block nearest the cup"
  ambiguous: [sr8, sr9]
- id: t2_0223
  scene: stack_row.yaml
  construction: distance
  say: The loose block closest to the short stack.
  target: sr10
- id: t2_0224
  scene: stack_row.yaml
  construction: size
  say: go and get the top block of the taller stack
  target: sr3
- id: t2_0225
  scene: stack_row.yaml
  construction: size
  say: the bottom block of the shorter stack
  target: sr4
- id: t2_0226
  scene: stack_row.yaml
  construction: size
  say: grab the short stack
  targets: [sr4, sr5]
- id: t2_0227
  scene: stack_row.yaml
  construction: counting
  say: The three green blocks.
  targets: [sr1, sr5, sr10]
- id: t2_0228
  scene: stack_row.yaml
  construction: counting
  say: the two yellow blocks
  targets: [sr4, sr9]
- id: t2_0229
  scene: stack_row.yaml
  construction: counting
  say: the two cups
  refuse: true
- id: t2_0230
  scene: stack_row.yaml
  construction: counting
  say: can you get the four blocks in the front row
  targets: [sr7, sr8, sr9, sr10]
- id: t2_0231
  scene: stack_row.yaml
  construction: typos
  say: lift the blcok on tpo of the red one
  target: sr3
- id: t2_0232
  scene: stack_row.yaml
  construction: typos
  say: pick up the grene block at the end of the frnt row
  target: sr10
- id: t2_0233
  scene: stack_row.yaml
  construction: typos
  say: "could you grab the cpu between the stakcs?"
  target: sr6
- id: t2_0234
  scene: stack_row.yaml
  construction: polite
  say: could you grab the cup for me
  target: sr6
- id: t2_0235
  scene: stack_row.yaml
  construction: polite
  say: please pick up the red block from the front row
  target: sr7
- id: t2_0236
  scene: stack_row.yaml
  construction: polite
  say: "Would you mind taking the blue block off the top of the stack?"
  target: sr3
- id: t2_0237
  scene: clutter.yaml
  construction: ordinal
  say: the second thing from the left in the front row
  target: cl2
- id: t2_0238
  scene: clutter.yaml
  construction: ordinal
  say: pick up the third object from the right in the middle row
  target: cl6
- id: t2_0239
  scene: clutter.yaml
  construction: ordinal
  say: pass me the leftmost apple
  target: cl5
- id: t2_0240
  scene: clutter.yaml
  construction: typos
  say: grab the frontmost appel
  target: cl5
- id: t2_0241
  scene: clutter.yaml
  construction: middle
  say: Go and get the middle object of the front row.
  ambiguous: [cl2, cl3]
- id: t2_0242
  scene: clutter.yaml
  construction: middle
  say: the thing in the middle of the middle row
  ambiguous: [cl6, cl7]
- id: t2_0243
  scene: clutter.yaml
  construction: middle
  say: the container in the middle of the back row
  target: cl10
- id: t2_0244
  scene: clutter.yaml
  construction: between
  say: the thing between the banana and the can
  target: cl3
- id: t2_0245
  scene: clutter.yaml
  construction: between
  say: "what's between the cup and the bottle"
  target: cl7
- id: t2_0246
  scene: clutter.yaml
  construction: between
  say: bring me the container between the tape and the bag
  target: cl10
- id: t2_0247
  scene: clutter.yaml
  construction: between
  say: the thing between the green apple and the cup
  refuse: true
- id: t2_0248
  scene: clutter.yaml
  construction: between
  say: pick up whatever is between the banana and the bowl
  target: cl6
- id: t2_0249
  scene: clutter.yaml
  construction: negation
  say: "The apple that isn't in the bowl."
  target: cl5
- id: t2_0250
  scene: clutter.yaml
  construction: negation
  say: find the blue thing that is not the bowl
  target: cl3
- id: t2_0251
  scene: clutter.yaml
  construction: negation
  say: "now pick up the apple that isn't green"
  target: cl11
- id: t2_0252
  scene: clutter.yaml
  construction: negation
  say: "lift something from the front row that isn't the block"
  any_of: [cl2, cl3, cl4]
  count: 1
- id: t2_0253
  scene: clutter.yaml
  construction: groups
  say: "Next, take everything in the front row."
  targets: [cl1, cl2, cl3, cl4]
- id: t2_0254
  scene: clutter.yaml
  construction: groups
  say: the object in the back left corner
  target: cl9
- id: t2_0255
  scene: clutter.yaml
  construction: viewpoint
  say: pass me the thing on my far left in the middle row
  target: cl8
- id: t2_0256
  scene: clutter.yaml
  construction: viewpoint
  say: Go and get the thing closest to me on my right.
  target: cl9
- id: t2_0257
  scene: clutter.yaml
  construction: viewpoint
  say: "from your side, the object on the far right at the front"
  target: cl4
- id: t2_0258
  scene: clutter.yaml
  construction: viewpoint
  say: The second thing from my right in the front row.
  target: cl2
- id: t2_0259
  scene: clutter.yaml
  construction: distance
  say: the thing nearest the bag
  target: cl8
- id: t2_0260
  scene: clutter.yaml
  construction: distance
  say: Get me the nearest thing to the tape.
  target: cl5
- id: t2_0261
  scene: clutter.yaml
  construction: distance
  say: Whatever is closest to the red block.
  ambiguous: [cl2, cl5]
- id: t2_0262
  scene: clutter.yaml
  construction: size
  say: grab the tallest thing on the floor
  target: cl8
- id: t2_0263
  scene: clutter.yaml
  construction: size
  say: can you get the tallest thing at the back
  target: cl12
- id: t2_0264
  scene: clutter.yaml
  construction: support
  say: pass me the apple in the bowl
  target: cl11
- id: t2_0265
  scene: clutter.yaml
  construction: support
  say: Go get the thing in the blue bowl.
  target: cl11
- id: t2_0266
  scene: clutter.yaml
  construction: support
  say: grab the apple on the floor
  target: cl5
- id: t2_0267
  scene: clutter.yaml
  construction: support
  say: pick up the bowl with the apple in it
  target: cl10
- id: t2_0268
  scene: clutter.yaml
  construction: counting
  say: the two apples
  targets: [cl5, cl11]
- id: t2_0269
  scene: clutter.yaml
  construction: counting
  say: fetch me the three apples
  refuse: true
- id: t2_0270
  scene: clutter.yaml
  construction: counting
  say: pick up the two blue things
  targets: [cl3, cl10]
- id: t2_0271
  scene: clutter.yaml
  construction: counting
  say: pick any three things from the middle row
  any_of: [cl5, cl6, cl7, cl8]
  count: 3
- id: t2_0272
  scene: clutter.yaml
  construction: typos
  say: Take the bananna.
  target: cl2
- id: t2_0273
  scene: clutter.yaml
  construction: typos
  say: the orage next to the cup
  target: cl7
- id: t2_0274
  scene: clutter.yaml
  construction: typos
  say: "hand me the see-through botle"
  target: cl8
- id: t2_0275
  scene: clutter.yaml
  construction: typos
  say: can you get the aple in the bowl
  target: cl11
- id: t2_0276
  scene: clutter.yaml
  construction: polite
  say: would you mind handing me the tape
  target: cl9
- id: t2_0277
  scene: clutter.yaml
  construction: polite
  say: please fetch the pink bag
  target: cl12
- id: t2_0278
  scene: clutter.yaml
  construction: polite
  say: Could I have the silver can please.
  target: cl4
- id: t2_0279
  scene: clutter.yaml
  construction: polite
  say: "if it's no trouble, pass me the orange"
  target: cl7
- id: t2_0280
  scene: cups_mugs.yaml
  construction: distance
  say: grab the white cup closest to you
  target: cm1
- id: t2_0281
  scene: cups_mugs.yaml
  construction: distance
  say: fetch the white cup farthest away
  target: cm3
- id: t2_0282
  scene: cups_mugs.yaml
  construction: distance
  say: "could you grab the mug nearest the robot?"
  target: cm4
- id: t2_0283
  scene: cups_mugs.yaml
  construction: distance
  say: Take the white mug farther from you.
  target: cm5
- id: t2_0284
  scene: cups_mugs.yaml
  construction: distance
  say: Get the cup nearest the yellow block.
  target: cm6
- id: t2_0285
  scene: cups_mugs.yaml
  construction: distance
  say: "next, take the mug closest to the yellow block"
  target: cm7
- id: t2_0286
  scene: cups_mugs.yaml
  construction: distance
  say: pick up the nearest cup
  ambiguous: [cm1, cm6]
- id: t2_0287
  scene: cups_mugs.yaml
  construction: distance
  say: The white mug nearest the red cup.
  target: cm4
- id: t2_0288
  scene: cups_mugs.yaml
  construction: distance
  say: the white mug closest to the blue cup
  target: cm5
- id: t2_0289
  scene: cups_mugs.yaml
  construction: distance
  say: The cup farthest from you.
  ambiguous: [cm3, cm8]
- id: t2_0290
  scene: cups_mugs.yaml
  construction: ordinal
  say: The second white cup from the front.
  target: cm2
- id: t2_0291
  scene: cups_mugs.yaml
  construction: ordinal
  say: the third cup from the front in the left column
  target: cm3
- id: t2_0292
  scene: cups_mugs.yaml
  construction: ordinal
  say: The fourth white cup counting from the front.
  refuse: true
- id: t2_0293
  scene: cups_mugs.yaml
  construction: ordinal
  say: "next, take the rightmost mug"
  target: cm7
- id: t2_0294
  scene: cups_mugs.yaml
  construction: ordinal
  say: I want the frontmost red thing
  target: cm6
- id: t2_0295
  scene: cups_mugs.yaml
  construction: middle
  say: the middle one of the three white cups
  target: cm2
- id: t2_0296
  scene: cups_mugs.yaml
  construction: middle
  say: grab the cup in the middle of the left column
  target: cm2
- id: t2_0297
  scene: cups_mugs.yaml
  construction: middle
  say: Grab the cup halfway down the left column.
  target: cm2
- id: t2_0298
  scene: cups_mugs.yaml
  construction: between
  say: The thing between the two white mugs.
  refuse: true
- id: t2_0299
  scene: cups_mugs.yaml
  construction: between
  say: pick up the cup between the other two white cups
  target: cm2
- id: t2_0300
  scene: cups_mugs.yaml
  construction: negation
  say: "can you get the cup that isn't white or red?"
  target: cm8
- id: t2_0301
  scene: cups_mugs.yaml
  construction: negation
  say: lift a white cup that is not the nearest one
  any_of: [cm2, cm3]
  count: 1
- id: t2_0302
  scene: cups_mugs.yaml
  construction: negation
  say: "not that mug, the other white one"
  target: cm5
  previous: cm4
- id: t2_0303
  scene: cups_mugs.yaml
  construction: negation
  say: "get the mugs that aren't red"
  targets: [cm4, cm5]
- id: t2_0304
  scene: cups_mugs.yaml
  construction: negation
  say: "take the red thing that isn't a cup"
  target: cm7
- id: t2_0305
  scene: cups_mugs.yaml
  construction: groups
  say: Lift the column of white cups.
  targets: [cm1, cm2, cm3]
- id: t2_0306
  scene: cups_mugs.yaml
  construction: groups
  say: the red pair
  targets: [cm6, cm7]
- id: t2_0307
  scene: cups_mugs.yaml
  construction: groups
  say: fetch me the white mugs in the middle
  targets: [cm4, cm5]
- id: t2_0308
  scene: cups_mugs.yaml
  construction: viewpoint
  say: the white cup closest to me
  target: cm3
- id: t2_0309
  scene: cups_mugs.yaml
  construction: viewpoint
  say: Pass me the mug nearest me.
  target: cm5
- id: t2_0310
  scene: cups_mugs.yaml
  construction: viewpoint
  say: the cup farthest to my left
  target: cm8
- id: t2_0311
  scene: cups_mugs.yaml
  construction: viewpoint
  say: now pick up the white mug farther from me
  target: cm4
- id: t2_0312
  scene: cups_mugs.yaml
  construction: viewpoint
  say: lift the second white cup from my end
  target: cm2
- id: t2_0313
  scene: cups_mugs.yaml
  construction: counting
  say: The three white cups.
  targets: [cm1, cm2, cm3]
- id: t2_0314
  scene: cups_mugs.yaml
  construction: counting
  say: the two white cups
  refuse: true
- id: t2_0315
  scene: cups_mugs.yaml
  construction: counting
  say: all four white cups
  refuse: true
- id: t2_0316
  scene: cups_mugs.yaml
  construction: counting
  say: the two red things
  targets: [cm6, cm7]
- id: t2_0317
  scene: cups_mugs.yaml
  construction: counting
  say: two white mugs
  targets: [cm4, cm5]
- id: t2_0318
  scene: cups_mugs.yaml
  construction: typos
  say: Fetch the whtie mug closest to yuo.
  target: cm4
- id: t2_0319
  scene: cups_mugs.yaml
  construction: typos
  say: the bleu cup
  target: cm8
- id: t2_0320
  scene: cups_mugs.yaml
  construction: polite
  say: could you please bring me the red mug
  target: cm7
- id: t2_0321
  scene: cups_mugs.yaml
  construction: polite
  say: "I'd love the yellow block, if you don't mind"
  target: cm9
- id: t2_0322
  scene: cups_mugs.yaml
  construction: polite
  say: "Please hand me the white cup that's farthest from you."
  target: cm3
- id: t2_0323
  scene: three_groups.yaml
  construction: groups
  say: Fetch the left group.
  targets: [tg1, tg2, tg3]
- id: t2_0324
  scene: three_groups.yaml
  construction: groups
  say: the red block in the right group
  target: tg4
- id: t2_0325
  scene: three_groups.yaml
  construction: groups
  say: the red block in the left group
  target: tg1
- id: t2_0326
  scene: three_groups.yaml
  construction: groups
  say: pick up the yellow block in the back group
  target: tg8
- id: t2_0327
  scene: three_groups.yaml
  construction: groups
  say: I want the group with the cup in it
  targets: [tg4, tg5, tg6]
- id: t2_0328
  scene: three_groups.yaml
  construction: groups
  say: grab the blue thing in the left group
  target: tg2
- id: t2_0329
  scene: three_groups.yaml
  construction: groups
  say: The things at the back.
  targets: [tg7, tg8, tg9]
- id: t2_0330
  scene: three_groups.yaml
  construction: groups
  say: fetch the block at the back of the left group
  target: tg3
- id: t2_0331
  scene: three_groups.yaml
  construction: groups
  say: the green thing in the right group
  target: tg5
- id: t2_0332
  scene: three_groups.yaml
  construction: groups
  say: go and get the blue block in the group on the right
  refuse: true
- id: t2_0333
  scene: three_groups.yaml
  construction: ordinal
  say: find the leftmost thing in the back row
  target: tg7
- id: t2_0334
  scene: three_groups.yaml
  construction: ordinal
  say: pick up the second block from the left at the front
  target: tg2
- id: t2_0335
  scene: three_groups.yaml
  construction: ordinal
  say: Go get the rightmost red thing.
  target: tg4
- id: t2_0336
  scene: three_groups.yaml
  construction: ordinal
  say: The third thing from the right at the back.
  target: tg7
- id: t2_0337
  scene: three_groups.yaml
  construction: middle
  say: Pick up the middle of the back line.
  target: tg8
- id: t2_0338
  scene: three_groups.yaml
  construction: middle
  say: Grab the block in the centre of the three at the back.
  target: tg8
- id: t2_0339
  scene: three_groups.yaml
  construction: middle
  say: the middle block of the four at the front
  ambiguous: [tg2, tg4]
- id: t2_0340
  scene: three_groups.yaml
  construction: between
  say: the thing between the apple and the pear
  target: tg8
- id: t2_0341
  scene: three_groups.yaml
  construction: between
  say: "what's between the two groups at the front"
  refuse: true
- id: t2_0342
  scene: three_groups.yaml
  construction: negation
  say: "The red thing that isn't a block."
  target: tg7
- id: t2_0343
  scene: three_groups.yaml
  construction: negation
  say: "get a yellow block that's not at the back"
  target: tg3
- id: t2_0344
  scene: three_groups.yaml
  construction: negation
  say: "not the red block on the left, the other red block"
  target: tg4
  previous: tg1
- id: t2_0345
  scene: three_groups.yaml
  construction: negation
  say: everything in the right group except the cup
  targets: [tg4, tg5]
- id: t2_0346
  scene: three_groups.yaml
  construction: negation
  say: "a block that isn't red or yellow"
  any_of: [tg2, tg5]
  count: 1
- id: t2_0347
  scene: three_groups.yaml
  construction: viewpoint
  say: give me the group on my left
  targets: [tg4, tg5, tg6]
- id: t2_0348
  scene: three_groups.yaml
  construction: viewpoint
  say: the red block on my right
  target: tg1
- id: t2_0349
  scene: three_groups.yaml
  construction: viewpoint
  say: the thing on my right at the back
  target: tg7
- id: t2_0350
  scene: three_groups.yaml
  construction: viewpoint
  say: the block closest to me
  target: tg8
- id: t2_0351
  scene: three_groups.yaml
  construction: viewpoint
  say: Now pick up the front block farthest to my left.
  target: tg5
- id: t2_0352
  scene: three_groups.yaml
  construction: distance
  say: the block nearest the cup
  ambiguous: [tg4, tg5]
- id: t2_0353
  scene: three_groups.yaml
  construction: distance
  say: take the thing closest to the apple
  target: tg8
- id: t2_0354
  scene: three_groups.yaml
  construction: distance
  say: the block farthest from the pear
  target: tg1
- id: t2_0355
  scene: three_groups.yaml
  construction: size
  say: The taller of the two fruits.
  target: tg9
- id: t2_0356
  scene: three_groups.yaml
  construction: counting
  say: the three red things
  targets: [tg1, tg4, tg7]
- id: t2_0357
  scene: three_groups.yaml
  construction: counting
  say: the two blue things
  targets: [tg2, tg6]
- id: t2_0358
  scene: three_groups.yaml
  construction: counting
  say: The three yellow blocks.
  refuse: true
- id: t2_0359
  scene: three_groups.yaml
  construction: counting
  say: Three blocks from the front.
  any_of: [tg1, tg2, tg4, tg5]
  count: 3
- id: t2_0360
  scene: three_groups.yaml
  construction: typos
  say: The gren pear.
  target: tg9
- id: t2_0361
  scene: three_groups.yaml
  construction: typos
  say: Pick up the blue cpu in the rihgt group.
  target: tg6
- id: t2_0362
  scene: three_groups.yaml
  construction: polite
  say: "Would you grab the apple for me please?"
  target: tg7
- id: t2_0363
  scene: three_groups.yaml
  construction: polite
  say: "can you pass the yellow block from the left group, please"
  target: tg3
- id: t2_0364
  scene: sizes.yaml
  construction: size
  say: the big red block
  target: sz1
- id: t2_0365
  scene: sizes.yaml
  construction: size
  say: go and get the little red one
  target: sz2
- id: t2_0366
  scene: sizes.yaml
  construction: size
  say: go get the small blue block
  target: sz3
- id: t2_0367
  scene: sizes.yaml
  construction: size
  say: the larger blue block
  target: sz4
- id: t2_0368
  scene: sizes.yaml
  construction: size
  say: The biggest green block.
  target: sz5
- id: t2_0369
  scene: sizes.yaml
  construction: size
  say: "I'm looking for the smallest green block"
  target: sz7
- id: t2_0370
  scene: sizes.yaml
  construction: size
  say: "I want the medium-sized green block"
  target: sz6
- id: t2_0371
  scene: sizes.yaml
  construction: size
  say: pick up the tall yellow block
  target: sz8
- id: t2_0372
  scene: sizes.yaml
  construction: size
  say: the flat yellow block
  target: sz9
- id: t2_0373
  scene: sizes.yaml
  construction: size
  say: I want the shorter yellow block
  target: sz9
- id: t2_0374
  scene: sizes.yaml
  construction: size
  say: The big cup.
  target: sz10
- id: t2_0375
  scene: sizes.yaml
  construction: size
  say: can you pick up the smaller cup
  target: sz11
- id: t2_0376
  scene: sizes.yaml
  construction: size
  say: A small block.
  any_of: [sz2, sz3, sz7]
  count: 1
- id: t2_0377
  scene: sizes.yaml
  construction: size
  say: a big block
  any_of: [sz1, sz4, sz5]
  count: 1
- id: t2_0378
  scene: sizes.yaml
  construction: size
  say: the tiny green one
  target: sz7
- id: t2_0379
  scene: sizes.yaml
  construction: size
  say: now pick up the huge red block
  target: sz1
- id: t2_0380
  scene: sizes.yaml
  construction: size
  say: the biggest block
  ambiguous: [sz1, sz4, sz5]
- id: t2_0381
  scene: sizes.yaml
  construction: size
  say: the smallest thing
  ambiguous: [sz2, sz3, sz7]
- id: t2_0382
  scene: sizes.yaml
  construction: size
  say: the tallest block
  target: sz8
- id: t2_0383
  scene: sizes.yaml
  construction: size
  say: get me the small white cup
  target: sz11
- id: t2_0384
  scene: sizes.yaml
  construction: size
  say: The big purple block.
  refuse: true
- id: t2_0385
  scene: sizes.yaml
  construction: size
  say: the smaller of the two red blocks
  target: sz2
- id: t2_0386
  scene: sizes.yaml
  construction: size
  say: The bigger of the white cups.
  target: sz10
- id: t2_0387
  scene: sizes.yaml
  construction: size
  say: the little blue one
  target: sz3
- id: t2_0388
  scene: sizes.yaml
  construction: size
  say: The big block on the left of the front row.
  target: sz1
- id: t2_0389
  scene: sizes.yaml
  construction: size
  say: "can you pick up the short yellow block?"
  target: sz9
- id: t2_0390
  scene: sizes.yaml
  construction: ordinal
  say: Grab the second block from the left in the front row.
  target: sz2
- id: t2_0391
  scene: sizes.yaml
  construction: ordinal
  say: The third block from the left in the middle row.
  target: sz7
- id: t2_0392
  scene: sizes.yaml
  construction: ordinal
  say: Find the rightmost block in the middle row.
  target: sz9
- id: t2_0393
  scene: sizes.yaml
  construction: middle
  say: the middle block of the middle row
  target: sz7
- id: t2_0394
  scene: sizes.yaml
  construction: middle
  say: Grab the middle of the front row.
  ambiguous: [sz2, sz3]
- id: t2_0395
  scene: sizes.yaml
  construction: middle
  say: go get the middle one of the three green blocks
  target: sz6
- id: t2_0396
  scene: sizes.yaml
  construction: negation
  say: "could you hand me the red block that isn't big?"
  target: sz2
- id: t2_0397
  scene: sizes.yaml
  construction: negation
  say: a green block that is not the smallest
  any_of: [sz5, sz6]
  count: 1
- id: t2_0398
  scene: sizes.yaml
  construction: negation
  say: "not the small blue block, the other one"
  target: sz4
  previous: sz3
- id: t2_0399
  scene: sizes.yaml
  construction: between
  say: "what's between the big red block and the big blue block"
  targets: [sz2, sz3]
- id: t2_0400
  scene: sizes.yaml
  construction: between
  say: go and get the block between the big green block and the small green one
  target: sz6
- id: t2_0401
  scene: sizes.yaml
  construction: distance
  say: "next, take the cup nearest the big green block"
  target: sz10
- id: t2_0402
  scene: sizes.yaml
  construction: viewpoint
  say: Pick up the small block on my left in the front row.
  target: sz3
- id: t2_0403
  scene: sizes.yaml
  construction: viewpoint
  say: the big block on my right at the front
  target: sz1
- id: t2_0404
  scene: sizes.yaml
  construction: counting
  say: the three green blocks
  targets: [sz5, sz6, sz7]
- id: t2_0405
  scene: sizes.yaml
  construction: counting
  say: Two small red blocks.
  refuse: true
- id: t2_0406
  scene: sizes.yaml
  construction: counting
  say: Bring me the two cups.
  targets: [sz10, sz11]
- id: t2_0407
  scene: sizes.yaml
  construction: typos
  say: I want the smal red blcok
  target: sz2
- id: t2_0408
  scene: sizes.yaml
  construction: typos
  say: "Can you pick up the bigest green block?"
  target: sz5
- id: t2_0409
  scene: sizes.yaml
  construction: polite
  say: Please pass me the tall yellow block.
  target: sz8
- id: t2_0410
  scene: sizes.yaml
  construction: polite
  say: could you get me the little cup please
  target: sz11
- id: t2_0411
  scene: table.yaml
  construction: support
  say: the apple in the box
  target: tt3
- id: t2_0412
  scene: table.yaml
  construction: support
  say: I need the block in the box
  target: tt2
- id: t2_0413
  scene: table.yaml
  construction: support
  say: The block on top of the red block.
  target: tt5
- id: t2_0414
  scene: table.yaml
  construction: support
  say: the block under the white one
  target: tt4
- id: t2_0415
  scene: table.yaml
  construction: support
  say: Fetch me the orange in the bowl.
  target: tt9
- id: t2_0416
  scene: table.yaml
  construction: support
  say: The thing in the black bowl.
  target: tt9
- id: t2_0417
  scene: table.yaml
  construction: support
  say: grab the block standing right on the table
  target: tt4
- id: t2_0418
  scene: table.yaml
  construction: support
  say: pass me the things in the brown box
  targets: [tt2, tt3]
- id: t2_0419
  scene: table.yaml
  construction: support
  say: the apple in the bowl
  refuse: true
- id: t2_0420
  scene: table.yaml
  construction: support
  say: The container with the orange in it.
  target: tt8
- id: t2_0421
  scene: table.yaml
  construction: support
  say: the block that is sitting on another block
  target: tt5
- id: t2_0422
  scene: table.yaml
  construction: ordinal
  say: fetch the leftmost thing at the front
  target: tt7
- id: t2_0423
  scene: table.yaml
  construction: middle
  say: the thing in the middle of the front
  target: tt6
- id: t2_0424
  scene: table.yaml
  construction: between
  say: "What's between the cup and the bowl?"
  target: tt6
- id: t2_0425
  scene: table.yaml
  construction: between
  say: "next, take the stack between the box and the can"
  targets: [tt4, tt5]
- id: t2_0426
  scene: table.yaml
  construction: negation
  say: "hand me the block that isn't red and isn't in the box"
  target: tt5
- id: t2_0427
  scene: table.yaml
  construction: negation
  say: "next, take a container that isn't the bowl"
  target: tt1
- id: t2_0428
  scene: table.yaml
  construction: negation
  say: "Something to drink from that isn't the blue mug."
  target: tt7
- id: t2_0429
  scene: table.yaml
  construction: viewpoint
  say: the container on my left
  target: tt8
- id: t2_0430
  scene: table.yaml
  construction: viewpoint
  say: grab the object closest to me
  target: tt10
- id: t2_0431
  scene: table.yaml
  construction: viewpoint
  say: "ok, grab the container on my right"
  target: tt1
- id: t2_0432
  scene: table.yaml
  construction: viewpoint
  say: "from your side, can you get the container on the left"
  target: tt1
- id: t2_0433
  scene: table.yaml
  construction: distance
  say: the container nearest the can
  target: tt8
- id: t2_0434
  scene: table.yaml
  construction: counting
  say: the two stacked blocks
  targets: [tt4, tt5]
- id: t2_0435
  scene: table.yaml
  construction: counting
  say: now pick up the three blocks
  targets: [tt2, tt4, tt5]
- id: t2_0436
  scene: table.yaml
  construction: counting
  say: Take the two apples.
  refuse: true
- id: t2_0437
  scene: table.yaml
  construction: typos
  say: grab the oragne in the bowl
  target: tt9
- id: t2_0438
  scene: table.yaml
  construction: typos
  say: the apel in the box
  target: tt3
- id: t2_0439
  scene: table.yaml
  construction: polite
  say: could you please hand me the blue mug
  target: tt6
- id: t2_0440
  scene: table.yaml
  construction: polite
  say: "Would you mind getting the silver can off the table?"
  target: tt10
- id: t2_0441
  scene: table.yaml
  construction: polite
  say: Please pass the yellow cup.
  target: tt7
- id: t2_0442
  scene: table.yaml
  construction: polite
  say: "could you pass me the orange, please"
  target: tt9
