# Held-out referring-expression corpus (see README.md next to this file for the format and the
# conventions: robot frame by default, the speaker stands across the table facing the robot).
- id: h0001
  scene: rows_two.yaml
  construction: ordinal
  say: pick up the second block from the left in the back row
  target: r2

- id: h0002
  scene: rows_two.yaml
  construction: ordinal
  say: grab the block third from the right in the back row
  target: r3

- id: h0003
  scene: rows_two.yaml
  construction: ordinal
  say: take the second block from the right in the front row
  target: r8

- id: h0004
  scene: rows_two.yaml
  construction: ordinal
  say: go get the fourth block of the front row, counting from the left
  target: r9

- id: h0005
  scene: rows_two.yaml
  construction: ordinal
  say: Could you get me the fifth block in the front row?
  refuse: true

- id: h0006
  scene: rows_two.yaml
  construction: ordinal
  say: the 2nd red block from the left
  target: r3

- id: h0007
  scene: rows_two.yaml
  construction: ordinal
  say: get the third red block counting from the right
  target: r1

- id: h0008
  scene: rows_two.yaml
  construction: ordinal
  say: please take the second yellow block from the left
  target: r5

- id: h0009
  scene: rows_two.yaml
  construction: ordinal
  say: Pick up the very first block on the left end of the far row.
  target: r1

- id: h0010
  scene: rows_two.yaml
  construction: middle
  say: Pick up the middle block of the back row.
  target: r3

- id: h0011
  scene: rows_two.yaml
  construction: middle
  say: could you pick up the middle one in the front row
  ambiguous: [r7, r8]

- id: h0012
  scene: rows_two.yaml
  construction: middle
  say: grab the centre block of the row at the back
  target: r3

- id: h0013
  scene: rows_two.yaml
  construction: middle
  say: lift the middle red block
  target: r3

- id: h0014
  scene: rows_two.yaml
  construction: between
  say: take the block between the blue block and the green block at the back
  target: r3

- id: h0015
  scene: rows_two.yaml
  construction: between
  say: the block in between the two red blocks in the back row
  target: r2

- id: h0016
  scene: rows_two.yaml
  construction: between
  say: grab the block that sits between the yellow block and the red block in the front row
  target: r8

- id: h0017
  scene: rows_two.yaml
  construction: negation
  say: pick up the red block that is not in the back row
  target: r9

- id: h0018
  scene: rows_two.yaml
  construction: negation
  say: go get the blocks in the back row that aren't red please
  targets: [r2, r4, r5]

- id: h0019
  scene: rows_two.yaml
  construction: negation
  say: now take the other red block in the back row
  target: r3
  previous: r1

- id: h0020
  scene: rows_two.yaml
  construction: negation
  say: the front block that's neither blue nor yellow nor red
  target: r8

- id: h0021
  scene: rows_two.yaml
  construction: groups
  say: pick up the whole back row
  targets: [r1, r2, r3, r4, r5]

- id: h0022
  scene: rows_two.yaml
  construction: groups
  say: the row of blocks closest to you
  targets: [r6, r7, r8, r9]

- id: h0023
  scene: rows_two.yaml
  construction: groups
  say: the leftmost block in the back row
  target: r1

- id: h0024
  scene: rows_two.yaml
  construction: groups
  say: get me the rightmost block of the front row
  target: r9

- id: h0025
  scene: rows_two.yaml
  construction: groups
  say: the blue one in the back row
  target: r2

- id: h0026
  scene: rows_two.yaml
  construction: viewpoint
  say: get the yellow block nearest to you
  target: r7

- id: h0027
  scene: rows_two.yaml
  construction: viewpoint
  say: hand me the yellow block closest to me
  target: r5

- id: h0028
  scene: rows_two.yaml
  construction: viewpoint
  say: The red block on your right.
  target: r9

- id: h0029
  scene: rows_two.yaml
  construction: viewpoint
  say: grab the block at the far left as I see it
  target: r5

- id: h0030
  scene: rows_two.yaml
  construction: distance
  say: The block closest to the blue block at the front.
  target: r7

- id: h0031
  scene: rows_two.yaml
  construction: distance
  say: pick up whichever block is right next to the green one
  ambiguous: [r3, r5]

- id: h0032
  scene: rows_two.yaml
  construction: counting
  say: pick up the three red blocks
  targets: [r1, r3, r9]

- id: h0033
  scene: rows_two.yaml
  construction: counting
  say: both blue blocks please
  targets: [r2, r6]

- id: h0034
  scene: rows_two.yaml
  construction: counting
  say: can you get the two green blocks
  refuse: true

- id: h0035
  scene: rows_two.yaml
  construction: counting
  say: give me two red blocks
  any_of: [r1, r3, r9]
  count: 2

- id: h0036
  scene: rows_two.yaml
  construction: counting
  say: grab the four blocks in the back row
  refuse: true

- id: h0037
  scene: rows_two.yaml
  construction: typos
  say: pick up the secnd blok from the left in the back row
  target: r2

- id: h0038
  scene: rows_two.yaml
  construction: typos
  say: reach for the midle block in the bak row
  target: r3

- id: h0039
  scene: rows_two.yaml
  construction: typos
  say: grab the whtie block
  target: r8

- id: h0040
  scene: rows_two.yaml
  construction: polite
  say: could you please hand me the white block
  target: r8

- id: h0041
  scene: rows_two.yaml
  construction: polite
  say: would you mind passing me the green block at the back
  target: r4

- id: h0042
  scene: rows_two.yaml
  construction: polite
  say: I'd like the yellow block that's in the front row, please
  target: r7

- id: h0043
  scene: rows_two.yaml
  construction: middle
  say: fetch the block in the very middle of the far row
  target: r3

- id: h0044
  scene: rows_same.yaml
  construction: ordinal
  say: pick up the second red block from the left
  target: q2

- id: h0045
  scene: rows_same.yaml
  construction: ordinal
  say: grab the third blue block from the left
  target: q8

- id: h0046
  scene: rows_same.yaml
  construction: ordinal
  say: now grab the red block fourth from the left
  target: q4

- id: h0047
  scene: rows_same.yaml
  construction: ordinal
  say: take the last blue block on the right
  target: q9

- id: h0048
  scene: rows_same.yaml
  construction: ordinal
  say: the second blue block from the right
  target: q8

- id: h0049
  scene: rows_same.yaml
  construction: ordinal
  say: get the third red block from the right
  target: q3

- id: h0050
  scene: rows_same.yaml
  construction: ordinal
  say: could you pick up the first red block on the right
  target: q5

- id: h0051
  scene: rows_same.yaml
  construction: ordinal
  say: the sixth red block from the left
  refuse: true

- id: h0052
  scene: rows_same.yaml
  construction: ordinal
  say: get me the red block second from the right
  target: q4

- id: h0053
  scene: rows_same.yaml
  construction: middle
  say: grab the middle red block
  target: q3

- id: h0054
  scene: rows_same.yaml
  construction: middle
  say: pick up the red block in the middle of the back row
  target: q3

- id: h0055
  scene: rows_same.yaml
  construction: middle
  say: the middle blue block
  ambiguous: [q7, q8]

- id: h0056
  scene: rows_same.yaml
  construction: negation
  say: the block that is not red or blue
  target: q10

- id: h0057
  scene: rows_same.yaml
  construction: negation
  say: grab the blocks that are not red
  targets: [q6, q7, q8, q9, q10]

- id: h0058
  scene: rows_same.yaml
  construction: negation
  say: Any block except the red ones.
  any_of: [q6, q7, q8, q9, q10]
  count: 1

- id: h0059
  scene: rows_same.yaml
  construction: negation
  say: take a different blue block
  any_of: [q7, q8, q9]
  count: 1
  previous: q6

- id: h0060
  scene: rows_same.yaml
  construction: groups
  say: Pick up the back row.
  targets: [q1, q2, q3, q4, q5]

- id: h0061
  scene: rows_same.yaml
  construction: groups
  say: please take the row of red blocks
  targets: [q1, q2, q3, q4, q5]

- id: h0062
  scene: rows_same.yaml
  construction: groups
  say: pick up the leftmost block of the back row
  target: q1

- id: h0063
  scene: rows_same.yaml
  construction: groups
  say: the line of blue blocks in front of you
  targets: [q6, q7, q8, q9]

- id: h0064
  scene: rows_same.yaml
  construction: groups
  say: can you grab the rightmost block in the row of red ones
  target: q5

- id: h0065
  scene: rows_same.yaml
  construction: viewpoint
  say: grab the red block farthest to my left
  target: q5

- id: h0066
  scene: rows_same.yaml
  construction: viewpoint
  say: the blue block farthest to my right
  target: q6

- id: h0067
  scene: rows_same.yaml
  construction: viewpoint
  say: the red block on your far left
  target: q1

- id: h0068
  scene: rows_same.yaml
  construction: viewpoint
  say: get the red block at the right end from where you are
  target: q5

- id: h0069
  scene: rows_same.yaml
  construction: counting
  say: the five red blocks
  targets: [q1, q2, q3, q4, q5]

- id: h0070
  scene: rows_same.yaml
  construction: counting
  say: pick up the four red blocks
  refuse: true

- id: h0071
  scene: rows_same.yaml
  construction: counting
  say: grab three blue blocks
  any_of: [q6, q7, q8, q9]
  count: 3

- id: h0072
  scene: rows_same.yaml
  construction: counting
  say: give me every blue block
  targets: [q6, q7, q8, q9]

- id: h0073
  scene: rows_same.yaml
  construction: counting
  say: all the blocks but the green one
  targets: [q1, q2, q3, q4, q5, q6, q7, q8, q9]

- id: h0074
  scene: rows_same.yaml
  construction: distance
  say: pick up the blue block closest to the green block
  target: q9

- id: h0075
  scene: rows_same.yaml
  construction: distance
  say: the block right next to the green one
  target: q9

- id: h0076
  scene: rows_same.yaml
  construction: typos
  say: pick up the secnod red block from the rigth
  target: q4

- id: h0077
  scene: rows_same.yaml
  construction: typos
  say: the lefmost blu block
  target: q6

- id: h0078
  scene: rows_same.yaml
  construction: typos
  say: I want the gren block
  target: q10

- id: h0079
  scene: rows_same.yaml
  construction: polite
  say: could you grab me the green block please
  target: q10

- id: h0080
  scene: rows_same.yaml
  construction: polite
  say: I'd like the red block at the far right end
  target: q5

- id: h0081
  scene: rows_same.yaml
  construction: polite
  say: would you please give me the third red block from the left
  target: q3

- id: h0082
  scene: rows_same.yaml
  construction: middle
  say: grab the centre block of the red row
  target: q3

