# A URL without its scheme that ends like a video file: it names another host, not a path
# beside the annotation, so it is neither played nor linked.
video:
  id: hostile-scheme-relative
  source: "//evil.example/clip.mp4"
units:
  - motion: cut
    start: "0:01"
    end: "0:02"
    inputs:
      - object: onion
    outputs:
      - object: onion
        states: [chopped]
