# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: chopped-sweet-potato
  title: How to chop a sweet potato
  source: https://www.youtube.com/watch?v=chopped-sweet-potato
units:
  - motion: peel
    start: "0:05"
    end: "0:40"
    inputs:
      - object: peeler
        in_motion: true
      - object: sweet potato
        states: [whole, raw, {"on": cutting board}]
    outputs:
      - object: sweet potato
        states: [peeled, raw, {"on": cutting board}]
      - object: peeler
  - motion: chop
    start: "0:45"
    end: "1:30"
    inputs:
      - object: knife
        in_motion: true
      - object: sweet potato
        states: [peeled, raw, {"on": cutting board}]
    outputs:
      - object: sweet potato
        states: [chopped, {"on": cutting board}]
      - object: knife
