# A parallel-jaw gripper for the cubicle task, in the flange frame (z out of the flange).
# Sized like common two-finger grippers (about 0.1 m palm, 0.1 m fingers); our own design.
name: gripper
bodies:
  - {name: gripper_palm, shape: box, size: [0.06, 0.11, 0.07], position: [0, 0, 0.035]}
  - {name: gripper_finger_left, shape: box, size: [0.02, 0.015, 0.11], position: [0, 0.04, 0.125]}
  - {name: gripper_finger_right, shape: box, size: [0.02, 0.015, 0.11], position: [0, -0.04, 0.125]}
# Tool centre point: between the fingertips, 0.17 m from the flange, axes as the flange's.
tool_centre_point: {position: [0, 0, 0.17]}
# The gripper enters a bin along its z axis: the optimiser's initial path backs out of the start
# bin and into the goal bin over this distance (the bins are 0.35 m deep, the TCP at the middle).
approach: {axis: [0, 0, 1], distance: 0.3}
