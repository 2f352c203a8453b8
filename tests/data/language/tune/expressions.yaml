# Tuning corpus of referring expressions (see README.md). One entry per sentence;
# scene files are in scenes/. Answers are scene object ids.

- id: t0001
  scene: rows.yaml
  construction: ordinal
  say: pick up the second block from the left
  target: k1
- id: t0002
  scene: rows.yaml
  construction: ordinal
  say: the third block from the right
  target: f3
- id: t0003
  scene: rows.yaml
  construction: ordinal
  say: grab the second block from the left in the front row
  target: f2
- id: t0004
  scene: rows.yaml
  construction: ordinal
  say: pick up the second block in the back row
  target: k2
- id: t0005
  scene: rows.yaml
  construction: ordinal
  say: take the last block on the right in the front row
  target: f4
- id: t0006
  scene: rows.yaml
  construction: ordinal
  say: the second red block from the right
  target: k2
- id: t0007
  scene: rows.yaml
  construction: ordinal
  say: pick up the block third from the left
  target: f2
- id: t0008
  scene: rows.yaml
  construction: ordinal
  say: grab the 2nd blue block from the left
  target: f2
- id: t0009
  scene: rows.yaml
  construction: ordinal
  say: grab the fourth block from the left
  target: k2
- id: t0010
  scene: rows.yaml
  construction: ordinal
  say: the first block in the front row
  target: f1
- id: t0011
  scene: rows.yaml
  construction: ordinal
  say: hand me the fifth block counting from the left
  target: f3
- id: t0012
  scene: rows.yaml
  construction: ordinal
  say: the eighth block from the left
  refuse: true
- id: t0013
  scene: rows.yaml
  construction: ordinal
  say: "in the back row, the third block from the right"
  target: k1
- id: t0014
  scene: column.yaml
  construction: ordinal
  say: give me the third nearest block
  target: c3
- id: t0015
  scene: column.yaml
  construction: ordinal
  say: pick up the second nearest block
  target: c2
- id: t0016
  scene: column.yaml
  construction: ordinal
  say: the last block in the column
  target: c4
- id: t0017
  scene: column.yaml
  construction: ordinal
  say: grab the first block of the column
  target: c1
- id: t0018
  scene: column.yaml
  construction: ordinal
  say: take the second green block counting from you
  target: c3
- id: t0019
  scene: column.yaml
  construction: ordinal
  say: hand me the second farthest block
  target: c3
- id: t0020
  scene: column.yaml
  construction: ordinal
  say: the fifth nearest block
  refuse: true
- id: t0021
  scene: pairs.yaml
  construction: ordinal
  say: get me the 2nd largest box
  target: x2
- id: t0022
  scene: pairs.yaml
  construction: ordinal
  say: pick up the second tallest block
  target: k1
- id: t0023
  scene: pairs.yaml
  construction: ordinal
  say: the second biggest cup
  target: c2
- id: t0024
  scene: clutter.yaml
  construction: ordinal
  say: bring me the second object from the left in the back row
  target: o10
- id: t0025
  scene: clutter.yaml
  construction: ordinal
  say: grab the third thing from the left in the front row
  target: o3
- id: t0026
  scene: clutter.yaml
  construction: ordinal
  say: the second fruit from the right
  target: o6
- id: t0027
  scene: stacks.yaml
  construction: ordinal
  say: lift the second block from the top of the tall stack
  target: a2
- id: t0028
  scene: stacks.yaml
  construction: ordinal
  say: take the third block from the bottom of the tall stack
  target: a3
- id: t0029
  scene: kitchen.yaml
  construction: ordinal
  say: the second mug from the right
  target: m1
- id: t0030
  scene: rows.yaml
  construction: middle
  say: pick up the middle block of the back row
  target: k2
- id: t0031
  scene: rows.yaml
  construction: middle
  say: pick up the one in the middle of the back row
  target: k2
- id: t0032
  scene: rows.yaml
  construction: middle
  say: the block in the middle of the front row
  ambiguous: [f2, f3]
- id: t0033
  scene: rows.yaml
  construction: middle
  say: grab the middle red block
  target: k2
- id: t0034
  scene: rows.yaml
  construction: middle
  say: grab the middle block
  target: k2
- id: t0035
  scene: rows.yaml
  construction: middle
  say: the center block of the back row
  target: k2
- id: t0036
  scene: rows.yaml
  construction: middle
  say: I want the middle one of the three blocks at the back
  target: k2
- id: t0037
  scene: column.yaml
  construction: middle
  say: the middle block of the column
  ambiguous: [c2, c3]
- id: t0038
  scene: column.yaml
  construction: middle
  say: take the one in the middle of the column
  ambiguous: [c2, c3]
- id: t0039
  scene: groups.yaml
  construction: middle
  say: show me the middle block of the left group
  target: g2
- id: t0040
  scene: groups.yaml
  construction: middle
  say: the block in the middle of the right group
  target: h2
- id: t0041
  scene: groups.yaml
  construction: middle
  say: pick up the thing in the middle
  target: p1
- id: t0042
  scene: groups.yaml
  construction: middle
  say: pick up the center block of the left cluster
  target: g2
- id: t0043
  scene: groups.yaml
  construction: middle
  say: the middle one in the right group
  target: h2