- id: h0083
  scene: column.yaml
  construction: ordinal
  say: pick up the second closest block in the column
  target: c2

- id: h0084
  scene: column.yaml
  construction: ordinal
  say: grab the third block from the front
  target: c3

- id: h0085
  scene: column.yaml
  construction: ordinal
  say: grab the second block from the back
  target: c4

- id: h0086
  scene: column.yaml
  construction: ordinal
  say: the block that's fourth nearest to you
  target: c4

- id: h0087
  scene: column.yaml
  construction: ordinal
  say: Get the farthest block.
  target: c5

- id: h0088
  scene: column.yaml
  construction: ordinal
  say: take the nearest block
  target: c1

- id: h0089
  scene: column.yaml
  construction: ordinal
  say: hand me the second red block counting from the front
  target: c4

- id: h0090
  scene: column.yaml
  construction: ordinal
  say: pick up the first red block in the column counting from the robot
  target: c2

- id: h0091
  scene: column.yaml
  construction: ordinal
  say: reach for the sixth block in the column
  refuse: true

- id: h0092
  scene: column.yaml
  construction: middle
  say: go ahead and pick up the middle block of the column
  target: c3

- id: h0093
  scene: column.yaml
  construction: middle
  say: pick up the block in the middle of the line of blocks
  target: c3

- id: h0094
  scene: column.yaml
  construction: middle
  say: grab the one in the centre of the column
  target: c3

- id: h0095
  scene: column.yaml
  construction: between
  say: the block between the two red blocks
  target: c3

- id: h0096
  scene: column.yaml
  construction: between
  say: take the block between the green block and the blue one
  target: c2

- id: h0097
  scene: column.yaml
  construction: between
  say: please pick up the block in between the blue block and the yellow one
  target: c4

- id: h0098
  scene: column.yaml
  construction: negation
  say: pick up the blocks in the column that aren't red
  targets: [c1, c3, c5]

- id: h0099
  scene: column.yaml
  construction: negation
  say: take the other red block
  target: c4
  previous: c2

- id: h0100
  scene: column.yaml
  construction: negation
  say: the block in the column that's not red, green or yellow
  target: c3

- id: h0101
  scene: column.yaml
  construction: negation
  say: fetch the block that is not in the column
  refuse: true

- id: h0102
  scene: column.yaml
  construction: groups
  say: pick up the column of blocks
  targets: [c1, c2, c3, c4, c5]

- id: h0103
  scene: column.yaml
  construction: groups
  say: pass me the block at the far end of the column
  target: c5

- id: h0104
  scene: column.yaml
  construction: groups
  say: the front block of the column
  target: c1

- id: h0105
  scene: column.yaml
  construction: groups
  say: Go get the line of blocks going away from you.
  targets: [c1, c2, c3, c4, c5]

- id: h0106
  scene: column.yaml
  construction: viewpoint
  say: Take the red block closest to me.
  target: c4

- id: h0107
  scene: column.yaml
  construction: viewpoint
  say: the red block nearest to you
  target: c2

- id: h0108
  scene: column.yaml
  construction: viewpoint
  say: the thing on my right that's closest to you
  target: c6

- id: h0109
  scene: column.yaml
  construction: viewpoint
  say: the object on your left that's farther away from you
  target: c7

- id: h0110
  scene: column.yaml
  construction: viewpoint
  say: the block closest to me
  target: c5

- id: h0111
  scene: column.yaml
  construction: distance
  say: the block right beside the bucket
  target: c3

- id: h0112
  scene: column.yaml
  construction: distance
  say: hand me the block farthest from the mug, please
  target: c5

- id: h0113
  scene: column.yaml
  construction: support
  say: get the orange in the bucket
  target: c9

- id: h0114
  scene: column.yaml
  construction: support
  say: what's inside the bucket
  target: c9

- id: h0115
  scene: column.yaml
  construction: support
  say: pick up the bucket with the orange in it
  target: c8

- id: h0116
  scene: column.yaml
  construction: size
  say: could you pick up the large blue object
  target: c8

- id: h0117
  scene: column.yaml
  construction: size
  say: go get the little blue one
  target: c3

- id: h0118
  scene: column.yaml
  construction: size
  say: pick up the tallest thing
  target: c8

- id: h0119
  scene: column.yaml
  construction: counting
  say: the two red blocks
  targets: [c2, c4]

- id: h0120
  scene: column.yaml
  construction: counting
  say: go ahead and pick up the three red blocks
  refuse: true

- id: h0121
  scene: column.yaml
  construction: counting
  say: pick up all five blocks for me
  targets: [c1, c2, c3, c4, c5]

- id: h0122
  scene: column.yaml
  construction: typos
  say: I'd like you to pick up the second closest blcok in the colunm
  target: c2

- id: h0123
  scene: column.yaml
  construction: typos
  say: the bluee block in the midle
  target: c3

- id: h0124
  scene: column.yaml
  construction: polite
  say: could you fetch me the yellow block at the end of the column
  target: c5

- id: h0125
  scene: column.yaml
  construction: polite
  say: please hand me the orange
  target: c9

- id: h0126
  scene: column.yaml
  construction: middle
  say: get the block halfway along the column
  target: c3

- id: h0127
  scene: columns_two.yaml
  construction: ordinal
  say: I need the second block in the left column, counting from the front
  target: k2

- id: h0128
  scene: columns_two.yaml
  construction: ordinal
  say: pick up the third block of the left column from the front
  target: k3

- id: h0129
  scene: columns_two.yaml
  construction: ordinal
  say: go get the second block from the back in the right column
  target: k6

- id: h0130
  scene: columns_two.yaml
  construction: ordinal
  say: grab the farthest block in the left column
  target: k4

- id: h0131
  scene: columns_two.yaml
  construction: ordinal
  say: pick up the nearest block in the right column
  target: k5

- id: h0132
  scene: columns_two.yaml
  construction: ordinal
  say: the nearest red block
  target: k1

- id: h0133
  scene: columns_two.yaml
  construction: ordinal
  say: Would you take the fourth block of the right column?
  refuse: true

- id: h0134
  scene: columns_two.yaml
  construction: ordinal
  say: take the last block in the left column
  target: k4

- id: h0135
  scene: columns_two.yaml
  construction: middle
  say: the middle block of the right column
  target: k6

- id: h0136
  scene: columns_two.yaml
  construction: middle
  say: I need the middle block in the left column.
  ambiguous: [k2, k3]

- id: h0137
  scene: columns_two.yaml
  construction: middle
  say: I'd like you to pick up the one in the middle at the front
  target: k8

- id: h0138
  scene: columns_two.yaml
  construction: between
  say: give me the cup between the two columns
  target: k8

- id: h0139
  scene: columns_two.yaml
  construction: between
  say: please pick up the thing between the red block and the yellow block at the front
  target: k8

- id: h0140
  scene: columns_two.yaml
  construction: between
  say: pick up the block between the green and the blue block in the left column
  target: k3

- id: h0141
  scene: columns_two.yaml
  construction: between
  say: the block between the yellow block and the green block
  target: k6

- id: h0142
  scene: columns_two.yaml
  construction: negation
  say: ok, take the blocks in the left column that are not red
  targets: [k2, k4]

- id: h0143
  scene: columns_two.yaml
  construction: negation
  say: the block in the right column that isn't red or green
  target: k5

- id: h0144
  scene: columns_two.yaml
  construction: negation
  say: the other green block
  target: k7
  previous: k2

- id: h0145
  scene: columns_two.yaml
  construction: groups
  say: can you get the left column now
  targets: [k1, k2, k3, k4]

- id: h0146
  scene: columns_two.yaml
  construction: groups
  say: pick up all the blocks in the right column
  targets: [k5, k6, k7]

- id: h0147
  scene: columns_two.yaml
  construction: groups
  say: the red block in the right column
  target: k6

- id: h0148
  scene: columns_two.yaml
  construction: groups
  say: give me the green block of the left column
  target: k2

- id: h0149
  scene: columns_two.yaml
  construction: groups
  say: the front block of the right column
  target: k5

- id: h0150
  scene: columns_two.yaml
  construction: viewpoint
  say: the column on my left
  targets: [k5, k6, k7]

- id: h0151
  scene: columns_two.yaml
  construction: viewpoint
  say: the red block on my right that is closest to me
  target: k3

- id: h0152
  scene: columns_two.yaml
  construction: viewpoint
  say: the green block nearest to you
  target: k2

- id: h0153
  scene: columns_two.yaml
  construction: viewpoint
  say: lift the green block on your right
  target: k7

- id: h0154
  scene: columns_two.yaml
  construction: viewpoint
  say: grab the block in the left column farthest from you
  target: k4

- id: h0155
  scene: columns_two.yaml
  construction: distance
  say: can you get the block just left of the cup
  target: k1

- id: h0156
  scene: columns_two.yaml
  construction: distance
  say: the block closest to the cup
  ambiguous: [k1, k5]

- id: h0157
  scene: columns_two.yaml
  construction: distance
  say: I need the red block closest to the yellow block, please
  target: k6

- id: h0158
  scene: columns_two.yaml
  construction: distance
  say: bring me the block farthest from the cup
  target: k4

- id: h0159
  scene: columns_two.yaml
  construction: counting
  say: the three red blocks
  targets: [k1, k3, k6]

- id: h0160
  scene: columns_two.yaml
  construction: counting
  say: both green blocks
  targets: [k2, k7]

- id: h0161
  scene: columns_two.yaml
  construction: counting
  say: grab the two blue blocks
  refuse: true

- id: h0162
  scene: columns_two.yaml
  construction: counting
  say: the two red blocks in the left column
  targets: [k1, k3]

- id: h0163
  scene: columns_two.yaml
  construction: typos
  say: The grean block in the rigth column.
  target: k7

- id: h0164
  scene: columns_two.yaml
  construction: typos
  say: pick up the yelow block
  target: k5

- id: h0165
  scene: columns_two.yaml
  construction: typos
  say: grab the blue blok at the back of the lfet column
  target: k4

- id: h0166
  scene: columns_two.yaml
  construction: polite
  say: can you pass me the white cup
  target: k8

- id: h0167
  scene: columns_two.yaml
  construction: polite
  say: would you be so kind as to get the blue block at the back of the left column
  target: k4

- id: h0168
  scene: columns_two.yaml
  construction: polite
  say: hand me the front red block, would you
  target: k1

- id: h0169
  scene: columns_two.yaml
  construction: middle
  say: Would you take the red block in the middle of the right column?
  target: k6

- id: h0170
  scene: stacks.yaml
  construction: support
  say: pick up the block on top of the green block
  target: s2

- id: h0171
  scene: stacks.yaml
  construction: support
  say: get the block under the red one
  target: s1

