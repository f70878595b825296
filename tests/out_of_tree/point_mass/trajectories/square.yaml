# A 2 m square 1 m up (NED: z = -1), one side every 5 s, turning to face each new side; shipped
# inside the plugin (FILES in CMakeLists.txt) and flown with --trajectory square. Format:
# docs/trajectories.md, "User files".
name: square
interpolation: cubic
waypoints:
  - {t: 0,  x: 0, y: 0, z: -1, yaw: 0}
  - {t: 5,  x: 2, y: 0, z: -1, yaw: 0}
  - {t: 10, x: 2, y: 2, z: -1, yaw: 1.5708}
  - {t: 15, x: 0, y: 2, z: -1, yaw: 3.1416}
  - {t: 20, x: 0, y: 0, z: -1, yaw: 4.7124}
