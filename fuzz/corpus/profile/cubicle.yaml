# The cubicle task's profile (paper, Appendix A): the elbow (joint 3) is limited to
# [-pi, pi) because the UR5 is in self-collision at elbow = +-pi, which splits the
# configuration space. 2^5 = 32 equivalent configurations per pose. Half-open.
name: cubicle
lower: [-2*pi, -2*pi, -pi, -2*pi, -2*pi, -2*pi]
upper: [2*pi, 2*pi, pi, 2*pi, 2*pi, 2*pi]