- id: h0172
  scene: stacks.yaml
  construction: support
  say: grab the block underneath the green block
  target: s6

- id: h0173
  scene: stacks.yaml
  construction: support
  say: Take the block on top of the yellow one.
  target: s5

- id: h0174
  scene: stacks.yaml
  construction: support
  say: the block under the yellow block
  target: s3

- id: h0175
  scene: stacks.yaml
  construction: support
  say: the top block of the tall stack
  target: s5

- id: h0176
  scene: stacks.yaml
  construction: support
  say: please take the bottom block of the tallest stack
  target: s3

- id: h0177
  scene: stacks.yaml
  construction: support
  say: the block sitting on the white block
  target: s4

- id: h0178
  scene: stacks.yaml
  construction: support
  say: Reach for the red block that's on top of something.
  target: s2

- id: h0179
  scene: stacks.yaml
  construction: support
  say: can you grab the red block at the bottom of a stack
  target: s6

- id: h0180
  scene: stacks.yaml
  construction: support
  say: ok, take the block on top of the purple block
  refuse: true

- id: h0181
  scene: stacks.yaml
  construction: support
  say: would you take the green block that has a block on it
  target: s1

- id: h0182
  scene: stacks.yaml
  construction: support
  say: get the blue block off the top of the pile
  target: s5

- id: h0183
  scene: stacks.yaml
  construction: middle
  say: grab the block in the middle of the three-block stack
  target: s4

- id: h0184
  scene: stacks.yaml
  construction: middle
  say: please take the top block of the middle stack
  target: s5

- id: h0185
  scene: stacks.yaml
  construction: middle
  say: ok, take the middle stack's bottom block
  target: s3

- id: h0186
  scene: stacks.yaml
  construction: middle
  say: the block sandwiched in the middle of the tall pile
  target: s4

- id: h0187
  scene: stacks.yaml
  construction: ordinal
  say: Please pick up the second block from the top of the tall stack.
  target: s4

- id: h0188
  scene: stacks.yaml
  construction: ordinal
  say: pass me the third block from the bottom in the tall stack
  target: s5

- id: h0189
  scene: stacks.yaml
  construction: groups
  say: pick up the tall stack
  targets: [s3, s4, s5]

- id: h0190
  scene: stacks.yaml
  construction: groups
  say: would you take the stack on the left
  targets: [s1, s2]

- id: h0191
  scene: stacks.yaml
  construction: groups
  say: get the stack on the right
  targets: [s6, s7]

- id: h0192
  scene: stacks.yaml
  construction: between
  say: grab the stack in between the other two
  targets: [s3, s4, s5]

- id: h0193
  scene: stacks.yaml
  construction: counting
  say: I want the two green blocks
  targets: [s1, s7]

- id: h0194
  scene: stacks.yaml
  construction: counting
  say: lift both red blocks
  targets: [s2, s6]

- id: h0195
  scene: stacks.yaml
  construction: counting
  say: the three red blocks
  refuse: true

- id: h0196
  scene: stacks.yaml
  construction: negation
  say: I want the blocks that aren't part of a stack
  targets: [s8, s9, s10]

- id: h0197
  scene: stacks.yaml
  construction: negation
  say: the red block that isn't on top of anything
  target: s6

- id: h0198
  scene: stacks.yaml
  construction: negation
  say: I'd like you to pick up the green block that has nothing on top of it
  target: s7

- id: h0199
  scene: stacks.yaml
  construction: negation
  say: fetch the other green block
  target: s1
  previous: s7

- id: h0200
  scene: stacks.yaml
  construction: viewpoint
  say: get the stack on my left
  targets: [s6, s7]

- id: h0201
  scene: stacks.yaml
  construction: viewpoint
  say: pick up the top block of the stack on your left
  target: s2

- id: h0202
  scene: stacks.yaml
  construction: viewpoint
  say: the loose block closest to me
  target: s10

- id: h0203
  scene: stacks.yaml
  construction: distance
  say: Ok, take the stack farthest from the pink block.
  targets: [s6, s7]

- id: h0204
  scene: stacks.yaml
  construction: size
  say: the tallest stack
  targets: [s3, s4, s5]

- id: h0205
  scene: stacks.yaml
  construction: typos
  say: the blokc on top of the yelow block
  target: s5

- id: h0206
  scene: stacks.yaml
  construction: typos
  say: Could you pick up the red block undr the green one?
  target: s6

- id: h0207
  scene: stacks.yaml
  construction: polite
  say: could you please take the blue block off the top of the stack
  target: s5

- id: h0208
  scene: stacks.yaml
  construction: polite
  say: hand me the pink block, please
  target: s10

- id: h0209
  scene: stacks.yaml
  construction: polite
  say: would you grab the purple block for me
  target: s9

- id: h0210
  scene: stacks.yaml
  construction: middle
  say: the middle block of the stack in the centre
  target: s4

- id: h0211
  scene: boxes.yaml
  construction: support
  say: ok, take the red block in the box
  target: x2

- id: h0212
  scene: boxes.yaml
  construction: support
  say: pick up the red block on the floor
  target: x8

- id: h0213
  scene: boxes.yaml
  construction: support
  say: the apple that's in the bowl
  target: x6

- id: h0214
  scene: boxes.yaml
  construction: support
  say: take the empty box
  target: x4

- id: h0215
  scene: boxes.yaml
  construction: support
  say: The box with the yellow block in it.
  target: x1

- id: h0216
  scene: boxes.yaml
  construction: support
  say: all the blocks in the box
  targets: [x2, x3]

- id: h0217
  scene: boxes.yaml
  construction: support
  say: the blocks lying on the floor
  targets: [x8, x9]

- id: h0218
  scene: boxes.yaml
  construction: support
  say: what's in the green bowl
  target: x6

- id: h0219
  scene: boxes.yaml
  construction: support
  say: I'd like you to pick up the box that has stuff in it
  target: x1

- id: h0220
  scene: boxes.yaml
  construction: support
  say: Grab the apple on the ground.
  target: x7

- id: h0221
  scene: boxes.yaml
  construction: negation
  say: the box that isn't white
  target: x1

- id: h0222
  scene: boxes.yaml
  construction: negation
  say: the red block that's not in the box
  target: x8

- id: h0223
  scene: boxes.yaml
  construction: negation
  say: get me any block except the ones in the box, please
  any_of: [x8, x9]
  count: 1

- id: h0224
  scene: boxes.yaml
  construction: negation
  say: get me the apple which isn't in a bowl
  target: x7

- id: h0225
  scene: boxes.yaml
  construction: negation
  say: take the other apple
  target: x7
  previous: x6

- id: h0226
  scene: boxes.yaml
  construction: negation
  say: pick up the non-brown box please
  target: x4

- id: h0227
  scene: boxes.yaml
  construction: between
  say: get the thing in between the two boxes
  target: x7

- id: h0228
  scene: boxes.yaml
  construction: between
  say: The bowl between the red block and the blue block.
  target: x5

- id: h0229
  scene: boxes.yaml
  construction: distance
  say: the block closest to the white box
  target: x9

- id: h0230
  scene: boxes.yaml
  construction: distance
  say: the block near the bowl
  ambiguous: [x8, x9]

- id: h0231
  scene: boxes.yaml
  construction: distance
  say: hand me the apple near the red block on the floor please
  target: x6

- id: h0232
  scene: boxes.yaml
  construction: distance
  say: Now grab the block next to the yellow block.
  target: x2

- id: h0233
  scene: boxes.yaml
  construction: viewpoint
  say: the box on my left
  target: x4

- id: h0234
  scene: boxes.yaml
  construction: viewpoint
  say: the box on your left
  target: x1

- id: h0235
  scene: boxes.yaml
  construction: viewpoint
  say: Please take the block on the floor on my right.
  target: x8

- id: h0236
  scene: boxes.yaml
  construction: middle
  say: the apple in the middle at the back
  target: x7

- id: h0237
  scene: boxes.yaml
  construction: middle
  say: pick up the bowl in the middle of the front for me
  target: x5

- id: h0238
  scene: boxes.yaml
  construction: counting
  say: the three red blocks
  refuse: true

- id: h0239
  scene: boxes.yaml
  construction: counting
  say: go ahead and pick up both apples
  targets: [x6, x7]

- id: h0240
  scene: boxes.yaml
  construction: counting
  say: Fetch the two red blocks.
  targets: [x2, x8]

- id: h0241
  scene: boxes.yaml
  construction: counting
  say: grab the two boxes
  targets: [x1, x4]

- id: h0242
  scene: boxes.yaml
  construction: counting
  say: all three blocks
  refuse: true

- id: h0243
  scene: boxes.yaml
  construction: typos
  say: lift the yelow blok in the box, please
  target: x3

- id: h0244
  scene: boxes.yaml
  construction: typos
  say: please pick up the empyt box
  target: x4

- id: h0245
  scene: boxes.yaml
  construction: typos
  say: can you get the aple in the bowel
  target: x6

- id: h0246
  scene: boxes.yaml
  construction: polite
  say: could you give me the apple from the bowl
  target: x6

- id: h0247
  scene: boxes.yaml
  construction: polite
  say: would you mind getting the blue block for me
  target: x9

- id: h0248
  scene: boxes.yaml
  construction: polite
  say: can you hand me the red block that's in the brown box
  target: x2

- id: h0249
  scene: containers.yaml
  construction: support
  say: Get the empty box.
  target: n3

- id: h0250
  scene: containers.yaml
  construction: support
  say: pick up the box with the apple in it
  target: n1

- id: h0251
  scene: containers.yaml
  construction: support
  say: the empty bowl
  target: n4

- id: h0252
  scene: containers.yaml
  construction: support
  say: please take the bowl with the orange in it
  target: n5

- id: h0253
  scene: containers.yaml
  construction: support
  say: The green block in the box.
  target: n2

- id: h0254
  scene: containers.yaml
  construction: support
  say: now grab the green block that is on the floor for me
  target: n8

- id: h0255
  scene: containers.yaml
  construction: support
  say: everything in the left box
  targets: [n2, n9]

- id: h0256
  scene: containers.yaml
  construction: support
  say: Ok, take the brown box that's got something in it.
  target: n1

- id: h0257
  scene: containers.yaml
  construction: support
  say: please pick up the orange in the bowl
  target: n6

- id: h0258
  scene: containers.yaml
  construction: support
  say: get me the apple in the empty box
  refuse: true

- id: h0259
  scene: containers.yaml
  construction: support
  say: the block in the bowl
  refuse: true

- id: h0260
  scene: containers.yaml
  construction: support
  say: the box the green block is in
  target: n1