- id: t0044
  scene: clutter.yaml
  construction: middle
  say: grab the thing right in the center of the table
  target: o6
- id: t0045
  scene: clutter.yaml
  construction: middle
  say: the middle object in the back row
  ambiguous: [o10, o11]
- id: t0046
  scene: clutter.yaml
  construction: middle
  say: hand me the middle one of the front row
  ambiguous: [o2, o3]
- id: t0047
  scene: kitchen.yaml
  construction: middle
  say: the middle one in the front row
  target: m2
- id: t0048
  scene: kitchen.yaml
  construction: middle
  say: give me the one in the middle at the back
  target: j1
- id: t0049
  scene: kitchen.yaml
  construction: middle
  say: hand me the object in the middle of the front row
  target: m2
- id: t0050
  scene: kitchen.yaml
  construction: middle
  say: the thing in the middle of the back row
  target: j1
- id: t0051
  scene: stacks.yaml
  construction: middle
  say: take the middle block of the tall stack
  target: a2
- id: t0052
  scene: stacks.yaml
  construction: middle
  say: the block in the middle of the stack of three
  target: a2
- id: t0053
  scene: stacks.yaml
  construction: middle
  say: get me the top block of the middle stack
  target: d2
- id: t0054
  scene: pairs.yaml
  construction: middle
  say: the middle block of the row
  ambiguous: [k2, k3]
- id: t0055
  scene: rows.yaml
  construction: between
  say: bring me the block between the two red blocks in the front row
  target: f2
- id: t0056
  scene: rows.yaml
  construction: between
  say: the block between the blue block and the yellow block in the back row
  target: k2
- id: t0057
  scene: rows.yaml
  construction: between
  say: grab the block between the blue block and the green block in the front row
  target: f3
- id: t0058
  scene: groups.yaml
  construction: between
  say: lift the thing in between the two groups
  target: p1
- id: t0059
  scene: groups.yaml
  construction: between
  say: the cup between the groups
  target: p1
- id: t0060
  scene: clutter.yaml
  construction: between
  say: pick up the thing between the mug and the cup
  target: o3
- id: t0061
  scene: clutter.yaml
  construction: between
  say: pick up the object between the banana and the tape
  target: o6
- id: t0062
  scene: clutter.yaml
  construction: between
  say: the item between the bag and the orange
  target: o10
- id: t0063
  scene: clutter.yaml
  construction: between
  say: whatever is between the apple and the can
  target: o2
- id: t0064
  scene: clutter.yaml
  construction: between
  say: grab the fruit between the banana and the tape
  target: o6
- id: t0065
  scene: clutter.yaml
  construction: between
  say: the thing between the pear and the bottle
  target: o7
- id: t0066
  scene: clutter.yaml
  construction: between
  say: grab the thing in between the jar and the purple block
  target: o11
- id: t0067
  scene: kitchen.yaml
  construction: between
  say: I want the cup between the two mugs
  target: m2
- id: t0068
  scene: kitchen.yaml
  construction: between
  say: the thing between the bowl and the bucket
  target: j1
- id: t0069
  scene: kitchen.yaml
  construction: between
  say: "what's between the mugs"
  target: m2
- id: t0070
  scene: boxes.yaml
  construction: between
  say: show me the block between the brown box and the white box
  target: r1
- id: t0071
  scene: boxes.yaml
  construction: between
  say: pick up the block between the bowl and the blue box
  target: g1
- id: t0072
  scene: boxes.yaml
  construction: between
  say: the thing between the red block and the green block
  refuse: true
- id: t0073
  scene: column.yaml
  construction: between
  say: pick up the block between the red block and the blue block
  target: c3
- id: t0074
  scene: column.yaml
  construction: between
  say: the block between the two green blocks
  target: c2
- id: t0075
  scene: stacks.yaml
  construction: between
  say: grab the yellow block in between the cup and the blue block on the floor
  target: d2
- id: t0076
  scene: pairs.yaml
  construction: between
  say: the bottle between the small cup and the short bottle
  target: t1
- id: t0077
  scene: pairs.yaml
  construction: between
  say: hand me the block between the little red block and the green block
  target: k3
- id: t0078
  scene: pairs.yaml
  construction: between
  say: the thing between the two cups
  refuse: true
- id: t0079
  scene: pairs.yaml
  construction: between
  say: get the thing between the two bottles
  refuse: true
- id: t0080
  scene: kitchen.yaml
  construction: negation
  say: give me the mug that is not on the left
  target: m3
- id: t0081
  scene: kitchen.yaml
  construction: negation
  say: the other mug
  previous: m1
  target: m3
- id: t0082
  scene: kitchen.yaml
  construction: negation
  say: "no, the other one"
  previous: m3
  target: m1
- id: t0083
  scene: kitchen.yaml
  construction: negation
  say: take the thing in the bowl that is not the apple
  target: q1b
- id: t0084
  scene: kitchen.yaml
  construction: negation
  say: the white mug that is not on my left
  target: m1
- id: t0085
  scene: kitchen.yaml
  construction: negation
  say: "get me the fruit that isn't in the bowl"
  refuse: true
- id: t0086
  scene: boxes.yaml
  construction: negation
  say: "the box that isn't white"
  ambiguous: [x1, x3]
