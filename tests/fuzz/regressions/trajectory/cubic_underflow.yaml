waypoints:
  - {t: 0, x: 0, y: 0, z: 0, yaw: 0}
  - {t: 1e-160, x: 1e-150, y: 0, z: 0, yaw: 0}
  - {t: 1, x: 0, y: 0, z: 0, yaw: 0}
interpolation: cubic