- id: h0261
  scene: containers.yaml
  construction: negation
  say: would you take the bowl that isn't white
  target: n5

- id: h0262
  scene: containers.yaml
  construction: negation
  say: ok, take the box that isn't empty
  target: n1

- id: h0263
  scene: containers.yaml
  construction: negation
  say: the green block not in a box
  target: n8

- id: h0264
  scene: containers.yaml
  construction: negation
  say: The other brown box.
  target: n3
  previous: n1

- id: h0265
  scene: containers.yaml
  construction: negation
  say: go ahead and pick up the other bowl
  target: n4
  previous: n5

- id: h0266
  scene: containers.yaml
  construction: negation
  say: bring me the box that isn't brown
  refuse: true

- id: h0267
  scene: containers.yaml
  construction: counting
  say: both bowls
  targets: [n4, n5]

- id: h0268
  scene: containers.yaml
  construction: counting
  say: would you take the two brown boxes
  targets: [n1, n3]

- id: h0269
  scene: containers.yaml
  construction: counting
  say: the three boxes
  refuse: true

- id: h0270
  scene: containers.yaml
  construction: counting
  say: all the things in the brown boxes
  targets: [n2, n9]

- id: h0271
  scene: containers.yaml
  construction: counting
  say: get me both green blocks
  targets: [n2, n8]

- id: h0272
  scene: containers.yaml
  construction: viewpoint
  say: I'd like you to pick up the box on my right
  target: n1

- id: h0273
  scene: containers.yaml
  construction: viewpoint
  say: get the bowl on your right
  target: n5

- id: h0274
  scene: containers.yaml
  construction: viewpoint
  say: go ahead and pick up the bowl on my left now
  target: n5

- id: h0275
  scene: containers.yaml
  construction: between
  say: the block between the two bowls
  target: n7

- id: h0276
  scene: containers.yaml
  construction: between
  say: pick up the thing between the boxes
  target: n8

- id: h0277
  scene: containers.yaml
  construction: distance
  say: I want the block next to the empty box
  target: n8

- id: h0278
  scene: containers.yaml
  construction: distance
  say: get the block near the white bowl
  target: n7

- id: h0279
  scene: containers.yaml
  construction: middle
  say: I want the block in the middle at the front
  target: n7

- id: h0280
  scene: containers.yaml
  construction: middle
  say: the block in the middle of the back
  target: n8

- id: h0281
  scene: containers.yaml
  construction: typos
  say: pick up the oragne in the bowl
  target: n6

- id: h0282
  scene: containers.yaml
  construction: typos
  say: lift the bowll that is emty
  target: n4

- id: h0283
  scene: containers.yaml
  construction: typos
  say: the grene block in the box
  target: n2

- id: h0284
  scene: containers.yaml
  construction: polite
  say: could you pass me the apple from the box
  target: n9

- id: h0285
  scene: containers.yaml
  construction: polite
  say: I'd like the red block please
  target: n7

- id: h0286
  scene: containers.yaml
  construction: polite
  say: would you mind bringing me the empty brown box
  target: n3

- id: h0287
  scene: kitchen.yaml
  construction: distance
  say: give me the fruit nearest the pear
  target: a4

- id: h0288
  scene: kitchen.yaml
  construction: distance
  say: pick up the cup near the orange
  target: a3

- id: h0289
  scene: kitchen.yaml
  construction: distance
  say: take the apple closest to the bottle
  target: a1

- id: h0290
  scene: kitchen.yaml
  construction: distance
  say: can you get the apple far from the bottle
  target: a11

- id: h0291
  scene: kitchen.yaml
  construction: distance
  say: I need the fruit closest to the cup
  target: a4

- id: h0292
  scene: kitchen.yaml
  construction: distance
  say: can you get the can by the red apple
  target: a2

- id: h0293
  scene: kitchen.yaml
  construction: viewpoint
  say: go get the apple closest to me
  target: a11

- id: h0294
  scene: kitchen.yaml
  construction: viewpoint
  say: the apple nearest to you
  target: a1

- id: h0295
  scene: kitchen.yaml
  construction: viewpoint
  say: fetch the object on my left that's nearest to me
  target: a12

- id: h0296
  scene: kitchen.yaml
  construction: viewpoint
  say: take the thing in your front left corner
  target: a1

- id: h0297
  scene: kitchen.yaml
  construction: viewpoint
  say: hand me the fruit on my right that is closest to you
  target: a1

- id: h0298
  scene: kitchen.yaml
  construction: viewpoint
  say: the thing in the far right corner from where you stand
  target: a12

- id: h0299
  scene: kitchen.yaml
  construction: polite
  say: could you please grab the little yellow thing next to the mug for me
  target: a7

- id: h0300
  scene: kitchen.yaml
  construction: polite
  say: would you mind handing me the transparent bottle
  target: a5

- id: h0301
  scene: kitchen.yaml
  construction: polite
  say: I'd like the brown jar, please.
  target: a9

- id: h0302
  scene: kitchen.yaml
  construction: polite
  say: can you pass me the bag
  target: a12

- id: h0303
  scene: kitchen.yaml
  construction: polite
  say: Fetch me the green apple from the bowl.
  target: a11

- id: h0304
  scene: kitchen.yaml
  construction: polite
  say: give me the orange, please
  target: a4

- id: h0305
  scene: kitchen.yaml
  construction: polite
  say: be a dear and bring me the silver can
  target: a2

- id: h0306
  scene: kitchen.yaml
  construction: support
  say: reach for the apple in the bowl
  target: a11

- id: h0307
  scene: kitchen.yaml
  construction: support
  say: grab the bowl with the apple inside now
  target: a10

- id: h0308
  scene: kitchen.yaml
  construction: negation
  say: please take the apple that isn't in the bowl
  target: a1

- id: h0309
  scene: kitchen.yaml
  construction: negation
  say: now grab the apple that is not green
  target: a1

- id: h0310
  scene: kitchen.yaml
  construction: negation
  say: I'd like you to pick up the apple that isn't red or green
  refuse: true

- id: h0311
  scene: kitchen.yaml
  construction: negation
  say: the things in the front row that aren't fruit
  targets: [a2, a3]

- id: h0312
  scene: kitchen.yaml
  construction: ordinal
  say: pick up the second thing from the left in the front row
  target: a2

- id: h0313
  scene: kitchen.yaml
  construction: ordinal
  say: take the third object from the left in the middle row
  target: a7

- id: h0314
  scene: kitchen.yaml
  construction: groups
  say: can you get the middle row please
  targets: [a5, a6, a7, a8]

- id: h0315
  scene: kitchen.yaml
  construction: groups
  say: the front row
  targets: [a1, a2, a3, a4]

- id: h0316
  scene: kitchen.yaml
  construction: groups
  say: pass me the leftmost thing in the middle row
  target: a5

- id: h0317
  scene: kitchen.yaml
  construction: groups
  say: go ahead and pick up the rightmost object in the front row
  target: a4

- id: h0318
  scene: kitchen.yaml
  construction: size
  say: Please pick up the tallest thing here.
  target: a5

- id: h0319
  scene: kitchen.yaml
  construction: size
  say: the flat round thing
  target: a7

- id: h0320
  scene: kitchen.yaml
  construction: size
  say: I need the small round thing inside the bowl
  target: a11

- id: h0321
  scene: kitchen.yaml
  construction: counting
  say: take both apples
  targets: [a1, a11]

- id: h0322
  scene: kitchen.yaml
  construction: counting
  say: could you pick up the three apples
  refuse: true

- id: h0323
  scene: kitchen.yaml
  construction: counting
  say: get the two green fruits
  targets: [a8, a11]

- id: h0324
  scene: kitchen.yaml
  construction: counting
  say: all the fruit
  targets: [a1, a4, a8, a11]

- id: h0325
  scene: kitchen.yaml
  construction: counting
  say: I'd like you to pick up the two pieces of fruit in the front row
  targets: [a1, a4]

- id: h0326
  scene: kitchen.yaml
  construction: between
  say: lift the thing between the can and the orange
  target: a3

- id: h0327
  scene: kitchen.yaml
  construction: between
  say: go get the thing in between the bottle and the tape
  target: a6

- id: h0328
  scene: kitchen.yaml
  construction: between
  say: the bowl between the jar and the bag
  target: a10

- id: h0329
  scene: kitchen.yaml
  construction: typos
  say: the tpae next to the cup
  target: a7

- id: h0330
  scene: kitchen.yaml
  construction: typos
  say: grab the bule mug
  target: a6

- id: h0331
  scene: kitchen.yaml
  construction: typos
  say: the bottel on the left
  target: a5

- id: h0332
  scene: kitchen.yaml
  construction: typos
  say: pick up the orenge
  target: a4

- id: h0333
  scene: kitchen.yaml
  construction: middle
  say: pick up the object in the middle of the middle row for me
  ambiguous: [a6, a7]

- id: h0334
  scene: between.yaml
  construction: between
  say: the block between the cup and the mug
  ambiguous: [w2, w4]

- id: h0335
  scene: between.yaml
  construction: between
  say: pick up the block between the white cup and the mug
  target: w2

- id: h0336
  scene: between.yaml
  construction: between
  say: give me the block between the mug and the red cup
  target: w4

- id: h0337
  scene: between.yaml
  construction: between
  say: I want the thing in between the two boxes
  target: w7

- id: h0338
  scene: between.yaml
  construction: between
  say: grab the apple between the bowls
  target: w10

- id: h0339
  scene: between.yaml
  construction: between
  say: reach for the thing between the green bowl and the blue bowl now
  target: w10

- id: h0340
  scene: between.yaml
  construction: between
  say: Can you grab the mug between the two blocks?
  target: w3

- id: h0341
  scene: between.yaml
  construction: between
  say: I want the object between the red block and the green block
  target: w3

- id: h0342
  scene: between.yaml
  construction: between
  say: Take the thing between the apple and the yellow block.
  target: w3

- id: h0343
  scene: between.yaml
  construction: between
  say: what's between the mug and the yellow block
  refuse: true

- id: h0344
  scene: between.yaml
  construction: between
  say: get the block between the two cups
  ambiguous: [w2, w4]

- id: h0345
  scene: between.yaml
  construction: between
  say: the block between the boxes
  target: w7

- id: h0346
  scene: between.yaml
  construction: between
  say: the red block between the white cup and the mug
  target: w2

- id: h0347
  scene: between.yaml
  construction: between
  say: the block in between the two bowls
  refuse: true

- id: h0348
  scene: between.yaml
  construction: between
  say: reach for the apple between the two boxes
  refuse: true

- id: h0349
  scene: between.yaml
  construction: between
  say: the green thing between the mug and the red cup
  target: w4