- id: t0087
  scene: boxes.yaml
  construction: negation
  say: bring me the red block that is not in a box
  target: r1
- id: t0088
  scene: boxes.yaml
  construction: negation
  say: the box that is not empty
  ambiguous: [x1, x2]
- id: t0089
  scene: boxes.yaml
  construction: negation
  say: any block except the blue one
  any_of: [g1, r1, x1a, x2a]
  count: 1
- id: t0090
  scene: boxes.yaml
  construction: negation
  say: lift the box that is neither white nor brown
  target: x3
- id: t0091
  scene: groups.yaml
  construction: negation
  say: the block in the left group that is not red
  target: g2
- id: t0092
  scene: groups.yaml
  construction: negation
  say: any block except the red ones
  any_of: [g2, h1, h3]
  count: 1
- id: t0093
  scene: groups.yaml
  construction: negation
  say: a block that is not in the left group
  any_of: [h1, h2, h3]
  count: 1
- id: t0094
  scene: column.yaml
  construction: negation
  say: pick up the block that is not green and not red
  target: c4
- id: t0095
  scene: column.yaml
  construction: negation
  say: the other green block
  previous: c1
  target: c3
- id: t0096
  scene: column.yaml
  construction: negation
  say: "grab the green block that isn't closest to the robot"
  target: c3
- id: t0097
  scene: stacks.yaml
  construction: negation
  say: the blue block that is not on a stack
  target: e2
- id: t0098
  scene: stacks.yaml
  construction: negation
  say: I want the green block that is not under another block
  target: e1
- id: t0099
  scene: clutter.yaml
  construction: negation
  say: "the red thing that isn't the apple"
  target: o4
- id: t0100
  scene: clutter.yaml
  construction: negation
  say: "show me the green thing that's not a bottle"
  target: o6
- id: t0101
  scene: clutter.yaml
  construction: negation
  say: the block that is not purple
  refuse: true
- id: t0102
  scene: pairs.yaml
  construction: negation
  say: "pick up the cup that isn't the big one"
  target: c2
- id: t0103
  scene: pairs.yaml
  construction: negation
  say: the bottle that is not tall
  target: t2
- id: t0104
  scene: pairs.yaml
  construction: negation
  say: "grab the block that isn't red or green"
  target: k3
- id: t0105
  scene: pairs.yaml
  construction: negation
  say: the non-white cup
  refuse: true
- id: t0106
  scene: rows.yaml
  construction: negation
  say: hand me the other blue block
  previous: f2
  target: k1
- id: t0107
  scene: rows.yaml
  construction: negation
  say: "the red block in the front row that isn't on the left"
  target: f3
- id: t0108
  scene: rows.yaml
  construction: negation
  say: "give me the non-red block in the back row that isn't yellow"
  target: k1
- id: t0109
  scene: rows.yaml
  construction: negation
  say: "the front-row block that isn't red"
  ambiguous: [f2, f4]
- id: t0110
  scene: rows.yaml
  construction: groups
  say: take the back row
  targets: [k1, k2, k3]
- id: t0111
  scene: rows.yaml
  construction: groups
  say: pick up the row of blocks in front of the robot
  targets: [f1, f2, f3, f4]
- id: t0112
  scene: rows.yaml
  construction: groups
  say: the leftmost block in the back row
  target: k1
- id: t0113
  scene: rows.yaml
  construction: groups
  say: get me the rightmost block of the front row
  target: f4
- id: t0114
  scene: rows.yaml
  construction: groups
  say: grab the red block in the back row
  target: k2
- id: t0115
  scene: rows.yaml
  construction: groups
  say: the blue one in the front row
  target: f2
- id: t0116
  scene: rows.yaml
  construction: groups
  say: bring me the far row of blocks
  targets: [k1, k2, k3]
- id: t0117
  scene: rows.yaml
  construction: groups
  say: the green block in the front row
  target: f4
- id: t0118
  scene: rows.yaml
  construction: groups
  say: lift the blue block in the back row
  target: k1
- id: t0119
  scene: column.yaml
  construction: groups
  say: the column of blocks
  targets: [c1, c2, c3, c4]
- id: t0120
  scene: column.yaml
  construction: groups
  say: pick up the nearest block in the column
  target: c1
- id: t0121
  scene: column.yaml
  construction: groups
  say: the red block in the column
  target: c2
- id: t0122
  scene: groups.yaml
  construction: groups
  say: grab the left group
  targets: [g1, g2, g3]
- id: t0123
  scene: groups.yaml
  construction: groups
  say: the group on the right
  targets: [h1, h2, h3]
- id: t0124
  scene: groups.yaml
  construction: groups
  say: I want the blue block in the left group
  target: g2
- id: t0125
  scene: groups.yaml
  construction: groups
  say: the blue block in the right group
  target: h3
- id: t0126
  scene: groups.yaml
  construction: groups
  say: show me the front block of the right group
  target: h1
- id: t0127
  scene: groups.yaml
  construction: groups
  say: the back block of the left group
  target: g3
- id: t0128
  scene: groups.yaml
  construction: groups
  say: pick up the red block in the right group
  target: h2
- id: t0129
  scene: groups.yaml
  construction: groups
  say: the right cluster
  targets: [h1, h2, h3]
