interpolation: cubic
waypoints:
  - t: 0.5
    x: 0
    y: 0
    z: -1
    yaw: 0
  - {t: 2, x: 0.5, y: -0.25, z: -1.2, yaw: 0.3}
  - {t: 3, x: 1, y: 0.5, z: -1, yaw: 6.28}