- id: h0350
  scene: between.yaml
  construction: ordinal
  say: get the second thing from the left in the middle row
  target: w2

- id: h0351
  scene: between.yaml
  construction: ordinal
  say: the fourth object from the left in the line
  target: w4

- id: h0352
  scene: between.yaml
  construction: ordinal
  say: the second cup from the left
  target: w5

- id: h0353
  scene: between.yaml
  construction: middle
  say: grab the middle thing in the line
  target: w3

- id: h0354
  scene: between.yaml
  construction: middle
  say: take the thing in the centre of the back row
  target: w7

- id: h0355
  scene: between.yaml
  construction: middle
  say: the middle object of the front row
  target: w10

- id: h0356
  scene: between.yaml
  construction: distance
  say: lift the cup closest to the green block
  target: w5

- id: h0357
  scene: between.yaml
  construction: distance
  say: pick up the bowl near the red block
  target: w9

- id: h0358
  scene: between.yaml
  construction: distance
  say: bring me the box farthest from the red cup
  target: w6

- id: h0359
  scene: between.yaml
  construction: distance
  say: Pick up the block beside the white cup.
  target: w2

- id: h0360
  scene: between.yaml
  construction: negation
  say: bring me the cup that isn't white
  target: w5

- id: h0361
  scene: between.yaml
  construction: negation
  say: the bowl that's not green
  target: w11

- id: h0362
  scene: between.yaml
  construction: negation
  say: I'd like you to pick up the box that isn't white.
  target: w6

- id: h0363
  scene: between.yaml
  construction: negation
  say: could you pick up the blocks that are not red
  targets: [w4, w7]

- id: h0364
  scene: between.yaml
  construction: negation
  say: bring me the other cup, please
  target: w5
  previous: w1

- id: h0365
  scene: between.yaml
  construction: groups
  say: hand me the line of things in the middle
  targets: [w1, w2, w3, w4, w5]

- id: h0366
  scene: between.yaml
  construction: groups
  say: pick up the front row
  targets: [w9, w10, w11]

- id: h0367
  scene: between.yaml
  construction: groups
  say: take the leftmost thing in the middle row
  target: w1

- id: h0368
  scene: between.yaml
  construction: viewpoint
  say: the cup on my left
  target: w5

- id: h0369
  scene: between.yaml
  construction: viewpoint
  say: pick up the bowl on my right
  target: w9

- id: h0370
  scene: between.yaml
  construction: viewpoint
  say: the box on your right
  target: w8

- id: h0371
  scene: between.yaml
  construction: counting
  say: the two bowls
  targets: [w9, w11]

- id: h0372
  scene: between.yaml
  construction: counting
  say: the three blocks
  targets: [w2, w4, w7]

- id: h0373
  scene: between.yaml
  construction: counting
  say: Please take both cups.
  targets: [w1, w5]

- id: h0374
  scene: between.yaml
  construction: counting
  say: bring me the three boxes
  refuse: true

- id: h0375
  scene: between.yaml
  construction: typos
  say: give me the blok between the too boxes now
  target: w7

- id: h0376
  scene: between.yaml
  construction: typos
  say: I'd like you to pick up the mugg between the blocks
  target: w3

- id: h0377
  scene: between.yaml
  construction: polite
  say: could you pass me the red fruit sitting between the two bowls, please
  target: w10

- id: h0378
  scene: between.yaml
  construction: polite
  say: would you mind giving me the block between the mug and the red cup
  target: w4

- id: h0379
  scene: between.yaml
  construction: middle
  say: now grab the mug in the middle of the row
  target: w3

- id: h0380
  scene: between.yaml
  construction: middle
  say: the block in the middle of the back row
  target: w7

- id: h0381
  scene: between.yaml
  construction: typos
  say: pick up the rd block beetween the white cup and the mug
  target: w2

- id: h0382
  scene: sizes.yaml
  construction: size
  say: pick up the big red block
  target: z1

- id: h0383
  scene: sizes.yaml
  construction: size
  say: Pass me the little red block.
  target: z2

- id: h0384
  scene: sizes.yaml
  construction: size
  say: grab the tall blue block
  target: z3

- id: h0385
  scene: sizes.yaml
  construction: size
  say: the short blue block
  target: z4

- id: h0386
  scene: sizes.yaml
  construction: size
  say: the flat block
  target: z5

- id: h0387
  scene: sizes.yaml
  construction: size
  say: get the biggest box
  target: z6

- id: h0388
  scene: sizes.yaml
  construction: size
  say: the small box
  target: z7

- id: h0389
  scene: sizes.yaml
  construction: size
  say: take the taller cup
  target: z8

- id: h0390
  scene: sizes.yaml
  construction: size
  say: I need the short cup.
  target: z9

- id: h0391
  scene: sizes.yaml
  construction: size
  say: the cup that's taller than the tall blue block
  target: z8

- id: h0392
  scene: sizes.yaml
  construction: size
  say: can you grab the smallest block
  target: z2

- id: h0393
  scene: sizes.yaml
  construction: size
  say: hand me the thin green block
  target: z5

- id: h0394
  scene: sizes.yaml
  construction: size
  say: the smaller of the two cups
  target: z9

- id: h0395
  scene: sizes.yaml
  construction: size
  say: Take the largest block.
  target: z1

- id: h0396
  scene: sizes.yaml
  construction: size
  say: please take the shortest blue block
  target: z4

- id: h0397
  scene: sizes.yaml
  construction: size
  say: the big cup
  target: z8

- id: h0398
  scene: sizes.yaml
  construction: size
  say: ok, take the box that is smaller than the other one
  target: z7

- id: h0399
  scene: sizes.yaml
  construction: size
  say: can you grab the blue block that's shorter than the big red one
  target: z4

- id: h0400
  scene: sizes.yaml
  construction: size
  say: the tiny block
  target: z2

- id: h0401
  scene: sizes.yaml
  construction: size
  say: can you grab the large brown box for me
  target: z6

- id: h0402
  scene: sizes.yaml
  construction: ordinal
  say: get the second block from the left
  target: z2

- id: h0403
  scene: sizes.yaml
  construction: ordinal
  say: can you get the 2nd largest box
  target: z7

- id: h0404
  scene: sizes.yaml
  construction: ordinal
  say: the third largest box
  refuse: true

- id: h0405
  scene: sizes.yaml
  construction: ordinal
  say: pick up the second tallest block
  target: z1

- id: h0406
  scene: sizes.yaml
  construction: ordinal
  say: please take the block third from the right
  target: z3

- id: h0407
  scene: sizes.yaml
  construction: middle
  say: could you pick up the middle block
  target: z3

- id: h0408
  scene: sizes.yaml
  construction: middle
  say: ok, take the block in the middle of the front row
  target: z3

- id: h0409
  scene: sizes.yaml
  construction: negation
  say: the block that isn't red or blue
  target: z5

- id: h0410
  scene: sizes.yaml
  construction: negation
  say: get the red block that is not big
  target: z2

- id: h0411
  scene: sizes.yaml
  construction: negation
  say: the cup that isn't tall
  target: z9

- id: h0412
  scene: sizes.yaml
  construction: negation
  say: grab the box that's not the big one
  target: z7

- id: h0413
  scene: sizes.yaml
  construction: counting
  say: hand me the two cups please
  targets: [z8, z9]

- id: h0414
  scene: sizes.yaml
  construction: counting
  say: both red blocks
  targets: [z1, z2]

- id: h0415
  scene: sizes.yaml
  construction: counting
  say: the three boxes
  refuse: true

- id: h0416
  scene: sizes.yaml
  construction: counting
  say: The two blue blocks.
  targets: [z3, z4]

- id: h0417
  scene: sizes.yaml
  construction: viewpoint
  say: the cup nearest to me
  target: z8

- id: h0418
  scene: sizes.yaml
  construction: viewpoint
  say: the cup nearest to you
  target: z9

- id: h0419
  scene: sizes.yaml
  construction: viewpoint
  say: grab the box on my left
  target: z7

- id: h0420
  scene: sizes.yaml
  construction: distance
  say: the block next to the flat one
  target: z4

- id: h0421
  scene: sizes.yaml
  construction: typos
  say: the tal blue block
  target: z3

- id: h0422
  scene: sizes.yaml
  construction: typos
  say: the litle red blokc
  target: z2

- id: h0423
  scene: sizes.yaml
  construction: polite
  say: could you pass me the big box please
  target: z6

- id: h0424
  scene: sizes.yaml
  construction: polite
  say: I'd like the short white cup
  target: z9

- id: h0425
  scene: sizes.yaml
  construction: middle
  say: the middle one of the five blocks in front
  target: z3

- id: h0426
  scene: scatter.yaml
  construction: size
  say: pick up a big red block
  any_of: [m1, m3, m11]
  count: 1

- id: h0427
  scene: scatter.yaml
  construction: size
  say: I want a small red block.
  any_of: [m4, m6]
  count: 1

- id: h0428
  scene: scatter.yaml
  construction: size
  say: the small blue block
  target: m2

- id: h0429
  scene: scatter.yaml
  construction: size
  say: the big green block
  target: m7

- id: h0430
  scene: scatter.yaml
  construction: size
  say: grab the little green block
  target: m9

- id: h0431
  scene: scatter.yaml
  construction: size
  say: a large blue block
  any_of: [m5, m8]
  count: 1

- id: h0432
  scene: scatter.yaml
  construction: size
  say: the big yellow block
  target: m10

- id: h0433
  scene: scatter.yaml
  construction: size
  say: the small yellow block
  refuse: true

- id: h0434
  scene: scatter.yaml
  construction: size
  say: Grab the large red block in the front row.
  target: m11

- id: h0435
  scene: scatter.yaml
  construction: size
  say: give me the small block in the middle row
  target: m6

- id: h0436
  scene: scatter.yaml
  construction: size
  say: pass me the big blocks in the back row
  targets: [m1, m3]

- id: h0437
  scene: scatter.yaml
  construction: counting
  say: could you pick up three blocks
  any_of: [m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11]
  count: 3

- id: h0438
  scene: scatter.yaml
  construction: counting
  say: go get two small red blocks
  targets: [m4, m6]

- id: h0439
  scene: scatter.yaml
  construction: counting
  say: can you get the three big red blocks
  targets: [m1, m3, m11]

- id: h0440
  scene: scatter.yaml
  construction: counting
  say: reach for the two big red blocks
  refuse: true

- id: h0441
  scene: scatter.yaml
  construction: counting
  say: grab all the small blocks
  targets: [m2, m4, m6, m9]

- id: h0442
  scene: scatter.yaml
  construction: counting
  say: every red block
  targets: [m1, m3, m4, m6, m11]

