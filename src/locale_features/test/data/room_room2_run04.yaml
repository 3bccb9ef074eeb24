format_version: 1
name: room_room2_run04
width: 100
height: 100
resolution: 0.2
origin: [-10, -2, 0]
multi_frame_image: room_room2_run04.tiff
frames:
  - sensor: sonar
    map_server_yaml: room_room2_run04_sonar.yaml
    cells_sensed: 1386
  - sensor: infrared
    map_server_yaml: room_room2_run04_infrared.yaml
    cells_sensed: 301
  - sensor: bumper
    map_server_yaml: room_room2_run04_bumper.yaml
    cells_sensed: 0
  - sensor: vision
    map_server_yaml: room_room2_run04_vision.yaml
    cells_sensed: 0
