# Collecting (Phase I, base-dominant): a bottle far left on a table goes into a bin at the
# front centre; the base translates laterally, torso motion is optional.
name: collecting
summary: A bottle far left on a 0.75 m table goes into a 0.35 m bin at the front centre.
robot_start: [0.0, 0.0, 0.0]
furniture:
  - {name: table, kind: box, center: [0.85, 0.95], size: [0.6, 1.3], bottom: 0.0, top: 0.75}
  - {name: bin, kind: container, center: [0.7, 0.0], size: [0.34, 0.34], bottom: 0.0, top: 0.35,
     wall: 0.015, rgba: [0.3, 0.3, 0.35, 1.0]}
objects:
  - {name: bottle, kind: bottle, position: [0.7, 1.35, 0.75], target: bin}
