# Transferring (Phase I, rotation-dominant): a spray bottle on a table in front goes into a
# basket on a side table about 90 degrees to the left; the base turns in place.
name: transferring
summary: A spray bottle on a 0.75 m table in front goes into a basket on a 0.6 m side table to the left.
robot_start: [0.0, 0.0, 0.0]
furniture:
  - {name: table, kind: box, center: [0.85, 0.0], size: [0.6, 0.8], bottom: 0.0, top: 0.75}
  - {name: side_table, kind: box, center: [0.0, 0.95], size: [0.8, 0.5], bottom: 0.0, top: 0.6,
     rgba: [0.45, 0.35, 0.25, 1.0]}
  - {name: basket, kind: container, center: [0.0, 0.85], size: [0.36, 0.26], bottom: 0.6, top: 0.75,
     wall: 0.012, rgba: [0.7, 0.55, 0.3, 1.0]}
objects:
  - {name: spray_bottle, kind: spray_bottle, position: [0.7, 0.1, 0.75], target: basket}
