video:
  id: knife
  title: Sliced onion
units:
  - motion: slice
    start: "0:12"
    end: "0:41"
    inputs:
      - object: onion
        in_motion: true
        states: [whole]
      - object: "kni\u2028fe"
    outputs:
      - object: onion
        states: [sliced]
