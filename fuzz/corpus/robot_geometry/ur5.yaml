# UR5 collision bodies, one or two primitives per link, placed in the DH frames of
# data/robots/ur5.yaml (frame i moves with link i; frame 0 is the base).
# Sources: lengths from the DH table and ur5.urdf.xacro (shoulder offset 0.13585 m along the
# shoulder axis, elbow offset -0.1197 m, so the upper arm runs 0.13585 m and the forearm
# 0.01615 m along z1 from the base plane; wrist links 0.093 / 0.09465 / 0.0823 m); radii from
# ros-industrial ur_description (about 0.06 m base, shoulder and elbow, 0.054 m upper arm,
# 0.045 m forearm and wrists 1-2, 0.0375 m wrist 3).
# The meshes are STL only, so these capsules approximate them; they are slightly convex-hull
# like (caps at the joints) and err on the large side.
robot: ur5
bodies:
  - {name: base, link: 0, shape: cylinder, radius: 0.075, from: [0, 0, 0.0], to: [0, 0, 0.07]}
  # Shoulder housing around the shoulder-lift axis (z1), up to the upper arm's plane.
  - {name: shoulder, link: 1, shape: capsule, radius: 0.06, from: [0, 0, -0.02], to: [0, 0, 0.13585]}
  # Upper arm: from the shoulder axis (x = -a2 in frame 2) to the elbow axis, 0.13585 m along z.
  - {name: upper_arm, link: 2, shape: capsule, radius: 0.054, from: [0.425, 0, 0.13585], to: [0, 0, 0.13585]}
  # Elbow housing around the elbow axis (z2), between the upper arm and forearm planes.
  - {name: elbow, link: 2, shape: capsule, radius: 0.055, from: [0, 0, 0.03], to: [0, 0, 0.13585]}
  # Forearm: from the elbow axis (x = -a3 in frame 3) to the wrist-1 axis, 0.01615 m along z.
  - {name: forearm, link: 3, shape: capsule, radius: 0.045, from: [0.39225, 0, 0.01615], to: [0, 0, 0.01615]}
  # Wrist 1 housing around the wrist-1 axis (z3), from the forearm plane to the wrist-2 axis.
  - {name: wrist1, link: 3, shape: capsule, radius: 0.045, from: [0, 0, 0.01615], to: [0, 0, 0.10915]}
  # Wrist 2 housing along the wrist-2 axis (z4), from frame 4 to frame 5 (d5).
  - {name: wrist2, link: 4, shape: capsule, radius: 0.045, from: [0, 0, 0], to: [0, 0, 0.09465]}
  # Wrist 3 housing along the wrist-3 axis (z5), from frame 5 to the flange (d6).
  - {name: wrist3, link: 5, shape: capsule, radius: 0.0375, from: [0, 0, 0], to: [0, 0, 0.0723]}
# Pairs two or more links apart that touch by construction and are never checked:
#  wrist1 (link 3) and wrist3 (link 5) meet at the wrist-2 housing between them.
allowed_pairs:
  - [wrist1, wrist3]
