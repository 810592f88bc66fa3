# The vine task's profile (paper, Appendix A): elbow (joint 3) in [-pi, pi) as for the
# cubicles, and shoulder lift (joint 2) in [-pi, 0) because the arm is mounted on a flat
# wall that splits the configuration space. 2^4 = 16 equivalent configurations per pose.
name: vine
lower: [-2*pi, -pi, -pi, -2*pi, -2*pi, -2*pi]
upper: [2*pi, 0, pi, 2*pi, 2*pi, 2*pi]
