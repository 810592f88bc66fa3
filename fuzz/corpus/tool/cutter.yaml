# The vine-pruning cutter: a motor body along the flange axis and a saw disc at its end, in
# the flange frame (z out of the flange). Our own design, sized after the paper's robot
# (Botterill et al. 2016: a small router-like mill/saw on the UR5's wrist).
name: cutter
bodies:
  - {name: cutter_motor, shape: cylinder, radius: 0.02, from: [0, 0, 0], to: [0, 0, 0.14]}
  - {name: cutter_disc, shape: cylinder, radius: 0.045, from: [0, 0, 0.14], to: [0, 0, 0.143]}
# Tool centre point: in the disc's mid-plane, 0.03 m from the disc centre along the flange's
# x axis. The cane being cut passes through it, perpendicular to the disc axis (z of the TCP).
tool_centre_point: {position: [0.03, 0, 0.1415]}
