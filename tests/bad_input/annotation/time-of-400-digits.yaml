# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: crushed-ice
  title: Crushed ice in a blender
  source: https://www.youtube.com/watch?v=crushed-ice
units:
  - motion: pour
    start: "9999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999"
    end: "0:12"
    inputs:
      - object: ice tray
        in_motion: true
        states: [{contains: [ice]}]
      - object: ice
        in_motion: true
        states: [cubed, frozen, {in: ice tray}]
      - object: blender
        states: [empty]
    outputs:
      - object: blender
        states: [{contains: [ice]}]
      - object: ice
        states: [cubed, frozen, {in: blender}]
  - motion: blend
    start: "0:13"
    end: "0:30"
    inputs:
      - object: blender
        states: [{contains: [ice]}]
      - object: ice
        states: [cubed, frozen, {in: blender}]
    outputs:
      - object: ice
        states: [crushed, frozen, {in: blender}]
  - motion: pour
    start: "0:31"
    end: "0:38"
    inputs:
      - object: ice
        in_motion: true
        states: [crushed, frozen, {in: blender}]
      - object: drinking glass
        states: [empty]
    outputs:
      - object: ice
        goal: true
        states: [crushed, frozen, {in: drinking glass}]
      - object: drinking glass
        states: [{contains: [ice]}]
