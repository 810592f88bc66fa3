# multigoal task file. Goal configurations are computed from the goal poses with the
# analytic IK (goalsets::computeGoalConfigurations), never stored.
name: vine
robot: ur5
tool: cutter
profile: vine
generator: "vine seed 1; cuts kept when RRTConnect* reaches them within 200000 iterations"
scenes:
  - name: vine_0
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v0_trunk, shape: cylinder, radius: 0.03, length: 0.800654868, position: [-0.45487851, -0.116532983, 0.516340858], orientation: [0.719685279, -0.012937941, 0.694179883, 0]}
      - {id: v0_cordonL1, shape: cylinder, radius: 0.018, length: 0.164279305, position: [-0.067794513, -0.190195174, 0.530417653], orientation: [0.705846744, 0.699552206, -0.111387097, 0]}
      - {id: v0_cordonL2, shape: cylinder, radius: 0.018, length: 0.162633898, position: [-0.075102455, -0.352429743, 0.531116124], orientation: [0.711402231, 0.701111531, 0.048471504, 0]}
      - {id: v0_cordonL3, shape: cylinder, radius: 0.018, length: 0.163279201, position: [-0.061624662, -0.514664312, 0.527303135], orientation: [0.685987153, 0.724213399, 0.07026079, 0]}
      - {id: v0_cordonR1, shape: cylinder, radius: 0.018, length: 0.157393082, position: [-0.064352078, -0.031003257, 0.527926468], orientation: [0.694488259, -0.714265054, -0.086668856, 0]}
      - {id: v0_cordonR2, shape: cylinder, radius: 0.018, length: 0.156170873, position: [-0.075093686, 0.125146009, 0.525424247], orientation: [0.708379944, -0.705738248, -0.011462153, 0]}
      - {id: v0_cordonR3, shape: cylinder, radius: 0.018, length: 0.157940096, position: [-0.065874179, 0.281295274, 0.531240274], orientation: [0.731465856, -0.675808256, 0.09077942, 0]}
      - {id: v0_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.07487851, 0, 0.530710132], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v0_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.24512149, 0, 0.560710132], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v0_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.49512149, 0, 0.560710132], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v0_cane0_0, shape: cylinder, radius: 0.00594339, length: 0.06, position: [-0.007867008, -0.292451628, 0.510615055], orientation: [0.650358364, 0.312832424, 0.692220971, 0]}
      - {id: v0_cane0_1, shape: cylinder, radius: 0.005745277, length: 0.06, position: [0.045299914, -0.318566696, 0.50125329], orientation: [0.648848663, 0.357245011, 0.671841808, 0]}
      - {id: v0_cane0_2, shape: cylinder, radius: 0.005547164, length: 0.06, position: [0.096975114, -0.347966718, 0.49355819], orientation: [0.671374521, 0.384587761, 0.633520723, 0]}
      - {id: v0_cane0_3, shape: cylinder, radius: 0.005349051, length: 0.06, position: [0.149296995, -0.376248858, 0.486352706], orientation: [0.655106748, 0.325392122, 0.681876173, 0]}
      - {id: v0_cane0_4, shape: cylinder, radius: 0.005150938, length: 0.06, position: [0.201384667, -0.404728136, 0.478296514], orientation: [0.660730865, 0.395755781, 0.637818223, 0]}
      - {id: v0_cane0_5, shape: cylinder, radius: 0.004952825, length: 0.06, position: [0.253195736, -0.43436758, 0.473152149], orientation: [0.691155055, 0.336397265, 0.639641752, 0]}
      - {id: v0_cane0_6, shape: cylinder, radius: 0.004754712, length: 0.06, position: [0.305511907, -0.463636924, 0.472218555], orientation: [0.711860096, 0.358665607, 0.603832912, 0]}
      - {id: v0_cane0_7, shape: cylinder, radius: 0.004556599, length: 0.06, position: [0.357708205, -0.493190305, 0.472984681], orientation: [0.711353615, 0.333500255, 0.618670845, 0]}
      - {id: v0_cane0_8, shape: cylinder, radius: 0.004358486, length: 0.06, position: [0.410111058, -0.522262873, 0.471354426], orientation: [0.683231382, 0.361965499, 0.634173365, 0]}
      - {id: v0_cane0_9, shape: cylinder, radius: 0.004160373, length: 0.06, position: [0.460262122, -0.55442663, 0.465310171], orientation: [0.657614856, 0.439096574, 0.612157578, 0]}
      - {id: v0_cane0_10, shape: cylinder, radius: 0.00396226, length: 0.06, position: [0.505911627, -0.591918933, 0.455669083], orientation: [0.637854135, 0.526946944, 0.56166629, 0]}
      - {id: v0_cane0_11, shape: cylinder, radius: 0.003764147, length: 0.06, position: [0.550948176, -0.629244786, 0.442911323], orientation: [0.616857164, 0.463611807, 0.636043498, 0]}
      - {id: v0_cane0_12, shape: cylinder, radius: 0.003566034, length: 0.06, position: [0.597177166, -0.6654917, 0.43117058], orientation: [0.651005527, 0.488679377, 0.580847889, 0]}
      - {id: v0_cane1_0, shape: cylinder, radius: 0.005456672, length: 0.06, position: [-0.009359312, -0.248592462, 0.543398905], orientation: [0.73847145, -0.350636107, 0.575946385, 0]}
      - {id: v0_cane1_1, shape: cylinder, radius: 0.005258248, length: 0.06, position: [0.04158001, -0.217370832, 0.548908751], orientation: [0.73925009, -0.353636412, 0.573106092, 0]}
      - {id: v0_cane1_2, shape: cylinder, radius: 0.005059824, length: 0.06, position: [0.09163825, -0.184930959, 0.55519901], orientation: [0.747226171, -0.373700509, 0.549546158, 0]}
      - {id: v0_cane1_3, shape: cylinder, radius: 0.004861399, length: 0.06, position: [0.14057796, -0.150982629, 0.562414498], orientation: [0.749607351, -0.382289087, 0.540318307, 0]}
      - {id: v0_cane1_4, shape: cylinder, radius: 0.004662975, length: 0.06, position: [0.189161771, -0.116846214, 0.570959143], orientation: [0.761905222, -0.370615045, 0.531173156, 0]}
      - {id: v0_cane1_5, shape: cylinder, radius: 0.00446455, length: 0.06, position: [0.238492577, -0.083668165, 0.578784489], orientation: [0.74156785, -0.364894374, 0.56296467, 0]}
      - {id: v0_cane1_6, shape: cylinder, radius: 0.004266126, length: 0.06, position: [0.289118005, -0.052441528, 0.586372821], orientation: [0.759308443, -0.329049437, 0.561406409, 0]}
      - {id: v0_cane1_7, shape: cylinder, radius: 0.004067701, length: 0.06, position: [0.340880311, -0.023858589, 0.596404569], orientation: [0.768535296, -0.294758482, 0.567865245, 0]}
      - {id: v0_cane1_8, shape: cylinder, radius: 0.003869277, length: 0.06, position: [0.392642287, 0.003864354, 0.608637254], orientation: [0.783091041, -0.300752717, 0.544349359, 0]}
      - {id: v0_cane1_9, shape: cylinder, radius: 0.003670852, length: 0.06, position: [0.442016889, 0.034190356, 0.623879385], orientation: [0.800502307, -0.337184045, 0.49548257, 0]}
      - {id: v0_cane1_10, shape: cylinder, radius: 0.003472428, length: 0.06, position: [0.49091165, 0.063702145, 0.64196196], orientation: [0.812755994, -0.273078944, 0.514641219, 0]}
      - {id: v0_cane1_11, shape: cylinder, radius: 0.003274003, length: 0.06, position: [0.542426791, 0.088862063, 0.65945788], orientation: [0.79437168, -0.248479931, 0.554284546, 0]}
      - {id: v0_cane2_0, shape: cylinder, radius: 0.004303252, length: 0.06, position: [-0.005245996, -0.247189245, 0.540781075], orientation: [0.722880144, -0.103321925, 0.683204857, 0]}
      - {id: v0_cane2_1, shape: cylinder, radius: 0.004057352, length: 0.06, position: [0.053823498, -0.237063307, 0.543400484], orientation: [0.721873331, -0.130322418, 0.67964326, 0]}
      - {id: v0_cane2_2, shape: cylinder, radius: 0.003811452, length: 0.06, position: [0.113108933, -0.228424789, 0.544992297], orientation: [0.710935379, -0.070187836, 0.699746065, 0]}
      - {id: v0_cane2_3, shape: cylinder, radius: 0.003565552, length: 0.06, position: [0.172924912, -0.225562416, 0.546707322], orientation: [0.723294295, 0.003031673, 0.690533252, 0]}
      - {id: v0_cane2_4, shape: cylinder, radius: 0.003319651, length: 0.06, position: [0.232782029, -0.227884541, 0.549443373], orientation: [0.722804414, 0.050510608, 0.68920422, 0]}
      - {id: v0_cane2_5, shape: cylinder, radius: 0.003073751, length: 0.06, position: [0.29246801, -0.233322918, 0.552065612], orientation: [0.721981828, 0.074974643, 0.687837949, 0]}
      - {id: v0_cane2_6, shape: cylinder, radius: 0.002827851, length: 0.06, position: [0.351827109, -0.241674177, 0.553306481], orientation: [0.706698934, 0.120358633, 0.697201847, 0]}
      - {id: v0_cane2_7, shape: cylinder, radius: 0.002581951, length: 0.06, position: [0.411262325, -0.248941479, 0.551554053], orientation: [0.686563532, 0.05252883, 0.7251698, 0]}
      - {id: v0_cane3_0, shape: cylinder, radius: 0.0040678, length: 0.06, position: [-0.005420193, -0.142001925, 0.539903959], orientation: [0.637104997, -0.015076615, 0.77062956, 0]}
      - {id: v0_cane3_1, shape: cylinder, radius: 0.003932207, length: 0.06, position: [0.053228242, -0.144795925, 0.528210158], orientation: [0.631823185, 0.088904699, 0.769997024, 0]}
      - {id: v0_cane3_2, shape: cylinder, radius: 0.003796613, length: 0.06, position: [0.111571302, -0.152693648, 0.516720807], orientation: [0.639773614, 0.11794276, 0.759459826, 0]}
      - {id: v0_cane3_3, shape: cylinder, radius: 0.00366102, length: 0.06, position: [0.169524575, -0.164396284, 0.506914008], orientation: [0.653638337, 0.182956332, 0.73435952, 0]}
      - {id: v0_cane3_4, shape: cylinder, radius: 0.003525427, length: 0.06, position: [0.226979288, -0.179455492, 0.498453538], orientation: [0.657076165, 0.199976098, 0.726815296, 0]}
      - {id: v0_cane3_5, shape: cylinder, radius: 0.003389833, length: 0.06, position: [0.284102959, -0.195827826, 0.490181502], orientation: [0.656036312, 0.215647675, 0.723265123, 0]}
      - {id: v0_cane3_6, shape: cylinder, radius: 0.00325424, length: 0.06, position: [0.340164825, -0.214366223, 0.479868833], orientation: [0.630665164, 0.265593504, 0.72919239, 0]}
      - {id: v0_cane3_7, shape: cylinder, radius: 0.003118647, length: 0.06, position: [0.39611375, -0.2314958, 0.466965767], orientation: [0.622262277, 0.189618417, 0.759496224, 0]}
      - {id: v0_cane3_8, shape: cylinder, radius: 0.002983053, length: 0.06, position: [0.452848152, -0.24174708, 0.450999132], orientation: [0.588794599, 0.089780503, 0.80328101, 0]}
      - {id: v0_cane3_9, shape: cylinder, radius: 0.00284746, length: 0.06, position: [0.509654887, -0.247587957, 0.432597396], orientation: [0.588748952, 0.075559667, 0.80477662, 0]}
      - {id: v0_cane3_10, shape: cylinder, radius: 0.002711867, length: 0.06, position: [0.566649543, -0.252778603, 0.414584286], orientation: [0.59426944, 0.070717241, 0.801150988, 0]}
      - {id: v0_cane3_11, shape: cylinder, radius: 0.002576273, length: 0.06, position: [0.623563774, -0.25817205, 0.396385993], orientation: [0.586121955, 0.081665069, 0.806096688, 0]}
      - {id: v0_cane3_12, shape: cylinder, radius: 0.00244068, length: 0.06, position: [0.680489763, -0.260274512, 0.37790321], orientation: [0.590266609, -0.021726883, 0.806915902, 0]}
      - {id: v0_cane4_0, shape: cylinder, radius: 0.005459635, length: 0.06, position: [-0.005318153, 0.085282212, 0.535620288], orientation: [0.726668811, 0.110837388, 0.677987841, 0]}
      - {id: v0_cane4_1, shape: cylinder, radius: 0.005186654, length: 0.06, position: [0.053889052, 0.076107325, 0.538789196], orientation: [0.724408421, 0.099905935, 0.682093281, 0]}
      - {id: v0_cane4_2, shape: cylinder, radius: 0.004913672, length: 0.06, position: [0.113435627, 0.069404507, 0.539616117], orientation: [0.69929569, 0.056257946, 0.712615311, 0]}
      - {id: v0_cane4_3, shape: cylinder, radius: 0.00464069, length: 0.06, position: [0.173292814, 0.065651153, 0.538175601], orientation: [0.697837333, 0.033266996, 0.715483308, 0]}
      - {id: v0_cane4_4, shape: cylinder, radius: 0.004367708, length: 0.06, position: [0.2332102, 0.065165437, 0.536137341], orientation: [0.692135866, -0.021844964, 0.721436581, 0]}
      - {id: v0_cane4_5, shape: cylinder, radius: 0.004094727, length: 0.06, position: [0.293024356, 0.063132304, 0.534598279], orientation: [0.703773327, 0.069632134, 0.707003868, 0]}
      - {id: v0_cane4_6, shape: cylinder, radius: 0.003821745, length: 0.06, position: [0.352828525, 0.060275737, 0.532585769], orientation: [0.686411886, -0.002033458, 0.72721014, 0]}
      - {id: v0_cane4_7, shape: cylinder, radius: 0.003548763, length: 0.06, position: [0.412466472, 0.064672109, 0.5310089], orientation: [0.708912949, -0.101390564, 0.697970189, 0]}
      - {id: v0_cane4_8, shape: cylinder, radius: 0.003275781, length: 0.06, position: [0.471843296, 0.073243994, 0.531820235], orientation: [0.714817944, -0.099308716, 0.692223292, 0]}
queries:
  - id: "vine0_cane2_0"
    scene: 0
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.349935175, -0.554718931, -0.686747152, -0.313385752], branch: 5}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.665654638, -0.29724914, -0.388561682, -0.563530541], branch: 7}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.304417104, -0.573970411, -0.708100632, -0.27655323], branch: 5}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.381247832, -0.539669119, -0.669870412, -0.33864578], branch: 5}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.147092347, 0.630058859, 0.756597726, -0.094602095], branch: 4}
      region: {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.770646154, 0.016268733, -0.013445573, -0.636913692], free_axis: [0.981232689, 0.188152555, 0.042202213]}
    allowed_contacts:
      - [cutter_disc, v0_cane2_0]
      - [cutter_disc, v0_cane2_1]
      - [cutter_disc, v0_cane2_2]