- id: t0130
  scene: groups.yaml
  construction: groups
  say: grab the group of blocks on the left
  targets: [g1, g2, g3]
- id: t0131
  scene: clutter.yaml
  construction: groups
  say: grab the back row
  targets: [o10, o11, o12, o9]
- id: t0132
  scene: clutter.yaml
  construction: groups
  say: the leftmost thing in the middle row
  target: o5
- id: t0133
  scene: clutter.yaml
  construction: groups
  say: hand me the rightmost object in the front row
  target: o4
- id: t0134
  scene: clutter.yaml
  construction: groups
  say: the front row
  targets: [o1, o2, o3, o4]
- id: t0135
  scene: clutter.yaml
  construction: groups
  say: give me the fruit in the back row
  target: o11
- id: t0136
  scene: kitchen.yaml
  construction: groups
  say: the row of things in front
  targets: [m1, m2, m3]
- id: t0137
  scene: pairs.yaml
  construction: groups
  say: take the row of blocks
  targets: [k1, k2, k3, k4]
- id: t0138
  scene: pairs.yaml
  construction: groups
  say: the back row
  targets: [x1, x2]
- id: t0139
  scene: pairs.yaml
  construction: groups
  say: get me the bottle at the right end of the front row
  target: t2
- id: t0140
  scene: kitchen.yaml
  construction: viewpoint
  say: the mug on your left
  target: m1
- id: t0141
  scene: kitchen.yaml
  construction: viewpoint
  say: bring me the mug on my left
  target: m3
- id: t0142
  scene: kitchen.yaml
  construction: viewpoint
  say: pick up the mug on my right
  target: m1
- id: t0143
  scene: kitchen.yaml
  construction: viewpoint
  say: the mug on your right
  target: m3
- id: t0144
  scene: kitchen.yaml
  construction: viewpoint
  say: lift the mug on the left side of the table
  target: m1
- id: t0145
  scene: groups.yaml
  construction: viewpoint
  say: the group on my left
  targets: [h1, h2, h3]
- id: t0146
  scene: groups.yaml
  construction: viewpoint
  say: pick up the red block on my left
  target: h2
- id: t0147
  scene: groups.yaml
  construction: viewpoint
  say: the blue block on your right
  target: h3
- id: t0148
  scene: groups.yaml
  construction: viewpoint
  say: grab the blue block on my right
  target: g2
- id: t0149
  scene: groups.yaml
  construction: viewpoint
  say: grab the blocks on the left side of the table
  targets: [g1, g2, g3]
- id: t0150
  scene: column.yaml
  construction: viewpoint
  say: the block closest to you
  target: c1
- id: t0151
  scene: column.yaml
  construction: viewpoint
  say: I want the block nearest to me
  target: c4
- id: t0152
  scene: column.yaml
  construction: viewpoint
  say: the block farthest from you
  target: c4
- id: t0153
  scene: column.yaml
  construction: viewpoint
  say: hand me the block farthest from me
  target: c1
- id: t0154
  scene: column.yaml
  construction: viewpoint
  say: show me the green block closest to me
  target: c3
- id: t0155
  scene: column.yaml
  construction: viewpoint
  say: the thing on your left at the back
  target: u3
- id: t0156
  scene: column.yaml
  construction: viewpoint
  say: pick up the block right in front of the robot
  target: c1
- id: t0157
  scene: rows.yaml
  construction: viewpoint
  say: the blue block closest to you
  target: f2
- id: t0158
  scene: rows.yaml
  construction: viewpoint
  say: grab the blue block nearest to me
  target: k1
- id: t0159
  scene: rows.yaml
  construction: viewpoint
  say: the red block on my left
  target: f3
- id: t0160
  scene: clutter.yaml
  construction: viewpoint
  say: hand me the thing on your far left in the back
  target: o9
- id: t0161
  scene: clutter.yaml
  construction: viewpoint
  say: the object on my far left in the back row
  target: o12
- id: t0162
  scene: clutter.yaml
  construction: viewpoint
  say: give me the red thing on my left
  target: o4
- id: t0163
  scene: clutter.yaml
  construction: viewpoint
  say: the green thing on your right
  target: o8
- id: t0164
  scene: clutter.yaml
  construction: viewpoint
  say: take the green thing on my right
  target: o6
- id: t0165
  scene: column.yaml
  construction: viewpoint
  say: the thing on my right closest to you
  target: u1
- id: t0166
  scene: stacks.yaml
  construction: viewpoint
  say: get me the blue block on your right
  target: e2
- id: t0167
  scene: stacks.yaml
  construction: viewpoint
  say: the blue block on my right
  target: a3
- id: t0168
  scene: pairs.yaml
  construction: viewpoint
  say: bring me the cup on my left
  target: c2
- id: t0169
  scene: pairs.yaml
  construction: viewpoint
  say: the bottle on your left
  target: t1
- id: t0170
  scene: boxes.yaml
  construction: viewpoint
  say: lift the box closest to me
  target: x3
- id: t0171
  scene: boxes.yaml
  construction: viewpoint
  say: the red block on my left
  target: x2a
- id: t0172
  scene: boxes.yaml
  construction: viewpoint
  say: pick up the box in front of you on your right
  target: x2
