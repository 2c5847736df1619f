# Labels that would break a page that did not escape them.
video:
  id: hostile
  title: "<script>alert('title')</script> & \"quotes\""
  source: "javascript:alert(1)"
units:
  - motion: "<img src=x onerror=alert(1)>"
    start: "0:01"
    end: "0:02"
    inputs:
      - object: "</script><script>alert('label')</script>"
        states: ["it's \"whole\"", {in: "../../etc/passwd"}]
    outputs:
      - object: "</script><script>alert('label')</script>"
        states: [sliced, {in: "../../etc/passwd"}]