- id: h0443
  scene: scatter.yaml
  construction: counting
  say: give me the four blue blocks
  refuse: true

- id: h0444
  scene: scatter.yaml
  construction: counting
  say: two big blue blocks
  targets: [m5, m8]

- id: h0445
  scene: scatter.yaml
  construction: negation
  say: every block except the red ones
  targets: [m2, m5, m7, m8, m9, m10]

- id: h0446
  scene: scatter.yaml
  construction: negation
  say: pass me a block that isn't red
  any_of: [m2, m5, m7, m8, m9, m10]
  count: 1

- id: h0447
  scene: scatter.yaml
  construction: negation
  say: the small block that's not red or blue
  target: m9

- id: h0448
  scene: scatter.yaml
  construction: negation
  say: Fetch the big block that's not red, blue or green now.
  target: m10

- id: h0449
  scene: scatter.yaml
  construction: negation
  say: please pick up another big red block
  any_of: [m3, m11]
  count: 1
  previous: m1

- id: h0450
  scene: scatter.yaml
  construction: ordinal
  say: please take the second big red block from the left
  target: m3

- id: h0451
  scene: scatter.yaml
  construction: ordinal
  say: the second block from the left in the back row
  target: m2

- id: h0452
  scene: scatter.yaml
  construction: ordinal
  say: get me the third block in the middle row counting from the right
  target: m6

- id: h0453
  scene: scatter.yaml
  construction: middle
  say: pick up the middle block of the front row
  target: m10

- id: h0454
  scene: scatter.yaml
  construction: middle
  say: take the middle block in the back row
  ambiguous: [m2, m3]

- id: h0455
  scene: scatter.yaml
  construction: viewpoint
  say: The small red block closest to me.
  target: m4

- id: h0456
  scene: scatter.yaml
  construction: viewpoint
  say: the small red block nearest to you
  target: m6

- id: h0457
  scene: scatter.yaml
  construction: viewpoint
  say: the big blue block on my right
  target: m5

- id: h0458
  scene: scatter.yaml
  construction: viewpoint
  say: Please take the big blue block on your right.
  target: m8

- id: h0459
  scene: scatter.yaml
  construction: viewpoint
  say: now grab the big red block on your left, please
  target: m1

- id: h0460
  scene: scatter.yaml
  construction: viewpoint
  say: now grab the big red block nearest to you
  target: m11

- id: h0461
  scene: scatter.yaml
  construction: distance
  say: the red block next to the small blue block
  ambiguous: [m1, m3, m6]

- id: h0462
  scene: scatter.yaml
  construction: typos
  say: pick up a bigg red blok
  any_of: [m1, m3, m11]
  count: 1

- id: h0463
  scene: scatter.yaml
  construction: typos
  say: the smal blue one
  target: m2

- id: h0464
  scene: scatter.yaml
  construction: typos
  say: the big yelow block
  target: m10

- id: h0465
  scene: scatter.yaml
  construction: polite
  say: could you give me a big blue block
  any_of: [m5, m8]
  count: 1

- id: h0466
  scene: scatter.yaml
  construction: polite
  say: please grab me a small red block
  any_of: [m4, m6]
  count: 1

- id: h0467
  scene: scatter.yaml
  construction: polite
  say: can I have the little green one, please
  target: m9

- id: h0468
  scene: scatter.yaml
  construction: middle
  say: I'd like you to pick up the middle block of the middle row please
  ambiguous: [m6, m7]

- id: h0469
  scene: scatter.yaml
  construction: typos
  say: get me the midle block of the frnt row
  target: m10

- id: h0470
  scene: groups.yaml
  construction: groups
  say: pick up the left group
  targets: [g1, g2, g3]

- id: h0471
  scene: groups.yaml
  construction: groups
  say: please take the group of blocks on the right
  targets: [g4, g5, g6]

- id: h0472
  scene: groups.yaml
  construction: groups
  say: the rightmost block in the left group
  target: g2

- id: h0473
  scene: groups.yaml
  construction: groups
  say: bring me the red block in the right group
  target: g4

- id: h0474
  scene: groups.yaml
  construction: groups
  say: the blue block of the left group
  target: g2

- id: h0475
  scene: groups.yaml
  construction: groups
  say: can you get the block at the back of the right group
  target: g6

- id: h0476
  scene: groups.yaml
  construction: groups
  say: The things in the back row.
  targets: [g7, g8, g9]

- id: h0477
  scene: groups.yaml
  construction: groups
  say: go get the leftmost block of the right group
  target: g4

- id: h0478
  scene: groups.yaml
  construction: groups
  say: grab the blue block in the group on the right
  target: g6

- id: h0479
  scene: groups.yaml
  construction: groups
  say: the group at the back
  targets: [g7, g8, g9]

- id: h0480
  scene: groups.yaml
  construction: groups
  say: the green block in the right group
  refuse: true

- id: h0481
  scene: groups.yaml
  construction: groups
  say: The yellow block in the left group.
  refuse: true

- id: h0482
  scene: groups.yaml
  construction: groups
  say: would you take the back block of the left group
  target: g3

- id: h0483
  scene: groups.yaml
  construction: groups
  say: now grab the cluster of three blocks on the left side
  targets: [g1, g2, g3]

- id: h0484
  scene: groups.yaml
  construction: middle
  say: would you take the middle thing in the back row
  target: g8

- id: h0485
  scene: groups.yaml
  construction: middle
  say: the one in the middle at the back
  target: g8

- id: h0486
  scene: groups.yaml
  construction: ordinal
  say: go get the second thing from the left in the back row now
  target: g8

- id: h0487
  scene: groups.yaml
  construction: ordinal
  say: I want the third item from the left at the back.
  target: g9

- id: h0488
  scene: groups.yaml
  construction: ordinal
  say: the second red block from the left
  target: g4

- id: h0489
  scene: groups.yaml
  construction: ordinal
  say: I want the first blue block from the right
  target: g6

- id: h0490
  scene: groups.yaml
  construction: viewpoint
  say: pick up the group on my left
  targets: [g4, g5, g6]

- id: h0491
  scene: groups.yaml
  construction: viewpoint
  say: hand me the red block on my left
  target: g4

- id: h0492
  scene: groups.yaml
  construction: viewpoint
  say: ok, take the blue block on my right
  target: g2

- id: h0493
  scene: groups.yaml
  construction: viewpoint
  say: the group on your left
  targets: [g1, g2, g3]

- id: h0494
  scene: groups.yaml
  construction: viewpoint
  say: the red block on your left
  target: g1

- id: h0495
  scene: groups.yaml
  construction: counting
  say: would you take both red blocks
  targets: [g1, g4]

- id: h0496
  scene: groups.yaml
  construction: counting
  say: I'd like you to pick up the two blue blocks
  targets: [g2, g6]

- id: h0497
  scene: groups.yaml
  construction: counting
  say: Go ahead and pick up the three red blocks.
  refuse: true

- id: h0498
  scene: groups.yaml
  construction: counting
  say: Pick up all six blocks.
  targets: [g1, g2, g3, g4, g5, g6]

- id: h0499
  scene: groups.yaml
  construction: counting
  say: get the two blocks in the left group that aren't green
  targets: [g1, g2]

- id: h0500
  scene: groups.yaml
  construction: negation
  say: lift the block in the left group that isn't red or blue
  target: g3

- id: h0501
  scene: groups.yaml
  construction: negation
  say: pick up the blocks in the right group that are not yellow
  targets: [g4, g6]

- id: h0502
  scene: groups.yaml
  construction: negation
  say: take the other red block
  target: g4
  previous: g1

- id: h0503
  scene: groups.yaml
  construction: negation
  say: get me the thing at the back that's not a mug or a can
  target: g8

- id: h0504
  scene: groups.yaml
  construction: distance
  say: ok, take the thing farthest from the mug
  target: g5

- id: h0505
  scene: groups.yaml
  construction: distance
  say: I'd like you to pick up the block next to the can
  target: g6

- id: h0506
  scene: groups.yaml
  construction: distance
  say: Pick up the block nearest the mug.
  target: g3

- id: h0507
  scene: groups.yaml
  construction: distance
  say: The thing farthest from the yellow block.
  target: g1

- id: h0508
  scene: groups.yaml
  construction: distance
  say: pick up the thing at the back closest to the blue block on the right
  target: g9

- id: h0509
  scene: groups.yaml
  construction: between
  say: the cup between the mug and the can
  target: g8

- id: h0510
  scene: groups.yaml
  construction: between
  say: pass me the block between the two red blocks
  target: g2

- id: h0511
  scene: groups.yaml
  construction: size
  say: go get the tall silver thing, please
  target: g9

- id: h0512
  scene: groups.yaml
  construction: typos
  say: go get the lft group
  targets: [g1, g2, g3]

- id: h0513
  scene: groups.yaml
  construction: typos
  say: ok, take the blakc mug
  target: g7

- id: h0514
  scene: groups.yaml
  construction: polite
  say: could you hand me the silver can at the back
  target: g9

- id: h0515
  scene: groups.yaml
  construction: polite
  say: please fetch the yellow block from the right group
  target: g5

- id: h0516
  scene: groups.yaml
  construction: middle
  say: Could you pick up the centre item of the back group?
  target: g8

- id: h0517
  scene: groups.yaml
  construction: typos
  say: the rigth group
  targets: [g4, g5, g6]

- id: h0518
  scene: cups_fruit.yaml
  construction: ordinal
  say: pick up the second cup from the left
  target: u2

- id: h0519
  scene: cups_fruit.yaml
  construction: ordinal
  say: the third cup from the left
  target: u3

- id: h0520
  scene: cups_fruit.yaml
  construction: ordinal
  say: go ahead and pick up the cup second from the right
  target: u3

- id: h0521
  scene: cups_fruit.yaml
  construction: ordinal
  say: grab the last cup on the right
  target: u4

- id: h0522
  scene: cups_fruit.yaml
  construction: ordinal
  say: Grab the second fruit from the right in the front row.
  target: u7

- id: h0523
  scene: cups_fruit.yaml
  construction: ordinal
  say: could you pick up the third thing in the front row from the left
  target: u7

- id: h0524
  scene: cups_fruit.yaml
  construction: ordinal
  say: the fifth cup
  refuse: true

- id: h0525
  scene: cups_fruit.yaml
  construction: ordinal
  say: I want the first apple from the left.
  target: u5

- id: h0526
  scene: cups_fruit.yaml
  construction: middle
  say: the thing right in the middle
  target: u9

- id: h0527
  scene: cups_fruit.yaml
  construction: middle
  say: get the middle cup
  ambiguous: [u2, u3]

- id: h0528
  scene: cups_fruit.yaml
  construction: middle
  say: take the thing lying in the middle between the rows
  target: u9

