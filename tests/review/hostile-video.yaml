# A video file whose name would end the player's src attribute and open a script, if it
# were not escaped.
video:
  id: hostile-video
  source: "\"><script>alert('src')</script>'.mp4"
units:
  - motion: slice
    start: "0:01"
    end: "0:02"
    inputs:
      - object: bread
    outputs:
      - object: bread
        states: [sliced]