- id: t0173
  scene: clutter.yaml
  construction: distance
  say: the thing next to the pear
  target: o7
- id: t0174
  scene: clutter.yaml
  construction: distance
  say: grab the fruit near the bag
  target: o5
- id: t0175
  scene: clutter.yaml
  construction: distance
  say: the purple block by the orange
  target: o12
- id: t0176
  scene: clutter.yaml
  construction: distance
  say: I want the object closest to the bottle
  target: o7
- id: t0177
  scene: clutter.yaml
  construction: distance
  say: the red thing close to the can
  target: o4
- id: t0178
  scene: clutter.yaml
  construction: distance
  say: show me the red thing far from the can
  target: o1
- id: t0179
  scene: clutter.yaml
  construction: distance
  say: grab the object farthest from the apple
  target: o12
- id: t0180
  scene: clutter.yaml
  construction: distance
  say: the fruit closest to the can
  target: o6
- id: t0181
  scene: kitchen.yaml
  construction: distance
  say: pick up the mug next to the bucket
  target: m3
- id: t0182
  scene: kitchen.yaml
  construction: distance
  say: the mug near the bowl
  target: m1
- id: t0183
  scene: kitchen.yaml
  construction: distance
  say: grab the white mug far from the bowl
  target: m3
- id: t0184
  scene: column.yaml
  construction: distance
  say: the block next to the cup
  target: c2
- id: t0185
  scene: column.yaml
  construction: distance
  say: pick up the block beside the can
  target: c1
- id: t0186
  scene: column.yaml
  construction: distance
  say: hand me the block near the mug
  target: c4
- id: t0187
  scene: column.yaml
  construction: distance
  say: the block close to the bowl
  target: c3
- id: t0188
  scene: column.yaml
  construction: distance
  say: give me the block far from the can
  target: c4
- id: t0189
  scene: column.yaml
  construction: distance
  say: the block farthest from the mug
  target: c1
- id: t0190
  scene: pairs.yaml
  construction: distance
  say: take the block next to the small cup
  target: k2
- id: t0191
  scene: pairs.yaml
  construction: distance
  say: the cup near the big red block
  target: c1
- id: t0192
  scene: pairs.yaml
  construction: distance
  say: get me the box closest to the green block
  target: x1
- id: t0193
  scene: stacks.yaml
  construction: distance
  say: the yellow block next to the cup
  target: d2
- id: t0194
  scene: stacks.yaml
  construction: distance
  say: bring me the green block near the cup
  target: d1
- id: t0195
  scene: stacks.yaml
  construction: distance
  say: the blue block farthest from the cup
  target: e2
- id: t0196
  scene: boxes.yaml
  construction: distance
  say: lift the block next to the bowl
  target: g1
- id: t0197
  scene: boxes.yaml
  construction: distance
  say: the box closest to the bowl
  target: x1
- id: t0198
  scene: rows.yaml
  construction: distance
  say: pick up the block next to the yellow block
  target: k2
- id: t0199
  scene: rows.yaml
  construction: distance
  say: the red block close to the green block
  target: f3
- id: t0200
  scene: rows.yaml
  construction: distance
  say: grab the red block farthest from the green block
  target: f1
- id: t0201
  scene: groups.yaml
  construction: distance
  say: the block nearest the cup
  target: h1
- id: t0202
  scene: stacks.yaml
  construction: support
  say: I want the block on top of the yellow block
  target: b2
- id: t0203
  scene: stacks.yaml
  construction: support
  say: the block on top of the green block
  ambiguous: [a3, d2]
- id: t0204
  scene: stacks.yaml
  construction: support
  say: show me the block under the red one
  target: b1
- id: t0205
  scene: stacks.yaml
  construction: support
  say: take the block underneath the blue block
  target: a2
- id: t0206
  scene: stacks.yaml
  construction: support
  say: the block sitting on the red block
  target: a2
- id: t0207
  scene: stacks.yaml
  construction: support
  say: pick up the red block under the green block
  target: a1
- id: t0208
  scene: stacks.yaml
  construction: support
  say: the top block of the tall stack
  target: a3
- id: t0209
  scene: stacks.yaml
  construction: support
  say: grab the block at the bottom of the tall stack
  target: a1
- id: t0210
  scene: stacks.yaml
  construction: support
  say: the blue block on the floor
  target: e2
- id: t0211
  scene: stacks.yaml
  construction: support
  say: hand me the green block with nothing on it
  target: e1
- id: t0212
  scene: stacks.yaml
  construction: support
  say: the yellow block on top of a green block
  target: d2
- id: t0213
  scene: stacks.yaml
  construction: support
  say: give me the thing on top of the cup
  refuse: true
- id: t0214
  scene: boxes.yaml
  construction: support
  say: the red block in the brown box
  target: x1a
- id: t0215
  scene: boxes.yaml
  construction: support
  say: take the red block in the box
  ambiguous: [x1a, x2a]
- id: t0216
  scene: boxes.yaml
  construction: support
  say: the empty box
  target: x3
- id: t0217
  scene: boxes.yaml
  construction: support
  say: get me the box with the blue block in it
  target: x1
- id: t0218
  scene: boxes.yaml
  construction: support
  say: the box with the red block in it
  ambiguous: [x1, x2]
