# Cleaning (Phase II, composite): rigid bottles and a deformable cloth across tables of
# different heights, a multi-level shelf and a wall-mounted organizer; complete when every
# object is in its target.
name: cleaning
summary: Three bottles and a cloth, two tables (0.75 m, 0.5 m), a three-board shelf and a wall organizer.
robot_start: [0.0, 0.0, 0.0]
furniture:
  - {name: table_high, kind: box, center: [0.9, 0.0], size: [0.6, 0.9], bottom: 0.0, top: 0.75}
  - {name: table_low, kind: box, center: [0.0, 1.15], size: [0.9, 0.6], bottom: 0.0, top: 0.5,
     rgba: [0.45, 0.35, 0.25, 1.0]}
  - {name: shelf_side_front, kind: box, center: [0.42, -1.2], size: [0.03, 0.4], bottom: 0.0, top: 1.4}
  - {name: shelf_side_back, kind: box, center: [-0.42, -1.2], size: [0.03, 0.4], bottom: 0.0, top: 1.4}
  - {name: shelf_back, kind: box, center: [0.0, -1.415], size: [0.87, 0.03], bottom: 0.0, top: 1.4}
  - {name: shelf_board_1, kind: box, center: [0.0, -1.2], size: [0.81, 0.4], bottom: 0.37, top: 0.4}
  - {name: shelf_board_2, kind: box, center: [0.0, -1.2], size: [0.81, 0.4], bottom: 0.77, top: 0.8}
  - {name: shelf_board_3, kind: box, center: [0.0, -1.2], size: [0.81, 0.4], bottom: 1.17, top: 1.2}
  - {name: wall, kind: box, center: [-1.35, 0.0], size: [0.1, 2.4], bottom: 0.0, top: 2.0,
     rgba: [0.85, 0.85, 0.8, 1.0]}
  - {name: wall_organizer, kind: container, center: [-1.15, 0.0], size: [0.3, 0.5], bottom: 0.9, top: 1.05,
     wall: 0.015, rgba: [0.3, 0.45, 0.6, 1.0]}
targets:
  - {name: shelf_middle, center: [0.0, -1.2, 0.95], size: [0.81, 0.4, 0.3]}
  - {name: table_low_top, center: [0.0, 1.15, 0.6], size: [0.9, 0.6, 0.2]}
  - {name: table_high_top, center: [0.9, 0.0, 0.85], size: [0.6, 0.9, 0.2]}
objects:
  - {name: bottle_1, kind: bottle, position: [0.72, 0.2, 0.75], target: shelf_middle}
  - {name: bottle_2, kind: bottle, position: [0.0, 1.0, 0.5], target: wall_organizer}
  - {name: bottle_3, kind: bottle, position: [0.0, -1.1, 0.4], target: table_high_top}
  - {name: cloth, kind: cloth, position: [0.8, -0.2, 0.75], target: table_low_top}
