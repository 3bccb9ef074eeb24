# Locale database of locale_topology; the format: src/locale_topology/README.md
format_version: 1
name: "EB floor 3"
locales:
  - id: door_d312
    name: "EB 312 door"
    type: door
    frame: [1.85, 2.4, 0]
    rejection_distance: 0
    patterns: []
  - id: door_d315
    name: "EB 315 door"
    type: door
    frame: [4.05, 0, -3.14159265]
    rejection_distance: 0
    patterns: []
  - id: door_d320
    name: "EB 320 door"
    type: door
    frame: [7.55, 2.4, 0]
    rejection_distance: 0
    patterns: []
  - id: door_d330
    name: "EB 330 door"
    type: door
    frame: [12.45, 2.4, 0]
    rejection_distance: 0
    patterns: []
  - id: door_d325
    name: "EB 325 door"
    type: door
    frame: [12.85, 0, -3.14159265]
    rejection_distance: 0
    patterns: []
  - id: door_d335
    name: "EB 335 door"
    type: door
    frame: [21.85, 0, -3.14159265]
    rejection_distance: 0
    patterns: []
  - id: door_d340
    name: "EB 340 door"
    type: door
    frame: [25.35, 2.4, 0]
    rejection_distance: 0
    patterns: []
  - id: door_d345
    name: "EB 345 door"
    type: door
    frame: [27.25, 0, -3.14159265]
    rejection_distance: 0
    patterns: []
  - id: door_d350
    name: "EB 350 door"
    type: door
    frame: [33.25, 2.4, 0]
    rejection_distance: 0
    patterns: []
  - id: door_d360
    name: "EB 360 door"
    type: door
    frame: [36.05, 0, -3.14159265]
    rejection_distance: 0
    patterns: []
  - id: room_eb312
    name: "EB 312"
    type: room
    frame: [1.85, 2.4, 0]
    entered_through: door_d312
    rejection_distance: 0
    patterns: []
  - id: room_eb320
    name: "EB 320"
    type: room
    frame: [7.55, 2.4, 0]
    entered_through: door_d320
    rejection_distance: 0
    patterns: []
  - id: room_eb330
    name: "EB 330"
    type: room
    frame: [12.45, 2.4, 0]
    entered_through: door_d330
    rejection_distance: 0
    patterns: []
  - id: room_eb340
    name: "EB 340"
    type: room
    frame: [25.35, 2.4, 0]
    entered_through: door_d340
    rejection_distance: 0
    patterns: []
  - id: room_eb350
    name: "EB 350"
    type: room
    frame: [33.25, 2.4, 0]
    entered_through: door_d350
    rejection_distance: 0
    patterns: []
  - id: room_eb315
    name: "EB 315"
    type: room
    frame: [4.05, 0, -3.14159265]
    entered_through: door_d315
    rejection_distance: 0
    patterns: []
  - id: room_eb325
    name: "EB 325"
    type: room
    frame: [12.85, 0, -3.14159265]
    entered_through: door_d325
    rejection_distance: 0
    patterns: []
  - id: room_eb335
    name: "EB 335"
    type: room
    frame: [21.85, 0, -3.14159265]
    entered_through: door_d335
    rejection_distance: 0
    patterns: []
  - id: room_eb345
    name: "EB 345"
    type: room
    frame: [27.25, 0, -3.14159265]
    entered_through: door_d345
    rejection_distance: 0
    patterns: []
  - id: room_eb360
    name: "EB 360"
    type: room
    frame: [36.05, 0, -3.14159265]
    entered_through: door_d360
    rejection_distance: 0
    patterns: []
relations:
  - {from: door_d312, to: door_d315, kind: corridor, direction: east}
  - {from: door_d315, to: door_d320, kind: corridor, direction: east}
  - {from: door_d320, to: door_d330, kind: corridor, direction: east}
  - {from: door_d330, to: door_d325, kind: corridor, direction: east}
  - {from: door_d325, to: door_d335, kind: corridor, direction: east}
  - {from: door_d335, to: door_d340, kind: corridor, direction: east}
  - {from: door_d340, to: door_d345, kind: corridor, direction: east}
  - {from: door_d345, to: door_d350, kind: corridor, direction: east}
  - {from: door_d350, to: door_d360, kind: corridor, direction: east}
