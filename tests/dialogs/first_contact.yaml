name: first contact - greetings, thanks, help and questions never start a teaching episode
scene: scenes/two_red.yaml
turns:
  - say: hello
    expect: {unchanged: true, holding: null, reply: "(?i)^hello.*try for example.*(pick up|put)"}
  - say: help
    expect: {unchanged: true, reply: "(?i)i can pick things up.*teach|learn.*try for example"}
  - say: what can you do?
    expect: {unchanged: true, reply: "(?i)i can pick things up.*haven't learned any tasks"}
  - say: thanks
    expect: {unchanged: true, reply: "(?i)welcome"}
  - say: can you juggle?
    expect: {unchanged: true, reply: "(?i)don't know how to juggle.*teach"}
  - say: what is in the white box?
    expect: {unchanged: true, reply: "(?i)white box is empty"}
  - say: undo
    expect: {unchanged: true, reply: "(?i)nothing to undo"}
  - say: no, the other one
    expect: {unchanged: true, reply: "(?i)wasn't asking|which|don't"}
