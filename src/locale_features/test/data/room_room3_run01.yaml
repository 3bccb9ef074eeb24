format_version: 1
name: room_room3_run01
width: 100
height: 100
resolution: 0.2
origin: [-10, -2, 0]
multi_frame_image: room_room3_run01.tiff
frames:
  - sensor: sonar
    map_server_yaml: room_room3_run01_sonar.yaml
    cells_sensed: 649
  - sensor: infrared
    map_server_yaml: room_room3_run01_infrared.yaml
    cells_sensed: 244
  - sensor: bumper
    map_server_yaml: room_room3_run01_bumper.yaml
    cells_sensed: 0
  - sensor: vision
    map_server_yaml: room_room3_run01_vision.yaml
    cells_sensed: 18