- id: h0529
  scene: cups_fruit.yaml
  construction: between
  say: the fruit between the two rows
  target: u9

- id: h0530
  scene: cups_fruit.yaml
  construction: between
  say: the cup between the white cup and the blue cup
  target: u2

- id: h0531
  scene: cups_fruit.yaml
  construction: between
  say: could you pick up the thing between the orange and the red apple
  target: u7

- id: h0532
  scene: cups_fruit.yaml
  construction: between
  say: the thing in between the red cup and the yellow cup
  target: u3

- id: h0533
  scene: cups_fruit.yaml
  construction: between
  say: the fruit between the two apples
  ambiguous: [u6, u7]

- id: h0534
  scene: cups_fruit.yaml
  construction: negation
  say: the apple that isn't green
  target: u8

- id: h0535
  scene: cups_fruit.yaml
  construction: negation
  say: bring me the cups that aren't red
  targets: [u1, u3, u4]

- id: h0536
  scene: cups_fruit.yaml
  construction: negation
  say: pick up the other apple
  target: u5
  previous: u8

- id: h0537
  scene: cups_fruit.yaml
  construction: negation
  say: Now grab a cup that's not white.
  any_of: [u2, u3, u4]
  count: 1

- id: h0538
  scene: cups_fruit.yaml
  construction: negation
  say: the fruit that is not an apple, an orange or a pear
  target: u9

- id: h0539
  scene: cups_fruit.yaml
  construction: groups
  say: can you grab the row of cups
  targets: [u1, u2, u3, u4]

- id: h0540
  scene: cups_fruit.yaml
  construction: groups
  say: the front row
  targets: [u5, u6, u7, u8]

- id: h0541
  scene: cups_fruit.yaml
  construction: groups
  say: please take the rightmost cup in the back row
  target: u4

- id: h0542
  scene: cups_fruit.yaml
  construction: groups
  say: the leftmost fruit in the front row
  target: u5

- id: h0543
  scene: cups_fruit.yaml
  construction: viewpoint
  say: the cup on my far left
  target: u4

- id: h0544
  scene: cups_fruit.yaml
  construction: viewpoint
  say: the apple on my right
  target: u5

- id: h0545
  scene: cups_fruit.yaml
  construction: viewpoint
  say: take the apple on your right
  target: u8

- id: h0546
  scene: cups_fruit.yaml
  construction: viewpoint
  say: I'd like you to pick up the yellow thing closest to you
  target: u7

- id: h0547
  scene: cups_fruit.yaml
  construction: viewpoint
  say: the yellow thing closest to me
  target: u4

- id: h0548
  scene: cups_fruit.yaml
  construction: distance
  say: pick up the cup closest to the orange
  target: u2

- id: h0549
  scene: cups_fruit.yaml
  construction: distance
  say: grab the fruit near the blue cup
  target: u9

- id: h0550
  scene: cups_fruit.yaml
  construction: distance
  say: the cup next to the white cup
  target: u2

- id: h0551
  scene: cups_fruit.yaml
  construction: distance
  say: hand me the fruit farthest from the white cup
  target: u8

- id: h0552
  scene: cups_fruit.yaml
  construction: size
  say: hand me the long yellow thing
  target: u9

- id: h0553
  scene: cups_fruit.yaml
  construction: size
  say: the tall fruit
  target: u7

- id: h0554
  scene: cups_fruit.yaml
  construction: counting
  say: the two apples
  targets: [u5, u8]

- id: h0555
  scene: cups_fruit.yaml
  construction: counting
  say: pass me all four cups
  targets: [u1, u2, u3, u4]

- id: h0556
  scene: cups_fruit.yaml
  construction: counting
  say: the three apples
  refuse: true

- id: h0557
  scene: cups_fruit.yaml
  construction: counting
  say: Pass me two cups.
  any_of: [u1, u2, u3, u4]
  count: 2

- id: h0558
  scene: cups_fruit.yaml
  construction: counting
  say: lift the three yellow things for me
  targets: [u4, u7, u9]

- id: h0559
  scene: cups_fruit.yaml
  construction: typos
  say: can you get the bananna
  target: u9

- id: h0560
  scene: cups_fruit.yaml
  construction: typos
  say: The secnd cup from the rihgt.
  target: u3

- id: h0561
  scene: cups_fruit.yaml
  construction: polite
  say: could you grab me the orange please
  target: u6

- id: h0562
  scene: cups_fruit.yaml
  construction: polite
  say: Would you mind handing me the red cup?
  target: u2

- id: h0563
  scene: cups_fruit.yaml
  construction: middle
  say: please take the middle one in the front row
  ambiguous: [u6, u7]

- id: h0564
  scene: sides.yaml
  construction: viewpoint
  say: pick up the red block on your left
  target: v1

- id: h0565
  scene: sides.yaml
  construction: viewpoint
  say: I'd like you to pick up the red block on my left
  target: v2

- id: h0566
  scene: sides.yaml
  construction: viewpoint
  say: grab the blue block on my right
  target: v3

- id: h0567
  scene: sides.yaml
  construction: viewpoint
  say: the blue block on your right
  target: v4

- id: h0568
  scene: sides.yaml
  construction: viewpoint
  say: the cup on my left
  target: v6

- id: h0569
  scene: sides.yaml
  construction: viewpoint
  say: please pick up the cup on your left please
  target: v5

- id: h0570
  scene: sides.yaml
  construction: viewpoint
  say: I want the block on my left closest to me
  target: v4

- id: h0571
  scene: sides.yaml
  construction: viewpoint
  say: can you get the block on your left nearest to you please
  target: v1

- id: h0572
  scene: sides.yaml
  construction: viewpoint
  say: the block on your right that's nearest to me
  target: v4

- id: h0573
  scene: sides.yaml
  construction: viewpoint
  say: The red block on the right from where you are.
  target: v2

- id: h0574
  scene: sides.yaml
  construction: viewpoint
  say: please pick up the blue block to the left of me
  target: v4

- id: h0575
  scene: sides.yaml
  construction: viewpoint
  say: the blocks on the left side from your point of view
  targets: [v1, v3]

- id: h0576
  scene: sides.yaml
  construction: viewpoint
  say: fetch the block in your far left corner
  target: v3

- id: h0577
  scene: sides.yaml
  construction: viewpoint
  say: get the block in the corner closest to me on my right
  target: v3

- id: h0578
  scene: sides.yaml
  construction: viewpoint
  say: please take the second cup from my left
  target: v5

- id: h0579
  scene: sides.yaml
  construction: viewpoint
  say: take the red block on my right-hand side
  target: v1

- id: h0580
  scene: sides.yaml
  construction: ordinal
  say: Bring me the second cup from the left.
  target: v6

- id: h0581
  scene: sides.yaml
  construction: between
  say: go get the thing between the two blue blocks
  target: v8

- id: h0582
  scene: sides.yaml
  construction: between
  say: the bowl between the red blocks
  target: v7

- id: h0583
  scene: sides.yaml
  construction: between
  say: grab the thing in between the two cups, please
  refuse: true

- id: h0584
  scene: sides.yaml
  construction: distance
  say: hand me the cup near the jar
  ambiguous: [v5, v6]

- id: h0585
  scene: sides.yaml
  construction: distance
  say: could you pick up the red block closest to the cup on your left
  target: v1

- id: h0586
  scene: sides.yaml
  construction: distance
  say: The blue block near the cup on my left.
  target: v4

- id: h0587
  scene: sides.yaml
  construction: distance
  say: I'd like you to pick up the block farthest from the bowl for me
  ambiguous: [v3, v4]

- id: h0588
  scene: sides.yaml
  construction: distance
  say: The cup closest to the red block on my right.
  target: v5

- id: h0589
  scene: sides.yaml
  construction: middle
  say: please take the thing in the middle of the back
  target: v8

- id: h0590
  scene: sides.yaml
  construction: middle
  say: the thing in the middle of the front row
  target: v7

- id: h0591
  scene: sides.yaml
  construction: negation
  say: the block on your left that isn't red
  target: v3

- id: h0592
  scene: sides.yaml
  construction: negation
  say: fetch the cup that isn't the one on my left
  target: v5

- id: h0593
  scene: sides.yaml
  construction: negation
  say: The other cup.
  target: v6
  previous: v5

- id: h0594
  scene: sides.yaml
  construction: negation
  say: the other red block
  target: v1
  previous: v2

- id: h0595
  scene: sides.yaml
  construction: counting
  say: the two red blocks
  targets: [v1, v2]

- id: h0596
  scene: sides.yaml
  construction: counting
  say: fetch both cups
  targets: [v5, v6]

- id: h0597
  scene: sides.yaml
  construction: counting
  say: take the two blocks nearest to me
  targets: [v3, v4]

- id: h0598
  scene: sides.yaml
  construction: counting
  say: get the three cups
  refuse: true

- id: h0599
  scene: sides.yaml
  construction: counting
  say: give me all four blocks
  targets: [v1, v2, v3, v4]

- id: h0600
  scene: sides.yaml
  construction: size
  say: ok, take the big green thing
  target: v7

- id: h0601
  scene: sides.yaml
  construction: size
  say: hand me the small brown thing
  target: v8

- id: h0602
  scene: sides.yaml
  construction: typos
  say: now grab the red blcok on yuor left
  target: v1

- id: h0603
  scene: sides.yaml
  construction: typos
  say: grab the cupp on my rigt
  target: v5

- id: h0604
  scene: sides.yaml
  construction: polite
  say: could you hand me the jar please
  target: v8

- id: h0605
  scene: sides.yaml
  construction: polite
  say: I'd like the blue block on your left, please
  target: v3

- id: h0606
  scene: sides.yaml
  construction: polite
  say: Would you mind fetching the cup on my right?
  target: v5

- id: h0607
  scene: sides.yaml
  construction: typos
  say: the bleu block on my rihgt
  target: v3

- id: h0608
  scene: table.yaml
  construction: support
  say: the green block on the table
  target: t3

- id: h0609
  scene: table.yaml
  construction: support
  say: pick up the green block in the box
  target: t2

- id: h0610
  scene: table.yaml
  construction: support
  say: the block on top of the red block
  target: t5

- id: h0611
  scene: table.yaml
  construction: support
  say: Would you take the block under the yellow one?
  target: t4

- id: h0612
  scene: table.yaml
  construction: support
  say: Ok, take the box with the green block inside.
  target: t1

- id: h0613
  scene: table.yaml
  construction: support
  say: fetch the block stacked on another block
  target: t5

- id: h0614
  scene: table.yaml
  construction: support
  say: what's in the blue box
  target: t2

- id: h0615
  scene: table.yaml
  construction: support
  say: hand me the mug on the table
  ambiguous: [t6, t7]

