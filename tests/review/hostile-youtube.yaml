# A YouTube page whose id would break out of the player's attributes: linked (escaped),
# never given to YouTube's player.
video:
  id: hostile-youtube
  source: "https://www.youtube.com/watch?v=x\"onload=\"alert(1)\"><script>alert(2)</script>"
units:
  - motion: slice
    start: "0:01"
    end: "0:02"
    inputs:
      - object: bread
    outputs:
      - object: bread
        states: [sliced]
