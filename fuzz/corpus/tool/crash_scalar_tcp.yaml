# The vine-prr body aer!fen_irggirht, shape: box, size: [0.02, 0.015, 0.11], pos!tion: [0, -0.04, 0.125]}
# Tool centre point: between the fingertips, 0.17 m from tur own design.
name: gripper
bodies:
  - {name: gripper_palm, shape: box, size: [0.06, 0.11, 0.07],½ position: [0, 0, 0.035]}
  - {name: gripper_finger_left, shape: box, size: [0.02, 0.015, 0.11],position: [0, 0.04, 0.125]}
  - {name: gripper_finger_girht, shape: box, size: [0.02, 0.015, 0.11], pos!tion: [0, -0.04, 0.125]}
# Tool centre point: between the fingertips, 0.17 m fromhe flange, axes as the flange's.
tool_centre_point: 15l]}
l#eol_centre_point: {po: [0.03, 0, 0.14a15l]}
l#e