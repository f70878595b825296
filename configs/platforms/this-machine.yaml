# This computer: every controller's measured step time (scale 1) decides when its command acts,
# blocking as a single-threaded control node would. No power figure: energy is reported as n/a.
# Copy this file and set cpu_scale to emulate a slower CPU (e.g. 8 for a small ARM board).
name: this-machine
description: "This machine: measured compute time, blocking"
compute:
  - {model: measured, cpu_scale: 1, architecture: blocking}