- id: t0219
  scene: boxes.yaml
  construction: support
  say: bring me the red block on the floor
  target: r1
- id: t0220
  scene: boxes.yaml
  construction: support
  say: "what's in the white box"
  target: x2a
- id: t0221
  scene: boxes.yaml
  construction: support
  say: the thing in the bowl
  target: w1a
- id: t0222
  scene: boxes.yaml
  construction: support
  say: lift the bowl with the orange in it
  target: w1
- id: t0223
  scene: boxes.yaml
  construction: support
  say: the green block in a box
  refuse: true
- id: t0224
  scene: boxes.yaml
  construction: support
  say: pick up the box that contains just one block
  target: x2
- id: t0225
  scene: boxes.yaml
  construction: support
  say: pick up the blue block in the brown box
  target: x1b
- id: t0226
  scene: kitchen.yaml
  construction: support
  say: the can in the bucket
  target: q2a
- id: t0227
  scene: kitchen.yaml
  construction: support
  say: grab the apple in the bowl
  target: q1a
- id: t0228
  scene: kitchen.yaml
  construction: support
  say: grab whatever the can is sitting in
  target: q2
- id: t0229
  scene: kitchen.yaml
  construction: support
  say: grab the orange in the blue bowl
  target: q1b
- id: t0230
  scene: pairs.yaml
  construction: support
  say: the empty box
  ambiguous: [x1, x2]
- id: t0231
  scene: pairs.yaml
  construction: size
  say: I want the big cup
  target: c1
- id: t0232
  scene: pairs.yaml
  construction: size
  say: the little cup
  target: c2
- id: t0233
  scene: pairs.yaml
  construction: size
  say: pick up the tall bottle
  target: t1
- id: t0234
  scene: pairs.yaml
  construction: size
  say: show me the short bottle
  target: t2
- id: t0235
  scene: pairs.yaml
  construction: size
  say: the small red block
  target: k2
- id: t0236
  scene: pairs.yaml
  construction: size
  say: a big red block
  target: k1
- id: t0237
  scene: pairs.yaml
  construction: size
  say: pick up the flat block
  target: k3
- id: t0238
  scene: pairs.yaml
  construction: size
  say: the tall thin block
  target: k4
- id: t0239
  scene: pairs.yaml
  construction: size
  say: grab the tallest block
  target: k4
- id: t0240
  scene: pairs.yaml
  construction: size
  say: grab the biggest block
  target: k1
- id: t0241
  scene: pairs.yaml
  construction: size
  say: the tiny block
  target: k2
- id: t0242
  scene: pairs.yaml
  construction: size
  say: hand me the wide box
  target: x1
- id: t0243
  scene: pairs.yaml
  construction: size
  say: the smaller box
  target: x2
- id: t0244
  scene: pairs.yaml
  construction: size
  say: give me the block taller than the big red block
  target: k4
- id: t0245
  scene: pairs.yaml
  construction: size
  say: the bottle taller than the green block
  ambiguous: [t1, t2]
- id: t0246
  scene: pairs.yaml
  construction: size
  say: take the box bigger than the small box
  target: x1
- id: t0247
  scene: pairs.yaml
  construction: size
  say: the taller cup
  target: c1
- id: t0248
  scene: pairs.yaml
  construction: size
  say: get me the tallest thing
  target: t1
- id: t0249
  scene: clutter.yaml
  construction: size
  say: the tall green thing
  target: o8
- id: t0250
  scene: clutter.yaml
  construction: size
  say: bring me the short green thing
  target: o6
- id: t0251
  scene: clutter.yaml
  construction: size
  say: the tallest object
  target: o8
- id: t0252
  scene: kitchen.yaml
  construction: size
  say: lift the tall thing at the back
  target: q2
- id: t0253
  scene: kitchen.yaml
  construction: size
  say: the widest object at the back
  target: q1
- id: t0254
  scene: pairs.yaml
  construction: size
  say: pick up the shortest cup
  target: c2
- id: t0255
  scene: groups.yaml
  construction: size
  say: the big red block
  target: g3
- id: t0256
  scene: groups.yaml
  construction: size
  say: grab the little red block
  target: g1
- id: t0257
  scene: groups.yaml
  construction: size
  say: the red block bigger than the green block
  target: g3
- id: t0258
  scene: stacks.yaml
  construction: size
  say: I want the top block of the highest stack
  target: a3
- id: t0259
  scene: rows.yaml
  construction: counting
  say: the two red blocks in the front row
  targets: [f1, f3]
- id: t0260
  scene: rows.yaml
  construction: counting
  say: all the red blocks
  targets: [f1, f3, k2]
- id: t0261
  scene: rows.yaml
  construction: counting
  say: pick up the three red blocks
  targets: [f1, f3, k2]
- id: t0262
  scene: rows.yaml
  construction: counting
  say: show me the four red blocks
  refuse: true
- id: t0263
  scene: rows.yaml
  construction: counting
  say: both blue blocks
  targets: [f2, k1]
- id: t0264
  scene: rows.yaml
  construction: counting
  say: the two green blocks
  refuse: true
- id: t0265
  scene: rows.yaml
  construction: counting
  say: every block but the red ones
  targets: [f2, f4, k1, k3]
