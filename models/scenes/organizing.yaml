# Organizing (Phase I, torso-dominant): a bottle on a lower shelf goes to the shelf directly
# above it, with minimal base motion.
name: organizing
summary: A bottle moves from the 0.45 m shelf board to the 0.85 m board directly above.
robot_start: [0.0, 0.0, 0.0]
furniture:
  - {name: shelf_side_left, kind: box, center: [0.85, 0.42], size: [0.4, 0.03], bottom: 0.0, top: 1.25}
  - {name: shelf_side_right, kind: box, center: [0.85, -0.42], size: [0.4, 0.03], bottom: 0.0, top: 1.25}
  - {name: shelf_back, kind: box, center: [1.065, 0.0], size: [0.03, 0.87], bottom: 0.0, top: 1.25}
  - {name: shelf_board_lower, kind: box, center: [0.85, 0.0], size: [0.4, 0.81], bottom: 0.42, top: 0.45}
  - {name: shelf_board_upper, kind: box, center: [0.85, 0.0], size: [0.4, 0.81], bottom: 0.82, top: 0.85}
  - {name: shelf_top, kind: box, center: [0.85, 0.0], size: [0.4, 0.81], bottom: 1.22, top: 1.25}
targets:
  - {name: shelf_upper, center: [0.85, 0.0, 1.0], size: [0.4, 0.81, 0.3]}
objects:
  - {name: bottle, kind: bottle, position: [0.72, 0.0, 0.45], target: shelf_upper}
