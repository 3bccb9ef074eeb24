format_version: 1
name: fixture_room
width: 100
height: 100
resolution: 0.2
origin: [-10, -10, 0]
multi_frame_image: fixture_room.tiff
frames:
  - sensor: sonar
    map_server_yaml: fixture_room_sonar.yaml
    cells_sensed: 6
  - sensor: infrared
    map_server_yaml: fixture_room_infrared.yaml
    cells_sensed: 3
  - sensor: bumper
    map_server_yaml: fixture_room_bumper.yaml
    cells_sensed: 1