- id: t0266
  scene: rows.yaml
  construction: counting
  say: three blocks
  any_of: [f1, f2, f3, f4, k1, k2, k3]
  count: 3
- id: t0267
  scene: rows.yaml
  construction: counting
  say: a red block
  any_of: [f1, f3, k2]
  count: 1
- id: t0268
  scene: rows.yaml
  construction: counting
  say: grab two blocks from the back row
  any_of: [k1, k2, k3]
  count: 2
- id: t0269
  scene: kitchen.yaml
  construction: counting
  say: both mugs
  targets: [m1, m3]
- id: t0270
  scene: kitchen.yaml
  construction: counting
  say: pick up the two fruits in the bowl
  targets: [q1a, q1b]
- id: t0271
  scene: kitchen.yaml
  construction: counting
  say: both bowls
  refuse: true
- id: t0272
  scene: boxes.yaml
  construction: counting
  say: all the blocks in the brown box
  targets: [x1a, x1b]
- id: t0273
  scene: boxes.yaml
  construction: counting
  say: all the blocks in boxes
  targets: [x1a, x1b, x2a]
- id: t0274
  scene: boxes.yaml
  construction: counting
  say: the two blocks on the floor
  targets: [g1, r1]
- id: t0275
  scene: boxes.yaml
  construction: counting
  say: every block but the blue one
  targets: [g1, r1, x1a, x2a]
- id: t0276
  scene: boxes.yaml
  construction: counting
  say: grab the three boxes
  targets: [x1, x2, x3]
- id: t0277
  scene: boxes.yaml
  construction: counting
  say: the two boxes
  refuse: true
- id: t0278
  scene: pairs.yaml
  construction: counting
  say: both cups
  targets: [c1, c2]
- id: t0279
  scene: pairs.yaml
  construction: counting
  say: hand me the two bottles
  targets: [t1, t2]
- id: t0280
  scene: pairs.yaml
  construction: counting
  say: hand me the red blocks
  targets: [k1, k2]
- id: t0281
  scene: pairs.yaml
  construction: counting
  say: the blocks shorter than the green block
  targets: [k1, k2, k3]
- id: t0282
  scene: groups.yaml
  construction: counting
  say: give me the two red blocks on the left
  targets: [g1, g3]
- id: t0283
  scene: groups.yaml
  construction: counting
  say: the three blocks on the right
  targets: [h1, h2, h3]
- id: t0284
  scene: groups.yaml
  construction: counting
  say: two blue blocks
  targets: [g2, h3]
- id: t0285
  scene: groups.yaml
  construction: counting
  say: four blocks on the left
  refuse: true
- id: t0286
  scene: stacks.yaml
  construction: counting
  say: all the blocks in the tall stack
  targets: [a1, a2, a3]
- id: t0287
  scene: stacks.yaml
  construction: counting
  say: both yellow blocks
  targets: [b1, d2]
- id: t0288
  scene: stacks.yaml
  construction: counting
  say: take the three green blocks
  targets: [a2, d1, e1]
- id: t0289
  scene: column.yaml
  construction: counting
  say: the two green blocks
  targets: [c1, c3]
- id: t0290
  scene: column.yaml
  construction: counting
  say: all four blocks
  targets: [c1, c2, c3, c4]
- id: t0291
  scene: column.yaml
  construction: counting
  say: five blocks
  refuse: true
- id: t0292
  scene: clutter.yaml
  construction: counting
  say: get me the two red things
  targets: [o1, o4]
- id: t0293
  scene: clutter.yaml
  construction: counting
  say: the two green things
  targets: [o6, o8]
- id: t0294
  scene: rows.yaml
  construction: typos
  say: bring me the secnd block from the left
  target: k1
- id: t0295
  scene: rows.yaml
  construction: typos
  say: the rd block in the back row
  target: k2
- id: t0296
  scene: rows.yaml
  construction: typos
  say: pick up the blok in the midle of the back row
  target: k2
- id: t0297
  scene: rows.yaml
  construction: typos
  say: lift the bleu block in the front row
  target: f2
- id: t0298
  scene: rows.yaml
  construction: typos
  say: teh green blcok
  target: f4
- id: t0299
  scene: stacks.yaml
  construction: typos
  say: the blcok on top of the yelow block
  target: b2
- id: t0300
  scene: stacks.yaml
  construction: typos
  say: pick up the block undr the red one
  target: b1
- id: t0301
  scene: boxes.yaml
  construction: typos
  say: the emtpy box
  target: x3
- id: t0302
  scene: boxes.yaml
  construction: typos
  say: grab the red blok in the brwn box
  target: x1a
- id: t0303
  scene: clutter.yaml
  construction: typos
  say: the cupp
  target: o4
- id: t0304
  scene: clutter.yaml
  construction: typos
  say: hand me the bananna
  target: o5
- id: t0305
  scene: clutter.yaml
  construction: typos
  say: I want the bottel next to the tape
  target: o8
- id: t0306
  scene: clutter.yaml
  construction: typos
  say: grab the pare
  target: o6
- id: t0307
  scene: clutter.yaml
  construction: typos
  say: the thing betwen the mug and the cup
  target: o3
