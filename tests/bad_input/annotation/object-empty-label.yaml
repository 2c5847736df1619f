video:
  id: ok
  title: Sliced onion
  source: https://example.org/ok
units:
  - motion: slice
    start: "0:12"
    end: "0:41"
    inputs:
      - object: onion
        in_motion: true
        states: [whole, {on: cutting board}]
      - object: ""
    outputs:
      - object: onion
        states: [sliced, {on: cutting board}]
