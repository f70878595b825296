# a 1 m square at 1 m height
name: square
waypoints:
  - {t: 0,  x: 0, y: 0, z: -1, yaw: 0}
  - {t: 4,  x: 1, y: 0, z: -1, yaw: 0}
  - {t: 6,  x: 1, y: 1, z: -1, yaw: 1.5}
  - {t: 10, x: 0, y: 1, z: -2, yaw: 3.5}