- id: t0308
  scene: clutter.yaml
  construction: typos
  say: show me the purpel block
  target: o12
- id: t0309
  scene: clutter.yaml
  construction: typos
  say: the jarr
  target: o10
- id: t0310
  scene: kitchen.yaml
  construction: typos
  say: pick up the mugg on the left
  target: m1
- id: t0311
  scene: kitchen.yaml
  construction: typos
  say: the buckett
  target: q2
- id: t0312
  scene: kitchen.yaml
  construction: typos
  say: grab the aple in the bowl
  target: q1a
- id: t0313
  scene: kitchen.yaml
  construction: typos
  say: the cup betwen the mugs
  target: m2
- id: t0314
  scene: pairs.yaml
  construction: typos
  say: hand me the tall botle
  target: t1
- id: t0315
  scene: pairs.yaml
  construction: typos
  say: the smal cup
  target: c2
- id: t0316
  scene: pairs.yaml
  construction: typos
  say: give me the bigest box
  target: x1
- id: t0317
  scene: column.yaml
  construction: typos
  say: the thrid nearest block
  target: c3
- id: t0318
  scene: column.yaml
  construction: typos
  say: take the farthest blokc
  target: c4
- id: t0319
  scene: column.yaml
  construction: typos
  say: the cupp left of the bowl
  target: u1
- id: t0320
  scene: groups.yaml
  construction: typos
  say: get me the left gruop
  targets: [g1, g2, g3]
- id: t0321
  scene: groups.yaml
  construction: typos
  say: the bule block in the right group
  target: h3
- id: t0322
  scene: clutter.yaml
  construction: polite
  say: could you please grab the red cup next to the can for me
  target: o4
- id: t0323
  scene: kitchen.yaml
  construction: polite
  say: would you mind handing me the mug on the right
  target: m3
- id: t0324
  scene: rows.yaml
  construction: polite
  say: "I'd like the yellow block"
  target: k3
- id: t0325
  scene: column.yaml
  construction: polite
  say: "fetch me the block nearest to you, please"
  target: c1
- id: t0326
  scene: clutter.yaml
  construction: polite
  say: give me the banana please
  target: o5
- id: t0327
  scene: pairs.yaml
  construction: polite
  say: "can you pass me the little cup?"
  target: c2
- id: t0328
  scene: stacks.yaml
  construction: polite
  say: please could you take the blue block off the top of the tall stack
  target: a3
- id: t0329
  scene: boxes.yaml
  construction: polite
  say: would you be so kind as to get me the red block out of the brown box
  target: x1a
- id: t0330
  scene: groups.yaml
  construction: polite
  say: "hey robot, can you pick up the blue block in the left group for me?"
  target: g2
- id: t0331
  scene: kitchen.yaml
  construction: polite
  say: "I'd love it if you could bring me the can in the bucket"
  target: q2a
- id: t0332
  scene: pairs.yaml
  construction: polite
  say: "could you hand me the tall bottle, thanks"
  target: t1
- id: t0333
  scene: rows.yaml
  construction: polite
  say: please pick up the second block from the left in the front row
  target: f2
- id: t0334
  scene: clutter.yaml
  construction: polite
  say: would you fetch the pear for me
  target: o6
- id: t0335
  scene: column.yaml
  construction: polite
  say: "can you get me the red block, please?"
  target: c2
- id: t0336
  scene: boxes.yaml
  construction: polite
  say: kindly pass me the box that has nothing in it
  target: x3
- id: t0337
  scene: stacks.yaml
  construction: polite
  say: "I'd like you to grab the yellow block on top, please"
  target: d2
- id: t0338
  scene: kitchen.yaml
  construction: polite
  say: "could you give me the orange from the bowl?"
  target: q1b
- id: t0339
  scene: groups.yaml
  construction: polite
  say: please hand me both red blocks on the left
  targets: [g1, g3]
- id: t0340
  scene: pairs.yaml
  construction: polite
  say: "I need the big red block, please"
  target: k1
- id: t0341
  scene: clutter.yaml
  construction: polite
  say: would you mind grabbing the thing between the bag and the orange
  target: o10
- id: t0342
  scene: rows.yaml
  construction: polite
  say: could I have the red block in the back row please
  target: k2
- id: t0343
  scene: column.yaml
  construction: polite
  say: "pretty please, bring me the block farthest from you"
  target: c4
- id: t0344
  scene: boxes.yaml
  construction: polite
  say: can you please take the blue block out of the box for me
  target: x1b
- id: t0345
  scene: kitchen.yaml
  construction: polite
  say: be a dear and pass me the jar
  target: j1
- id: t0346
  scene: clutter.yaml
  construction: polite
  say: could you please grab the little purple thing next to the orange for me
  target: o12
- id: t0347
  scene: groups.yaml
  construction: polite
  say: "robot, would you please give me any block that isn't red"
  any_of: [g2, h1, h3]
  count: 1
- id: t0348
  scene: pairs.yaml
  construction: polite
  say: "could you get me a red block?"
  any_of: [k1, k2]
  count: 1
- id: t0349
  scene: kitchen.yaml
  construction: polite
  say: please give me the green apple
  target: q1a
- id: t0350
  scene: kitchen.yaml
  construction: polite
  say: could you please hand me the green cup
  refuse: true
