# Every joint through its whole +-360 deg range. Half-open: joint i in [lower, upper).
# A UR5 pose away from the limits has 2^6 = 64 equivalent configurations here.
name: full
lower: [-2*pi, -2*pi, -2*pi, -2*pi, -2*pi, -2*pi]
upper: [2*pi, 2*pi, 2*pi, 2*pi, 2*pi, 2*pi]