- id: h0616
  scene: table.yaml
  construction: support
  say: grab the red block with something on top of it
  target: t4

- id: h0617
  scene: table.yaml
  construction: support
  say: I need the block lying in the box
  target: t2

- id: h0618
  scene: table.yaml
  construction: support
  say: I want the block on the yellow block
  refuse: true

- id: h0619
  scene: table.yaml
  construction: support
  say: the green block standing directly on the table top
  target: t3

- id: h0620
  scene: table.yaml
  construction: negation
  say: the green block that isn't in the box
  target: t3

- id: h0621
  scene: table.yaml
  construction: negation
  say: pick up the mug that isn't black
  target: t6

- id: h0622
  scene: table.yaml
  construction: negation
  say: the other mug
  target: t6
  previous: t7

- id: h0623
  scene: table.yaml
  construction: negation
  say: reach for the other green block
  target: t3
  previous: t2

- id: h0624
  scene: table.yaml
  construction: viewpoint
  say: bring me the mug on my left
  target: t7

- id: h0625
  scene: table.yaml
  construction: viewpoint
  say: the mug on your left
  target: t6

- id: h0626
  scene: table.yaml
  construction: viewpoint
  say: could you pick up the green block nearest to me
  target: t2

- id: h0627
  scene: table.yaml
  construction: viewpoint
  say: grab the blocks on the left side of the table
  targets: [t3, t4, t5]

- id: h0628
  scene: table.yaml
  construction: viewpoint
  say: the thing on the right side of the table nearest to you
  target: t7

- id: h0629
  scene: table.yaml
  construction: distance
  say: the mug next to the green block on the table
  target: t6

- id: h0630
  scene: table.yaml
  construction: counting
  say: get both green blocks
  targets: [t2, t3]

- id: h0631
  scene: table.yaml
  construction: counting
  say: the two mugs
  targets: [t6, t7]

- id: h0632
  scene: table.yaml
  construction: counting
  say: lift the three mugs
  refuse: true

- id: h0633
  scene: table.yaml
  construction: size
  say: get the tallest thing on the table
  target: t8

- id: h0634
  scene: table.yaml
  construction: middle
  say: the mug in the middle of the table
  target: t6

- id: h0635
  scene: table.yaml
  construction: ordinal
  say: please pick up the second mug from the left
  target: t7

- id: h0636
  scene: table.yaml
  construction: typos
  say: Pick up the grren block in the boks.
  target: t2

- id: h0637
  scene: table.yaml
  construction: typos
  say: bring me the yello block on the red one
  target: t5

- id: h0638
  scene: table.yaml
  construction: polite
  say: Could you take the yellow block off the red one?
  target: t5

- id: h0639
  scene: table.yaml
  construction: polite
  say: please get me the black mug
  target: t7

- id: h0640
  scene: table.yaml
  construction: polite
  say: can you grab the bottle for me
  target: t8

- id: h0641
  scene: pairs.yaml
  construction: negation
  say: can you get the other red cup
  target: p2
  previous: p1

- id: h0642
  scene: pairs.yaml
  construction: negation
  say: grab not that mug, the other one
  target: p4
  previous: p3

- id: h0643
  scene: pairs.yaml
  construction: negation
  say: now the other can
  target: p5
  previous: p6

- id: h0644
  scene: pairs.yaml
  construction: negation
  say: could you pick up the fruit that isn't the banana
  target: p8

- id: h0645
  scene: pairs.yaml
  construction: negation
  say: pass me the red cup that isn't closest to you
  target: p2

- id: h0646
  scene: pairs.yaml
  construction: negation
  say: the mug that isn't on the left
  target: p4

- id: h0647
  scene: pairs.yaml
  construction: viewpoint
  say: the red cup nearest to you
  target: p1

- id: h0648
  scene: pairs.yaml
  construction: viewpoint
  say: can you grab the red cup closest to me
  target: p2

- id: h0649
  scene: pairs.yaml
  construction: viewpoint
  say: the mug on my left
  target: p4

- id: h0650
  scene: pairs.yaml
  construction: viewpoint
  say: the can on your left
  target: p5

- id: h0651
  scene: pairs.yaml
  construction: viewpoint
  say: I want the mug on your left
  target: p3

- id: h0652
  scene: pairs.yaml
  construction: viewpoint
  say: the can on my right
  target: p5

- id: h0653
  scene: pairs.yaml
  construction: distance
  say: the can next to the orange
  target: p5

- id: h0654
  scene: pairs.yaml
  construction: distance
  say: pick up the mug next to the banana now
  target: p4

- id: h0655
  scene: pairs.yaml
  construction: distance
  say: take the cup near the orange
  target: p2

- id: h0656
  scene: pairs.yaml
  construction: distance
  say: the can farthest from the orange
  target: p6

- id: h0657
  scene: pairs.yaml
  construction: distance
  say: pick up the mug closest to the front red cup
  target: p3

- id: h0658
  scene: pairs.yaml
  construction: distance
  say: Ok, take the can by the banana.
  target: p6

- id: h0659
  scene: pairs.yaml
  construction: ordinal
  say: Grab the second mug from the left.
  target: p4

- id: h0660
  scene: pairs.yaml
  construction: ordinal
  say: take the first can on the right
  target: p6

- id: h0661
  scene: pairs.yaml
  construction: counting
  say: both red cups
  targets: [p1, p2]

- id: h0662
  scene: pairs.yaml
  construction: counting
  say: the two mugs
  targets: [p3, p4]

- id: h0663
  scene: pairs.yaml
  construction: counting
  say: the three cans
  refuse: true

- id: h0664
  scene: pairs.yaml
  construction: counting
  say: pick up the two bananas
  refuse: true

- id: h0665
  scene: pairs.yaml
  construction: counting
  say: a pair of cans
  targets: [p5, p6]

- id: h0666
  scene: pairs.yaml
  construction: between
  say: go get the thing between the orange and the can on the right
  target: p5

- id: h0667
  scene: pairs.yaml
  construction: between
  say: pick up the thing between the two mugs
  refuse: true

- id: h0668
  scene: pairs.yaml
  construction: between
  say: can you grab the thing in between the red cups
  refuse: true

- id: h0669
  scene: pairs.yaml
  construction: typos
  say: Please pick up the bananna by the mug.
  target: p7

- id: h0670
  scene: pairs.yaml
  construction: typos
  say: the sliver can on the left
  target: p5

- id: h0671
  scene: pairs.yaml
  construction: typos
  say: the orage
  target: p8

- id: h0672
  scene: pairs.yaml
  construction: polite
  say: could you hand me the white mug
  ambiguous: [p3, p4]

- id: h0673
  scene: pairs.yaml
  construction: polite
  say: grab me a silver can
  any_of: [p5, p6]
  count: 1

- id: h0674
  scene: pairs.yaml
  construction: polite
  say: would you please pass me the orange
  target: p8

- id: h0675
  scene: pairs.yaml
  construction: polite
  say: can I get the red cup, please
  ambiguous: [p1, p2]

- id: h0676
  scene: sizes_two.yaml
  construction: size
  say: go ahead and pick up the big bowl, please
  target: e1

- id: h0677
  scene: sizes_two.yaml
  construction: size
  say: pick up the small bowl
  target: e2

- id: h0678
  scene: sizes_two.yaml
  construction: size
  say: The tall bottle.
  target: e3

- id: h0679
  scene: sizes_two.yaml
  construction: size
  say: grab the short bottle
  target: e4

- id: h0680
  scene: sizes_two.yaml
  construction: size
  say: the big yellow block
  target: e5

- id: h0681
  scene: sizes_two.yaml
  construction: size
  say: get me the tiny yellow block
  target: e6

- id: h0682
  scene: sizes_two.yaml
  construction: size
  say: can you grab the flat box please
  target: e7

- id: h0683
  scene: sizes_two.yaml
  construction: size
  say: pick up the larger of the two bowls
  target: e1

- id: h0684
  scene: sizes_two.yaml
  construction: size
  say: the smaller bottle
  target: e4

- id: h0685
  scene: sizes_two.yaml
  construction: size
  say: take a tall green bottle
  target: e3

- id: h0686
  scene: sizes_two.yaml
  construction: size
  say: I need the biggest block
  target: e5

- id: h0687
  scene: sizes_two.yaml
  construction: size
  say: grab the bottle that's taller than the other one
  target: e3

- id: h0688
  scene: sizes_two.yaml
  construction: size
  say: The shallow red box.
  target: e7

- id: h0689
  scene: sizes_two.yaml
  construction: counting
  say: both bowls
  targets: [e1, e2]

- id: h0690
  scene: sizes_two.yaml
  construction: counting
  say: the two bottles
  targets: [e3, e4]

- id: h0691
  scene: sizes_two.yaml
  construction: counting
  say: the three bottles
  refuse: true

- id: h0692
  scene: sizes_two.yaml
  construction: viewpoint
  say: the bottle closest to me
  target: e3

- id: h0693
  scene: sizes_two.yaml
  construction: viewpoint
  say: ok, take the bottle nearest to you
  target: e4

- id: h0694
  scene: sizes_two.yaml
  construction: ordinal
  say: the second biggest bowl
  target: e2

- id: h0695
  scene: sizes_two.yaml
  construction: negation
  say: please take the bowl that's not the big one
  target: e2

- id: h0696
  scene: sizes_two.yaml
  construction: negation
  say: go ahead and pick up the block that isn't yellow
  target: e8

- id: h0697
  scene: sizes_two.yaml
  construction: support
  say: Take the bowl with the red block in it for me.
  target: e1

- id: h0698
  scene: sizes_two.yaml
  construction: support
  say: go get the empty bowl
  target: e2

- id: h0699
  scene: sizes_two.yaml
  construction: support
  say: take the little red block in the big bowl for me
  target: e8

- id: h0700
  scene: sizes_two.yaml
  construction: distance
  say: the block next to the big yellow block
  target: e6

- id: h0701
  scene: sizes_two.yaml
  construction: between
  say: the box between the tiny yellow block and the short bottle
  target: e7

- id: h0702
  scene: sizes_two.yaml
  construction: typos
  say: pass me the smal bowl
  target: e2

- id: h0703
  scene: sizes_two.yaml
  construction: typos
  say: take the tal bottle now
  target: e3

- id: h0704
  scene: sizes_two.yaml
  construction: polite
  say: could you hand me the short bottle
  target: e4

- id: h0705
  scene: sizes_two.yaml
  construction: polite
  say: would you mind giving me the big yellow block
  target: e5

- id: h0706
  scene: sizes_two.yaml
  construction: typos
  say: reach for the bigg bowl with the red blok in it
  target: e1
