# Labels that would open a comment and a script inside the page's JSON data, where the
# HTML parser would then take the page's own script for part of it: written \u003c there,
# they leave the page's script to run.
video:
  id: script-labels
  title: "<!--<script>"
  source: "https://www.youtube.com/watch?v=script"
units:
  - motion: "<!--<script>"
    start: "0:01"
    end: "0:02"
    inputs:
      - object: "<!--<script>"
        states: ["<script>"]
    outputs:
      - object: "<script>"
        states: ["<!--", {in: "<!--<script>"}]
