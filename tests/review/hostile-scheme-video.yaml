# A script URL that ends like a video file: neither played nor linked.
video:
  id: hostile-scheme-video
  source: "JavaScript:alert(1)//clip.mp4"
units:
  - motion: slice
    start: "0:01"
    end: "0:02"
    inputs:
      - object: bread
    outputs:
      - object: bread
        states: [sliced]
