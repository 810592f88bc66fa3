# multigoal task file. Goal configurations are computed from the goal poses with the
# analytic IK (goalsets::computeGoalConfigurations), never stored.
name: vine
robot: ur5
tool: cutter
profile: vine
generator: "vine seed 1"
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
  - name: vine_1
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v1_trunk, shape: cylinder, radius: 0.03, length: 0.800137765, position: [-0.452106099, -0.0296082, 0.572660311], orientation: [0.710240968, 0.011468492, 0.703865215, 0]}
      - {id: v1_cordonL1, shape: cylinder, radius: 0.018, length: 0.151095637, position: [-0.062038834, -0.110857305, 0.581112805], orientation: [0.729669232, 0.677839266, -0.090092964, 0]}
      - {id: v1_cordonL2, shape: cylinder, radius: 0.018, length: 0.149598363, position: [-0.074235505, -0.260320642, 0.583781582], orientation: [0.696489751, 0.717237697, -0.021728149, 0]}
      - {id: v1_cordonL3, shape: cylinder, radius: 0.018, length: 0.150724326, position: [-0.066970279, -0.409783979, 0.579595653], orientation: [0.697867193, 0.710474586, 0.090593837, 0]}
      - {id: v1_cordonR1, shape: cylinder, radius: 0.018, length: 0.131547826, position: [-0.057718863, 0.029378097, 0.578206049], orientation: [0.717730982, -0.693778255, -0.059447199, 0]}
      - {id: v1_cordonR2, shape: cylinder, radius: 0.018, length: 0.131254735, position: [-0.067349449, 0.160385564, 0.580460761], orientation: [0.708524221, -0.704362739, -0.043203707, 0]}
      - {id: v1_cordonR3, shape: cylinder, radius: 0.018, length: 0.131977386, position: [-0.065330918, 0.291393031, 0.575496231], orientation: [0.678518897, -0.731483582, 0.067408268, 0]}
      - {id: v1_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.072106099, 0, 0.576214709], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v1_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.247893901, 0, 0.606214709], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v1_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.497893901, 0, 0.606214709], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v1_cane0_0, shape: cylinder, radius: 0.005727106, length: 0.06, position: [-0.003104864, -0.415220145, 0.579100234], orientation: [0.691001901, -0.182263462, 0.69949725, 0]}
      - {id: v1_cane0_1, shape: cylinder, radius: 0.005399843, length: 0.06, position: [0.055654808, -0.403868021, 0.577576098], orientation: [0.705063184, -0.089719148, 0.703446075, 0]}
      - {id: v1_cane0_2, shape: cylinder, radius: 0.00507258, length: 0.06, position: [0.115274772, -0.397506304, 0.578708113], orientation: [0.722324597, -0.059212919, 0.689014518, 0]}
      - {id: v1_cane0_3, shape: cylinder, radius: 0.004745316, length: 0.06, position: [0.174865284, -0.391372456, 0.581873327], orientation: [0.72869798, -0.08159739, 0.679956705, 0]}
      - {id: v1_cane0_4, shape: cylinder, radius: 0.004418053, length: 0.06, position: [0.234157695, -0.384766062, 0.587828435], orientation: [0.753824285, -0.067186351, 0.653632115, 0]}
      - {id: v1_cane0_5, shape: cylinder, radius: 0.00409079, length: 0.06, position: [0.292317306, -0.374700337, 0.597657654], orientation: [0.771731345, -0.151756674, 0.617576427, 0]}
      - {id: v1_cane0_6, shape: cylinder, radius: 0.003763527, length: 0.06, position: [0.349241351, -0.358639278, 0.607381385], orientation: [0.752657238, -0.200049809, 0.627285546, 0]}
      - {id: v1_cane0_7, shape: cylinder, radius: 0.003436264, length: 0.06, position: [0.406613326, -0.344208851, 0.616597762], orientation: [0.766233232, -0.117377033, 0.631750953, 0]}
      - {id: v1_cane1_0, shape: cylinder, radius: 0.00433764, length: 0.06, position: [-0.00465282, -0.299373494, 0.564237675], orientation: [0.753879814, 0.251589676, 0.606933161, 0]}
      - {id: v1_cane1_1, shape: cylinder, radius: 0.004193052, length: 0.06, position: [0.049766572, -0.322365168, 0.574502193], orientation: [0.776363652, 0.249272593, 0.578897793, 0]}
      - {id: v1_cane1_2, shape: cylinder, radius: 0.004048464, length: 0.06, position: [0.105205876, -0.341705192, 0.586102462], orientation: [0.768503288, 0.167608335, 0.617503151, 0]}
      - {id: v1_cane1_3, shape: cylinder, radius: 0.003903876, length: 0.06, position: [0.162687305, -0.355635807, 0.596016628], orientation: [0.758049329, 0.136362308, 0.637782514, 0]}
      - {id: v1_cane1_4, shape: cylinder, radius: 0.003759288, length: 0.06, position: [0.220990136, -0.366530698, 0.604945234], orientation: [0.757740932, 0.103217549, 0.644340607, 0]}
      - {id: v1_cane1_5, shape: cylinder, radius: 0.0036147, length: 0.06, position: [0.279967933, -0.374021832, 0.612723644], orientation: [0.74529783, 0.062579104, 0.66378837, 0]}
      - {id: v1_cane1_6, shape: cylinder, radius: 0.003470112, length: 0.06, position: [0.339199844, -0.379652569, 0.62039363], orientation: [0.75654758, 0.062396008, 0.650955066, 0]}
      - {id: v1_cane1_7, shape: cylinder, radius: 0.003325524, length: 0.06, position: [0.398188768, -0.381431231, 0.630406771], orientation: [0.771052164, -0.022775598, 0.636364544, 0]}
      - {id: v1_cane1_8, shape: cylinder, radius: 0.003180936, length: 0.06, position: [0.456299465, -0.37513434, 0.643185246], orientation: [0.786417919, -0.111120321, 0.607617586, 0]}
      - {id: v1_cane1_9, shape: cylinder, radius: 0.003036348, length: 0.06, position: [0.514002207, -0.368406823, 0.657703556], orientation: [0.789631994, -0.031328859, 0.612780398, 0]}
      - {id: v1_cane1_10, shape: cylinder, radius: 0.00289176, length: 0.06, position: [0.572483042, -0.365663119, 0.67069996], orientation: [0.770122103, -0.02725559, 0.637313956, 0]}
      - {id: v1_cane1_11, shape: cylinder, radius: 0.002747172, length: 0.06, position: [0.630763558, -0.3606737, 0.683688357], orientation: [0.789547485, -0.07873732, 0.608617452, 0]}
      - {id: v1_cane1_12, shape: cylinder, radius: 0.002602584, length: 0.06, position: [0.687435136, -0.350168914, 0.699982879], orientation: [0.805102555, -0.140246629, 0.576316544, 0]}
      - {id: v1_cane2_0, shape: cylinder, radius: 0.006304369, length: 0.06, position: [-0.004108606, -0.170171872, 0.589126879], orientation: [0.803865879, 0.12979682, 0.580476041, 0]}
      - {id: v1_cane2_1, shape: cylinder, radius: 0.006124244, length: 0.06, position: [0.052126201, -0.182938719, 0.60566547], orientation: [0.793374334, 0.136683969, 0.593190238, 0]}
      - {id: v1_cane2_2, shape: cylinder, radius: 0.005944119, length: 0.06, position: [0.108112098, -0.196630639, 0.622285616], orientation: [0.804710883, 0.148820043, 0.574711222, 0]}
      - {id: v1_cane2_3, shape: cylinder, radius: 0.005763994, length: 0.06, position: [0.16337483, -0.210779916, 0.640859088], orientation: [0.813632748, 0.142649355, 0.563607056, 0]}
      - {id: v1_cane2_4, shape: cylinder, radius: 0.005583869, length: 0.06, position: [0.219763388, -0.22111071, 0.657990613], orientation: [0.789637368, 0.071065164, 0.609444477, 0]}
      - {id: v1_cane2_5, shape: cylinder, radius: 0.005403745, length: 0.06, position: [0.277521856, -0.227589812, 0.672887264], orientation: [0.790411508, 0.065623196, 0.609051101, 0]}
      - {id: v1_cane2_6, shape: cylinder, radius: 0.00522362, length: 0.06, position: [0.335109288, -0.23671714, 0.686691633], orientation: [0.77802472, 0.128855535, 0.614877049, 0]}
      - {id: v1_cane2_7, shape: cylinder, radius: 0.005043495, length: 0.06, position: [0.393095571, -0.244845677, 0.699179033], orientation: [0.776402516, 0.045366708, 0.628602415, 0]}
      - {id: v1_cane2_8, shape: cylinder, radius: 0.00486337, length: 0.06, position: [0.451705689, -0.244761125, 0.711270256], orientation: [0.773769681, -0.047342286, 0.631695487, 0]}
      - {id: v1_cane2_9, shape: cylinder, radius: 0.004683245, length: 0.06, position: [0.509982525, -0.236205194, 0.72182968], orientation: [0.759783436, -0.139469761, 0.635041193, 0]}
      - {id: v1_cane2_10, shape: cylinder, radius: 0.00450312, length: 0.06, position: [0.567803322, -0.223560149, 0.731655217], orientation: [0.765825104, -0.136824891, 0.628323849, 0]}
      - {id: v1_cane2_11, shape: cylinder, radius: 0.004322996, length: 0.06, position: [0.625485802, -0.209609971, 0.740188864], orientation: [0.745479284, -0.171324728, 0.644133896, 0]}
      - {id: v1_cane2_12, shape: cylinder, radius: 0.004142871, length: 0.06, position: [0.683596153, -0.196403851, 0.746825862], orientation: [0.744900842, -0.124020492, 0.655546835, 0]}
      - {id: v1_cane2_13, shape: cylinder, radius: 0.003962746, length: 0.06, position: [0.742512355, -0.186384331, 0.751787185], orientation: [0.726506338, -0.102695639, 0.679442527, 0]}
      - {id: v1_cane2_14, shape: cylinder, radius: 0.003782621, length: 0.06, position: [0.80175186, -0.177175564, 0.753105691], orientation: [0.702967737, -0.112196343, 0.702316411, 0]}
      - {id: v1_cane3_0, shape: cylinder, radius: 0.00650179, length: 0.06, position: [-0.002301028, -0.091461715, 0.588434447], orientation: [0.744255402, 0.02445626, 0.667447217, 0]}
      - {id: v1_cane3_1, shape: cylinder, radius: 0.006265362, length: 0.06, position: [0.057367255, -0.093094719, 0.594479411], orientation: [0.739481781, 0.012191006, 0.673066175, 0]}
      - {id: v1_cane3_2, shape: cylinder, radius: 0.006028933, length: 0.06, position: [0.117195167, -0.094360521, 0.598550812], orientation: [0.721819492, 0.016737806, 0.691878939, 0]}
      - {id: v1_cane3_3, shape: cylinder, radius: 0.005792504, length: 0.06, position: [0.177088791, -0.096877849, 0.598789045], orientation: [0.694944006, 0.042987343, 0.717777762, 0]}
      - {id: v1_cane3_4, shape: cylinder, radius: 0.005556076, length: 0.06, position: [0.236938858, -0.100538177, 0.598877623], orientation: [0.72008966, 0.043233027, 0.692532877, 0]}
      - {id: v1_cane3_5, shape: cylinder, radius: 0.005319647, length: 0.06, position: [0.296845308, -0.102951467, 0.600753632], orientation: [0.716057048, 0.012694319, 0.697926328, 0]}
      - {id: v1_cane3_6, shape: cylinder, radius: 0.005083218, length: 0.06, position: [0.356743889, -0.105776104, 0.601547236], orientation: [0.707452504, 0.053696068, 0.704718162, 0]}
      - {id: v1_cane3_7, shape: cylinder, radius: 0.004846789, length: 0.06, position: [0.416586782, -0.10997123, 0.600836595], orientation: [0.698331541, 0.045725208, 0.714312442, 0]}
      - {id: v1_cane3_8, shape: cylinder, radius: 0.004610361, length: 0.06, position: [0.476507524, -0.111383141, 0.600624138], orientation: [0.713296646, -0.011775619, 0.700763319, 0]}
      - {id: v1_cane3_9, shape: cylinder, radius: 0.004373932, length: 0.06, position: [0.536368214, -0.108298303, 0.600080071], orientation: [0.6943631, -0.061948066, 0.716953501, 0]}
      - {id: v1_cane3_10, shape: cylinder, radius: 0.004137503, length: 0.06, position: [0.596005878, -0.102473416, 0.597181859], orientation: [0.685241815, -0.078902078, 0.724029086, 0]}
      - {id: v1_cane3_11, shape: cylinder, radius: 0.003901074, length: 0.06, position: [0.655770676, -0.099667976, 0.595431176], orientation: [0.708001138, 0.010324372, 0.70613582, 0]}
      - {id: v1_cane4_0, shape: cylinder, radius: 0.006140071, length: 0.06, position: [-0.0039014, -0.054958101, 0.583449116], orientation: [0.76410275, -0.194093372, 0.615203015, 0]}
      - {id: v1_cane4_1, shape: cylinder, radius: 0.005935402, length: 0.06, position: [0.052519724, -0.037032569, 0.593207335], orientation: [0.760778535, -0.197760036, 0.618148032, 0]}
      - {id: v1_cane4_2, shape: cylinder, radius: 0.005730733, length: 0.06, position: [0.108952063, -0.018742855, 0.602184796], orientation: [0.755539784, -0.204326734, 0.622422864, 0]}
      - {id: v1_cane4_3, shape: cylinder, radius: 0.005526064, length: 0.06, position: [0.164627968, 0.00216576, 0.609647647], orientation: [0.744003014, -0.260885951, 0.615140664, 0]}
      - {id: v1_cane4_4, shape: cylinder, radius: 0.005321395, length: 0.06, position: [0.218005042, 0.028232145, 0.617371969], orientation: [0.758418242, -0.316896134, 0.569542457, 0]}
      - {id: v1_cane4_5, shape: cylinder, radius: 0.005116726, length: 0.06, position: [0.268434004, 0.05925035, 0.626750097], orientation: [0.762301708, -0.362888194, 0.535918151, 0]}
      - {id: v1_cane4_6, shape: cylinder, radius: 0.004912057, length: 0.06, position: [0.318392415, 0.089803359, 0.639214139], orientation: [0.791599736, -0.293818333, 0.535761743, 0]}
      - {id: v1_cane4_7, shape: cylinder, radius: 0.004707388, length: 0.06, position: [0.371157855, 0.114143053, 0.653582421], orientation: [0.782841761, -0.221085619, 0.581618369, 0]}
      - {id: v1_cane4_8, shape: cylinder, radius: 0.004502719, length: 0.06, position: [0.425704351, 0.13431118, 0.668286317], orientation: [0.795124968, -0.205075182, 0.570719244, 0]}
      - {id: v1_cane4_9, shape: cylinder, radius: 0.00429805, length: 0.06, position: [0.480422853, 0.151048582, 0.686012317], orientation: [0.814376825, -0.142312865, 0.562616597, 0]}
      - {id: v1_cane4_10, shape: cylinder, radius: 0.004093381, length: 0.06, position: [0.535951068, 0.162520607, 0.705474189], orientation: [0.813114339, -0.092611979, 0.574689562, 0]}
      - {id: v1_cane4_11, shape: cylinder, radius: 0.003888712, length: 0.06, position: [0.591348951, 0.175358524, 0.724208889], orientation: [0.806901522, -0.171843953, 0.565136789, 0]}
      - {id: v1_cane4_12, shape: cylinder, radius: 0.003684042, length: 0.06, position: [0.646626975, 0.188630585, 0.743076863], orientation: [0.814479073, -0.101340682, 0.571273932, 0]}
      - {id: v1_cane5_0, shape: cylinder, radius: 0.006581503, length: 0.06, position: [-0.002548121, -0.066481585, 0.55980706], orientation: [0.656611384, 0.077219931, 0.750265668, 0]}
      - {id: v1_cane5_1, shape: cylinder, radius: 0.00636212, length: 0.06, position: [0.056061523, -0.076598421, 0.55323602], orientation: [0.677749325, 0.173973537, 0.714415188, 0]}
      - {id: v1_cane5_2, shape: cylinder, radius: 0.006142736, length: 0.06, position: [0.114093492, -0.089928586, 0.546212983], orientation: [0.65084963, 0.160189023, 0.742114705, 0]}
      - {id: v1_cane5_3, shape: cylinder, radius: 0.005923353, length: 0.06, position: [0.171976823, -0.103382838, 0.538052483], orientation: [0.663616174, 0.180795111, 0.72589717, 0]}
      - {id: v1_cane5_4, shape: cylinder, radius: 0.005703969, length: 0.06, position: [0.22977298, -0.118509239, 0.532946368], orientation: [0.688848067, 0.191810267, 0.699068782, 0]}
      - {id: v1_cane5_5, shape: cylinder, radius: 0.005484586, length: 0.06, position: [0.287528786, -0.134611514, 0.531766559], orientation: [0.71121365, 0.191564261, 0.676371405, 0]}
      - {id: v1_cane5_6, shape: cylinder, radius: 0.005265202, length: 0.06, position: [0.345353025, -0.150557053, 0.531199497], orientation: [0.696221304, 0.186026864, 0.693303614, 0]}
      - {id: v1_cane5_7, shape: cylinder, radius: 0.005045819, length: 0.06, position: [0.402764446, -0.16739885, 0.52739756], orientation: [0.672242722, 0.22489012, 0.705346834, 0]}
      - {id: v1_cane5_8, shape: cylinder, radius: 0.004826436, length: 0.06, position: [0.460531958, -0.182659391, 0.523041541], orientation: [0.689557404, 0.149605546, 0.708610448, 0]}
      - {id: v1_cane5_9, shape: cylinder, radius: 0.004607052, length: 0.06, position: [0.51880326, -0.19667919, 0.520957889], orientation: [0.699845026, 0.186472277, 0.68952522, 0]}
      - {id: v1_cane5_10, shape: cylinder, radius: 0.004387669, length: 0.06, position: [0.576388371, -0.213323134, 0.52194347], orientation: [0.725701927, 0.202421084, 0.65755792, 0]}
      - {id: v1_cane5_11, shape: cylinder, radius: 0.004168285, length: 0.06, position: [0.634010479, -0.229690801, 0.525117582], orientation: [0.725436817, 0.173546581, 0.666050305, 0]}
      - {id: v1_cane5_12, shape: cylinder, radius: 0.003948902, length: 0.06, position: [0.690937549, -0.248059469, 0.528304087], orientation: [0.72584423, 0.248327932, 0.641469713, 0]}
      - {id: v1_cane6_0, shape: cylinder, radius: 0.004887574, length: 0.06, position: [-0.003225807, 0.122411101, 0.576103612], orientation: [0.628062678, 0.134871629, 0.766385619, 0]}
      - {id: v1_cane6_1, shape: cylinder, radius: 0.004692071, length: 0.06, position: [0.053733051, 0.108377295, 0.564161766], orientation: [0.63757863, 0.233993013, 0.733989619, 0]}
      - {id: v1_cane6_2, shape: cylinder, radius: 0.004496568, length: 0.06, position: [0.109426795, 0.088839073, 0.553520278], orientation: [0.645085549, 0.273526641, 0.713475866, 0]}
      - {id: v1_cane6_3, shape: cylinder, radius: 0.004301065, length: 0.06, position: [0.164561141, 0.067074387, 0.54427507], orientation: [0.655574419, 0.284173198, 0.699619736, 0]}
      - {id: v1_cane6_4, shape: cylinder, radius: 0.004105562, length: 0.06, position: [0.21884253, 0.04293749, 0.536081118], orientation: [0.658525874, 0.327982468, 0.677326489, 0]}
      - {id: v1_cane6_5, shape: cylinder, radius: 0.003910059, length: 0.06, position: [0.273825772, 0.020817565, 0.527667303], orientation: [0.65277363, 0.233894982, 0.720541273, 0]}
      - {id: v1_cane6_6, shape: cylinder, radius: 0.003714556, length: 0.06, position: [0.328821808, -0.000471578, 0.517233896], orientation: [0.632452744, 0.319610549, 0.705586723, 0]}
      - {id: v1_cane6_7, shape: cylinder, radius: 0.003519053, length: 0.06, position: [0.382854894, -0.023903667, 0.505827922], orientation: [0.640237433, 0.294259959, 0.709582346, 0]}
      - {id: v1_cane6_8, shape: cylinder, radius: 0.00332355, length: 0.06, position: [0.436810703, -0.048203528, 0.496140509], orientation: [0.654705382, 0.33083804, 0.679637443, 0]}
      - {id: v1_cane6_9, shape: cylinder, radius: 0.003128047, length: 0.06, position: [0.490940375, -0.073159056, 0.489746816], orientation: [0.68176192, 0.292366043, 0.670613735, 0]}
      - {id: v1_cane6_10, shape: cylinder, radius: 0.002932544, length: 0.06, position: [0.544956869, -0.09894327, 0.486172974], orientation: [0.689664159, 0.334094294, 0.642451828, 0]}
      - {id: v1_cane7_0, shape: cylinder, radius: 0.005446606, length: 0.06, position: [-0.00434456, 0.240744966, 0.599125327], orientation: [0.747510327, 0.241028523, 0.618977836, 0]}
      - {id: v1_cane7_1, shape: cylinder, radius: 0.005228742, length: 0.06, position: [0.05170816, 0.220845242, 0.606773652], orientation: [0.754122265, 0.200883546, 0.625256276, 0]}
      - {id: v1_cane7_2, shape: cylinder, radius: 0.005010877, length: 0.06, position: [0.108859242, 0.204444929, 0.614591258], orientation: [0.749395121, 0.16259485, 0.641848789, 0]}
      - {id: v1_cane7_3, shape: cylinder, radius: 0.004793013, length: 0.06, position: [0.167226482, 0.193937294, 0.622656928], orientation: [0.756858492, 0.070395544, 0.649776646, 0]}
      - {id: v1_cane7_4, shape: cylinder, radius: 0.004575149, length: 0.06, position: [0.226562914, 0.19179222, 0.630046797], orientation: [0.741842099, -0.023627974, 0.670158205, 0]}
      - {id: v1_cane7_5, shape: cylinder, radius: 0.004357285, length: 0.06, position: [0.285934353, 0.193880585, 0.638182746], orientation: [0.765029052, -0.02258457, 0.643599633, 0]}
      - {id: v1_cane7_6, shape: cylinder, radius: 0.00413942, length: 0.06, position: [0.344938961, 0.196399747, 0.648755768], orientation: [0.768731155, -0.032141526, 0.638763911, 0]}
      - {id: v1_cane7_7, shape: cylinder, radius: 0.003921556, length: 0.06, position: [0.404032452, 0.195145713, 0.658020747], orientation: [0.750645542, 0.060759395, 0.657905438, 0]}
      - {id: v1_cane7_8, shape: cylinder, radius: 0.003703692, length: 0.06, position: [0.463203361, 0.188896477, 0.665710625], orientation: [0.751462514, 0.077908287, 0.65515982, 0]}
      - {id: v1_cane7_9, shape: cylinder, radius: 0.003485828, length: 0.06, position: [0.522522663, 0.183374024, 0.672614831], orientation: [0.741872081, 0.045150271, 0.669019632, 0]}
      - {id: v1_cane7_10, shape: cylinder, radius: 0.003267963, length: 0.06, position: [0.581719177, 0.17640239, 0.678803659], orientation: [0.743487022, 0.111230157, 0.659435289, 0]}
  - name: vine_2
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v2_trunk, shape: cylinder, radius: 0.03, length: 0.801216093, position: [-0.490966739, -0.127345075, 0.597785996], orientation: [0.707951497, 0.038861159, 0.7051911, 0]}
      - {id: v2_cordonL1, shape: cylinder, radius: 0.018, length: 0.151993618, position: [-0.103948632, -0.224256379, 0.597436478], orientation: [0.700998891, 0.702677163, -0.121841537, 0]}
      - {id: v2_cordonL2, shape: cylinder, radius: 0.018, length: 0.149808349, position: [-0.117530907, -0.373993169, 0.59836496], orientation: [0.71758192, 0.696451719, -0.005584954, 0]}
      - {id: v2_cordonL3, shape: cylinder, radius: 0.018, length: 0.153850029, position: [-0.10055369, -0.523729958, 0.598809213], orientation: [0.698824593, 0.696358305, 0.163490979, 0]}
      - {id: v2_cordonR1, shape: cylinder, radius: 0.018, length: 0.125886234, position: [-0.094924188, -0.086592597, 0.597036693], orientation: [0.697452523, -0.715212099, -0.045073622, 0]}
      - {id: v2_cordonR2, shape: cylinder, radius: 0.018, length: 0.126926234, position: [-0.108042235, 0.038998178, 0.595954155], orientation: [0.710577226, -0.696249772, -0.101568992, 0]}
      - {id: v2_cordonR3, shape: cylinder, radius: 0.018, length: 0.128435887, position: [-0.104070571, 0.164588953, 0.593710306], orientation: [0.691134765, -0.707422087, 0.147941636, 0]}
      - {id: v2_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.110966739, 0, 0.598743708], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v2_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.209033261, 0, 0.628743708], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v2_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.459033261, 0, 0.628743708], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v2_cane0_0, shape: cylinder, radius: 0.005953529, length: 0.06, position: [-0.043988549, -0.504161918, 0.593781925], orientation: [0.709259182, -0.308311328, 0.633952315, 0]}
      - {id: v2_cane0_1, shape: cylinder, radius: 0.005613327, length: 0.06, position: [0.010046382, -0.478083082, 0.594068072], orientation: [0.708322333, -0.304910069, 0.636639083, 0]}
      - {id: v2_cane0_2, shape: cylinder, radius: 0.005273125, length: 0.06, position: [0.06414159, -0.452130929, 0.59446396], orientation: [0.710547397, -0.304780916, 0.634216832, 0]}
      - {id: v2_cane0_3, shape: cylinder, radius: 0.004932924, length: 0.06, position: [0.116286006, -0.422795135, 0.593135945], orientation: [0.687741818, -0.396033207, 0.608415065, 0]}
      - {id: v2_cane0_4, shape: cylinder, radius: 0.004592722, length: 0.06, position: [0.164666302, -0.387842859, 0.588055978], orientation: [0.665090282, -0.466356756, 0.583237767, 0]}
      - {id: v2_cane0_5, shape: cylinder, radius: 0.00425252, length: 0.06, position: [0.211234902, -0.350384727, 0.583136637], orientation: [0.689685358, -0.455472689, 0.562919832, 0]}
      - {id: v2_cane0_6, shape: cylinder, radius: 0.003912319, length: 0.06, position: [0.257152045, -0.311835068, 0.581456731], orientation: [0.704510947, -0.466084282, 0.535191337, 0]}
      - {id: v2_cane0_7, shape: cylinder, radius: 0.003572117, length: 0.06, position: [0.303004906, -0.273175486, 0.580253662], orientation: [0.69542302, -0.454349198, 0.556734793, 0]}
      - {id: v2_cane1_0, shape: cylinder, radius: 0.004750055, length: 0.06, position: [-0.041335672, -0.457859777, 0.593033937], orientation: [0.760296535, -0.005755891, 0.649550651, 0]}
      - {id: v2_cane1_1, shape: cylinder, radius: 0.00459172, length: 0.06, position: [0.017734647, -0.453204567, 0.601463336], orientation: [0.749959446, -0.097619476, 0.654240985, 0]}
      - {id: v2_cane1_2, shape: cylinder, radius: 0.004433384, length: 0.06, position: [0.075788944, -0.440039131, 0.607263281], orientation: [0.730908047, -0.200043338, 0.652499878, 0]}
      - {id: v2_cane1_3, shape: cylinder, radius: 0.004275049, length: 0.06, position: [0.131713078, -0.419267728, 0.612517981], orientation: [0.743876181, -0.268830732, 0.611864581, 0]}
      - {id: v2_cane1_4, shape: cylinder, radius: 0.004116714, length: 0.06, position: [0.187310474, -0.397632655, 0.618347825], orientation: [0.737436293, -0.217792046, 0.639338985, 0]}
      - {id: v2_cane1_5, shape: cylinder, radius: 0.003958379, length: 0.06, position: [0.243070586, -0.376659699, 0.625073372], orientation: [0.753843592, -0.25063754, 0.607371931, 0]}
      - {id: v2_cane1_6, shape: cylinder, radius: 0.003800044, length: 0.06, position: [0.298887818, -0.35733042, 0.634884389], orientation: [0.771515908, -0.172664162, 0.612331847, 0]}
      - {id: v2_cane1_7, shape: cylinder, radius: 0.003641709, length: 0.06, position: [0.356586424, -0.344699093, 0.644706489], orientation: [0.753966091, -0.10253641, 0.648861632, 0]}
      - {id: v2_cane1_8, shape: cylinder, radius: 0.003483373, length: 0.06, position: [0.414954909, -0.334697397, 0.654231819], orientation: [0.768303736, -0.116341947, 0.629423483, 0]}
      - {id: v2_cane1_9, shape: cylinder, radius: 0.003325038, length: 0.06, position: [0.473124406, -0.326488454, 0.666124948], orientation: [0.779697503, -0.060830977, 0.623194508, 0]}
      - {id: v2_cane1_10, shape: cylinder, radius: 0.003166703, length: 0.06, position: [0.531629057, -0.320463551, 0.677933909], orientation: [0.76739026, -0.069046097, 0.637451823, 0]}
      - {id: v2_cane1_11, shape: cylinder, radius: 0.003008368, length: 0.06, position: [0.589895878, -0.314132342, 0.690609406], orientation: [0.788904607, -0.066592141, 0.610896887, 0]}
      - {id: v2_cane1_12, shape: cylinder, radius: 0.002850033, length: 0.06, position: [0.647522774, -0.310746826, 0.706649379], orientation: [0.803095512, -0.004844264, 0.595830623, 0]}
      - {id: v2_cane2_0, shape: cylinder, radius: 0.004333559, length: 0.06, position: [-0.042820028, -0.363315588, 0.602390021], orientation: [0.640694297, -0.231093738, 0.73219294, 0]}
      - {id: v2_cane2_1, shape: cylinder, radius: 0.004085927, length: 0.06, position: [0.013152502, -0.344403567, 0.592003887], orientation: [0.645297291, -0.259012257, 0.718682167, 0]}
      - {id: v2_cane2_2, shape: cylinder, radius: 0.003838295, length: 0.06, position: [0.069304937, -0.324910884, 0.584154662], orientation: [0.672882595, -0.234421499, 0.701623527, 0]}
      - {id: v2_cane2_3, shape: cylinder, radius: 0.003590663, length: 0.06, position: [0.125467052, -0.30428411, 0.580556792], orientation: [0.698043337, -0.266518443, 0.664607718, 0]}
      - {id: v2_cane2_4, shape: cylinder, radius: 0.003343031, length: 0.06, position: [0.180040391, -0.279712389, 0.577494771], orientation: [0.679486444, -0.328906125, 0.655834532, 0]}
      - {id: v2_cane2_5, shape: cylinder, radius: 0.003095399, length: 0.06, position: [0.233490576, -0.253268228, 0.571129774], orientation: [0.657430516, -0.330451313, 0.677190554, 0]}
      - {id: v2_cane2_6, shape: cylinder, radius: 0.002847767, length: 0.06, position: [0.287416512, -0.227854215, 0.56457698], orientation: [0.677179364, -0.304672759, 0.669778037, 0]}
      - {id: v2_cane2_7, shape: cylinder, radius: 0.002600135, length: 0.06, position: [0.34260633, -0.204647243, 0.561795158], orientation: [0.703608132, -0.256484747, 0.66268482, 0]}
      - {id: v2_cane3_0, shape: cylinder, radius: 0.005679775, length: 0.06, position: [-0.04193165, -0.101475678, 0.602544923], orientation: [0.787506101, -0.047230164, 0.61449447, 0]}
      - {id: v2_cane3_1, shape: cylinder, radius: 0.005355217, length: 0.06, position: [0.015822347, -0.099478403, 0.618424901], orientation: [0.80280785, 0.004865592, 0.596217982, 0]}
      - {id: v2_cane3_2, shape: cylinder, radius: 0.005030658, length: 0.06, position: [0.072979037, -0.099182219, 0.636634903], orientation: [0.811787896, -0.010892665, 0.583850805, 0]}
      - {id: v2_cane3_3, shape: cylinder, radius: 0.004706099, length: 0.06, position: [0.130488881, -0.097755597, 0.653524177], orientation: [0.788979289, -0.018928893, 0.614128145, 0]}
      - {id: v2_cane3_4, shape: cylinder, radius: 0.004381541, length: 0.06, position: [0.188966845, -0.099252506, 0.666311], orientation: [0.768521563, 0.051895733, 0.637715799, 0]}
      - {id: v2_cane3_5, shape: cylinder, radius: 0.004056982, length: 0.06, position: [0.247540577, -0.107056265, 0.676216306], orientation: [0.757933403, 0.118980971, 0.641389495, 0]}
      - {id: v2_cane3_6, shape: cylinder, radius: 0.003732424, length: 0.06, position: [0.30587449, -0.117706677, 0.685362325], orientation: [0.760243777, 0.114867399, 0.639401971, 0]}
      - {id: v2_cane3_7, shape: cylinder, radius: 0.003407865, length: 0.06, position: [0.364508665, -0.128065021, 0.692370872], orientation: [0.73405621, 0.116219767, 0.669069837, 0]}
      - {id: v2_cane4_0, shape: cylinder, radius: 0.005592392, length: 0.06, position: [-0.045255456, -0.038876141, 0.618380459], orientation: [0.755440582, -0.327933537, 0.567246968, 0]}
      - {id: v2_cane4_1, shape: cylinder, radius: 0.005312772, length: 0.06, position: [0.008126964, -0.013024829, 0.626308136], orientation: [0.74929131, -0.244392138, 0.615495747, 0]}
      - {id: v2_cane4_2, shape: cylinder, radius: 0.005033153, length: 0.06, position: [0.063231173, 0.009261756, 0.634438671], orientation: [0.757675035, -0.248552703, 0.603448502, 0]}
      - {id: v2_cane4_3, shape: cylinder, radius: 0.004753533, length: 0.06, position: [0.118979311, 0.028491749, 0.644829523], orientation: [0.774021579, -0.170767453, 0.609695885, 0]}
      - {id: v2_cane4_4, shape: cylinder, radius: 0.004473913, length: 0.06, position: [0.175738318, 0.043600246, 0.657054697], orientation: [0.777588251, -0.153848254, 0.609661567, 0]}
      - {id: v2_cane4_5, shape: cylinder, radius: 0.004194294, length: 0.06, position: [0.232809955, 0.057221124, 0.669573673], orientation: [0.777178303, -0.138171703, 0.613923828, 0]}
      - {id: v2_cane4_6, shape: cylinder, radius: 0.003914674, length: 0.06, position: [0.290490971, 0.069002754, 0.681048933], orientation: [0.766321229, -0.116108542, 0.631878612, 0]}
      - {id: v2_cane4_7, shape: cylinder, radius: 0.003635055, length: 0.06, position: [0.348037795, 0.082203737, 0.691412465], orientation: [0.765164892, -0.171257133, 0.620639736, 0]}
      - {id: v2_cane4_8, shape: cylinder, radius: 0.003355435, length: 0.06, position: [0.404862554, 0.098276447, 0.702012003], orientation: [0.768883373, -0.177970494, 0.614121211, 0]}
      - {id: v2_cane5_0, shape: cylinder, radius: 0.006614278, length: 0.06, position: [-0.043428928, 0.019828233, 0.602929645], orientation: [0.606067046, -0.243325062, 0.757281751, 0]}
      - {id: v2_cane5_1, shape: cylinder, radius: 0.006349707, length: 0.06, position: [0.012059468, 0.034363096, 0.585672039], orientation: [0.587414644, -0.161344998, 0.793039613, 0]}
      - {id: v2_cane5_2, shape: cylinder, radius: 0.006085136, length: 0.06, position: [0.067124877, 0.048733186, 0.566921136], orientation: [0.585174321, -0.247319623, 0.772271984, 0]}
      - {id: v2_cane5_3, shape: cylinder, radius: 0.005820565, length: 0.06, position: [0.122485019, 0.062746036, 0.548876176], orientation: [0.59734553, -0.148695183, 0.788078715, 0]}
      - {id: v2_cane5_4, shape: cylinder, radius: 0.005555993, length: 0.06, position: [0.179494181, 0.073585905, 0.533783525], orientation: [0.625806792, -0.14675789, 0.766046984, 0]}
      - {id: v2_cane5_5, shape: cylinder, radius: 0.005291422, length: 0.06, position: [0.236758811, 0.087608119, 0.523375636], orientation: [0.659470272, -0.215114295, 0.72029494, 0]}
      - {id: v2_cane5_6, shape: cylinder, radius: 0.005026851, length: 0.06, position: [0.293771712, 0.103894059, 0.514310206], orientation: [0.643434899, -0.201373687, 0.738539213, 0]}
      - {id: v2_cane5_7, shape: cylinder, radius: 0.00476228, length: 0.06, position: [0.351152598, 0.115872113, 0.502156286], orientation: [0.619214167, -0.113148837, 0.777027127, 0]}
      - {id: v2_cane5_8, shape: cylinder, radius: 0.004497709, length: 0.06, position: [0.408485316, 0.124595251, 0.486832428], orientation: [0.60097936, -0.125332546, 0.789376692, 0]}
      - {id: v2_cane5_9, shape: cylinder, radius: 0.004233138, length: 0.06, position: [0.465003928, 0.136721813, 0.471082364], orientation: [0.613451502, -0.206678284, 0.762208201, 0]}
      - {id: v2_cane5_10, shape: cylinder, radius: 0.003968567, length: 0.06, position: [0.521509286, 0.15061188, 0.456514418], orientation: [0.617153257, -0.169672615, 0.768331349, 0]}
      - {id: v2_cane6_0, shape: cylinder, radius: 0.005364822, length: 0.06, position: [-0.04344618, 0.062951344, 0.61103189], orientation: [0.693202657, -0.285751922, 0.661676595, 0]}
      - {id: v2_cane6_1, shape: cylinder, radius: 0.005211541, length: 0.06, position: [0.011600775, 0.086765042, 0.609795939], orientation: [0.706307934, -0.281479157, 0.64953721, 0]}
      - {id: v2_cane6_2, shape: cylinder, radius: 0.00505826, length: 0.06, position: [0.066833418, 0.109997318, 0.607585257], orientation: [0.681384183, -0.27648667, 0.67769515, 0]}
      - {id: v2_cane6_3, shape: cylinder, radius: 0.00490498, length: 0.06, position: [0.121562186, 0.133969039, 0.602392329], orientation: [0.670199066, -0.315033323, 0.672002394, 0]}
      - {id: v2_cane6_4, shape: cylinder, radius: 0.004751699, length: 0.06, position: [0.174218459, 0.162032808, 0.596916585], orientation: [0.677916524, -0.378504476, 0.63020913, 0]}
      - {id: v2_cane6_5, shape: cylinder, radius: 0.004598419, length: 0.06, position: [0.227301126, 0.189416294, 0.592802881], orientation: [0.686926084, -0.290856625, 0.665984218, 0]}
      - {id: v2_cane6_6, shape: cylinder, radius: 0.004445138, length: 0.06, position: [0.282805737, 0.211611342, 0.588166967], orientation: [0.67146655, -0.253356568, 0.696378576, 0]}
      - {id: v2_cane6_7, shape: cylinder, radius: 0.004291857, length: 0.06, position: [0.339624463, 0.229184815, 0.580926398], orientation: [0.654565904, -0.187560567, 0.732369108, 0]}
      - {id: v2_cane6_8, shape: cylinder, radius: 0.004138577, length: 0.06, position: [0.396214769, 0.246784317, 0.572059599], orientation: [0.650971193, -0.261999751, 0.712455357, 0]}
      - {id: v2_cane6_9, shape: cylinder, radius: 0.003985296, length: 0.06, position: [0.451096341, 0.269462408, 0.563853451], orientation: [0.662923355, -0.312877625, 0.680176607, 0]}
      - {id: v2_cane6_10, shape: cylinder, radius: 0.003832015, length: 0.06, position: [0.506232892, 0.291825592, 0.556614087], orientation: [0.663231897, -0.249242924, 0.705692154, 0]}
      - {id: v2_cane6_11, shape: cylinder, radius: 0.003678735, length: 0.06, position: [0.562109482, 0.311687257, 0.547658285], orientation: [0.640983689, -0.258543074, 0.722700068, 0]}
      - {id: v2_cane6_12, shape: cylinder, radius: 0.003525454, length: 0.06, position: [0.617932471, 0.331242849, 0.537619606], orientation: [0.649483332, -0.246664749, 0.719255102, 0]}
      - {id: v2_cane6_13, shape: cylinder, radius: 0.003372174, length: 0.06, position: [0.674974471, 0.347209444, 0.528704593], orientation: [0.655429508, -0.161581467, 0.737769334, 0]}
      - {id: v2_cane6_14, shape: cylinder, radius: 0.003218893, length: 0.06, position: [0.733215531, 0.35719225, 0.518772425], orientation: [0.636298699, -0.09504159, 0.765565844, 0]}
  - name: vine_3
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v3_trunk, shape: cylinder, radius: 0.03, length: 0.800849275, position: [-0.426621108, 0.081901663, 0.587284043], orientation: [0.709672468, 0.032031537, 0.703803217, 0]}
      - {id: v3_cordonL1, shape: cylinder, radius: 0.018, length: 0.153218282, position: [-0.035493388, -0.012246074, 0.594982338], orientation: [0.728865079, 0.680032256, -0.079447002, 0]}
      - {id: v3_cordonL2, shape: cylinder, radius: 0.018, length: 0.151995462, position: [-0.042184911, -0.164131898, 0.597879157], orientation: [0.698257056, 0.71555215, 0.020547609, 0]}
      - {id: v3_cordonL3, shape: cylinder, radius: 0.018, length: 0.153028033, position: [-0.031796255, -0.316017721, 0.591550389], orientation: [0.686291664, 0.723115256, 0.078154197, 0]}
      - {id: v3_cordonR1, shape: cylinder, radius: 0.018, length: 0.160378285, position: [-0.038869293, 0.142905881, 0.592686734], orientation: [0.718008172, -0.687859618, -0.10636452, 0]}
      - {id: v3_cordonR2, shape: cylinder, radius: 0.018, length: 0.159167865, position: [-0.048678863, 0.301323967, 0.587858292], orientation: [0.673803075, -0.738561029, 0.022738133, 0]}
      - {id: v3_cordonR3, shape: cylinder, radius: 0.018, length: 0.161120532, position: [-0.033305462, 0.459742053, 0.587507847], orientation: [0.737059707, -0.666992899, 0.108919516, 0]}
      - {id: v3_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.046621108, 0, 0.59019514], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v3_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.273378892, 0, 0.62019514], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v3_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.523378892, 0, 0.62019514], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v3_cane0_0, shape: cylinder, radius: 0.004273529, length: 0.06, position: [0.020963701, -0.200312423, 0.606683178], orientation: [0.766136914, -0.23007159, 0.600084405, 0]}
      - {id: v3_cane0_1, shape: cylinder, radius: 0.004142036, length: 0.06, position: [0.074876092, -0.176517421, 0.617568212], orientation: [0.771006784, -0.285752376, 0.569116964, 0]}
      - {id: v3_cane0_2, shape: cylinder, radius: 0.004010543, length: 0.06, position: [0.128436904, -0.151999228, 0.628774248], orientation: [0.769620559, -0.244691401, 0.589754452, 0]}
      - {id: v3_cane0_3, shape: cylinder, radius: 0.00387905, length: 0.06, position: [0.182924519, -0.130098106, 0.641006259], orientation: [0.782017297, -0.225953014, 0.580856422, 0]}
      - {id: v3_cane0_4, shape: cylinder, radius: 0.003747556, length: 0.06, position: [0.236725171, -0.107864506, 0.655445322], orientation: [0.793158235, -0.244416333, 0.557817775, 0]}
      - {id: v3_cane0_5, shape: cylinder, radius: 0.003616063, length: 0.06, position: [0.290474627, -0.085530346, 0.66993244], orientation: [0.78252922, -0.227946986, 0.579386047, 0]}
      - {id: v3_cane0_6, shape: cylinder, radius: 0.00348457, length: 0.06, position: [0.344572909, -0.064688205, 0.685266694], orientation: [0.802009308, -0.210713068, 0.558910613, 0]}
      - {id: v3_cane0_7, shape: cylinder, radius: 0.003353077, length: 0.06, position: [0.398506733, -0.046891176, 0.704360836], orientation: [0.821594035, -0.155336223, 0.548501504, 0]}
      - {id: v3_cane0_8, shape: cylinder, radius: 0.003221584, length: 0.06, position: [0.45351739, -0.033457478, 0.724038218], orientation: [0.808046789, -0.11914118, 0.576945202, 0]}
      - {id: v3_cane0_9, shape: cylinder, radius: 0.00309009, length: 0.06, position: [0.509535175, -0.023721187, 0.743101358], orientation: [0.815340048, -0.080947655, 0.573295808, 0]}
      - {id: v3_cane0_10, shape: cylinder, radius: 0.002958597, length: 0.06, position: [0.565436306, -0.014191534, 0.762635033], orientation: [0.81288489, -0.114195376, 0.571119577, 0]}
      - {id: v3_cane0_11, shape: cylinder, radius: 0.002827104, length: 0.06, position: [0.62080538, -0.000493179, 0.781052053], orientation: [0.803846069, -0.168537501, 0.570461749, 0]}
      - {id: v3_cane0_12, shape: cylinder, radius: 0.002695611, length: 0.06, position: [0.676439246, 0.014156319, 0.797991701], orientation: [0.797595735, -0.13625963, 0.587600508, 0]}
      - {id: v3_cane0_13, shape: cylinder, radius: 0.002564118, length: 0.06, position: [0.732072, 0.029293428, 0.814456475], orientation: [0.798907969, -0.179751669, 0.573964629, 0]}
      - {id: v3_cane1_0, shape: cylinder, radius: 0.005587685, length: 0.06, position: [0.021445923, -0.15750525, 0.590844722], orientation: [0.794179758, -0.149464919, 0.589015068, 0]}
      - {id: v3_cane1_1, shape: cylinder, radius: 0.005401429, length: 0.06, position: [0.077507302, -0.146507215, 0.60875249], orientation: [0.8171544, -0.079053081, 0.570972238, 0]}
      - {id: v3_cane1_2, shape: cylinder, radius: 0.005215172, length: 0.06, position: [0.134259131, -0.13928714, 0.626679787], orientation: [0.79438465, -0.070162489, 0.603349196, 0]}
      - {id: v3_cane1_3, shape: cylinder, radius: 0.005028916, length: 0.06, position: [0.191999867, -0.13426433, 0.64210257], orientation: [0.791201242, -0.035360788, 0.610532726, 0]}
      - {id: v3_cane1_4, shape: cylinder, radius: 0.00484266, length: 0.06, position: [0.250298286, -0.133699219, 0.655937974], orientation: [0.777554283, 0.023868405, 0.628362664, 0]}
      - {id: v3_cane1_5, shape: cylinder, radius: 0.004656404, length: 0.06, position: [0.309195675, -0.134240382, 0.667169663], orientation: [0.76328511, -0.012498087, 0.645940894, 0]}
      - {id: v3_cane1_6, shape: cylinder, radius: 0.004470148, length: 0.06, position: [0.367987255, -0.129500165, 0.677552019], orientation: [0.768397755, -0.0904011, 0.633555468, 0]}
      - {id: v3_cane1_7, shape: cylinder, radius: 0.004283892, length: 0.06, position: [0.425798705, -0.118875811, 0.689321126], orientation: [0.778278014, -0.138264954, 0.612508069, 0]}
      - {id: v3_cane1_8, shape: cylinder, radius: 0.004097636, length: 0.06, position: [0.483415193, -0.10648486, 0.700454472], orientation: [0.761471662, -0.129889622, 0.635050859, 0]}
      - {id: v3_cane1_9, shape: cylinder, radius: 0.003911379, length: 0.06, position: [0.540998402, -0.092577893, 0.709746099], orientation: [0.758301633, -0.175227792, 0.627912298, 0]}
      - {id: v3_cane1_10, shape: cylinder, radius: 0.003725123, length: 0.06, position: [0.59725346, -0.074765148, 0.720300659], orientation: [0.775169633, -0.2115712, 0.595272768, 0]}
      - {id: v3_cane1_11, shape: cylinder, radius: 0.003538867, length: 0.06, position: [0.652892593, -0.055344168, 0.731535135], orientation: [0.765737098, -0.20853034, 0.608409232, 0]}
      - {id: v3_cane1_12, shape: cylinder, radius: 0.003352611, length: 0.06, position: [0.709260196, -0.038452847, 0.742974122], orientation: [0.777365092, -0.156737946, 0.609209922, 0]}
      - {id: v3_cane2_0, shape: cylinder, radius: 0.004877788, length: 0.06, position: [0.021685606, -0.167399147, 0.587870875], orientation: [0.621596438, 0.193827105, 0.758978868, 0]}
      - {id: v3_cane2_1, shape: cylinder, radius: 0.004682677, length: 0.06, position: [0.077896702, -0.183528845, 0.574563669], orientation: [0.625964138, 0.236988116, 0.742970747, 0]}
      - {id: v3_cane2_2, shape: cylinder, radius: 0.004487565, length: 0.06, position: [0.13335908, -0.201496034, 0.560434373], orientation: [0.610475743, 0.247523503, 0.75236393, 0]}
      - {id: v3_cane2_3, shape: cylinder, radius: 0.004292454, length: 0.06, position: [0.188063945, -0.22019048, 0.544407795], orientation: [0.600174742, 0.267367136, 0.753860129, 0]}
      - {id: v3_cane2_4, shape: cylinder, radius: 0.004097342, length: 0.06, position: [0.243220428, -0.235393645, 0.52683456], orientation: [0.588984756, 0.157761429, 0.792595918, 0]}
      - {id: v3_cane2_5, shape: cylinder, radius: 0.003902231, length: 0.06, position: [0.299153248, -0.244533811, 0.507276413], orientation: [0.5719509, 0.103884833, 0.813683052, 0]}
      - {id: v3_cane2_6, shape: cylinder, radius: 0.003707119, length: 0.06, position: [0.355359309, -0.251799622, 0.487609772], orientation: [0.587447714, 0.104996292, 0.802421935, 0]}
      - {id: v3_cane2_7, shape: cylinder, radius: 0.003512008, length: 0.06, position: [0.412484309, -0.258583745, 0.470658843], orientation: [0.61023741, 0.084211299, 0.787730132, 0]}
      - {id: v3_cane2_8, shape: cylinder, radius: 0.003316896, length: 0.06, position: [0.469905486, -0.267457683, 0.455951851], orientation: [0.618460818, 0.156048817, 0.770165556, 0]}
      - {id: v3_cane2_9, shape: cylinder, radius: 0.003121785, length: 0.06, position: [0.527426539, -0.279393014, 0.443941457], orientation: [0.646013141, 0.158529441, 0.746682956, 0]}
      - {id: v3_cane2_10, shape: cylinder, radius: 0.002926673, length: 0.06, position: [0.585914896, -0.287306006, 0.434093982], orientation: [0.646948553, 0.045554013, 0.76117173, 0]}
      - {id: v3_cane3_0, shape: cylinder, radius: 0.004095458, length: 0.06, position: [0.021175159, -0.127463079, 0.59785404], orientation: [0.717052726, -0.261572543, 0.64607677, 0]}
      - {id: v3_cane3_1, shape: cylinder, radius: 0.003931639, length: 0.06, position: [0.076406639, -0.104186928, 0.600368002], orientation: [0.726453554, -0.275825693, 0.629432618, 0]}
      - {id: v3_cane3_2, shape: cylinder, radius: 0.003767821, length: 0.06, position: [0.131973734, -0.082380706, 0.605620335], orientation: [0.748200585, -0.217939516, 0.626656407, 0]}
      - {id: v3_cane3_3, shape: cylinder, radius: 0.003604003, length: 0.06, position: [0.18848829, -0.063098992, 0.611261003], orientation: [0.730894672, -0.216583085, 0.64721306, 0]}
      - {id: v3_cane3_4, shape: cylinder, radius: 0.003440185, length: 0.06, position: [0.244201122, -0.041598018, 0.616311804], orientation: [0.741601633, -0.269754199, 0.614214693, 0]}
      - {id: v3_cane3_5, shape: cylinder, radius: 0.003276366, length: 0.06, position: [0.300270623, -0.02120094, 0.621204846], orientation: [0.729093769, -0.191883612, 0.656964957, 0]}
      - {id: v3_cane3_6, shape: cylinder, radius: 0.003112548, length: 0.06, position: [0.358273199, -0.007671713, 0.627258034], orientation: [0.754525507, -0.113430179, 0.64639373, 0]}
      - {id: v3_cane3_7, shape: cylinder, radius: 0.00294873, length: 0.06, position: [0.41722382, 0.001052759, 0.633819861], orientation: [0.734884373, -0.081403161, 0.673289301, 0]}
      - {id: v3_cane3_8, shape: cylinder, radius: 0.002784911, length: 0.06, position: [0.476075487, 0.010371624, 0.640299561], orientation: [0.753617911, -0.126712095, 0.64498379, 0]}
      - {id: v3_cane3_9, shape: cylinder, radius: 0.002621093, length: 0.06, position: [0.535002305, 0.018803677, 0.647000432], orientation: [0.73738811, -0.061082772, 0.672701769, 0]}
      - {id: v3_cane3_10, shape: cylinder, radius: 0.002457275, length: 0.06, position: [0.594201028, 0.026583118, 0.652406208], orientation: [0.739158336, -0.114475658, 0.663732083, 0]}
      - {id: v3_cane4_0, shape: cylinder, radius: 0.005431358, length: 0.06, position: [0.020580954, -0.114275187, 0.60813991], orientation: [0.788387299, -0.218528771, 0.575057078, 0]}
      - {id: v3_cane4_1, shape: cylinder, radius: 0.005069267, length: 0.06, position: [0.075993242, -0.097857893, 0.623631632], orientation: [0.797897759, -0.12700407, 0.589261514, 0]}
      - {id: v3_cane4_2, shape: cylinder, radius: 0.004707177, length: 0.06, position: [0.132526173, -0.089129428, 0.641359562], orientation: [0.811680146, -0.054378754, 0.58156538, 0]}
      - {id: v3_cane4_3, shape: cylinder, radius: 0.004345086, length: 0.06, position: [0.188911295, -0.082807511, 0.660839176], orientation: [0.815987482, -0.075034399, 0.573179089, 0]}
      - {id: v3_cane4_4, shape: cylinder, radius: 0.003982996, length: 0.06, position: [0.244061041, -0.072942807, 0.682100687], orientation: [0.829772833, -0.124352834, 0.544071152, 0]}
      - {id: v3_cane4_5, shape: cylinder, radius: 0.003620905, length: 0.06, position: [0.297966996, -0.064468598, 0.706661538], orientation: [0.84901387, -0.044819289, 0.52646622, 0]}
      - {id: v3_cane4_6, shape: cylinder, radius: 0.003258815, length: 0.06, position: [0.351850732, -0.061043382, 0.732801919], orientation: [0.845487116, -0.022513338, 0.533521027, 0]}
      - {id: v3_cane5_0, shape: cylinder, radius: 0.006270255, length: 0.06, position: [0.020107064, 0.033772645, 0.586836216], orientation: [0.765295089, -0.274765905, 0.582088587, 0]}
      - {id: v3_cane5_1, shape: cylinder, radius: 0.005991577, length: 0.06, position: [0.072420635, 0.060616913, 0.598531306], orientation: [0.780539299, -0.303799542, 0.546318809, 0]}
      - {id: v3_cane5_2, shape: cylinder, radius: 0.005712899, length: 0.06, position: [0.124325214, 0.088669056, 0.609108748], orientation: [0.753026625, -0.305976205, 0.582519926, 0]}
      - {id: v3_cane5_3, shape: cylinder, radius: 0.005434221, length: 0.06, position: [0.177602271, 0.114510216, 0.618505019], orientation: [0.767825129, -0.260837748, 0.585156595, 0]}
      - {id: v3_cane5_4, shape: cylinder, radius: 0.005155543, length: 0.06, position: [0.231188895, 0.138881938, 0.630064007], orientation: [0.776591511, -0.26515559, 0.571487654, 0]}
      - {id: v3_cane5_5, shape: cylinder, radius: 0.004876865, length: 0.06, position: [0.285660533, 0.161603101, 0.640411067], orientation: [0.754557231, -0.228966699, 0.614994013, 0]}
      - {id: v3_cane5_6, shape: cylinder, radius: 0.004598187, length: 0.06, position: [0.340315829, 0.184733434, 0.648835034], orientation: [0.755673768, -0.281519727, 0.591357591, 0]}
      - {id: v3_cane5_7, shape: cylinder, radius: 0.004319509, length: 0.06, position: [0.393101489, 0.211977049, 0.65706463], orientation: [0.752407529, -0.320734652, 0.575336591, 0]}
      - {id: v3_cane5_8, shape: cylinder, radius: 0.004040831, length: 0.06, position: [0.443750606, 0.24258613, 0.66659357], orientation: [0.769869191, -0.34918683, 0.534200325, 0]}
      - {id: v3_cane5_9, shape: cylinder, radius: 0.003762153, length: 0.06, position: [0.493062395, 0.274250127, 0.679349681], orientation: [0.787339366, -0.328835459, 0.521501642, 0]}
      - {id: v3_cane6_0, shape: cylinder, radius: 0.00604789, length: 0.06, position: [0.022990678, 0.144607568, 0.570861294], orientation: [0.701583863, 0.113740902, 0.703450844, 0]}
      - {id: v3_cane6_1, shape: cylinder, radius: 0.005846294, length: 0.06, position: [0.081878928, 0.133348708, 0.571402299], orientation: [0.718885826, 0.150022265, 0.678746262, 0]}
      - {id: v3_cane6_2, shape: cylinder, radius: 0.005644697, length: 0.06, position: [0.14027767, 0.120246344, 0.57522383], orientation: [0.739523732, 0.149452733, 0.65632959, 0]}
      - {id: v3_cane6_3, shape: cylinder, radius: 0.005443101, length: 0.06, position: [0.198887636, 0.108657205, 0.580466014], orientation: [0.735169624, 0.112393761, 0.66850076, 0]}
      - {id: v3_cane6_4, shape: cylinder, radius: 0.005241505, length: 0.06, position: [0.257307626, 0.096673501, 0.58657649], orientation: [0.749244222, 0.156290724, 0.643588615, 0]}
      - {id: v3_cane6_5, shape: cylinder, radius: 0.005039908, length: 0.06, position: [0.3157606, 0.086266746, 0.594393771], orientation: [0.754268587, 0.074702825, 0.652302374, 0]}
      - {id: v3_cane6_6, shape: cylinder, radius: 0.004838312, length: 0.06, position: [0.374618182, 0.07850343, 0.603016673], orientation: [0.758151663, 0.096342994, 0.644921766, 0]}
      - {id: v3_cane6_7, shape: cylinder, radius: 0.004636716, length: 0.06, position: [0.432428005, 0.066360012, 0.612895253], orientation: [0.768016312, 0.168417908, 0.617888625, 0]}
      - {id: v3_cane6_8, shape: cylinder, radius: 0.004435119, length: 0.06, position: [0.488289432, 0.048313789, 0.624925522], orientation: [0.78144445, 0.219366435, 0.584142909, 0]}
      - {id: v3_cane6_9, shape: cylinder, radius: 0.004233523, length: 0.06, position: [0.54343429, 0.028364211, 0.637580517], orientation: [0.774765223, 0.207895604, 0.597091506, 0]}
      - {id: v3_cane6_10, shape: cylinder, radius: 0.004031927, length: 0.06, position: [0.599686221, 0.010518585, 0.648185965], orientation: [0.759273538, 0.179588537, 0.62550112, 0]}
      - {id: v3_cane6_11, shape: cylinder, radius: 0.00383033, length: 0.06, position: [0.656424671, -0.007509036, 0.655097987], orientation: [0.733964622, 0.223585056, 0.64133116, 0]}
      - {id: v3_cane6_12, shape: cylinder, radius: 0.003628734, length: 0.06, position: [0.713032767, -0.026861369, 0.659666831], orientation: [0.733105269, 0.216115421, 0.644864938, 0]}
      - {id: v3_cane7_0, shape: cylinder, radius: 0.006565697, length: 0.06, position: [0.021953361, 0.148344972, 0.57255179], orientation: [0.639516143, 0.190935117, 0.74468979, 0]}
      - {id: v3_cane7_1, shape: cylinder, radius: 0.006190514, length: 0.06, position: [0.0784146, 0.132312582, 0.560269123], orientation: [0.621536786, 0.233454252, 0.747790837, 0]}
      - {id: v3_cane7_2, shape: cylinder, radius: 0.005815332, length: 0.06, position: [0.1339912, 0.116551745, 0.544309606], orientation: [0.589660984, 0.199403082, 0.782648283, 0]}
      - {id: v3_cane7_3, shape: cylinder, radius: 0.005440149, length: 0.06, position: [0.190269521, 0.10434204, 0.527679929], orientation: [0.612485625, 0.140272438, 0.777936374, 0]}
      - {id: v3_cane7_4, shape: cylinder, radius: 0.005064966, length: 0.06, position: [0.246965887, 0.090960561, 0.513686665], orientation: [0.625811711, 0.219091148, 0.748571153, 0]}
      - {id: v3_cane7_5, shape: cylinder, radius: 0.004689784, length: 0.06, position: [0.302512039, 0.071512103, 0.502579581], orientation: [0.650570234, 0.28748804, 0.70292887, 0]}
      - {id: v3_cane7_6, shape: cylinder, radius: 0.004314601, length: 0.06, position: [0.356378323, 0.047243764, 0.492374971], orientation: [0.637715873, 0.340968707, 0.690694438, 0]}
      - {id: v3_cane7_7, shape: cylinder, radius: 0.003939418, length: 0.06, position: [0.408265336, 0.019700827, 0.480318964], orientation: [0.626406432, 0.385704506, 0.677382474, 0]}
  - name: vine_4
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v4_trunk, shape: cylinder, radius: 0.03, length: 0.80028245, position: [-0.419569169, -0.017270645, 0.543878123], orientation: [0.706437602, 0.018755035, 0.707526793, 0]}
      - {id: v4_cordonL1, shape: cylinder, radius: 0.018, length: 0.124746728, position: [-0.027239596, -0.089602989, 0.53852679], orientation: [0.680566459, 0.72709455, -0.090348271, 0]}
      - {id: v4_cordonL2, shape: cylinder, radius: 0.018, length: 0.123460995, position: [-0.034567559, -0.213061373, 0.534141886], orientation: [0.708305253, 0.705895412, 0.003916208, 0]}
      - {id: v4_cordonL3, shape: cylinder, radius: 0.018, length: 0.124944627, position: [-0.027906596, -0.336519757, 0.541588263], orientation: [0.746941247, 0.661434076, 0.067703299, 0]}
      - {id: v4_cordonR1, shape: cylinder, radius: 0.018, length: 0.151629237, position: [-0.024407805, 0.047763623, 0.544971717], orientation: [0.715684794, -0.696998697, -0.044588016, 0]}
      - {id: v4_cordonR2, shape: cylinder, radius: 0.018, length: 0.151605314, position: [-0.034145677, 0.199038464, 0.545811889], orientation: [0.702378238, -0.710315409, -0.046009024, 0]}
      - {id: v4_cordonR3, shape: cylinder, radius: 0.018, length: 0.153254484, position: [-0.026775036, 0.350313304, 0.545207625], orientation: [0.708978284, -0.696130374, 0.112926057, 0]}
      - {id: v4_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.039569169, 0, 0.543121124], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v4_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.280430831, 0, 0.573121124], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v4_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.530430831, 0, 0.573121124], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v4_cane0_0, shape: cylinder, radius: 0.006963355, length: 0.06, position: [0.029040186, -0.388911767, 0.552374584], orientation: [0.638771384, 0.186430155, 0.746468295, 0]}
      - {id: v4_cane0_1, shape: cylinder, radius: 0.006731243, length: 0.06, position: [0.086711107, -0.402819562, 0.543743063], orientation: [0.669412007, 0.168372162, 0.72355952, 0]}
      - {id: v4_cane0_2, shape: cylinder, radius: 0.006499131, length: 0.06, position: [0.145335519, -0.414509486, 0.539303234], orientation: [0.691296186, 0.118793808, 0.712739514, 0]}
      - {id: v4_cane0_3, shape: cylinder, radius: 0.006267019, length: 0.06, position: [0.204697541, -0.421352207, 0.535088694], orientation: [0.672210715, 0.047490537, 0.738835166, 0]}
      - {id: v4_cane0_4, shape: cylinder, radius: 0.006034908, length: 0.06, position: [0.2643297, -0.425204353, 0.529702305], orientation: [0.677022611, 0.047677559, 0.734416254, 0]}
      - {id: v4_cane0_5, shape: cylinder, radius: 0.005802796, length: 0.06, position: [0.324143838, -0.428005329, 0.526584584], orientation: [0.699770219, 0.020584101, 0.71407138, 0]}
      - {id: v4_cane0_6, shape: cylinder, radius: 0.005570684, length: 0.06, position: [0.384040517, -0.430629567, 0.527366626], orientation: [0.723433261, 0.040547153, 0.689202616, 0]}
      - {id: v4_cane0_7, shape: cylinder, radius: 0.005338572, length: 0.06, position: [0.443937982, -0.432490708, 0.527732067], orientation: [0.694791335, 0.002426439, 0.719207281, 0]}
      - {id: v4_cane0_8, shape: cylinder, radius: 0.00510646, length: 0.06, position: [0.503666608, -0.428770094, 0.527423289], orientation: [0.71562469, -0.089007701, 0.692790685, 0]}
      - {id: v4_cane0_9, shape: cylinder, radius: 0.004874348, length: 0.06, position: [0.563360707, -0.423360336, 0.527356188], orientation: [0.697683989, -0.037934841, 0.715400587, 0]}
      - {id: v4_cane0_10, shape: cylinder, radius: 0.004642237, length: 0.06, position: [0.623181243, -0.424492696, 0.527004903], orientation: [0.712307734, 0.063651154, 0.698975123, 0]}
      - {id: v4_cane0_11, shape: cylinder, radius: 0.004410125, length: 0.06, position: [0.682994947, -0.42556009, 0.52835851], orientation: [0.717758874, -0.038382413, 0.695233046, 0]}
      - {id: v4_cane0_12, shape: cylinder, radius: 0.004178013, length: 0.06, position: [0.742904293, -0.422866551, 0.528380149], orientation: [0.696550683, -0.024898403, 0.71707546, 0]}
      - {id: v4_cane1_0, shape: cylinder, radius: 0.004084287, length: 0.06, position: [0.029754663, -0.347143895, 0.565353014], orientation: [0.7361156, 0.131637456, 0.663931777, 0]}
      - {id: v4_cane1_1, shape: cylinder, radius: 0.003958617, length: 0.06, position: [0.088397627, -0.357982193, 0.571756669], orientation: [0.751572621, 0.11141693, 0.650172948, 0]}
      - {id: v4_cane1_2, shape: cylinder, radius: 0.003832946, length: 0.06, position: [0.147112528, -0.367278334, 0.579848335], orientation: [0.754983242, 0.094303768, 0.648927657, 0]}
      - {id: v4_cane1_3, shape: cylinder, radius: 0.003707276, length: 0.06, position: [0.205915097, -0.374084298, 0.589416606], orientation: [0.767770463, 0.055009899, 0.638359168, 0]}
      - {id: v4_cane1_4, shape: cylinder, radius: 0.003581606, length: 0.06, position: [0.264997352, -0.378888637, 0.59855495], orientation: [0.750222803, 0.050434786, 0.659258733, 0]}
      - {id: v4_cane1_5, shape: cylinder, radius: 0.003455935, length: 0.06, position: [0.323687198, -0.386751399, 0.607510456], orientation: [0.765783374, 0.121716824, 0.631475129, 0]}
      - {id: v4_cane1_6, shape: cylinder, radius: 0.003330265, length: 0.06, position: [0.381380441, -0.400627024, 0.61568147], orientation: [0.741457605, 0.186189594, 0.644650335, 0]}
      - {id: v4_cane1_7, shape: cylinder, radius: 0.003204594, length: 0.06, position: [0.439800515, -0.412718289, 0.619645646], orientation: [0.7185473, 0.088330142, 0.689846043, 0]}
      - {id: v4_cane1_8, shape: cylinder, radius: 0.003078924, length: 0.06, position: [0.499501299, -0.417307302, 0.621971423], orientation: [0.722808914, 0.018005006, 0.690813356, 0]}
      - {id: v4_cane1_9, shape: cylinder, radius: 0.002953254, length: 0.06, position: [0.559222762, -0.421663408, 0.624521448], orientation: [0.721143325, 0.082629328, 0.687840605, 0]}
      - {id: v4_cane1_10, shape: cylinder, radius: 0.002827583, length: 0.06, position: [0.618966193, -0.426275553, 0.625904829], orientation: [0.709231022, 0.024366506, 0.704554917, 0]}
      - {id: v4_cane1_11, shape: cylinder, radius: 0.002701913, length: 0.06, position: [0.678826589, -0.425867487, 0.628358145], orientation: [0.733403003, -0.032836748, 0.679000576, 0]}
      - {id: v4_cane1_12, shape: cylinder, radius: 0.002576243, length: 0.06, position: [0.738626161, -0.422300479, 0.631129077], orientation: [0.712953179, -0.049607141, 0.699454714, 0]}
      - {id: v4_cane1_13, shape: cylinder, radius: 0.002450572, length: 0.06, position: [0.798228884, -0.415871876, 0.630970259], orientation: [0.699321669, -0.102636345, 0.707400158, 0]}
      - {id: v4_cane2_0, shape: cylinder, radius: 0.005302381, length: 0.06, position: [0.029443075, -0.116989157, 0.534425429], orientation: [0.643425344, 0.145753073, 0.751505069, 0]}
      - {id: v4_cane2_1, shape: cylinder, radius: 0.00506672, length: 0.06, position: [0.087550287, -0.126525428, 0.523084627], orientation: [0.630071781, 0.103411423, 0.769620445, 0]}
      - {id: v4_cane2_2, shape: cylinder, radius: 0.004831058, length: 0.06, position: [0.145237247, -0.137654862, 0.511393244], orientation: [0.638868668, 0.188354769, 0.745901673, 0]}
      - {id: v4_cane2_3, shape: cylinder, radius: 0.004595397, length: 0.06, position: [0.203220648, -0.148507985, 0.501092254], orientation: [0.648200329, 0.093414671, 0.755718223, 0]}
      - {id: v4_cane2_4, shape: cylinder, radius: 0.004359735, length: 0.06, position: [0.261506531, -0.159356339, 0.492689706], orientation: [0.663169561, 0.181332929, 0.726171125, 0]}
      - {id: v4_cane2_5, shape: cylinder, radius: 0.004124074, length: 0.06, position: [0.319330199, -0.174300414, 0.487242305], orientation: [0.685139488, 0.188010515, 0.703730011, 0]}
      - {id: v4_cane2_6, shape: cylinder, radius: 0.003888413, length: 0.06, position: [0.377363199, -0.189293935, 0.48584583], orientation: [0.712256483, 0.16999297, 0.681023563, 0]}
      - {id: v4_cane2_7, shape: cylinder, radius: 0.003652751, length: 0.06, position: [0.436185747, -0.200533629, 0.485286393], orientation: [0.695245814, 0.095289525, 0.712427655, 0]}
      - {id: v4_cane2_8, shape: cylinder, radius: 0.00341709, length: 0.06, position: [0.495707348, -0.206277553, 0.481345555], orientation: [0.671530068, 0.043903343, 0.739675513, 0]}
      - {id: v4_cane2_9, shape: cylinder, radius: 0.003181429, length: 0.06, position: [0.55509203, -0.205400274, 0.47417029], orientation: [0.655331688, -0.067299858, 0.752337097, 0]}
      - {id: v4_cane3_0, shape: cylinder, radius: 0.005587256, length: 0.06, position: [0.027992857, -0.019655149, 0.548667091], orientation: [0.646019015, -0.277549457, 0.711073647, 0]}
      - {id: v4_cane3_1, shape: cylinder, radius: 0.005307894, length: 0.06, position: [0.08238, 0.004263667, 0.541022475], orientation: [0.674721543, -0.325089233, 0.662621936, 0]}
      - {id: v4_cane3_2, shape: cylinder, radius: 0.005028531, length: 0.06, position: [0.135768387, 0.030956318, 0.534979068], orientation: [0.666353805, -0.338458044, 0.664393527, 0]}
      - {id: v4_cane3_3, shape: cylinder, radius: 0.004749168, length: 0.06, position: [0.187368391, 0.06003477, 0.526011009], orientation: [0.637577402, -0.406394676, 0.654475686, 0]}
      - {id: v4_cane3_4, shape: cylinder, radius: 0.004469805, length: 0.06, position: [0.237258513, 0.092084751, 0.517247942], orientation: [0.668912514, -0.411202181, 0.619248589, 0]}
      - {id: v4_cane3_5, shape: cylinder, radius: 0.004190442, length: 0.06, position: [0.287510434, 0.124460436, 0.512365947], orientation: [0.686432419, -0.385378759, 0.616679614, 0]}
      - {id: v4_cane3_6, shape: cylinder, radius: 0.003911079, length: 0.06, position: [0.339510935, 0.15403325, 0.508486002], orientation: [0.681281718, -0.335167881, 0.650782384, 0]}
      - {id: v4_cane3_7, shape: cylinder, radius: 0.003631717, length: 0.06, position: [0.392472727, 0.181982718, 0.504875184], orientation: [0.689691897, -0.344328703, 0.636995158, 0]}
      - {id: v4_cane3_8, shape: cylinder, radius: 0.003352354, length: 0.06, position: [0.446080503, 0.208774783, 0.503881177], orientation: [0.712571623, -0.293379212, 0.63731493, 0]}
      - {id: v4_cane4_0, shape: cylinder, radius: 0.006798072, length: 0.06, position: [0.030353897, -0.025778794, 0.527497205], orientation: [0.726504919, -0.031000042, 0.686461653, 0]}
      - {id: v4_cane4_1, shape: cylinder, radius: 0.00657147, length: 0.06, position: [0.090135773, -0.022448838, 0.531295647], orientation: [0.731777268, -0.045065055, 0.680052329, 0]}
      - {id: v4_cane4_2, shape: cylinder, radius: 0.006344867, length: 0.06, position: [0.149459003, -0.015732289, 0.536491517], orientation: [0.742361012, -0.106369947, 0.661502503, 0]}
      - {id: v4_cane4_3, shape: cylinder, radius: 0.006118265, length: 0.06, position: [0.208261155, -0.004828648, 0.540689348], orientation: [0.720322135, -0.142661801, 0.678810454, 0]}
      - {id: v4_cane4_4, shape: cylinder, radius: 0.005891662, length: 0.06, position: [0.267352386, 0.005156832, 0.542193907], orientation: [0.711485767, -0.089477847, 0.696980429, 0]}
      - {id: v4_cane4_5, shape: cylinder, radius: 0.00566506, length: 0.06, position: [0.326510656, 0.014845178, 0.543525192], orientation: [0.718314753, -0.136166228, 0.682262907, 0]}
      - {id: v4_cane4_6, shape: cylinder, radius: 0.005438458, length: 0.06, position: [0.385362002, 0.026442563, 0.544200274], orientation: [0.703757969, -0.135671, 0.697365113, 0]}
      - {id: v4_cane4_7, shape: cylinder, radius: 0.005211855, length: 0.06, position: [0.443369437, 0.0411889, 0.542196079], orientation: [0.686528575, -0.218916949, 0.693364179, 0]}
      - {id: v4_cane4_8, shape: cylinder, radius: 0.004985253, length: 0.06, position: [0.500588073, 0.059056773, 0.54111084], orientation: [0.714556646, -0.206428904, 0.668427938, 0]}
      - {id: v4_cane4_9, shape: cylinder, radius: 0.00475865, length: 0.06, position: [0.557869601, 0.076886741, 0.541530303], orientation: [0.704556487, -0.21241871, 0.677110366, 0]}
      - {id: v4_cane4_10, shape: cylinder, radius: 0.004532048, length: 0.06, position: [0.613923168, 0.097739623, 0.538739078], orientation: [0.676076727, -0.292699094, 0.676200784, 0]}
      - {id: v4_cane4_11, shape: cylinder, radius: 0.004305446, length: 0.06, position: [0.669733517, 0.117895092, 0.531069769], orientation: [0.644281339, -0.214250252, 0.734165094, 0]}
      - {id: v4_cane4_12, shape: cylinder, radius: 0.004078843, length: 0.06, position: [0.727004467, 0.132089466, 0.520462916], orientation: [0.638843229, -0.154240449, 0.753716932, 0]}
      - {id: v4_cane5_0, shape: cylinder, radius: 0.004224795, length: 0.06, position: [0.028667586, 0.236697652, 0.540544262], orientation: [0.718020027, -0.234216623, 0.655431014, 0]}
      - {id: v4_cane5_1, shape: cylinder, radius: 0.003983378, length: 0.06, position: [0.086233425, 0.252943973, 0.542859001], orientation: [0.723205522, -0.141868089, 0.675904741, 0]}
      - {id: v4_cane5_2, shape: cylinder, radius: 0.003741962, length: 0.06, position: [0.144728993, 0.265525588, 0.547073844], orientation: [0.739743979, -0.144771432, 0.657130184, 0]}
      - {id: v4_cane5_3, shape: cylinder, radius: 0.003500545, length: 0.06, position: [0.202510888, 0.280095396, 0.553758177], orientation: [0.751122097, -0.180711415, 0.634948013, 0]}
      - {id: v4_cane5_4, shape: cylinder, radius: 0.003259128, length: 0.06, position: [0.259765865, 0.296585546, 0.560790423], orientation: [0.743652937, -0.18704895, 0.641866808, 0]}
      - {id: v4_cane5_5, shape: cylinder, radius: 0.003017711, length: 0.06, position: [0.317625744, 0.309343429, 0.569139629], orientation: [0.765593714, -0.096045564, 0.636114388, 0]}
      - {id: v4_cane5_6, shape: cylinder, radius: 0.002776294, length: 0.06, position: [0.376485056, 0.314216623, 0.578924666], orientation: [0.759572391, -0.010121519, 0.650344015, 0]}
      - {id: v4_cane5_7, shape: cylinder, radius: 0.002534877, length: 0.06, position: [0.435232632, 0.310985371, 0.589791166], orientation: [0.777276092, 0.079176799, 0.624157761, 0]}
  - name: vine_5
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v5_trunk, shape: cylinder, radius: 0.03, length: 0.800656453, position: [-0.412332302, -0.094501874, 0.596723931], orientation: [0.706483096, -0.028626006, 0.707150752, 0]}
      - {id: v5_cordonL1, shape: cylinder, radius: 0.018, length: 0.16813525, position: [-0.025816185, -0.161281602, 0.594926297], orientation: [0.702500343, 0.702467808, -0.114158865, 0]}
      - {id: v5_cordonL2, shape: cylinder, radius: 0.018, length: 0.166250187, position: [-0.035438914, -0.327225672, 0.597077085], orientation: [0.720766222, 0.692428883, 0.032222595, 0]}
      - {id: v5_cordonL3, shape: cylinder, radius: 0.018, length: 0.167189253, position: [-0.022202695, -0.493169742, 0.596343294], orientation: [0.690084502, 0.719152691, 0.081257541, 0]}
      - {id: v5_cordonR1, shape: cylinder, radius: 0.018, length: 0.158736311, position: [-0.021175887, 0.000434954, 0.600534182], orientation: [0.726946053, -0.682404498, -0.076639007, 0]}
      - {id: v5_cordonR2, shape: cylinder, radius: 0.018, length: 0.158403216, position: [-0.032978917, 0.157923996, 0.597085598], orientation: [0.670610684, -0.741286146, -0.027859666, 0]}
      - {id: v5_cordonR3, shape: cylinder, radius: 0.018, length: 0.160621696, position: [-0.02015447, 0.315413038, 0.589083259], orientation: [0.706941155, -0.693478298, 0.13900379, 0]}
      - {id: v5_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.032332302, 0, 0.596018045], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v5_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.287667698, 0, 0.626018045], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v5_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.537667698, 0, 0.626018045], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v5_cane0_0, shape: cylinder, radius: 0.006094828, length: 0.06, position: [0.037274031, -0.477490657, 0.588120539], orientation: [0.760002343, 0.029296692, 0.649259688, 0]}
      - {id: v5_cane0_1, shape: cylinder, radius: 0.005823946, length: 0.06, position: [0.096268333, -0.476784197, 0.598449133], orientation: [0.771063987, -0.044146645, 0.635225473, 0]}
      - {id: v5_cane0_2, shape: cylinder, radius: 0.005553065, length: 0.06, position: [0.154917432, -0.475497073, 0.610695388], orientation: [0.780746165, 0.016122801, 0.624640281, 0]}
      - {id: v5_cane0_3, shape: cylinder, radius: 0.005282184, length: 0.06, position: [0.213659038, -0.478730701, 0.622245135], orientation: [0.763499312, 0.054100899, 0.643538572, 0]}
      - {id: v5_cane0_4, shape: cylinder, radius: 0.005011303, length: 0.06, position: [0.27178872, -0.488123227, 0.632826118], orientation: [0.770336633, 0.149591858, 0.619841712, 0]}
      - {id: v5_cane0_5, shape: cylinder, radius: 0.004740422, length: 0.06, position: [0.329852587, -0.498655592, 0.643088095], orientation: [0.760009481, 0.079345494, 0.645050293, 0]}
      - {id: v5_cane0_6, shape: cylinder, radius: 0.00446954, length: 0.06, position: [0.387990956, -0.508595718, 0.6536595], orientation: [0.773676725, 0.136187949, 0.618770691, 0]}
      - {id: v5_cane0_7, shape: cylinder, radius: 0.004198659, length: 0.06, position: [0.445080359, -0.522840883, 0.665284534], orientation: [0.771475783, 0.171170593, 0.612801553, 0]}
      - {id: v5_cane0_8, shape: cylinder, radius: 0.003927778, length: 0.06, position: [0.50154964, -0.539206026, 0.677233824], orientation: [0.777161478, 0.181041424, 0.602697303, 0]}
      - {id: v5_cane0_9, shape: cylinder, radius: 0.003656897, length: 0.06, position: [0.556140517, -0.558906058, 0.691938912], orientation: [0.800690222, 0.234342108, 0.551342856, 0]}
      - {id: v5_cane1_0, shape: cylinder, radius: 0.005540237, length: 0.06, position: [0.035994536, -0.464784692, 0.614854482], orientation: [0.756415191, -0.195645255, 0.624146612, 0]}
      - {id: v5_cane1_1, shape: cylinder, radius: 0.005223652, length: 0.06, position: [0.09284726, -0.446965529, 0.621704935], orientation: [0.736213477, -0.202382882, 0.645779285, 0]}
      - {id: v5_cane1_2, shape: cylinder, radius: 0.004907067, length: 0.06, position: [0.149680286, -0.429219018, 0.628824245], orientation: [0.759371365, -0.193289069, 0.621284528, 0]}
      - {id: v5_cane1_3, shape: cylinder, radius: 0.004590482, length: 0.06, position: [0.207586818, -0.416247867, 0.635978964], orientation: [0.736614177, -0.094225266, 0.669717219, 0]}
      - {id: v5_cane1_4, shape: cylinder, radius: 0.004273897, length: 0.06, position: [0.266799471, -0.410188236, 0.64294669], orientation: [0.757316528, -0.041708025, 0.651714752, 0]}
      - {id: v5_cane1_5, shape: cylinder, radius: 0.003957312, length: 0.06, position: [0.32515102, -0.402149269, 0.653388697], orientation: [0.774922661, -0.132137832, 0.618089364, 0]}
      - {id: v5_cane1_6, shape: cylinder, radius: 0.003640727, length: 0.06, position: [0.383201601, -0.392198292, 0.664546853], orientation: [0.765156277, -0.082928181, 0.638481628, 0]}
      - {id: v5_cane1_7, shape: cylinder, radius: 0.003324142, length: 0.06, position: [0.441687015, -0.388924219, 0.676649285], orientation: [0.785011516, 0.011318466, 0.619377762, 0]}
      - {id: v5_cane2_0, shape: cylinder, radius: 0.006515789, length: 0.06, position: [0.03643014, -0.396192438, 0.593509505], orientation: [0.707062497, 0.201012701, 0.677979733, 0]}
      - {id: v5_cane2_1, shape: cylinder, radius: 0.006278851, length: 0.06, position: [0.094509111, -0.411086341, 0.593392618], orientation: [0.705772273, 0.150336267, 0.692303767, 0]}
      - {id: v5_cane2_2, shape: cylinder, radius: 0.006041913, length: 0.06, position: [0.153462673, -0.421627021, 0.591225255], orientation: [0.682468157, 0.101945902, 0.723770854, 0]}
      - {id: v5_cane2_3, shape: cylinder, radius: 0.005804975, length: 0.06, position: [0.212882359, -0.427791611, 0.586165508], orientation: [0.670751894, 0.049449492, 0.740031515, 0]}
      - {id: v5_cane2_4, shape: cylinder, radius: 0.005568038, length: 0.06, position: [0.27227162, -0.434513675, 0.582131765], orientation: [0.694883327, 0.113495388, 0.710109821, 0]}
      - {id: v5_cane2_5, shape: cylinder, radius: 0.0053311, length: 0.06, position: [0.331368671, -0.444341672, 0.579019247], orientation: [0.682101069, 0.124518069, 0.720578505, 0]}
      - {id: v5_cane2_6, shape: cylinder, radius: 0.005094162, length: 0.06, position: [0.390737313, -0.451204347, 0.574892375], orientation: [0.682610376, 0.043134411, 0.729508394, 0]}
      - {id: v5_cane2_7, shape: cylinder, radius: 0.004857224, length: 0.06, position: [0.450590492, -0.451764048, 0.573059298], orientation: [0.709571549, -0.028348994, 0.704062889, 0]}
      - {id: v5_cane2_8, shape: cylinder, radius: 0.004620287, length: 0.06, position: [0.510441036, -0.453208478, 0.572620041], orientation: [0.699419245, 0.06318024, 0.711913602, 0]}
      - {id: v5_cane2_9, shape: cylinder, radius: 0.004383349, length: 0.06, position: [0.570167692, -0.458839648, 0.572153292], orientation: [0.709248592, 0.0700225, 0.701472226, 0]}
      - {id: v5_cane2_10, shape: cylinder, radius: 0.004146411, length: 0.06, position: [0.629977404, -0.462313817, 0.573830861], orientation: [0.724517716, 0.011372326, 0.689162353, 0]}
      - {id: v5_cane2_11, shape: cylinder, radius: 0.003909473, length: 0.06, position: [0.689775067, -0.465708219, 0.576431539], orientation: [0.720012991, 0.067129226, 0.690706131, 0]}
      - {id: v5_cane3_0, shape: cylinder, radius: 0.005140503, length: 0.06, position: [0.03519303, -0.312424296, 0.580972612], orientation: [0.733701989, -0.265950312, 0.625261404, 0]}
      - {id: v5_cane3_1, shape: cylinder, radius: 0.004912037, length: 0.06, position: [0.091704407, -0.293203784, 0.585106615], orientation: [0.728410219, -0.17189983, 0.663226206, 0]}
      - {id: v5_cane3_2, shape: cylinder, radius: 0.00468357, length: 0.06, position: [0.149297798, -0.276657005, 0.586856532], orientation: [0.706104686, -0.213234765, 0.675238555, 0]}
      - {id: v5_cane3_3, shape: cylinder, radius: 0.004455103, length: 0.06, position: [0.207466711, -0.262720556, 0.588213582], orientation: [0.723901697, -0.112871793, 0.680607296, 0]}
      - {id: v5_cane3_4, shape: cylinder, radius: 0.004226636, length: 0.06, position: [0.265700917, -0.2490221, 0.588941012], orientation: [0.698634503, -0.209837211, 0.68401621, 0]}
      - {id: v5_cane3_5, shape: cylinder, radius: 0.003998169, length: 0.06, position: [0.322434441, -0.229616117, 0.588346568], orientation: [0.7085213, -0.24958111, 0.660080932, 0]}
      - {id: v5_cane3_6, shape: cylinder, radius: 0.003769702, length: 0.06, position: [0.37964474, -0.212083919, 0.586919167], orientation: [0.688627295, -0.167535872, 0.705495698, 0]}
      - {id: v5_cane3_7, shape: cylinder, radius: 0.003541236, length: 0.06, position: [0.436675845, -0.194445391, 0.582583886], orientation: [0.673452125, -0.265209191, 0.690019072, 0]}
      - {id: v5_cane3_8, shape: cylinder, radius: 0.003312769, length: 0.06, position: [0.492627704, -0.173609722, 0.576687335], orientation: [0.669467238, -0.251924861, 0.698818633, 0]}
      - {id: v5_cane3_9, shape: cylinder, radius: 0.003084302, length: 0.06, position: [0.547268424, -0.149708029, 0.571565495], orientation: [0.682971167, -0.336333553, 0.648405835, 0]}
      - {id: v5_cane4_0, shape: cylinder, radius: 0.005933433, length: 0.06, position: [0.033933777, -0.27624002, 0.576636237], orientation: [0.628297834, 0.346089585, 0.696752345, 0]}
      - {id: v5_cane4_1, shape: cylinder, radius: 0.005735652, length: 0.06, position: [0.0881563, -0.298868308, 0.565160994], orientation: [0.643418827, 0.248191036, 0.724163947, 0]}
      - {id: v5_cane4_2, shape: cylinder, radius: 0.005537871, length: 0.06, position: [0.144879182, -0.316216695, 0.556512194], orientation: [0.664729682, 0.194739305, 0.72125658, 0]}
      - {id: v5_cane4_3, shape: cylinder, radius: 0.005340089, length: 0.06, position: [0.202548456, -0.330104361, 0.547812329], orientation: [0.642757105, 0.1587102, 0.749449382, 0]}
      - {id: v5_cane4_4, shape: cylinder, radius: 0.005142308, length: 0.06, position: [0.259482285, -0.346429789, 0.53941816], orientation: [0.668551036, 0.25439846, 0.69879964, 0]}
      - {id: v5_cane4_5, shape: cylinder, radius: 0.004944527, length: 0.06, position: [0.316066761, -0.363825416, 0.530492167], orientation: [0.635824636, 0.18849344, 0.748463263, 0]}
      - {id: v5_cane4_6, shape: cylinder, radius: 0.004746746, length: 0.06, position: [0.372959434, -0.380066971, 0.520878609], orientation: [0.659925036, 0.228577188, 0.715717413, 0]}
      - {id: v5_cane4_7, shape: cylinder, radius: 0.004548965, length: 0.06, position: [0.428564287, -0.401405697, 0.514645134], orientation: [0.67868086, 0.30176426, 0.669574956, 0]}
      - {id: v5_cane4_8, shape: cylinder, radius: 0.004351184, length: 0.06, position: [0.482277961, -0.427353293, 0.50855054], orientation: [0.661676441, 0.344062881, 0.666186927, 0]}
      - {id: v5_cane4_9, shape: cylinder, radius: 0.004153403, length: 0.06, position: [0.535217934, -0.453962267, 0.499297973], orientation: [0.638729081, 0.337896936, 0.691267547, 0]}
      - {id: v5_cane4_10, shape: cylinder, radius: 0.003955622, length: 0.06, position: [0.58910227, -0.477781183, 0.488162813], orientation: [0.637525817, 0.28415685, 0.716111526, 0]}
      - {id: v5_cane4_11, shape: cylinder, radius: 0.003757841, length: 0.06, position: [0.6427869, -0.501813396, 0.47659444], orientation: [0.633051824, 0.346542815, 0.69220912, 0]}
      - {id: v5_cane4_12, shape: cylinder, radius: 0.00356006, length: 0.06, position: [0.69459954, -0.529560485, 0.464639077], orientation: [0.632447102, 0.384335566, 0.672530175, 0]}
      - {id: v5_cane5_0, shape: cylinder, radius: 0.006811654, length: 0.06, position: [0.036286236, -0.032356898, 0.592604535], orientation: [0.765068231, -0.161216354, 0.623441969, 0]}
      - {id: v5_cane5_1, shape: cylinder, radius: 0.006539188, length: 0.06, position: [0.093472064, -0.018831615, 0.604535827], orientation: [0.783278665, -0.130323811, 0.607857086, 0]}
      - {id: v5_cane5_2, shape: cylinder, radius: 0.006266722, length: 0.06, position: [0.149332141, -0.003903435, 0.620156675], orientation: [0.804252448, -0.182434194, 0.565593285, 0]}
      - {id: v5_cane5_3, shape: cylinder, radius: 0.005994256, length: 0.06, position: [0.205200952, 0.010697591, 0.636022782], orientation: [0.785883652, -0.12295367, 0.606027459, 0]}
      - {id: v5_cane5_4, shape: cylinder, radius: 0.00572179, length: 0.06, position: [0.262464621, 0.019874729, 0.65117883], orientation: [0.796861152, -0.070683614, 0.600013443, 0]}
      - {id: v5_cane5_5, shape: cylinder, radius: 0.005449324, length: 0.06, position: [0.319903395, 0.024725699, 0.667716534], orientation: [0.800400336, -0.030640262, 0.598682283, 0]}
      - {id: v5_cane5_6, shape: cylinder, radius: 0.005176857, length: 0.06, position: [0.37639123, 0.031210634, 0.686428258], orientation: [0.819281006, -0.101989159, 0.56424892, 0]}
      - {id: v5_cane5_7, shape: cylinder, radius: 0.004904391, length: 0.06, position: [0.431928218, 0.044364705, 0.704503773], orientation: [0.793748839, -0.170931563, 0.583733828, 0]}
      - {id: v5_cane5_8, shape: cylinder, radius: 0.004631925, length: 0.06, position: [0.488693719, 0.056498945, 0.719019206], orientation: [0.782231847, -0.085090633, 0.617149027, 0]}
      - {id: v5_cane5_9, shape: cylinder, radius: 0.004359459, length: 0.06, position: [0.546382197, 0.064479437, 0.73341871], orientation: [0.792530803, -0.083842298, 0.604040889, 0]}
      - {id: v5_cane5_10, shape: cylinder, radius: 0.004086993, length: 0.06, position: [0.60445788, 0.071956483, 0.746228869], orientation: [0.765112786, -0.07602778, 0.639392057, 0]}
  - name: vine_6
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v6_trunk, shape: cylinder, radius: 0.03, length: 0.800824381, position: [-0.456082978, 0.048777072, 0.584338628], orientation: [0.707213026, -0.03207072, 0.706272755, 0]}
      - {id: v6_cordonL1, shape: cylinder, radius: 0.018, length: 0.142268499, position: [-0.062879754, -0.00371057, 0.589183456], orientation: [0.730211118, 0.680081799, -0.0654253, 0]}
      - {id: v6_cordonL2, shape: cylinder, radius: 0.018, length: 0.142642847, position: [-0.076112491, -0.14501258, 0.58657587], orientation: [0.669774854, 0.739502262, -0.067365048, 0]}
      - {id: v6_cordonL3, shape: cylinder, radius: 0.018, length: 0.145431357, position: [-0.065627344, -0.286314589, 0.582355313], orientation: [0.722076942, 0.672785786, 0.161134029, 0]}
      - {id: v6_cordonR1, shape: cylinder, radius: 0.018, length: 0.139355129, position: [-0.067012949, 0.135744803, 0.585666297], orientation: [0.71320664, -0.69227345, -0.109971626, 0]}
      - {id: v6_cordonR2, shape: cylinder, radius: 0.018, length: 0.137639477, position: [-0.078042005, 0.273353539, 0.588324673], orientation: [0.714522465, -0.699611773, -0.001007516, 0]}
      - {id: v6_cordonR3, shape: cylinder, radius: 0.018, length: 0.139133766, position: [-0.069346146, 0.410962275, 0.584469203], orientation: [0.679603078, -0.727659382, 0.093013332, 0]}
      - {id: v6_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.076082978, 0, 0.584458964], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v6_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.243917022, 0, 0.614458964], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v6_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.493917022, 0, 0.614458964], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v6_cane0_0, shape: cylinder, radius: 0.005169554, length: 0.06, position: [-0.006678161, -0.295218191, 0.565757689], orientation: [0.721646465, 0.134277395, 0.6791141, 0]}
      - {id: v6_cane0_1, shape: cylinder, radius: 0.005010491, length: 0.06, position: [0.052563265, -0.303863789, 0.568330428], orientation: [0.722568586, 0.065312124, 0.688207065, 0]}
      - {id: v6_cane0_2, shape: cylinder, radius: 0.004851427, length: 0.06, position: [0.11187495, -0.311371928, 0.572714419], orientation: [0.74226758, 0.105006809, 0.66182506, 0]}
      - {id: v6_cane0_3, shape: cylinder, radius: 0.004692364, length: 0.06, position: [0.170375331, -0.323262638, 0.578114782], orientation: [0.734196765, 0.163764489, 0.658890205, 0]}
      - {id: v6_cane0_4, shape: cylinder, radius: 0.004533301, length: 0.06, position: [0.227650668, -0.339508523, 0.584969999], orientation: [0.758425157, 0.198476267, 0.620804682, 0]}
      - {id: v6_cane0_5, shape: cylinder, radius: 0.004374238, length: 0.06, position: [0.283442853, -0.359741261, 0.593478523], orientation: [0.752728381, 0.248008319, 0.609829368, 0]}
      - {id: v6_cane0_6, shape: cylinder, radius: 0.004215175, length: 0.06, position: [0.338825447, -0.381756988, 0.600294264], orientation: [0.739591558, 0.243710027, 0.627383256, 0]}
      - {id: v6_cane0_7, shape: cylinder, radius: 0.004056112, length: 0.06, position: [0.395766213, -0.398991742, 0.60657156], orientation: [0.746743548, 0.143288857, 0.649493939, 0]}
      - {id: v6_cane0_8, shape: cylinder, radius: 0.003897048, length: 0.06, position: [0.454488806, -0.409305409, 0.612742152], orientation: [0.73838829, 0.087886587, 0.668624469, 0]}
      - {id: v6_cane0_9, shape: cylinder, radius: 0.003737985, length: 0.06, position: [0.513904824, -0.413610189, 0.618942814], orientation: [0.747079048, 0.009171585, 0.664671933, 0]}
      - {id: v6_cane0_10, shape: cylinder, radius: 0.003578922, length: 0.06, position: [0.573081962, -0.411951439, 0.62811657], orientation: [0.771212568, -0.0447318, 0.635004127, 0]}
      - {id: v6_cane0_11, shape: cylinder, radius: 0.003419859, length: 0.06, position: [0.631612256, -0.403653398, 0.637218513], orientation: [0.746277576, -0.139094301, 0.650939747, 0]}
      - {id: v6_cane0_12, shape: cylinder, radius: 0.003260796, length: 0.06, position: [0.690547235, -0.395716535, 0.643756982], orientation: [0.742996822, -0.038328702, 0.668196553, 0]}
      - {id: v6_cane0_13, shape: cylinder, radius: 0.003101732, length: 0.06, position: [0.750007879, -0.394392145, 0.651283158], orientation: [0.757226507, 0.008458429, 0.653097597, 0]}
      - {id: v6_cane1_0, shape: cylinder, radius: 0.006521445, length: 0.06, position: [-0.006623544, -0.224979532, 0.572495996], orientation: [0.64952945, 0.081856376, 0.755917341, 0]}
      - {id: v6_cane1_1, shape: cylinder, radius: 0.006231603, length: 0.06, position: [0.052607833, -0.22712702, 0.564267495], orientation: [0.664055583, -0.02616747, 0.747225165, 0]}
      - {id: v6_cane1_2, shape: cylinder, radius: 0.005941761, length: 0.06, position: [0.112212715, -0.224085609, 0.5582761], orientation: [0.677623487, -0.049162293, 0.733763912, 0]}
      - {id: v6_cane1_3, shape: cylinder, radius: 0.005651919, length: 0.06, position: [0.171809725, -0.219544393, 0.553063126], orientation: [0.673753297, -0.062891584, 0.736275182, 0]}
      - {id: v6_cane1_4, shape: cylinder, radius: 0.005362077, length: 0.06, position: [0.231517766, -0.215286572, 0.549654827], orientation: [0.699465169, -0.040874479, 0.713496849, 0]}
      - {id: v6_cane1_5, shape: cylinder, radius: 0.005072235, length: 0.06, position: [0.291119437, -0.209144105, 0.549916622], orientation: [0.717712847, -0.1028046, 0.688708562, 0]}
      - {id: v6_cane1_6, shape: cylinder, radius: 0.004782393, length: 0.06, position: [0.350506482, -0.201889174, 0.55368149], orientation: [0.740024366, -0.063688887, 0.669557812, 0]}
      - {id: v6_cane1_7, shape: cylinder, radius: 0.004492551, length: 0.06, position: [0.410201995, -0.19890243, 0.557955122], orientation: [0.723595975, -0.003659127, 0.690214079, 0]}
      - {id: v6_cane1_8, shape: cylinder, radius: 0.004202709, length: 0.06, position: [0.469947979, -0.202256641, 0.558464567], orientation: [0.69634734, 0.084083374, 0.71276249, 0]}
      - {id: v6_cane1_9, shape: cylinder, radius: 0.003912867, length: 0.06, position: [0.529548013, -0.208871133, 0.558624284], orientation: [0.719557032, 0.071836291, 0.690707771, 0]}
      - {id: v6_cane2_0, shape: cylinder, radius: 0.005046388, length: 0.06, position: [-0.007339676, -0.180147315, 0.57196209], orientation: [0.784090516, -0.109173605, 0.610969055, 0]}
      - {id: v6_cane2_1, shape: cylinder, radius: 0.004844532, length: 0.06, position: [0.049683105, -0.166375642, 0.583919319], orientation: [0.764518941, -0.188256809, 0.616498308, 0]}
      - {id: v6_cane2_2, shape: cylinder, radius: 0.004642677, length: 0.06, position: [0.10614449, -0.14843258, 0.593364784], orientation: [0.756924844, -0.204941275, 0.620535135, 0]}
      - {id: v6_cane2_3, shape: cylinder, radius: 0.004440821, length: 0.06, position: [0.16196399, -0.129196017, 0.603870937], orientation: [0.775994415, -0.213254421, 0.593595165, 0]}
      - {id: v6_cane2_4, shape: cylinder, radius: 0.004238966, length: 0.06, position: [0.216916613, -0.108459685, 0.616091284], orientation: [0.775567602, -0.232244477, 0.586990117, 0]}
      - {id: v6_cane2_5, shape: cylinder, radius: 0.00403711, length: 0.06, position: [0.271298434, -0.085819832, 0.627414085], orientation: [0.766295149, -0.257354617, 0.588693763, 0]}
      - {id: v6_cane2_6, shape: cylinder, radius: 0.003835255, length: 0.06, position: [0.326227849, -0.06424245, 0.638005027], orientation: [0.767663624, -0.211568491, 0.604922585, 0]}
      - {id: v6_cane2_7, shape: cylinder, radius: 0.003633399, length: 0.06, position: [0.380941926, -0.042625849, 0.649532745], orientation: [0.776415611, -0.254841924, 0.576397774, 0]}
      - {id: v6_cane2_8, shape: cylinder, radius: 0.003431544, length: 0.06, position: [0.433565273, -0.017392464, 0.663270203], orientation: [0.791287831, -0.281431309, 0.542825927, 0]}
      - {id: v6_cane2_9, shape: cylinder, radius: 0.003229688, length: 0.06, position: [0.485985817, 0.006465712, 0.679764254], orientation: [0.805459133, -0.217196742, 0.55141741, 0]}
      - {id: v6_cane2_10, shape: cylinder, radius: 0.003027833, length: 0.06, position: [0.538371657, 0.029033791, 0.698275327], orientation: [0.812252096, -0.247695943, 0.528103448, 0]}
      - {id: v6_cane3_0, shape: cylinder, radius: 0.005937014, length: 0.06, position: [-0.007928403, -0.182026305, 0.582741099], orientation: [0.699038296, 0.246460998, 0.671269274, 0]}
      - {id: v6_cane3_1, shape: cylinder, radius: 0.005767385, length: 0.06, position: [0.04914075, -0.20026433, 0.580826156], orientation: [0.692408663, 0.190178729, 0.695990154, 0]}
      - {id: v6_cane3_2, shape: cylinder, radius: 0.005597756, length: 0.06, position: [0.106810391, -0.216638662, 0.578431372], orientation: [0.693294435, 0.203700091, 0.691266301, 0]}
      - {id: v6_cane3_3, shape: cylinder, radius: 0.005428127, length: 0.06, position: [0.164833113, -0.230841368, 0.574018131], orientation: [0.667674181, 0.143015296, 0.730587307, 0]}
      - {id: v6_cane3_4, shape: cylinder, radius: 0.005258499, length: 0.06, position: [0.22316349, -0.24302537, 0.567064844], orientation: [0.662059711, 0.162491513, 0.731623843, 0]}
      - {id: v6_cane3_5, shape: cylinder, radius: 0.00508887, length: 0.06, position: [0.280952109, -0.257701148, 0.560673995], orientation: [0.674657533, 0.203091513, 0.709641494, 0]}
      - {id: v6_cane3_6, shape: cylinder, radius: 0.004919241, length: 0.06, position: [0.33783886, -0.275656073, 0.554488368], orientation: [0.664637819, 0.24409012, 0.706170364, 0]}
      - {id: v6_cane3_7, shape: cylinder, radius: 0.004749612, length: 0.06, position: [0.394353486, -0.294629567, 0.547722928], orientation: [0.66745729, 0.230716441, 0.708004725, 0]}
      - {id: v6_cane3_8, shape: cylinder, radius: 0.004579983, length: 0.06, position: [0.450820306, -0.31314496, 0.53959321], orientation: [0.647306322, 0.238830553, 0.723847009, 0]}
      - {id: v6_cane3_9, shape: cylinder, radius: 0.004410354, length: 0.06, position: [0.508336507, -0.327745436, 0.532068557], orientation: [0.674969361, 0.13147965, 0.726036819, 0]}
      - {id: v6_cane3_10, shape: cylinder, radius: 0.004240725, length: 0.06, position: [0.567157805, -0.338700646, 0.527709417], orientation: [0.686850801, 0.136626602, 0.713841123, 0]}
      - {id: v6_cane3_11, shape: cylinder, radius: 0.004071096, length: 0.06, position: [0.626369288, -0.346527954, 0.523271015], orientation: [0.673990066, 0.054322826, 0.736740403, 0]}
      - {id: v6_cane3_12, shape: cylinder, radius: 0.003901467, length: 0.06, position: [0.685935616, -0.348042042, 0.516906925], orientation: [0.663075588, -0.017159809, 0.748355734, 0]}
      - {id: v6_cane3_13, shape: cylinder, radius: 0.003731838, length: 0.06, position: [0.745470269, -0.344711773, 0.510597563], orientation: [0.674666384, -0.0654045, 0.735219369, 0]}
      - {id: v6_cane3_14, shape: cylinder, radius: 0.003562209, length: 0.06, position: [0.804993029, -0.340025605, 0.504726619], orientation: [0.668562785, -0.050820339, 0.741917176, 0]}
      - {id: v6_cane4_0, shape: cylinder, radius: 0.004488068, length: 0.06, position: [-0.006275356, 0.014598434, 0.597169302], orientation: [0.666167381, 0.008907844, 0.745749067, 0]}
      - {id: v6_cane4_1, shape: cylinder, radius: 0.004288598, length: 0.06, position: [0.053258937, 0.015993436, 0.590154771], orientation: [0.662806279, -0.04403118, 0.747495212, 0]}
      - {id: v6_cane4_2, shape: cylinder, radius: 0.004089129, length: 0.06, position: [0.112539558, 0.020459905, 0.582132798], orientation: [0.653443403, -0.069259278, 0.753800286, 0]}
      - {id: v6_cane4_3, shape: cylinder, radius: 0.003889659, length: 0.06, position: [0.171643887, 0.022542318, 0.572616499], orientation: [0.64374431, 0.016388716, 0.765065143, 0]}
      - {id: v6_cane4_4, shape: cylinder, radius: 0.003690189, length: 0.06, position: [0.230809396, 0.021936627, 0.562690977], orientation: [0.648203601, -0.000702389, 0.761466742, 0]}
      - {id: v6_cane4_5, shape: cylinder, radius: 0.003490719, length: 0.06, position: [0.290190409, 0.023068492, 0.554327235], orientation: [0.663653819, -0.027739068, 0.747525353, 0]}
      - {id: v6_cane4_6, shape: cylinder, radius: 0.00329125, length: 0.06, position: [0.349710936, 0.027256942, 0.548483904], orientation: [0.679834352, -0.07560422, 0.729458194, 0]}
      - {id: v6_cane4_7, shape: cylinder, radius: 0.00309178, length: 0.06, position: [0.408684971, 0.037128871, 0.545827284], orientation: [0.7025299, -0.161037724, 0.693194483, 0]}
      - {id: v6_cane4_8, shape: cylinder, radius: 0.00289231, length: 0.06, position: [0.467770782, 0.046713551, 0.545020949], orientation: [0.702148723, -0.066383143, 0.708929086, 0]}
      - {id: v6_cane4_9, shape: cylinder, radius: 0.002692841, length: 0.06, position: [0.527534138, 0.0511413, 0.546475923], orientation: [0.728859889, -0.037297951, 0.683646199, 0]}
      - {id: v6_cane5_0, shape: cylinder, radius: 0.006568743, length: 0.06, position: [-0.006460456, 0.137751636, 0.583006321], orientation: [0.667810669, 0.086444546, 0.739294428, 0]}
      - {id: v6_cane5_1, shape: cylinder, radius: 0.006193386, length: 0.06, position: [0.052362762, 0.127655916, 0.577938144], orientation: [0.685243966, 0.161305194, 0.710226261, 0]}
      - {id: v6_cane5_2, shape: cylinder, radius: 0.005818029, length: 0.06, position: [0.110841977, 0.114677989, 0.574531335], orientation: [0.688230019, 0.15367736, 0.709029414, 0]}
      - {id: v6_cane5_3, shape: cylinder, radius: 0.005442673, length: 0.06, position: [0.169449554, 0.10202425, 0.573084686], orientation: [0.70868091, 0.148346422, 0.689756991, 0]}
      - {id: v6_cane5_4, shape: cylinder, radius: 0.005067316, length: 0.06, position: [0.227663245, 0.087669472, 0.572256987], orientation: [0.695684113, 0.192782918, 0.691995925, 0]}
      - {id: v6_cane5_5, shape: cylinder, radius: 0.004691959, length: 0.06, position: [0.286128843, 0.074829777, 0.569882677], orientation: [0.690254864, 0.115723791, 0.714252215, 0]}
      - {id: v6_cane5_6, shape: cylinder, radius: 0.004316602, length: 0.06, position: [0.345646697, 0.068930254, 0.566870532], orientation: [0.688001317, 0.026811693, 0.725213983, 0]}
      - {id: v6_cane5_7, shape: cylinder, radius: 0.003941246, length: 0.06, position: [0.404869285, 0.062521184, 0.561498514], orientation: [0.661150925, 0.133662891, 0.738250422, 0]}
      - {id: v6_cane6_0, shape: cylinder, radius: 0.006311088, length: 0.06, position: [-0.010817412, 0.152151824, 0.578153799], orientation: [0.635518029, 0.396334627, 0.66259769, 0]}
      - {id: v6_cane6_1, shape: cylinder, radius: 0.005950454, length: 0.06, position: [0.038480615, 0.120549188, 0.565278918], orientation: [0.617685592, 0.444939628, 0.648454499, 0]}
      - {id: v6_cane6_2, shape: cylinder, radius: 0.005589821, length: 0.06, position: [0.085075127, 0.08478786, 0.55374742], orientation: [0.652895765, 0.491945831, 0.575948279, 0]}
      - {id: v6_cane6_3, shape: cylinder, radius: 0.005229187, length: 0.06, position: [0.128778737, 0.045105661, 0.543287884], orientation: [0.631982216, 0.53827563, 0.557546253, 0]}
      - {id: v6_cane6_4, shape: cylinder, radius: 0.004868554, length: 0.06, position: [0.172668695, 0.005656955, 0.532772029], orientation: [0.652176523, 0.486521364, 0.581345633, 0]}
      - {id: v6_cane6_5, shape: cylinder, radius: 0.00450792, length: 0.06, position: [0.219001109, -0.031665475, 0.525214905], orientation: [0.669860968, 0.454934232, 0.586788827, 0]}
      - {id: v6_cane6_6, shape: cylinder, radius: 0.004147286, length: 0.06, position: [0.26703696, -0.066778425, 0.517788811], orientation: [0.65384865, 0.428957301, 0.623279694, 0]}
      - {id: v6_cane6_7, shape: cylinder, radius: 0.003786653, length: 0.06, position: [0.315334994, -0.10095443, 0.507924549], orientation: [0.638809498, 0.452602752, 0.622152051, 0]}
  - name: vine_7
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v7_trunk, shape: cylinder, radius: 0.03, length: 0.80052927, position: [-0.468658832, 0.051050979, 0.547849018], orientation: [0.697338461, 0.017103589, 0.716537884, 0]}
      - {id: v7_cordonL1, shape: cylinder, radius: 0.018, length: 0.119033977, position: [-0.079224652, -0.01700961, 0.539493522], orientation: [0.722543782, 0.680322609, -0.122847995, 0]}
      - {id: v7_cordonL2, shape: cylinder, radius: 0.018, length: 0.11770612, position: [-0.087778093, -0.134034977, 0.536128978], orientation: [0.670147177, 0.741789668, 0.025511758, 0]}
      - {id: v7_cordonL3, shape: cylinder, radius: 0.018, length: 0.118225344, position: [-0.077417877, -0.251060344, 0.529195375], orientation: [0.701449826, 0.705574408, 0.100662291, 0]}
      - {id: v7_cordonR1, shape: cylinder, radius: 0.018, length: 0.147617414, position: [-0.074828563, 0.114982742, 0.533641913], orientation: [0.691488091, -0.719854777, -0.060442704, 0]}
      - {id: v7_cordonR2, shape: cylinder, radius: 0.018, length: 0.147007692, position: [-0.082870202, 0.261942079, 0.530194537], orientation: [0.706034356, -0.707947896, -0.01803511, 0]}
      - {id: v7_cordonR3, shape: cylinder, radius: 0.018, length: 0.14892207, position: [-0.073122974, 0.408901416, 0.533162314], orientation: [0.72209722, -0.683301621, 0.108048596, 0]}
      - {id: v7_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.088658832, 0, 0.5368665], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v7_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.231341168, 0, 0.5668665], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v7_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.481341168, 0, 0.5668665], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v7_cane0_0, shape: cylinder, radius: 0.006279934, length: 0.06, position: [-0.019480743, -0.241781913, 0.538106508], orientation: [0.713557124, -0.162389804, 0.681517265, 0]}
      - {id: v7_cane0_1, shape: cylinder, radius: 0.006000826, length: 0.06, position: [0.038799891, -0.227579757, 0.539351962], orientation: [0.715257859, -0.168929562, 0.678136416, 0]}
      - {id: v7_cane0_2, shape: cylinder, radius: 0.005721718, length: 0.06, position: [0.097643588, -0.216735581, 0.541642445], orientation: [0.725658955, -0.082556779, 0.683083786, 0]}
      - {id: v7_cane0_3, shape: cylinder, radius: 0.00544261, length: 0.06, position: [0.156709871, -0.207140734, 0.545245356], orientation: [0.730388655, -0.136921702, 0.669167288, 0]}
      - {id: v7_cane0_4, shape: cylinder, radius: 0.005163501, length: 0.06, position: [0.215777449, -0.197221287, 0.547419743], orientation: [0.709064309, -0.092118655, 0.699100822, 0]}
      - {id: v7_cane0_5, shape: cylinder, radius: 0.004884393, length: 0.06, position: [0.275515233, -0.192844985, 0.547851999], orientation: [0.71023382, -0.010729302, 0.703884084, 0]}
      - {id: v7_cane0_6, shape: cylinder, radius: 0.004605285, length: 0.06, position: [0.335404906, -0.19488522, 0.54842026], orientation: [0.710660918, 0.058571136, 0.701092349, 0]}
      - {id: v7_cane0_7, shape: cylinder, radius: 0.004326177, length: 0.06, position: [0.395183192, -0.197159495, 0.551349326], orientation: [0.737413598, -0.005044148, 0.67542264, 0]}
      - {id: v7_cane0_8, shape: cylinder, radius: 0.004047069, length: 0.06, position: [0.454987709, -0.197249816, 0.556135077], orientation: [0.732109083, 0.007136877, 0.681150024, 0]}
      - {id: v7_cane0_9, shape: cylinder, radius: 0.003767961, length: 0.06, position: [0.514535528, -0.200717283, 0.561798165], orientation: [0.747262394, 0.070344951, 0.660795356, 0]}
      - {id: v7_cane1_0, shape: cylinder, radius: 0.004766798, length: 0.06, position: [-0.019607718, -0.094073048, 0.529326076], orientation: [0.622675781, -0.08735959, 0.777588049, 0]}
      - {id: v7_cane1_1, shape: cylinder, radius: 0.004630603, length: 0.06, position: [0.038348386, -0.087241412, 0.515394294], orientation: [0.616505077, -0.096453215, 0.781420672, 0]}
      - {id: v7_cane1_2, shape: cylinder, radius: 0.004494409, length: 0.06, position: [0.096258395, -0.077797687, 0.503281416], orientation: [0.646560278, -0.151465426, 0.747675084, 0]}
      - {id: v7_cane1_3, shape: cylinder, radius: 0.004358215, length: 0.06, position: [0.154225184, -0.065251248, 0.494274843], orientation: [0.657153142, -0.169177894, 0.734526098, 0]}
      - {id: v7_cane1_4, shape: cylinder, radius: 0.004222021, length: 0.06, position: [0.21190568, -0.05026847, 0.487707663], orientation: [0.677271544, -0.204551919, 0.706726091, 0]}
      - {id: v7_cane1_5, shape: cylinder, radius: 0.004085827, length: 0.06, position: [0.269827069, -0.03583443, 0.482110478], orientation: [0.669340594, -0.152433794, 0.727149989, 0]}
      - {id: v7_cane1_6, shape: cylinder, radius: 0.003949632, length: 0.06, position: [0.327624019, -0.021235259, 0.475750982], orientation: [0.667826002, -0.211566189, 0.713616268, 0]}
      - {id: v7_cane1_7, shape: cylinder, radius: 0.003813438, length: 0.06, position: [0.385068563, -0.005497627, 0.468643775], orientation: [0.659965897, -0.183349549, 0.728579411, 0]}
      - {id: v7_cane1_8, shape: cylinder, radius: 0.003677244, length: 0.06, position: [0.442239665, 0.011559941, 0.46338337], orientation: [0.690486497, -0.236483051, 0.683596493, 0]}
      - {id: v7_cane1_9, shape: cylinder, radius: 0.00354105, length: 0.06, position: [0.497143009, 0.035081023, 0.459747168], orientation: [0.680165449, -0.336285352, 0.65137326, 0]}
      - {id: v7_cane1_10, shape: cylinder, radius: 0.003404855, length: 0.06, position: [0.550929778, 0.060847695, 0.453645103], orientation: [0.660055966, -0.304087648, 0.686918353, 0]}
      - {id: v7_cane1_11, shape: cylinder, radius: 0.003268661, length: 0.06, position: [0.604874924, 0.086121126, 0.446642515], orientation: [0.66904134, -0.329589472, 0.666148981, 0]}
      - {id: v7_cane1_12, shape: cylinder, radius: 0.003132467, length: 0.06, position: [0.65850709, 0.112590842, 0.442241522], orientation: [0.692122678, -0.318806136, 0.647556057, 0]}
      - {id: v7_cane1_13, shape: cylinder, radius: 0.002996273, length: 0.06, position: [0.714001089, 0.134609602, 0.4387917], orientation: [0.6807857, -0.214937486, 0.700237608, 0]}
      - {id: v7_cane1_14, shape: cylinder, radius: 0.002860079, length: 0.06, position: [0.770750003, 0.153702983, 0.435409691], orientation: [0.692938679, -0.248069062, 0.676976903, 0]}
      - {id: v7_cane2_0, shape: cylinder, radius: 0.005082541, length: 0.06, position: [-0.019207596, -0.092997536, 0.54671146], orientation: [0.661321495, -0.108377267, 0.742231937, 0]}
      - {id: v7_cane2_1, shape: cylinder, radius: 0.004897721, length: 0.06, position: [0.039597377, -0.086099027, 0.537330165], orientation: [0.637415858, -0.067935142, 0.767519277, 0]}
      - {id: v7_cane2_2, shape: cylinder, radius: 0.004712902, length: 0.06, position: [0.097990715, -0.080533203, 0.524787507], orientation: [0.620206996, -0.079748868, 0.780373885, 0]}
      - {id: v7_cane2_3, shape: cylinder, radius: 0.004528082, length: 0.06, position: [0.156102476, -0.075644187, 0.510717235], orientation: [0.61712134, -0.051890595, 0.785155156, 0]}
      - {id: v7_cane2_4, shape: cylinder, radius: 0.004343262, length: 0.06, position: [0.214364175, -0.073868909, 0.496643003], orientation: [0.620153785, 0.003926178, 0.784470438, 0]}
      - {id: v7_cane2_5, shape: cylinder, radius: 0.004158443, length: 0.06, position: [0.272442301, -0.072729087, 0.48173121], orientation: [0.605705697, -0.035383304, 0.794901648, 0]}
      - {id: v7_cane2_6, shape: cylinder, radius: 0.003973623, length: 0.06, position: [0.330546028, -0.069833506, 0.467119428], orientation: [0.62417219, -0.04298143, 0.78010363, 0]}
      - {id: v7_cane2_7, shape: cylinder, radius: 0.003788803, length: 0.06, position: [0.388906728, -0.063356446, 0.455313687], orientation: [0.643153732, -0.126133427, 0.755277191, 0]}
      - {id: v7_cane2_8, shape: cylinder, radius: 0.003603984, length: 0.06, position: [0.447196412, -0.054319093, 0.444367817], orientation: [0.635548664, -0.109353345, 0.764277268, 0]}
      - {id: v7_cane2_9, shape: cylinder, radius: 0.003419164, length: 0.06, position: [0.505798921, -0.047226576, 0.433738757], orientation: [0.647245621, -0.075256198, 0.758557586, 0]}
      - {id: v7_cane2_10, shape: cylinder, radius: 0.003234344, length: 0.06, position: [0.564793095, -0.040175852, 0.425619324], orientation: [0.667644535, -0.103053063, 0.737313259, 0]}
      - {id: v7_cane2_11, shape: cylinder, radius: 0.003049525, length: 0.06, position: [0.624089293, -0.034820742, 0.418784784], orientation: [0.663582538, -0.03081609, 0.747468115, 0]}
      - {id: v7_cane3_0, shape: cylinder, radius: 0.005432132, length: 0.06, position: [-0.018704002, -0.062856238, 0.529096522], orientation: [0.712193908, -0.037152743, 0.700998938, 0]}
      - {id: v7_cane3_1, shape: cylinder, radius: 0.00525106, length: 0.06, position: [0.041180715, -0.05925439, 0.529910103], orientation: [0.711575382, -0.047178208, 0.701024031, 0]}
      - {id: v7_cane3_2, shape: cylinder, radius: 0.005069989, length: 0.06, position: [0.100651595, -0.052101673, 0.531252692], orientation: [0.718357118, -0.119217988, 0.685383193, 0]}
      - {id: v7_cane3_3, shape: cylinder, radius: 0.004888918, length: 0.06, position: [0.160114369, -0.04481571, 0.531940412], orientation: [0.703864374, -0.050850169, 0.708511964, 0]}
      - {id: v7_cane3_4, shape: cylinder, radius: 0.004707847, length: 0.06, position: [0.219933929, -0.044604587, 0.533206429], orientation: [0.725034636, 0.044512228, 0.687272463, 0]}
      - {id: v7_cane3_5, shape: cylinder, radius: 0.004526776, length: 0.06, position: [0.279516009, -0.049513551, 0.537910178], orientation: [0.743451808, 0.066639356, 0.665461198, 0]}
      - {id: v7_cane3_6, shape: cylinder, radius: 0.004345705, length: 0.06, position: [0.338887841, -0.054250554, 0.54501515], orientation: [0.752127399, 0.039098306, 0.657856898, 0]}
      - {id: v7_cane3_7, shape: cylinder, radius: 0.004164634, length: 0.06, position: [0.3984555, -0.05562863, 0.55160806], orientation: [0.737689779, -0.008728563, 0.675083404, 0]}
      - {id: v7_cane3_8, shape: cylinder, radius: 0.003983563, length: 0.06, position: [0.45798607, -0.051645687, 0.55707272], orientation: [0.739521095, -0.081057078, 0.668235214, 0]}
      - {id: v7_cane3_9, shape: cylinder, radius: 0.003802492, length: 0.06, position: [0.517584417, -0.046523766, 0.560778627], orientation: [0.717546976, -0.035428943, 0.695608458, 0]}
      - {id: v7_cane3_10, shape: cylinder, radius: 0.003621421, length: 0.06, position: [0.577330785, -0.045956456, 0.565007784], orientation: [0.745394047, 0.021420574, 0.666279876, 0]}
      - {id: v7_cane3_11, shape: cylinder, radius: 0.00344035, length: 0.06, position: [0.636493279, -0.051768836, 0.57211132], orientation: [0.750186631, 0.107848126, 0.652371674, 0]}
      - {id: v7_cane3_12, shape: cylinder, radius: 0.003259279, length: 0.06, position: [0.694889437, -0.063038619, 0.579875379], orientation: [0.752742322, 0.14204529, 0.642808006, 0]}
      - {id: v7_cane4_0, shape: cylinder, radius: 0.005573049, length: 0.06, position: [-0.020089814, 0.132827959, 0.5475532], orientation: [0.710822293, 0.214525856, 0.669858436, 0]}
      - {id: v7_cane4_1, shape: cylinder, radius: 0.005387281, length: 0.06, position: [0.037642732, 0.116953639, 0.549934222], orientation: [0.731037185, 0.153319481, 0.664889292, 0]}
      - {id: v7_cane4_2, shape: cylinder, radius: 0.005201512, length: 0.06, position: [0.096573264, 0.107198957, 0.554177708], orientation: [0.732331485, 0.068952097, 0.677448304, 0]}
      - {id: v7_cane4_3, shape: cylinder, radius: 0.005015744, length: 0.06, position: [0.156329809, 0.104510514, 0.557071012], orientation: [0.715480485, -0.007950467, 0.698587479, 0]}
      - {id: v7_cane4_4, shape: cylinder, radius: 0.004829976, length: 0.06, position: [0.216047401, 0.107982858, 0.560323403], orientation: [0.736406262, -0.07086306, 0.672818136, 0]}
      - {id: v7_cane4_5, shape: cylinder, radius: 0.004644207, length: 0.06, position: [0.275515517, 0.113671732, 0.565858705], orientation: [0.74159346, -0.05748509, 0.66838208, 0]}
      - {id: v7_cane4_6, shape: cylinder, radius: 0.004458439, length: 0.06, position: [0.335127283, 0.118050036, 0.570946217], orientation: [0.731321407, -0.04148813, 0.680769958, 0]}
      - {id: v7_cane4_7, shape: cylinder, radius: 0.004272671, length: 0.06, position: [0.394589933, 0.123293104, 0.576594358], orientation: [0.747866756, -0.0762747, 0.659452413, 0]}
      - {id: v7_cane4_8, shape: cylinder, radius: 0.004086903, length: 0.06, position: [0.453867719, 0.126203131, 0.584445562], orientation: [0.756008409, 0.011299956, 0.654464358, 0]}
      - {id: v7_cane4_9, shape: cylinder, radius: 0.003901134, length: 0.06, position: [0.512937366, 0.122404674, 0.593823092], orientation: [0.764685202, 0.071617386, 0.64041197, 0]}
      - {id: v7_cane4_10, shape: cylinder, radius: 0.003715366, length: 0.06, position: [0.571958201, 0.117176757, 0.603128621], orientation: [0.755214337, 0.042858289, 0.65407528, 0]}
      - {id: v7_cane4_11, shape: cylinder, radius: 0.003529598, length: 0.06, position: [0.631429334, 0.117402817, 0.609648423], orientation: [0.7336993, -0.04925025, 0.677687059, 0]}
      - {id: v7_cane4_12, shape: cylinder, radius: 0.003343829, length: 0.06, position: [0.691088546, 0.121954679, 0.614120173], orientation: [0.732266687, -0.054255485, 0.678853328, 0]}
  - name: vine_8
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v8_trunk, shape: cylinder, radius: 0.03, length: 0.801575464, position: [-0.497666937, 0.104138481, 0.520951442], orientation: [0.719099149, -0.036508472, 0.693947798, 0]}
      - {id: v8_cordonL1, shape: cylinder, radius: 0.018, length: 0.155102022, position: [-0.10221373, 0.047770082, 0.535565306], orientation: [0.711216384, 0.701763735, -0.041217909, 0]}
      - {id: v8_cordonL2, shape: cylinder, radius: 0.018, length: 0.154974281, position: [-0.110052631, -0.107054576, 0.537335532], orientation: [0.711047929, 0.702508573, -0.029875527, 0]}
      - {id: v8_cordonL3, shape: cylinder, radius: 0.018, length: 0.155287754, position: [-0.107584577, -0.261879233, 0.536551396], orientation: [0.699551681, 0.71261198, 0.053024631, 0]}
      - {id: v8_cordonR1, shape: cylinder, radius: 0.018, length: 0.152015843, position: [-0.106145266, 0.200635036, 0.538157477], orientation: [0.723186736, -0.686333259, -0.077120698, 0]}
      - {id: v8_cordonR2, shape: cylinder, radius: 0.018, length: 0.150932548, position: [-0.115508238, 0.351540284, 0.54052348], orientation: [0.701791829, -0.712333123, -0.008351741, 0]}
      - {id: v8_cordonR3, shape: cylinder, radius: 0.018, length: 0.152234209, position: [-0.106799987, 0.502445533, 0.536445136], orientation: [0.693277916, -0.714915526, 0.090892914, 0]}
      - {id: v8_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.117666937, 0, 0.534661256], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v8_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.202333063, 0, 0.564661256], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v8_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.452333063, 0, 0.564661256], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v8_cane0_0, shape: cylinder, radius: 0.004159302, length: 0.06, position: [-0.049508602, -0.249638795, 0.511817692], orientation: [0.649630511, 0.236834637, 0.722419237, 0]}
      - {id: v8_cane0_1, shape: cylinder, radius: 0.004020658, length: 0.06, position: [0.005983066, -0.271002677, 0.504753651], orientation: [0.678414455, 0.298062193, 0.671500377, 0]}
      - {id: v8_cane0_2, shape: cylinder, radius: 0.003882015, length: 0.06, position: [0.060300042, -0.295857607, 0.499202208], orientation: [0.668752403, 0.317066727, 0.672487111, 0]}
      - {id: v8_cane0_3, shape: cylinder, radius: 0.003743372, length: 0.06, position: [0.115423144, -0.318774605, 0.49397688], orientation: [0.682408551, 0.248986952, 0.68725837, 0]}
      - {id: v8_cane0_4, shape: cylinder, radius: 0.003604728, length: 0.06, position: [0.171891245, -0.338726919, 0.490409124], orientation: [0.689097941, 0.236000927, 0.685162456, 0]}
      - {id: v8_cane0_5, shape: cylinder, radius: 0.003466085, length: 0.06, position: [0.227346859, -0.361095813, 0.486645635], orientation: [0.680014126, 0.309092326, 0.664862935, 0]}
      - {id: v8_cane0_6, shape: cylinder, radius: 0.003327441, length: 0.06, position: [0.281559165, -0.386467708, 0.482506628], orientation: [0.684541699, 0.310686341, 0.659451787, 0]}
      - {id: v8_cane0_7, shape: cylinder, radius: 0.003188798, length: 0.06, position: [0.336997581, -0.409019739, 0.480140852], orientation: [0.701407912, 0.232659826, 0.673718299, 0]}
      - {id: v8_cane0_8, shape: cylinder, radius: 0.003050155, length: 0.06, position: [0.393141136, -0.429966818, 0.481459126], orientation: [0.728009734, 0.255392914, 0.636220313, 0]}
      - {id: v8_cane0_9, shape: cylinder, radius: 0.002911511, length: 0.06, position: [0.449810024, -0.449234769, 0.48373738], orientation: [0.712722052, 0.189700879, 0.67530797, 0]}
      - {id: v8_cane0_10, shape: cylinder, radius: 0.002772868, length: 0.06, position: [0.506475984, -0.468368388, 0.48674189], orientation: [0.736276072, 0.249484733, 0.62901106, 0]}
      - {id: v8_cane0_11, shape: cylinder, radius: 0.002634225, length: 0.06, position: [0.561067046, -0.492533572, 0.492236535], orientation: [0.741265782, 0.295526158, 0.602651915, 0]}
      - {id: v8_cane0_12, shape: cylinder, radius: 0.002495581, length: 0.06, position: [0.614727124, -0.519034232, 0.495770221], orientation: [0.713736513, 0.311899764, 0.627135334, 0]}
      - {id: v8_cane1_0, shape: cylinder, radius: 0.004664034, length: 0.06, position: [-0.049049434, -0.111022885, 0.528109827], orientation: [0.69021865, 0.214668579, 0.691025048, 0]}
      - {id: v8_cane1_1, shape: cylinder, radius: 0.004508567, length: 0.06, position: [0.007806912, -0.129525179, 0.523504364], orientation: [0.668461285, 0.239659821, 0.704075764, 0]}
      - {id: v8_cane1_2, shape: cylinder, radius: 0.004353099, length: 0.06, position: [0.063855436, -0.150000372, 0.517379317], orientation: [0.671621469, 0.269571341, 0.690112957, 0]}
      - {id: v8_cane1_3, shape: cylinder, radius: 0.004197631, length: 0.06, position: [0.119856618, -0.170332963, 0.510498467], orientation: [0.658971749, 0.239504379, 0.713017452, 0]}
      - {id: v8_cane1_4, shape: cylinder, radius: 0.004042163, length: 0.06, position: [0.175586118, -0.19127404, 0.503380748], orientation: [0.668675995, 0.285925225, 0.68638122, 0]}
      - {id: v8_cane1_5, shape: cylinder, radius: 0.003886695, length: 0.06, position: [0.229702442, -0.215872704, 0.495596496], orientation: [0.650488189, 0.336341851, 0.680984049, 0]}
      - {id: v8_cane1_6, shape: cylinder, radius: 0.003731227, length: 0.06, position: [0.282153794, -0.24386048, 0.487862207], orientation: [0.669298362, 0.37005399, 0.64428235, 0]}
      - {id: v8_cane1_7, shape: cylinder, radius: 0.00357576, length: 0.06, position: [0.333801463, -0.274054841, 0.484002679], orientation: [0.698365401, 0.365944264, 0.615118332, 0]}
      - {id: v8_cane1_8, shape: cylinder, radius: 0.003420292, length: 0.06, position: [0.386190594, -0.303130095, 0.481580149], orientation: [0.686957259, 0.333390104, 0.645709504, 0]}
      - {id: v8_cane1_9, shape: cylinder, radius: 0.003264824, length: 0.06, position: [0.438855992, -0.331386361, 0.47662807], orientation: [0.667499119, 0.362416984, 0.650460495, 0]}
      - {id: v8_cane1_10, shape: cylinder, radius: 0.003109356, length: 0.06, position: [0.491233141, -0.359962452, 0.470326804], orientation: [0.670390794, 0.349579943, 0.654499844, 0]}
      - {id: v8_cane1_11, shape: cylinder, radius: 0.002953888, length: 0.06, position: [0.54233032, -0.390325617, 0.46274799], orientation: [0.651354451, 0.417127069, 0.633831513, 0]}
      - {id: v8_cane1_12, shape: cylinder, radius: 0.002798421, length: 0.06, position: [0.593453549, -0.42068195, 0.4553703], orientation: [0.672886236, 0.348114277, 0.652717828, 0]}
      - {id: v8_cane2_0, shape: cylinder, radius: 0.004869893, length: 0.06, position: [-0.048757083, -0.032206551, 0.530477734], orientation: [0.660513527, -0.177713044, 0.729479235, 0]}
      - {id: v8_cane2_1, shape: cylinder, radius: 0.00472005, length: 0.06, position: [0.009658232, -0.02157118, 0.522589688], orientation: [0.657460609, -0.091069052, 0.747965223, 0]}
      - {id: v8_cane2_2, shape: cylinder, radius: 0.004570207, length: 0.06, position: [0.068992413, -0.017265279, 0.51540431], orientation: [0.669319983, -0.017765332, 0.742761842, 0]}
      - {id: v8_cane2_3, shape: cylinder, radius: 0.004420364, length: 0.06, position: [0.128157589, -0.011841958, 0.508137653], orientation: [0.656429596, -0.119583278, 0.744848995, 0]}
      - {id: v8_cane2_4, shape: cylinder, radius: 0.004270521, length: 0.06, position: [0.186368612, 0.000605141, 0.501462847], orientation: [0.67664867, -0.190576944, 0.711215162, 0]}
      - {id: v8_cane2_5, shape: cylinder, radius: 0.004120678, length: 0.06, position: [0.244296991, 0.015421352, 0.496533247], orientation: [0.678223109, -0.173959298, 0.713968891, 0]}
      - {id: v8_cane2_6, shape: cylinder, radius: 0.003970836, length: 0.06, position: [0.302982263, 0.026996082, 0.492803933], orientation: [0.691272862, -0.108392729, 0.714417838, 0]}
      - {id: v8_cane2_7, shape: cylinder, radius: 0.003820993, length: 0.06, position: [0.362327175, 0.03552074, 0.49241273], orientation: [0.718068092, -0.09351298, 0.689661901, 0]}
      - {id: v8_cane2_8, shape: cylinder, radius: 0.00367115, length: 0.06, position: [0.421949879, 0.041874881, 0.493523353], orientation: [0.709146383, -0.054648319, 0.702940232, 0]}
      - {id: v8_cane2_9, shape: cylinder, radius: 0.003521307, length: 0.06, position: [0.481774579, 0.045271729, 0.491717394], orientation: [0.683382835, -0.026135394, 0.729592244, 0]}
      - {id: v8_cane2_10, shape: cylinder, radius: 0.003371464, length: 0.06, position: [0.541347771, 0.043851786, 0.485968453], orientation: [0.661189998, 0.062805244, 0.74758497, 0]}
      - {id: v8_cane2_11, shape: cylinder, radius: 0.003221621, length: 0.06, position: [0.600613795, 0.041243611, 0.477368046], orientation: [0.647678683, 0.003000543, 0.761907685, 0]}
      - {id: v8_cane2_12, shape: cylinder, radius: 0.003071778, length: 0.06, position: [0.659878263, 0.044425144, 0.469433613], orientation: [0.66953101, -0.082100661, 0.738232828, 0]}
      - {id: v8_cane2_13, shape: cylinder, radius: 0.002921936, length: 0.06, position: [0.718975978, 0.052295617, 0.462824191], orientation: [0.664508233, -0.114679704, 0.73842899, 0]}
      - {id: v8_cane3_0, shape: cylinder, radius: 0.006658395, length: 0.06, position: [-0.048020769, 0.100224353, 0.533658103], orientation: [0.677710167, -0.095686304, 0.729076855, 0]}
      - {id: v8_cane3_1, shape: cylinder, radius: 0.006453521, length: 0.06, position: [0.010772563, 0.110449193, 0.528002552], orientation: [0.668168953, -0.157993616, 0.72704076, 0]}
      - {id: v8_cane3_2, shape: cylinder, radius: 0.006248647, length: 0.06, position: [0.069596695, 0.12083737, 0.523103982], orientation: [0.686955171, -0.098361358, 0.720012247, 0]}
      - {id: v8_cane3_3, shape: cylinder, radius: 0.006043774, length: 0.06, position: [0.128856921, 0.129563515, 0.519685315], orientation: [0.686378044, -0.11344464, 0.718342185, 0]}
      - {id: v8_cane3_4, shape: cylinder, radius: 0.0058389, length: 0.06, position: [0.188142885, 0.138241456, 0.516647854], orientation: [0.69156404, -0.096544112, 0.715834068, 0]}
      - {id: v8_cane3_5, shape: cylinder, radius: 0.005634026, length: 0.06, position: [0.247481862, 0.146876121, 0.514827002], orientation: [0.700993334, -0.110050489, 0.7046256, 0]}
      - {id: v8_cane3_6, shape: cylinder, radius: 0.005429153, length: 0.06, position: [0.307083736, 0.152878253, 0.514730334], orientation: [0.712037367, -0.03214842, 0.701405209, 0]}
      - {id: v8_cane3_7, shape: cylinder, radius: 0.005224279, length: 0.06, position: [0.366974265, 0.153850082, 0.517232834], orientation: [0.731239439, 0.009153944, 0.682059446, 0]}
      - {id: v8_cane3_8, shape: cylinder, radius: 0.005019405, length: 0.06, position: [0.426843977, 0.151632451, 0.519206244], orientation: [0.705818, 0.04288188, 0.707094121, 0]}
      - {id: v8_cane3_9, shape: cylinder, radius: 0.004814532, length: 0.06, position: [0.486649421, 0.147969576, 0.521317386], orientation: [0.732807381, 0.042004376, 0.679138407, 0]}
      - {id: v8_cane3_10, shape: cylinder, radius: 0.004609658, length: 0.06, position: [0.546408539, 0.144883762, 0.525670179], orientation: [0.731805904, 0.028216645, 0.680928733, 0]}
      - {id: v8_cane3_11, shape: cylinder, radius: 0.004404784, length: 0.06, position: [0.606250009, 0.142944248, 0.529512934], orientation: [0.726984205, 0.016061052, 0.686466319, 0]}
      - {id: v8_cane3_12, shape: cylinder, radius: 0.004199911, length: 0.06, position: [0.665876554, 0.140326632, 0.535123645], orientation: [0.751668688, 0.04250649, 0.658169722, 0]}
      - {id: v8_cane3_13, shape: cylinder, radius: 0.003995037, length: 0.06, position: [0.725213143, 0.138790022, 0.543557378], orientation: [0.758654341, -0.008357734, 0.651439743, 0]}
      - {id: v8_cane4_0, shape: cylinder, radius: 0.006696376, length: 0.06, position: [-0.047786051, 0.409957398, 0.517756823], orientation: [0.73746629, 0.010317865, 0.675305126, 0]}
      - {id: v8_cane4_1, shape: cylinder, radius: 0.006490333, length: 0.06, position: [0.011626041, 0.411859598, 0.525115183], orientation: [0.760777755, -0.051673964, 0.646952091, 0]}
      - {id: v8_cane4_2, shape: cylinder, radius: 0.006284291, length: 0.06, position: [0.070236916, 0.418975578, 0.535476112], orientation: [0.770648664, -0.102883804, 0.628900278, 0]}
      - {id: v8_cane4_3, shape: cylinder, radius: 0.006078249, length: 0.06, position: [0.127915258, 0.429504376, 0.548096131], orientation: [0.785133296, -0.122517678, 0.607087413, 0]}
      - {id: v8_cane4_4, shape: cylinder, radius: 0.005872206, length: 0.06, position: [0.186117323, 0.43662859, 0.559752251], orientation: [0.76015417, -0.029657384, 0.649065541, 0]}
      - {id: v8_cane4_5, shape: cylinder, radius: 0.005666164, length: 0.06, position: [0.244735055, 0.442286936, 0.570717477], orientation: [0.777765652, -0.092266327, 0.621745539, 0]}
      - {id: v8_cane4_6, shape: cylinder, radius: 0.005460122, length: 0.06, position: [0.303006513, 0.450765647, 0.582170832], orientation: [0.765486674, -0.0908576, 0.637004748, 0]}
      - {id: v8_cane4_7, shape: cylinder, radius: 0.005254079, length: 0.06, position: [0.36157377, 0.459624418, 0.591683275], orientation: [0.75668412, -0.103208059, 0.645582868, 0]}
      - {id: v8_cane4_8, shape: cylinder, radius: 0.005048037, length: 0.06, position: [0.420040481, 0.470497049, 0.599445876], orientation: [0.746194227, -0.13818736, 0.6512284, 0]}
      - {id: v8_cane4_9, shape: cylinder, radius: 0.004841995, length: 0.06, position: [0.47850021, 0.482663692, 0.605213758], orientation: [0.734387869, -0.135708638, 0.665024528, 0]}
      - {id: v8_cane4_10, shape: cylinder, radius: 0.004635952, length: 0.06, position: [0.537681304, 0.491322366, 0.607937042], orientation: [0.711380722, -0.062763086, 0.69999876, 0]}
      - {id: v8_cane4_11, shape: cylinder, radius: 0.00442991, length: 0.06, position: [0.597036704, 0.499572157, 0.608089921], orientation: [0.704617242, -0.131770923, 0.69724527, 0]}
      - {id: v8_cane4_12, shape: cylinder, radius: 0.004223868, length: 0.06, position: [0.655884975, 0.511223433, 0.60849908], orientation: [0.714376551, -0.141857793, 0.68523172, 0]}
      - {id: v8_cane4_13, shape: cylinder, radius: 0.004017825, length: 0.06, position: [0.714428146, 0.524254343, 0.609933695], orientation: [0.716642439, -0.161645394, 0.678449984, 0]}
      - {id: v8_cane5_0, shape: cylinder, radius: 0.00478779, length: 0.06, position: [-0.048022298, 0.438648849, 0.554618217], orientation: [0.713821493, 0.106658648, 0.692158081, 0]}
      - {id: v8_cane5_1, shape: cylinder, radius: 0.004613688, length: 0.06, position: [0.011601337, 0.433352776, 0.554336346], orientation: [0.696965579, 0.017407814, 0.716893263, 0]}
      - {id: v8_cane5_2, shape: cylinder, radius: 0.004439587, length: 0.06, position: [0.071357303, 0.429169484, 0.554662128], orientation: [0.72088049, 0.07988686, 0.688439837, 0]}
      - {id: v8_cane5_3, shape: cylinder, radius: 0.004265486, length: 0.06, position: [0.130114772, 0.418511275, 0.558714407], orientation: [0.740181944, 0.162187061, 0.652553482, 0]}
      - {id: v8_cane5_4, shape: cylinder, radius: 0.004091384, length: 0.06, position: [0.188463043, 0.40817682, 0.566852223], orientation: [0.76665569, 0.068078792, 0.63843898, 0]}
      - {id: v8_cane5_5, shape: cylinder, radius: 0.003917283, length: 0.06, position: [0.247448695, 0.403782096, 0.576720668], orientation: [0.759416317, 0.027721816, 0.650014122, 0]}
      - {id: v8_cane5_6, shape: cylinder, radius: 0.003743181, length: 0.06, position: [0.306630581, 0.403847808, 0.586243183], orientation: [0.76288626, -0.029031335, 0.645880589, 0]}
      - {id: v8_cane5_7, shape: cylinder, radius: 0.00356908, length: 0.06, position: [0.365225042, 0.410349334, 0.596683429], orientation: [0.769420979, -0.112046789, 0.628837717, 0]}
      - {id: v8_cane5_8, shape: cylinder, radius: 0.003394978, length: 0.06, position: [0.423115947, 0.422827262, 0.605906333], orientation: [0.749470767, -0.162453735, 0.641796193, 0]}
      - {id: v8_cane5_9, shape: cylinder, radius: 0.003220877, length: 0.06, position: [0.480660171, 0.43844572, 0.612460356], orientation: [0.739950865, -0.187246631, 0.646073847, 0]}
      - {id: v8_cane5_10, shape: cylinder, radius: 0.003046775, length: 0.06, position: [0.538114651, 0.453665536, 0.620266297], orientation: [0.763263866, -0.150813234, 0.628238521, 0]}
      - {id: v8_cane5_11, shape: cylinder, radius: 0.002872674, length: 0.06, position: [0.596477588, 0.464683985, 0.627939548], orientation: [0.738455001, -0.09280256, 0.667886141, 0]}
  - name: vine_9
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v9_trunk, shape: cylinder, radius: 0.03, length: 0.800173652, position: [-0.436443031, 0.064641687, 0.59227809], orientation: [0.710029946, -0.013460025, 0.704042828, 0]}
      - {id: v9_cordonL1, shape: cylinder, radius: 0.018, length: 0.15382551, position: [-0.046947654, -0.003900712, 0.594994337], orientation: [0.704350253, 0.703200358, -0.096953485, 0]}
      - {id: v9_cordonL2, shape: cylinder, radius: 0.018, length: 0.152597434, position: [-0.056253534, -0.156280062, 0.590498327], orientation: [0.688809714, 0.724852477, 0.011404585, 0]}
      - {id: v9_cordonL3, shape: cylinder, radius: 0.018, length: 0.154973067, position: [-0.044378209, -0.308659412, 0.595836982], orientation: [0.748063215, 0.657206111, 0.092095355, 0]}
      - {id: v9_cordonR1, shape: cylinder, radius: 0.018, length: 0.121968853, position: [-0.046927316, 0.13222745, 0.59152369], orientation: [0.683108982, -0.719394041, -0.125834543, 0]}
      - {id: v9_cordonR2, shape: cylinder, radius: 0.018, length: 0.120407654, position: [-0.053144167, 0.252104423, 0.591151528], orientation: [0.728494226, -0.683322251, 0.048650426, 0]}
      - {id: v9_cordonR3, shape: cylinder, radius: 0.018, length: 0.121545906, position: [-0.039126205, 0.371981397, 0.592470097], orientation: [0.693132036, -0.711458328, 0.115736891, 0]}
      - {id: v9_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.056443031, 0, 0.595592829], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v9_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.263556969, 0, 0.625592829], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v9_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.513556969, 0, 0.625592829], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v9_cane0_0, shape: cylinder, radius: 0.005902521, length: 0.06, position: [0.010571053, -0.089256183, 0.607431954], orientation: [0.616894831, 0.294573957, 0.729840361, 0]}
      - {id: v9_cane0_1, shape: cylinder, radius: 0.005687884, length: 0.06, position: [0.065729593, -0.108610896, 0.594227067], orientation: [0.631948818, 0.222893681, 0.742266191, 0]}
      - {id: v9_cane0_2, shape: cylinder, radius: 0.005473247, length: 0.06, position: [0.121132575, -0.127988799, 0.582057955], orientation: [0.630731448, 0.288724549, 0.720288814, 0]}
      - {id: v9_cane0_3, shape: cylinder, radius: 0.005258609, length: 0.06, position: [0.176517503, -0.146587558, 0.568853284], orientation: [0.618142376, 0.206864433, 0.758358167, 0]}
      - {id: v9_cane0_4, shape: cylinder, radius: 0.005043972, length: 0.06, position: [0.23363446, -0.159173623, 0.555829285], orientation: [0.633114004, 0.129354398, 0.763173701, 0]}
      - {id: v9_cane0_5, shape: cylinder, radius: 0.004829335, length: 0.06, position: [0.291849981, -0.168317635, 0.544587171], orientation: [0.641714964, 0.109868274, 0.75903285, 0]}
      - {id: v9_cane0_6, shape: cylinder, radius: 0.004614698, length: 0.06, position: [0.350465719, -0.176371215, 0.534651288], orientation: [0.650079881, 0.098022132, 0.753516961, 0]}
      - {id: v9_cane0_7, shape: cylinder, radius: 0.004400061, length: 0.06, position: [0.409343486, -0.183570763, 0.525635065], orientation: [0.653548604, 0.086099573, 0.751971466, 0]}
      - {id: v9_cane0_8, shape: cylinder, radius: 0.004185424, length: 0.06, position: [0.468271064, -0.189703948, 0.51619792], orientation: [0.644661509, 0.071276932, 0.761138055, 0]}
      - {id: v9_cane0_9, shape: cylinder, radius: 0.003970787, length: 0.06, position: [0.526913302, -0.193922197, 0.504415484], orientation: [0.622926652, 0.03909713, 0.781302631, 0]}
      - {id: v9_cane0_10, shape: cylinder, radius: 0.00375615, length: 0.06, position: [0.585139434, -0.20010751, 0.491759459], orientation: [0.63326821, 0.124329501, 0.763880586, 0]}
      - {id: v9_cane0_11, shape: cylinder, radius: 0.003541512, length: 0.06, position: [0.642495658, -0.211223121, 0.478307197], orientation: [0.612182171, 0.1740107, 0.771332137, 0]}
      - {id: v9_cane1_0, shape: cylinder, radius: 0.004067179, length: 0.06, position: [0.010995362, -0.043340121, 0.601864915], orientation: [0.738486362, -0.266775607, 0.619248471, 0]}
      - {id: v9_cane1_1, shape: cylinder, radius: 0.003834769, length: 0.06, position: [0.06555367, -0.019414723, 0.608827423], orientation: [0.755433456, -0.267060576, 0.598330128, 0]}
      - {id: v9_cane1_2, shape: cylinder, radius: 0.003602359, length: 0.06, position: [0.120720889, 0.001563027, 0.618952031], orientation: [0.773345812, -0.191224492, 0.604457979, 0]}
      - {id: v9_cane1_3, shape: cylinder, radius: 0.003369949, length: 0.06, position: [0.17657831, 0.017944457, 0.633215603], orientation: [0.799789009, -0.156467746, 0.579530314, 0]}
      - {id: v9_cane1_4, shape: cylinder, radius: 0.003137538, length: 0.06, position: [0.232716094, 0.032408723, 0.648606792], orientation: [0.785402673, -0.147605701, 0.601128271, 0]}
      - {id: v9_cane1_5, shape: cylinder, radius: 0.002905128, length: 0.06, position: [0.28800626, 0.049592744, 0.663889081], orientation: [0.798653533, -0.21344729, 0.562665787, 0]}
      - {id: v9_cane1_6, shape: cylinder, radius: 0.002672718, length: 0.06, position: [0.342539704, 0.067950752, 0.680747697], orientation: [0.801953532, -0.168957881, 0.572995433, 0]}
      - {id: v9_cane1_7, shape: cylinder, radius: 0.002440308, length: 0.06, position: [0.397953711, 0.084147117, 0.697061655], orientation: [0.792950079, -0.16954794, 0.585221042, 0]}
      - {id: v9_cane2_0, shape: cylinder, radius: 0.006740539, length: 0.06, position: [0.013509493, -0.00388711, 0.584162875], orientation: [0.707847754, -0.039695915, 0.705248744, 0]}
      - {id: v9_cane2_1, shape: cylinder, radius: 0.006515854, length: 0.06, position: [0.073414145, -0.000507067, 0.584225306], orientation: [0.707101171, -0.039931194, 0.705984018, 0]}
      - {id: v9_cane2_2, shape: cylinder, radius: 0.006291169, length: 0.06, position: [0.133321635, 0.002464722, 0.585246518], orientation: [0.719046691, -0.029614802, 0.694330483, 0]}
      - {id: v9_cane2_3, shape: cylinder, radius: 0.006066485, length: 0.06, position: [0.193275962, 0.003831192, 0.586501044], orientation: [0.709845483, -0.002085066, 0.704354345, 0]}
      - {id: v9_cane2_4, shape: cylinder, radius: 0.0058418, length: 0.06, position: [0.253184444, 0.002129799, 0.585245276], orientation: [0.689340216, 0.04328288, 0.723143595, 0]}
      - {id: v9_cane2_5, shape: cylinder, radius: 0.005617116, length: 0.06, position: [0.312971726, -0.002301343, 0.583169603], orientation: [0.700153923, 0.062865801, 0.711218936, 0]}
      - {id: v9_cane2_6, shape: cylinder, radius: 0.005392431, length: 0.06, position: [0.372272056, -0.010552049, 0.580896372], orientation: [0.686947814, 0.136103546, 0.71384769, 0]}
      - {id: v9_cane2_7, shape: cylinder, radius: 0.005167746, length: 0.06, position: [0.430644193, -0.023368064, 0.576049152], orientation: [0.668816634, 0.179577191, 0.721412741, 0]}
      - {id: v9_cane2_8, shape: cylinder, radius: 0.004943062, length: 0.06, position: [0.48926674, -0.033774697, 0.56984309], orientation: [0.670261109, 0.079580442, 0.737846189, 0]}
      - {id: v9_cane2_9, shape: cylinder, radius: 0.004718377, length: 0.06, position: [0.548709581, -0.04042264, 0.565430804], orientation: [0.690805291, 0.083177383, 0.718240609, 0]}
      - {id: v9_cane2_10, shape: cylinder, radius: 0.004493692, length: 0.06, position: [0.608099739, -0.048585816, 0.56343008], orientation: [0.699601774, 0.11234041, 0.705646505, 0]}
      - {id: v9_cane2_11, shape: cylinder, radius: 0.004269008, length: 0.06, position: [0.667074919, -0.059248532, 0.561087084], orientation: [0.686663986, 0.144347721, 0.712500039, 0]}
      - {id: v9_cane2_12, shape: cylinder, radius: 0.004044323, length: 0.06, position: [0.726034622, -0.070044468, 0.559168628], orientation: [0.70464054, 0.114688117, 0.700234493, 0]}
      - {id: v9_cane3_0, shape: cylinder, radius: 0.005496642, length: 0.06, position: [0.012324463, 0.049266307, 0.58475728], orientation: [0.638861605, -0.169183283, 0.750488419, 0]}
      - {id: v9_cane3_1, shape: cylinder, radius: 0.005276777, length: 0.06, position: [0.069822195, 0.062762499, 0.574204328], orientation: [0.644959932, -0.181176894, 0.742429538, 0]}
      - {id: v9_cane3_2, shape: cylinder, radius: 0.005056911, length: 0.06, position: [0.126875936, 0.078867085, 0.565278415], orientation: [0.659743488, -0.229722505, 0.715518064, 0]}
      - {id: v9_cane3_3, shape: cylinder, radius: 0.004837045, length: 0.06, position: [0.182881628, 0.098047292, 0.555741291], orientation: [0.637013716, -0.263906694, 0.724269827, 0]}
      - {id: v9_cane3_4, shape: cylinder, radius: 0.00461718, length: 0.06, position: [0.238659528, 0.117038852, 0.544490706], orientation: [0.63773331, -0.232720816, 0.734259659, 0]}
      - {id: v9_cane3_5, shape: cylinder, radius: 0.004397314, length: 0.06, position: [0.295636376, 0.130586884, 0.532235563], orientation: [0.623733786, -0.124070104, 0.771727137, 0]}
      - {id: v9_cane3_6, shape: cylinder, radius: 0.004177448, length: 0.06, position: [0.354058355, 0.13542031, 0.520353018], orientation: [0.642583646, -0.004933833, 0.766199658, 0]}
      - {id: v9_cane3_7, shape: cylinder, radius: 0.003957583, length: 0.06, position: [0.412693078, 0.132205762, 0.508650682], orientation: [0.626136825, 0.090629077, 0.774428206, 0]}
      - {id: v9_cane3_8, shape: cylinder, radius: 0.003737717, length: 0.06, position: [0.470773922, 0.128091505, 0.494475948], orientation: [0.609677885, 0.019395092, 0.792411955, 0]}
      - {id: v9_cane3_9, shape: cylinder, radius: 0.003517851, length: 0.06, position: [0.528875958, 0.122637414, 0.481319326], orientation: [0.639543461, 0.123645638, 0.75874628, 0]}
      - {id: v9_cane3_10, shape: cylinder, radius: 0.003297985, length: 0.06, position: [0.586105829, 0.109793341, 0.469230283], orientation: [0.624099433, 0.216297453, 0.750809769, 0]}
      - {id: v9_cane4_0, shape: cylinder, radius: 0.006170747, length: 0.06, position: [0.010338991, 0.385645951, 0.591261497], orientation: [0.594517343, -0.28781912, 0.750805756, 0]}
      - {id: v9_cane4_1, shape: cylinder, radius: 0.005896492, length: 0.06, position: [0.06300287, 0.408691886, 0.574293989], orientation: [0.603122978, -0.353137691, 0.71521776, 0]}
      - {id: v9_cane4_2, shape: cylinder, radius: 0.005622237, length: 0.06, position: [0.113974649, 0.435900291, 0.55822692], orientation: [0.607007573, -0.396186111, 0.688896489, 0]}
      - {id: v9_cane4_3, shape: cylinder, radius: 0.005347981, length: 0.06, position: [0.164760894, 0.462741815, 0.541080484], orientation: [0.588020299, -0.351808879, 0.728328662, 0]}
      - {id: v9_cane4_4, shape: cylinder, radius: 0.005073726, length: 0.06, position: [0.217031081, 0.484658775, 0.521653545], orientation: [0.574847644, -0.275571956, 0.770461085, 0]}
      - {id: v9_cane4_5, shape: cylinder, radius: 0.00479947, length: 0.06, position: [0.271257243, 0.499524578, 0.501155365], orientation: [0.572637623, -0.156034987, 0.804822487, 0]}
      - {id: v9_cane4_6, shape: cylinder, radius: 0.004525215, length: 0.06, position: [0.325549717, 0.513896206, 0.480384561], orientation: [0.570881849, -0.263059018, 0.777749232, 0]}
      - {id: v9_cane4_7, shape: cylinder, radius: 0.004250959, length: 0.06, position: [0.3790016, 0.531130441, 0.459285142], orientation: [0.567835311, -0.241375694, 0.786956691, 0]}
      - {id: v9_cane4_8, shape: cylinder, radius: 0.003976704, length: 0.06, position: [0.432248197, 0.549394163, 0.43861165], orientation: [0.577065733, -0.289973411, 0.763485796, 0]}
      - {id: v9_cane4_9, shape: cylinder, radius: 0.003702448, length: 0.06, position: [0.484346926, 0.57254602, 0.420258448], orientation: [0.600922979, -0.363658183, 0.711789504, 0]}
  - name: vine_10
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v10_trunk, shape: cylinder, radius: 0.03, length: 0.800518451, position: [-0.412986106, -0.112329424, 0.548141322], orientation: [0.701683498, -0.023214686, 0.712110487, 0]}
      - {id: v10_cordonL1, shape: cylinder, radius: 0.018, length: 0.156583239, position: [-0.022049338, -0.177027941, 0.539983445], orientation: [0.697825852, 0.711448655, -0.082945113, 0]}
      - {id: v10_cordonL2, shape: cylinder, radius: 0.018, length: 0.1556741, position: [-0.034446194, -0.332504846, 0.535885929], orientation: [0.697706325, 0.715726117, -0.030692162, 0]}
      - {id: v10_cordonL3, shape: cylinder, radius: 0.018, length: 0.1574457, position: [-0.025396249, -0.48798175, 0.534647054], orientation: [0.71076628, 0.694669562, 0.110659366, 0]}
      - {id: v10_cordonR1, shape: cylinder, radius: 0.018, length: 0.119628315, position: [-0.023626182, -0.040531041, 0.538565816], orientation: [0.686354629, -0.715628726, -0.129587227, 0]}
      - {id: v10_cordonR2, shape: cylinder, radius: 0.018, length: 0.117707876, position: [-0.035688112, 0.076985856, 0.538141131], orientation: [0.72510769, -0.688433961, -0.016658918, 0]}
      - {id: v10_cordonR3, shape: cylinder, radius: 0.018, length: 0.118869379, position: [-0.028182185, 0.194502753, 0.540704804], orientation: [0.704299577, -0.701847725, 0.106639002, 0]}
      - {id: v10_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.032986106, 0, 0.542025146], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v10_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.287013894, 0, 0.572025146], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v10_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.537013894, 0, 0.572025146], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v10_cane0_0, shape: cylinder, radius: 0.00484442, length: 0.06, position: [0.036761527, -0.079828598, 0.539447626], orientation: [0.68553063, 0.083613801, 0.723226443, 0]}
      - {id: v10_cane0_1, shape: cylinder, radius: 0.004602199, length: 0.06, position: [0.096404963, -0.085746142, 0.537958975], orientation: [0.710800191, 0.058111859, 0.700989373, 0]}
      - {id: v10_cane0_2, shape: cylinder, radius: 0.004359978, length: 0.06, position: [0.156236007, -0.086814164, 0.536897588], orientation: [0.690704934, -0.034031265, 0.722335495, 0]}
      - {id: v10_cane0_3, shape: cylinder, radius: 0.004117757, length: 0.06, position: [0.215755568, -0.080469666, 0.534872299], orientation: [0.699408233, -0.117579479, 0.704984532, 0]}
      - {id: v10_cane0_4, shape: cylinder, radius: 0.003875536, length: 0.06, position: [0.27437259, -0.068101823, 0.5328652], orientation: [0.690924368, -0.179317262, 0.700334804, 0]}
      - {id: v10_cane0_5, shape: cylinder, radius: 0.003633315, length: 0.06, position: [0.332337619, -0.05346774, 0.528179923], orientation: [0.666735002, -0.179991636, 0.723234021, 0]}
      - {id: v10_cane0_6, shape: cylinder, radius: 0.003391094, length: 0.06, position: [0.390949735, -0.042188915, 0.523278365], orientation: [0.688310836, -0.098754343, 0.718662489, 0]}
      - {id: v10_cane0_7, shape: cylinder, radius: 0.003148873, length: 0.06, position: [0.45051641, -0.035870031, 0.5203801], orientation: [0.691320309, -0.054014102, 0.720526687, 0]}
      - {id: v10_cane0_8, shape: cylinder, radius: 0.002906652, length: 0.06, position: [0.510380626, -0.033410415, 0.517910313], orientation: [0.693478991, -0.005267002, 0.720457596, 0]}
      - {id: v10_cane1_0, shape: cylinder, radius: 0.006214903, length: 0.06, position: [0.034647592, -0.050020736, 0.539052174], orientation: [0.814013887, -0.131385289, 0.565790861, 0]}
      - {id: v10_cane1_1, shape: cylinder, radius: 0.005988907, length: 0.06, position: [0.089352482, -0.035280599, 0.558702485], orientation: [0.815405776, -0.170123284, 0.553327651, 0]}
      - {id: v10_cane1_2, shape: cylinder, radius: 0.00576291, length: 0.06, position: [0.143346533, -0.021104064, 0.580465723], orientation: [0.835364616, -0.116782625, 0.537147817, 0]}
      - {id: v10_cane1_3, shape: cylinder, radius: 0.005536914, length: 0.06, position: [0.196513594, -0.011877208, 0.606472996], orientation: [0.857683221, -0.065554335, 0.509982472, 0]}
      - {id: v10_cane1_4, shape: cylinder, radius: 0.005310917, length: 0.06, position: [0.249952761, -0.004797158, 0.632722015], orientation: [0.837772736, -0.073738366, 0.541017094, 0]}
      - {id: v10_cane1_5, shape: cylinder, radius: 0.005084921, length: 0.06, position: [0.305402069, -0.001263396, 0.654916566], orientation: [0.817340818, 0.003523586, 0.576143707, 0]}
      - {id: v10_cane1_6, shape: cylinder, radius: 0.004858924, length: 0.06, position: [0.362400675, -0.000418536, 0.673527627], orientation: [0.801335351, -0.021165899, 0.597840831, 0]}
      - {id: v10_cane1_7, shape: cylinder, radius: 0.004632928, length: 0.06, position: [0.420251967, 0.003134749, 0.688864103], orientation: [0.783242995, -0.053955697, 0.619369998, 0]}
      - {id: v10_cane1_8, shape: cylinder, radius: 0.004406931, length: 0.06, position: [0.478415677, 0.008144616, 0.702714127], orientation: [0.785725234, -0.05248319, 0.616345172, 0]}
      - {id: v10_cane1_9, shape: cylinder, radius: 0.004180935, length: 0.06, position: [0.537075514, 0.011147625, 0.714590577], orientation: [0.761955834, -0.011566007, 0.647525701, 0]}
      - {id: v10_cane1_10, shape: cylinder, radius: 0.003954938, length: 0.06, position: [0.596222977, 0.007799303, 0.722904015], orientation: [0.746980986, 0.086505756, 0.659193568, 0]}
      - {id: v10_cane1_11, shape: cylinder, radius: 0.003728942, length: 0.06, position: [0.654583577, -0.003659029, 0.729867932], orientation: [0.74705066, 0.169137188, 0.642890288, 0]}
      - {id: v10_cane2_0, shape: cylinder, radius: 0.004752499, length: 0.06, position: [0.03651918, -0.024612543, 0.564483303], orientation: [0.767789848, 0.016820044, 0.640480941, 0]}
      - {id: v10_cane2_1, shape: cylinder, radius: 0.004514874, length: 0.06, position: [0.095801877, -0.023091877, 0.572688231], orientation: [0.739761818, -0.051717591, 0.670878338, 0]}
      - {id: v10_cane2_2, shape: cylinder, radius: 0.004277249, length: 0.06, position: [0.15548943, -0.02208837, 0.577450273], orientation: [0.729465428, 0.029519679, 0.683380405, 0]}
      - {id: v10_cane2_3, shape: cylinder, radius: 0.004039624, length: 0.06, position: [0.215372744, -0.0224902, 0.580281118], orientation: [0.717677461, -0.020672812, 0.696068744, 0]}
      - {id: v10_cane2_4, shape: cylinder, radius: 0.003801999, length: 0.06, position: [0.275309249, -0.022708118, 0.582170024], orientation: [0.71862426, 0.025699608, 0.694923523, 0]}
      - {id: v10_cane2_5, shape: cylinder, radius: 0.003564374, length: 0.06, position: [0.33520525, -0.022002526, 0.584018974], orientation: [0.71721337, -0.042146761, 0.695577912, 0]}
      - {id: v10_cane2_6, shape: cylinder, radius: 0.003326749, length: 0.06, position: [0.394746177, -0.015669488, 0.586593362], orientation: [0.726987926, -0.103608888, 0.678788446, 0]}
      - {id: v10_cane2_7, shape: cylinder, radius: 0.003089124, length: 0.06, position: [0.454343823, -0.010701388, 0.588963878], orientation: [0.714840649, -0.010462832, 0.699209107, 0]}
      - {id: v10_cane2_8, shape: cylinder, radius: 0.002851499, length: 0.06, position: [0.514306971, -0.010023464, 0.588390416], orientation: [0.692419775, -0.005516124, 0.721473789, 0]}
      - {id: v10_cane3_0, shape: cylinder, radius: 0.004686217, length: 0.06, position: [0.033739093, -0.036878184, 0.534021101], orientation: [0.696930879, 0.325296059, 0.63911644, 0]}
      - {id: v10_cane3_1, shape: cylinder, radius: 0.00453001, length: 0.06, position: [0.085581213, -0.066846266, 0.532019719], orientation: [0.693491876, 0.393312702, 0.603634108, 0]}
      - {id: v10_cane3_2, shape: cylinder, radius: 0.004373803, length: 0.06, position: [0.136200109, -0.098936899, 0.529335749], orientation: [0.688720683, 0.380538463, 0.61713394, 0]}
      - {id: v10_cane3_3, shape: cylinder, radius: 0.004217595, length: 0.06, position: [0.186664506, -0.131292564, 0.527247095], orientation: [0.700608971, 0.395622072, 0.593826781, 0]}
      - {id: v10_cane3_4, shape: cylinder, radius: 0.004061388, length: 0.06, position: [0.234953714, -0.1667859, 0.52693819], orientation: [0.709928628, 0.442832166, 0.547632191, 0]}
      - {id: v10_cane3_5, shape: cylinder, radius: 0.003905181, length: 0.06, position: [0.279794698, -0.206490242, 0.528841683], orientation: [0.726447675, 0.478162179, 0.493593664, 0]}
      - {id: v10_cane3_6, shape: cylinder, radius: 0.003748974, length: 0.06, position: [0.321769068, -0.249240616, 0.531682759], orientation: [0.720850216, 0.506549647, 0.473056468, 0]}
      - {id: v10_cane3_7, shape: cylinder, radius: 0.003592766, length: 0.06, position: [0.362043138, -0.29343412, 0.536146707], orientation: [0.744831592, 0.498652286, 0.443364181, 0]}
      - {id: v10_cane3_8, shape: cylinder, radius: 0.003436559, length: 0.06, position: [0.400879049, -0.338546024, 0.543566269], orientation: [0.75424483, 0.504415913, 0.420332396, 0]}
      - {id: v10_cane3_9, shape: cylinder, radius: 0.003280352, length: 0.06, position: [0.441511328, -0.382078032, 0.549774643], orientation: [0.731155, 0.471966098, 0.492605693, 0]}
      - {id: v10_cane3_10, shape: cylinder, radius: 0.003124145, length: 0.06, position: [0.487070788, -0.420671841, 0.55438374], orientation: [0.736363132, 0.404895039, 0.542060279, 0]}
      - {id: v10_cane3_11, shape: cylinder, radius: 0.002967937, length: 0.06, position: [0.535910246, -0.454734751, 0.561262558], orientation: [0.756581987, 0.356293701, 0.548305112, 0]}
      - {id: v10_cane3_12, shape: cylinder, radius: 0.00281173, length: 0.06, position: [0.585532885, -0.487736403, 0.567874109], orientation: [0.733332263, 0.382448914, 0.562100187, 0]}
      - {id: v10_cane4_0, shape: cylinder, radius: 0.006570312, length: 0.06, position: [0.03682136, 0.061278517, 0.539054506], orientation: [0.745594005, -0.011430871, 0.66630242, 0]}
      - {id: v10_cane4_1, shape: cylinder, radius: 0.006331391, length: 0.06, position: [0.096260761, 0.058494552, 0.545739172], orientation: [0.745319187, 0.073689507, 0.662622944, 0]}
      - {id: v10_cane4_2, shape: cylinder, radius: 0.006092471, length: 0.06, position: [0.155698882, 0.052977359, 0.551648872], orientation: [0.736881469, 0.050253695, 0.674151516, 0]}
      - {id: v10_cane4_3, shape: cylinder, radius: 0.00585355, length: 0.06, position: [0.214789486, 0.044706549, 0.556643705], orientation: [0.735018992, 0.137160836, 0.664028604, 0]}
      - {id: v10_cane4_4, shape: cylinder, radius: 0.00561463, length: 0.06, position: [0.273437696, 0.033234954, 0.561950701], orientation: [0.740403278, 0.122065137, 0.660986451, 0]}
      - {id: v10_cane4_5, shape: cylinder, radius: 0.00537571, length: 0.06, position: [0.332411067, 0.025980429, 0.569305374], orientation: [0.757879195, 0.040285211, 0.651149927, 0]}
      - {id: v10_cane4_6, shape: cylinder, radius: 0.005136789, length: 0.06, position: [0.391944756, 0.023934915, 0.575890021], orientation: [0.731685208, 0.004866254, 0.68162532, 0]}
      - {id: v10_cane4_7, shape: cylinder, radius: 0.004897869, length: 0.06, position: [0.451601042, 0.025049662, 0.581784491], orientation: [0.750251903, -0.029509648, 0.660493197, 0]}
      - {id: v10_cane4_8, shape: cylinder, radius: 0.004658948, length: 0.06, position: [0.510755562, 0.03038802, 0.589828678], orientation: [0.755772365, -0.088430031, 0.648836083, 0]}
      - {id: v10_cane4_9, shape: cylinder, radius: 0.004420028, length: 0.06, position: [0.569976662, 0.036482555, 0.596873042], orientation: [0.739063061, -0.047008973, 0.671994009, 0]}
      - {id: v10_cane4_10, shape: cylinder, radius: 0.004181107, length: 0.06, position: [0.629366281, 0.042239014, 0.602947101], orientation: [0.744996712, -0.082145857, 0.661990904, 0]}
      - {id: v10_cane4_11, shape: cylinder, radius: 0.003942187, length: 0.06, position: [0.687859126, 0.053449708, 0.609048684], orientation: [0.739373346, -0.169936489, 0.651497234, 0]}
      - {id: v10_cane5_0, shape: cylinder, radius: 0.005776723, length: 0.06, position: [0.035825827, 0.215702817, 0.517351223], orientation: [0.632398697, 0.15326732, 0.75932932, 0]}
      - {id: v10_cane5_1, shape: cylinder, radius: 0.005446625, length: 0.06, position: [0.093154133, 0.201237213, 0.507883782], orientation: [0.665042258, 0.216779217, 0.714650661, 0]}
      - {id: v10_cane5_2, shape: cylinder, radius: 0.005116526, length: 0.06, position: [0.150228635, 0.183639002, 0.502331749], orientation: [0.682044657, 0.218660422, 0.697855791, 0]}
      - {id: v10_cane5_3, shape: cylinder, radius: 0.004786428, length: 0.06, position: [0.206974791, 0.164903641, 0.497137043], orientation: [0.669504775, 0.243642557, 0.701713375, 0]}
      - {id: v10_cane5_4, shape: cylinder, radius: 0.004456329, length: 0.06, position: [0.264202648, 0.149117112, 0.489481931], orientation: [0.651289619, 0.153524557, 0.743136625, 0]}
      - {id: v10_cane5_5, shape: cylinder, radius: 0.004126231, length: 0.06, position: [0.322115574, 0.13635448, 0.480393661], orientation: [0.651422023, 0.173039263, 0.738719677, 0]}
      - {id: v10_cane5_6, shape: cylinder, radius: 0.003796132, length: 0.06, position: [0.380032218, 0.125635446, 0.469465297], orientation: [0.627303722, 0.105098988, 0.771650337, 0]}
      - {id: v10_cane5_7, shape: cylinder, radius: 0.003466034, length: 0.06, position: [0.437883375, 0.116846444, 0.456237675], orientation: [0.621312856, 0.129651877, 0.772761753, 0]}
  - name: vine_11
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v11_trunk, shape: cylinder, radius: 0.03, length: 0.801144794, position: [-0.447402232, 0.053003507, 0.543814573], orientation: [0.704025762, 0.037447498, 0.709186443, 0]}
      - {id: v11_cordonL1, shape: cylinder, radius: 0.018, length: 0.150070542, position: [-0.051327188, -0.04303355, 0.541921552], orientation: [0.714559957, 0.698616051, -0.036601651, 0]}
      - {id: v11_cordonL2, shape: cylinder, radius: 0.018, length: 0.150037481, position: [-0.058466374, -0.192864897, 0.541248494], orientation: [0.696358957, 0.717034011, -0.030764086, 0]}
      - {id: v11_cordonL3, shape: cylinder, radius: 0.018, length: 0.151335629, position: [-0.051052977, -0.342696243, 0.539545288], orientation: [0.709718477, 0.697501891, 0.098948451, 0]}
      - {id: v11_cordonR1, shape: cylinder, radius: 0.018, length: 0.124302399, position: [-0.058450772, 0.093039566, 0.539646926], orientation: [0.703202212, -0.699664083, -0.126399445, 0]}
      - {id: v11_cordonR2, shape: cylinder, radius: 0.018, length: 0.12296122, position: [-0.06364749, 0.215354452, 0.54128381], orientation: [0.720332501, -0.690475294, 0.066067815, 0]}
      - {id: v11_cordonR3, shape: cylinder, radius: 0.018, length: 0.122566958, position: [-0.05411516, 0.337669338, 0.544978447], orientation: [0.714985444, -0.697876718, 0.041998826, 0]}
      - {id: v11_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.067402232, 0, 0.540331415], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v11_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.252597768, 0, 0.570331415], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v11_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.502597768, 0, 0.570331415], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v11_cane0_0, shape: cylinder, radius: 0.006616139, length: 0.06, position: [0.000982577, -0.227767841, 0.557244324], orientation: [0.735197177, 0.213135031, 0.643473829, 0]}
      - {id: v11_cane0_1, shape: cylinder, radius: 0.006375553, length: 0.06, position: [0.057392088, -0.247415482, 0.562779777], orientation: [0.742793824, 0.229894749, 0.628812961, 0]}
      - {id: v11_cane0_2, shape: cylinder, radius: 0.006134966, length: 0.06, position: [0.114036484, -0.266595971, 0.566926289], orientation: [0.719281491, 0.207026628, 0.663154667, 0]}
      - {id: v11_cane0_3, shape: cylinder, radius: 0.005894379, length: 0.06, position: [0.170204542, -0.287348983, 0.569157068], orientation: [0.720981126, 0.273201468, 0.636825858, 0]}
      - {id: v11_cane0_4, shape: cylinder, radius: 0.005653792, length: 0.06, position: [0.226331786, -0.308286765, 0.570636304], orientation: [0.710521043, 0.213913348, 0.670373722, 0]}
      - {id: v11_cane0_5, shape: cylinder, radius: 0.005413205, length: 0.06, position: [0.282923753, -0.328034246, 0.569406633], orientation: [0.688959608, 0.257104692, 0.677666464, 0]}
      - {id: v11_cane0_6, shape: cylinder, radius: 0.005172618, length: 0.06, position: [0.337579522, -0.352036141, 0.564523691], orientation: [0.666297451, 0.334530531, 0.666436066, 0]}
      - {id: v11_cane0_7, shape: cylinder, radius: 0.004932031, length: 0.06, position: [0.392065072, -0.375744634, 0.556921859], orientation: [0.655248428, 0.262869327, 0.708201394, 0]}
      - {id: v11_cane0_8, shape: cylinder, radius: 0.004691444, length: 0.06, position: [0.447641629, -0.396437406, 0.547829784], orientation: [0.647390853, 0.266662429, 0.713986157, 0]}
      - {id: v11_cane0_9, shape: cylinder, radius: 0.004450857, length: 0.06, position: [0.502972044, -0.417008154, 0.537135261], orientation: [0.634541581, 0.268242436, 0.724846865, 0]}
      - {id: v11_cane0_10, shape: cylinder, radius: 0.004210271, length: 0.06, position: [0.559668818, -0.432743963, 0.526531263], orientation: [0.648555073, 0.141934754, 0.747817386, 0]}
      - {id: v11_cane0_11, shape: cylinder, radius: 0.003969684, length: 0.06, position: [0.617773131, -0.443901043, 0.516571439], orientation: [0.642945764, 0.146044703, 0.751858823, 0]}
      - {id: v11_cane1_0, shape: cylinder, radius: 0.005900636, length: 0.06, position: [0.001010656, -0.109606504, 0.536195311], orientation: [0.691625065, 0.229903529, 0.684689081, 0]}
      - {id: v11_cane1_1, shape: cylinder, radius: 0.005732046, length: 0.06, position: [0.057837178, -0.128662419, 0.533439723], orientation: [0.689730605, 0.229932596, 0.686587718, 0]}
      - {id: v11_cane1_2, shape: cylinder, radius: 0.005563457, length: 0.06, position: [0.114842522, -0.147261523, 0.532029186], orientation: [0.707645916, 0.21393963, 0.673399653, 0]}
      - {id: v11_cane1_3, shape: cylinder, radius: 0.005394867, length: 0.06, position: [0.171657066, -0.166445271, 0.533282795], orientation: [0.7212009, 0.233410179, 0.652218483, 0]}
      - {id: v11_cane1_4, shape: cylinder, radius: 0.005226278, length: 0.06, position: [0.227478098, -0.188093916, 0.536720301], orientation: [0.73291271, 0.26261672, 0.627591761, 0]}
      - {id: v11_cane1_5, shape: cylinder, radius: 0.005057688, length: 0.06, position: [0.283045432, -0.210259312, 0.541188092], orientation: [0.733008958, 0.241399681, 0.635943442, 0]}
      - {id: v11_cane1_6, shape: cylinder, radius: 0.004889098, length: 0.06, position: [0.338722775, -0.231576945, 0.547639204], orientation: [0.755126749, 0.236179882, 0.611557566, 0]}
      - {id: v11_cane1_7, shape: cylinder, radius: 0.004720509, length: 0.06, position: [0.39562583, -0.248818731, 0.554060288], orientation: [0.732667495, 0.148795127, 0.664122242, 0]}
      - {id: v11_cane1_8, shape: cylinder, radius: 0.004551919, length: 0.06, position: [0.453371725, -0.264232083, 0.558742203], orientation: [0.73568353, 0.200999268, 0.646814532, 0]}
      - {id: v11_cane1_9, shape: cylinder, radius: 0.00438333, length: 0.06, position: [0.509770825, -0.283506794, 0.565250377], orientation: [0.753152916, 0.230196728, 0.616254941, 0]}
      - {id: v11_cane1_10, shape: cylinder, radius: 0.00421474, length: 0.06, position: [0.566050803, -0.302904235, 0.57255809], orientation: [0.744685103, 0.20131643, 0.636329939, 0]}
      - {id: v11_cane1_11, shape: cylinder, radius: 0.00404615, length: 0.06, position: [0.623637732, -0.31712049, 0.580598488], orientation: [0.761216608, 0.11431732, 0.638342248, 0]}
      - {id: v11_cane1_12, shape: cylinder, radius: 0.003877561, length: 0.06, position: [0.682380938, -0.323604257, 0.590155541], orientation: [0.761467988, 0.027634169, 0.647613199, 0]}
      - {id: v11_cane1_13, shape: cylinder, radius: 0.003708971, length: 0.06, position: [0.741175318, -0.325374878, 0.601782298], orientation: [0.783546927, 0.010807028, 0.621238619, 0]}
      - {id: v11_cane1_14, shape: cylinder, radius: 0.003540382, length: 0.06, position: [0.799561664, -0.326126277, 0.61558026], orientation: [0.784869568, 0.005167113, 0.619639461, 0]}
      - {id: v11_cane2_0, shape: cylinder, radius: 0.006060192, length: 0.06, position: [0.001105783, 0.029647603, 0.539084211], orientation: [0.676256073, -0.221447865, 0.702594169, 0]}
      - {id: v11_cane2_1, shape: cylinder, radius: 0.005839821, length: 0.06, position: [0.057877648, 0.04771845, 0.532209837], orientation: [0.654297196, -0.231432003, 0.719954448, 0]}
      - {id: v11_cane2_2, shape: cylinder, radius: 0.00561945, length: 0.06, position: [0.115066346, 0.064185055, 0.524917406], orientation: [0.67108469, -0.183312338, 0.718360581, 0]}
      - {id: v11_cane2_3, shape: cylinder, radius: 0.00539908, length: 0.06, position: [0.173528782, 0.076328457, 0.519736153], orientation: [0.680654918, -0.116611124, 0.723263941, 0]}
      - {id: v11_cane2_4, shape: cylinder, radius: 0.005178709, length: 0.06, position: [0.232667205, 0.085807793, 0.51629248], orientation: [0.692325308, -0.113554995, 0.712594507, 0]}
      - {id: v11_cane2_5, shape: cylinder, radius: 0.004958339, length: 0.06, position: [0.291467405, 0.09712713, 0.513100354], orientation: [0.683727699, -0.160939249, 0.711768917, 0]}
      - {id: v11_cane2_6, shape: cylinder, radius: 0.004737968, length: 0.06, position: [0.350033697, 0.109836877, 0.510617369], orientation: [0.700809075, -0.145247099, 0.698405269, 0]}
      - {id: v11_cane2_7, shape: cylinder, radius: 0.004517597, length: 0.06, position: [0.409128745, 0.119010085, 0.50747008], orientation: [0.675582586, -0.075632987, 0.733394724, 0]}
      - {id: v11_cane2_8, shape: cylinder, radius: 0.004297227, length: 0.06, position: [0.468457943, 0.124875537, 0.500862535], orientation: [0.658378619, -0.070872901, 0.749342796, 0]}
      - {id: v11_cane2_9, shape: cylinder, radius: 0.004076856, length: 0.06, position: [0.527880851, 0.127257768, 0.493632358], orientation: [0.667858257, 0.010417404, 0.744215578, 0]}
      - {id: v11_cane2_10, shape: cylinder, radius: 0.003856486, length: 0.06, position: [0.587369294, 0.122805521, 0.488493779], orientation: [0.684340828, 0.098265026, 0.722510633, 0]}
      - {id: v11_cane2_11, shape: cylinder, radius: 0.003636115, length: 0.06, position: [0.646670455, 0.114347339, 0.485100742], orientation: [0.689294568, 0.106954185, 0.716542951, 0]}
      - {id: v11_cane3_0, shape: cylinder, radius: 0.005841501, length: 0.06, position: [0.001928303, 0.140716816, 0.557383618], orientation: [0.6827198, -0.145624494, 0.716021774, 0]}
      - {id: v11_cane3_1, shape: cylinder, radius: 0.005607841, length: 0.06, position: [0.060223422, 0.154493948, 0.555185039], orientation: [0.705160042, -0.184636302, 0.684586555, 0]}
      - {id: v11_cane3_2, shape: cylinder, radius: 0.005374181, length: 0.06, position: [0.117676504, 0.171708243, 0.555002167], orientation: [0.706895639, -0.221683051, 0.671680862, 0]}
      - {id: v11_cane3_3, shape: cylinder, radius: 0.005140521, length: 0.06, position: [0.175542568, 0.186728939, 0.557306605], orientation: [0.733965849, -0.127578338, 0.66709662, 0]}
      - {id: v11_cane3_4, shape: cylinder, radius: 0.004906861, length: 0.06, position: [0.2345877, 0.196743622, 0.560341255], orientation: [0.715452051, -0.102415302, 0.691114656, 0]}
      - {id: v11_cane3_5, shape: cylinder, radius: 0.004673201, length: 0.06, position: [0.293957084, 0.205128566, 0.55967756], orientation: [0.690700203, -0.096244123, 0.716707959, 0]}
      - {id: v11_cane3_6, shape: cylinder, radius: 0.004439541, length: 0.06, position: [0.353554525, 0.209207205, 0.555802818], orientation: [0.677018607, -0.002217799, 0.735962559, 0]}
      - {id: v11_cane3_7, shape: cylinder, radius: 0.004205881, length: 0.06, position: [0.41321204, 0.205615843, 0.552481531], orientation: [0.697345697, 0.087987258, 0.711313729, 0]}
      - {id: v11_cane3_8, shape: cylinder, radius: 0.003972221, length: 0.06, position: [0.472531048, 0.196802316, 0.551461959], orientation: [0.704780906, 0.121363366, 0.698966958, 0]}
      - {id: v11_cane3_9, shape: cylinder, radius: 0.00373856, length: 0.06, position: [0.531770907, 0.18732539, 0.551503494], orientation: [0.70991275, 0.102004325, 0.696863692, 0]}
      - {id: v11_cane3_10, shape: cylinder, radius: 0.0035049, length: 0.06, position: [0.59046791, 0.175506677, 0.550220798], orientation: [0.688945296, 0.180804465, 0.701900366, 0]}
      - {id: v11_cane4_0, shape: cylinder, radius: 0.00685967, length: 0.06, position: [0.001921703, 0.193130683, 0.519585703], orientation: [0.63401154, -0.061715532, 0.77085703, 0]}
      - {id: v11_cane4_1, shape: cylinder, radius: 0.006631014, length: 0.06, position: [0.060559993, 0.200012193, 0.509219168], orientation: [0.652114845, -0.115874501, 0.749212473, 0]}
      - {id: v11_cane4_2, shape: cylinder, radius: 0.006402358, length: 0.06, position: [0.119318594, 0.207156362, 0.499613616], orientation: [0.643936098, -0.067562595, 0.762090282, 0]}
      - {id: v11_cane4_3, shape: cylinder, radius: 0.006173703, length: 0.06, position: [0.177852241, 0.209511448, 0.48716197], orientation: [0.614669726, 0.006921699, 0.788754219, 0]}
      - {id: v11_cane4_4, shape: cylinder, radius: 0.005945047, length: 0.06, position: [0.236236189, 0.213185008, 0.474693617], orientation: [0.643719852, -0.101722148, 0.758470406, 0]}
      - {id: v11_cane4_5, shape: cylinder, radius: 0.005716391, length: 0.06, position: [0.295117453, 0.217443361, 0.464604604], orientation: [0.646122687, -0.008499912, 0.763186232, 0]}
      - {id: v11_cane4_6, shape: cylinder, radius: 0.005487736, length: 0.06, position: [0.354551264, 0.217001674, 0.456727984], orientation: [0.671750311, 0.019134267, 0.740530485, 0]}
      - {id: v11_cane4_7, shape: cylinder, radius: 0.00525908, length: 0.06, position: [0.414050867, 0.212552002, 0.451120042], orientation: [0.674748704, 0.090860117, 0.732433359, 0]}
      - {id: v11_cane4_8, shape: cylinder, radius: 0.005030424, length: 0.06, position: [0.472827987, 0.202792289, 0.444593322], orientation: [0.660254134, 0.153507757, 0.735186947, 0]}
      - {id: v11_cane4_9, shape: cylinder, radius: 0.004801769, length: 0.06, position: [0.530008819, 0.18704971, 0.436332744], orientation: [0.652984057, 0.246594366, 0.716102674, 0]}
      - {id: v11_cane4_10, shape: cylinder, radius: 0.004573113, length: 0.06, position: [0.586559113, 0.16927424, 0.427199222], orientation: [0.649142863, 0.208329559, 0.731582079, 0]}
      - {id: v11_cane4_11, shape: cylinder, radius: 0.004344457, length: 0.06, position: [0.642494767, 0.149751265, 0.418383829], orientation: [0.657031448, 0.289403603, 0.696100015, 0]}
      - {id: v11_cane4_12, shape: cylinder, radius: 0.004115802, length: 0.06, position: [0.698777716, 0.131227854, 0.410095019], orientation: [0.65586801, 0.180792858, 0.732905926, 0]}
      - {id: v11_cane5_0, shape: cylinder, radius: 0.006739082, length: 0.06, position: [-5.405e-06, 0.248519413, 0.559055199], orientation: [0.799776975, 0.185471953, 0.570926391, 0]}
      - {id: v11_cane5_1, shape: cylinder, radius: 0.006494025, length: 0.06, position: [0.054509235, 0.228347445, 0.573563297], orientation: [0.775988682, 0.242095376, 0.582435743, 0]}
      - {id: v11_cane5_2, shape: cylinder, radius: 0.006248967, length: 0.06, position: [0.107136989, 0.203097872, 0.587032056], orientation: [0.788873168, 0.295311037, 0.538953167, 0]}
      - {id: v11_cane5_3, shape: cylinder, radius: 0.00600391, length: 0.06, position: [0.158157452, 0.175911446, 0.603016821], orientation: [0.802553347, 0.274304689, 0.529778314, 0]}
      - {id: v11_cane5_4, shape: cylinder, radius: 0.005758852, length: 0.06, position: [0.210457385, 0.152386214, 0.620374138], orientation: [0.803241401, 0.214061493, 0.555860531, 0]}
      - {id: v11_cane5_5, shape: cylinder, radius: 0.005513795, length: 0.06, position: [0.265086446, 0.134030002, 0.636852429], orientation: [0.793373449, 0.168891208, 0.584837012, 0]}
      - {id: v11_cane5_6, shape: cylinder, radius: 0.005268737, length: 0.06, position: [0.320860437, 0.117594648, 0.651632068], orientation: [0.78542084, 0.178157703, 0.59276803, 0]}
      - {id: v11_cane5_7, shape: cylinder, radius: 0.00502368, length: 0.06, position: [0.37656238, 0.101641473, 0.667121384], orientation: [0.800792963, 0.157290932, 0.577918846, 0]}
      - {id: v11_cane5_8, shape: cylinder, radius: 0.004778622, length: 0.06, position: [0.432200202, 0.087446686, 0.684496786], orientation: [0.805183615, 0.137387701, 0.576891641, 0]}
      - {id: v11_cane5_9, shape: cylinder, radius: 0.004533564, length: 0.06, position: [0.488528321, 0.075137761, 0.701010567], orientation: [0.79177587, 0.119385328, 0.59903098, 0]}
      - {id: v11_cane5_10, shape: cylinder, radius: 0.004288507, length: 0.06, position: [0.546151669, 0.06640556, 0.714950379], orientation: [0.778088152, 0.065558454, 0.624724673, 0]}
      - {id: v11_cane5_11, shape: cylinder, radius: 0.004043449, length: 0.06, position: [0.60447834, 0.059688108, 0.72729652], orientation: [0.774821172, 0.078659795, 0.627267716, 0]}
      - {id: v11_cane6_0, shape: cylinder, radius: 0.005299521, length: 0.06, position: [-0.000643064, 0.396516503, 0.530593431], orientation: [0.809913362, -0.202027082, 0.550659064, 0]}
      - {id: v11_cane6_1, shape: cylinder, radius: 0.005136459, length: 0.06, position: [0.053191488, 0.413395933, 0.550770079], orientation: [0.824813811, -0.142698142, 0.547100921, 0]}
      - {id: v11_cane6_2, shape: cylinder, radius: 0.004973397, length: 0.06, position: [0.107692885, 0.428637104, 0.570584389], orientation: [0.806176582, -0.169094608, 0.566997647, 0]}
      - {id: v11_cane6_3, shape: cylinder, radius: 0.004810334, length: 0.06, position: [0.162424275, 0.442930961, 0.590397554], orientation: [0.824802239, -0.123557904, 0.551756025, 0]}
      - {id: v11_cane6_4, shape: cylinder, radius: 0.004647272, length: 0.06, position: [0.218100953, 0.452259574, 0.610420893], orientation: [0.808346203, -0.066266215, 0.584965987, 0]}
      - {id: v11_cane6_5, shape: cylinder, radius: 0.00448421, length: 0.06, position: [0.274164945, 0.459547602, 0.630420608], orientation: [0.824563523, -0.082347929, 0.55974442, 0]}
      - {id: v11_cane6_6, shape: cylinder, radius: 0.004321148, length: 0.06, position: [0.329213496, 0.468721879, 0.652424044], orientation: [0.828745393, -0.102568921, 0.550146062, 0]}
      - {id: v11_cane6_7, shape: cylinder, radius: 0.004158086, length: 0.06, position: [0.384184491, 0.474886242, 0.675306737], orientation: [0.833402231, -0.02128127, 0.552257032, 0]}
      - {id: v11_cane6_8, shape: cylinder, radius: 0.003995024, length: 0.06, position: [0.439924047, 0.475696712, 0.697418329], orientation: [0.820955092, 0.005150136, 0.570969537, 0]}
      - {id: v11_cane6_9, shape: cylinder, radius: 0.003831961, length: 0.06, position: [0.496099225, 0.477052638, 0.718371316], orientation: [0.82173547, -0.032646512, 0.568933232, 0]}
      - {id: v11_cane6_10, shape: cylinder, radius: 0.003668899, length: 0.06, position: [0.552255369, 0.481700878, 0.738928873], orientation: [0.81693131, -0.061992828, 0.573393515, 0]}
      - {id: v11_cane6_11, shape: cylinder, radius: 0.003505837, length: 0.06, position: [0.608477481, 0.491166714, 0.757226226], orientation: [0.798485518, -0.134154019, 0.586876117, 0]}
      - {id: v11_cane6_12, shape: cylinder, radius: 0.003342775, length: 0.06, position: [0.665344155, 0.501429604, 0.773144386], orientation: [0.792290067, -0.080687776, 0.604785857, 0]}
      - {id: v11_cane6_13, shape: cylinder, radius: 0.003179713, length: 0.06, position: [0.722660758, 0.512276277, 0.786706309], orientation: [0.773504034, -0.151065494, 0.615524757, 0]}
  - name: vine_12
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v12_trunk, shape: cylinder, radius: 0.03, length: 0.800145057, position: [-0.412144636, 0.005559211, 0.579981801], orientation: [0.705776677, -0.013223692, 0.70831096, 0]}
      - {id: v12_cordonL1, shape: cylinder, radius: 0.018, length: 0.123776227, position: [-0.022955105, -0.047745469, 0.582948698], orientation: [0.732201046, 0.670561929, -0.119282555, 0]}
      - {id: v12_cordonL2, shape: cylinder, radius: 0.018, length: 0.121679194, position: [-0.031057326, -0.169290294, 0.586505072], orientation: [0.701773909, 0.711693397, 0.031715737, 0]}
      - {id: v12_cordonL3, shape: cylinder, radius: 0.018, length: 0.124189448, position: [-0.015666695, -0.29083512, 0.584315807], orientation: [0.699809315, 0.699265438, 0.145927273, 0]}
      - {id: v12_cordonR1, shape: cylinder, radius: 0.018, length: 0.14531463, position: [-0.019846192, 0.085263285, 0.57977521], orientation: [0.713390639, -0.69681741, -0.074291947, 0]}
      - {id: v12_cordonR2, shape: cylinder, radius: 0.018, length: 0.144730399, position: [-0.024887992, 0.229735967, 0.584472142], orientation: [0.723526597, -0.689829052, 0.025399648, 0]}
      - {id: v12_cordonR3, shape: cylinder, radius: 0.018, length: 0.146835258, position: [-0.012623818, 0.37420865, 0.578938073], orientation: [0.662689242, -0.74236155, 0.098703082, 0]}
      - {id: v12_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.032144636, 0, 0.578478102], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v12_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.287855364, 0, 0.608478102], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v12_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.537855364, 0, 0.608478102], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v12_cane0_0, shape: cylinder, radius: 0.005209067, length: 0.06, position: [0.034486374, -0.301200011, 0.595909108], orientation: [0.782838949, -0.256324879, 0.566975075, 0]}
      - {id: v12_cane0_1, shape: cylinder, radius: 0.004977553, length: 0.06, position: [0.088613593, -0.278170436, 0.607493917], orientation: [0.761737053, -0.240457202, 0.601611998, 0]}
      - {id: v12_cane0_2, shape: cylinder, radius: 0.004746039, length: 0.06, position: [0.144076716, -0.258292651, 0.618542091], orientation: [0.777105459, -0.190619238, 0.599809479, 0]}
      - {id: v12_cane0_3, shape: cylinder, radius: 0.004514525, length: 0.06, position: [0.199263586, -0.238321832, 0.63079582], orientation: [0.774813469, -0.238400274, 0.585516351, 0]}
      - {id: v12_cane0_4, shape: cylinder, radius: 0.004283011, length: 0.06, position: [0.253992731, -0.216107903, 0.641214361], orientation: [0.757170023, -0.24501287, 0.605526423, 0]}
      - {id: v12_cane0_5, shape: cylinder, radius: 0.004051497, length: 0.06, position: [0.308946728, -0.193322357, 0.648922368], orientation: [0.745090822, -0.26069668, 0.613903012, 0]}
      - {id: v12_cane0_6, shape: cylinder, radius: 0.003819983, length: 0.06, position: [0.364265876, -0.171296464, 0.656163503], orientation: [0.752014132, -0.229856727, 0.617770694, 0]}
      - {id: v12_cane0_7, shape: cylinder, radius: 0.003588469, length: 0.06, position: [0.420250203, -0.151297523, 0.664234779], orientation: [0.754318247, -0.212722113, 0.6210904, 0]}
      - {id: v12_cane0_8, shape: cylinder, radius: 0.003356954, length: 0.06, position: [0.477227404, -0.134665364, 0.6725722], orientation: [0.754957609, -0.154634481, 0.637281089, 0]}
      - {id: v12_cane0_9, shape: cylinder, radius: 0.00312544, length: 0.06, position: [0.535637556, -0.124069004, 0.680553196], orientation: [0.750370318, -0.079778648, 0.656185761, 0]}
      - {id: v12_cane1_0, shape: cylinder, radius: 0.005432223, length: 0.06, position: [0.037516889, -0.129627813, 0.601863626], orientation: [0.756765168, 0.023824567, 0.653252531, 0]}
      - {id: v12_cane1_1, shape: cylinder, radius: 0.005251149, length: 0.06, position: [0.097063388, -0.132348678, 0.608275059], orientation: [0.730865032, 0.037377832, 0.681497764, 0]}
      - {id: v12_cane1_2, shape: cylinder, radius: 0.005070075, length: 0.06, position: [0.156825756, -0.135843206, 0.612299379], orientation: [0.730005688, 0.04236128, 0.682126981, 0]}
      - {id: v12_cane1_3, shape: cylinder, radius: 0.004889001, length: 0.06, position: [0.21668398, -0.136678392, 0.613943769], orientation: [0.703205661, -0.024180984, 0.710575174, 0]}
      - {id: v12_cane1_4, shape: cylinder, radius: 0.004707927, length: 0.06, position: [0.276521424, -0.137836798, 0.611655095], orientation: [0.683635306, 0.053114547, 0.727888462, 0]}
      - {id: v12_cane1_5, shape: cylinder, radius: 0.004526853, length: 0.06, position: [0.336217259, -0.141657153, 0.607064838], orientation: [0.675380251, 0.040512871, 0.736356045, 0]}
      - {id: v12_cane1_6, shape: cylinder, radius: 0.004345779, length: 0.06, position: [0.395956412, -0.141155671, 0.603249598], orientation: [0.693018175, -0.051542103, 0.719075254, 0]}
      - {id: v12_cane1_7, shape: cylinder, radius: 0.004164705, length: 0.06, position: [0.455759649, -0.136684557, 0.602676898], orientation: [0.714269417, -0.054319786, 0.697759672, 0]}
      - {id: v12_cane1_8, shape: cylinder, radius: 0.003983631, length: 0.06, position: [0.515650807, -0.134598901, 0.602469277], orientation: [0.697394327, 0.005790177, 0.716664236, 0]}
      - {id: v12_cane1_9, shape: cylinder, radius: 0.003802556, length: 0.06, position: [0.575531363, -0.137302864, 0.601045423], orientation: [0.699935893, 0.058616803, 0.71179619, 0]}
      - {id: v12_cane1_10, shape: cylinder, radius: 0.003621482, length: 0.06, position: [0.635398543, -0.140895786, 0.600941014], orientation: [0.712986399, 0.026443749, 0.700679045, 0]}
      - {id: v12_cane1_11, shape: cylinder, radius: 0.003440408, length: 0.06, position: [0.695368778, -0.142520322, 0.601336108], orientation: [0.70585784, 0.01164762, 0.708257751, 0]}
      - {id: v12_cane1_12, shape: cylinder, radius: 0.003259334, length: 0.06, position: [0.754974843, -0.147546747, 0.602867407], orientation: [0.726144862, 0.10404561, 0.679623536, 0]}
      - {id: v12_cane2_0, shape: cylinder, radius: 0.006041605, length: 0.06, position: [0.037003558, -0.041476333, 0.578647402], orientation: [0.64757721, -0.13365996, 0.750185825, 0]}
      - {id: v12_cane2_1, shape: cylinder, radius: 0.005855709, length: 0.06, position: [0.095167954, -0.029650373, 0.57005804], orientation: [0.661428547, -0.167129435, 0.731149799, 0]}
      - {id: v12_cane2_2, shape: cylinder, radius: 0.005669814, length: 0.06, position: [0.152798403, -0.01481461, 0.562574513], orientation: [0.661654618, -0.206631286, 0.720775054, 0]}
      - {id: v12_cane2_3, shape: cylinder, radius: 0.005483918, length: 0.06, position: [0.210081907, 0.001544196, 0.555441943], orientation: [0.665835561, -0.204146827, 0.717626002, 0]}
      - {id: v12_cane2_4, shape: cylinder, radius: 0.005298023, length: 0.06, position: [0.266685809, 0.020174649, 0.548890202], orientation: [0.668929986, -0.260982982, 0.696003274, 0]}
      - {id: v12_cane2_5, shape: cylinder, radius: 0.005112127, length: 0.06, position: [0.322363239, 0.040777561, 0.5404696], orientation: [0.642019713, -0.262924206, 0.720195494, 0]}
      - {id: v12_cane2_6, shape: cylinder, radius: 0.004926232, length: 0.06, position: [0.376865803, 0.06301979, 0.529104795], orientation: [0.631187188, -0.319875461, 0.706599195, 0]}
      - {id: v12_cane2_7, shape: cylinder, radius: 0.004740336, length: 0.06, position: [0.42966774, 0.088490804, 0.516420884], orientation: [0.624663285, -0.35637696, 0.694831809, 0]}
      - {id: v12_cane2_8, shape: cylinder, radius: 0.00455444, length: 0.06, position: [0.480588315, 0.116567461, 0.501808547], orientation: [0.605191564, -0.405373595, 0.685138978, 0]}
      - {id: v12_cane2_9, shape: cylinder, radius: 0.004368545, length: 0.06, position: [0.532621379, 0.141910985, 0.486729877], orientation: [0.618410865, -0.28631999, 0.731839371, 0]}
      - {id: v12_cane2_10, shape: cylinder, radius: 0.004182649, length: 0.06, position: [0.586369727, 0.164819575, 0.473205941], orientation: [0.626234045, -0.326948755, 0.707767923, 0]}
      - {id: v12_cane2_11, shape: cylinder, radius: 0.003996754, length: 0.06, position: [0.63889566, 0.191534557, 0.462344178], orientation: [0.653300497, -0.368135713, 0.661569768, 0]}
      - {id: v12_cane2_12, shape: cylinder, radius: 0.003810858, length: 0.06, position: [0.690427166, 0.220830774, 0.45308621], orientation: [0.647224063, -0.382814951, 0.659206892, 0]}
      - {id: v12_cane2_13, shape: cylinder, radius: 0.003624963, length: 0.06, position: [0.741712899, 0.250767608, 0.444604011], orientation: [0.663122182, -0.378784174, 0.645593929, 0]}
      - {id: v12_cane3_0, shape: cylinder, radius: 0.006661507, length: 0.06, position: [0.035930244, 0.125808227, 0.559954408], orientation: [0.717325735, 0.244832305, 0.652304325, 0]}
      - {id: v12_cane3_1, shape: cylinder, radius: 0.006280849, length: 0.06, position: [0.092063722, 0.105140272, 0.564004011], orientation: [0.743597454, 0.227060236, 0.628893056, 0]}
      - {id: v12_cane3_2, shape: cylinder, radius: 0.005900192, length: 0.06, position: [0.147460537, 0.083425267, 0.571472174], orientation: [0.755997491, 0.255391506, 0.602696417, 0]}
      - {id: v12_cane3_3, shape: cylinder, radius: 0.005519534, length: 0.06, position: [0.201890839, 0.060174735, 0.581234317], orientation: [0.768875916, 0.252880238, 0.587266048, 0]}
      - {id: v12_cane3_4, shape: cylinder, radius: 0.005138877, length: 0.06, position: [0.254358229, 0.034087512, 0.593641563], orientation: [0.784612814, 0.30633393, 0.539019717, 0]}
      - {id: v12_cane3_5, shape: cylinder, radius: 0.004758219, length: 0.06, position: [0.304112726, 0.004159847, 0.608653561], orientation: [0.796606987, 0.324427082, 0.510063111, 0]}
      - {id: v12_cane3_6, shape: cylinder, radius: 0.004377561, length: 0.06, position: [0.353993669, -0.025494051, 0.623764885], orientation: [0.785667047, 0.300115378, 0.54097879, 0]}
      - {id: v12_cane3_7, shape: cylinder, radius: 0.003996904, length: 0.06, position: [0.406789402, -0.050658539, 0.636603264], orientation: [0.772463771, 0.237703541, 0.588894515, 0]}
      - {id: v12_cane4_0, shape: cylinder, radius: 0.00527022, length: 0.06, position: [0.035697555, 0.259794469, 0.592182847], orientation: [0.697419837, 0.266269098, 0.66536181, 0]}
      - {id: v12_cane4_1, shape: cylinder, radius: 0.005006709, length: 0.06, position: [0.089865648, 0.234266779, 0.591332271], orientation: [0.706703131, 0.339265721, 0.620861865, 0]}
      - {id: v12_cane4_2, shape: cylinder, radius: 0.004743198, length: 0.06, position: [0.143407818, 0.207280154, 0.590598669], orientation: [0.698816123, 0.300532466, 0.649104201, 0]}
      - {id: v12_cane4_3, shape: cylinder, radius: 0.004479687, length: 0.06, position: [0.197997869, 0.182408078, 0.589587617], orientation: [0.703423891, 0.290745989, 0.648584304, 0]}
      - {id: v12_cane4_4, shape: cylinder, radius: 0.004216176, length: 0.06, position: [0.251256385, 0.155069455, 0.590993223], orientation: [0.727063676, 0.345397588, 0.593362383, 0]}
      - {id: v12_cane4_5, shape: cylinder, radius: 0.003952665, length: 0.06, position: [0.302718697, 0.124719891, 0.59621022], orientation: [0.747213732, 0.340866368, 0.570510086, 0]}
      - {id: v12_cane4_6, shape: cylinder, radius: 0.003689154, length: 0.06, position: [0.35348705, 0.093558453, 0.603352501], orientation: [0.748805482, 0.353439274, 0.560687997, 0]}
      - {id: v12_cane4_7, shape: cylinder, radius: 0.003425643, length: 0.06, position: [0.40331775, 0.061185284, 0.611559164], orientation: [0.758991484, 0.362185294, 0.541067223, 0]}
      - {id: v12_cane4_8, shape: cylinder, radius: 0.003162132, length: 0.06, position: [0.454012181, 0.03012197, 0.619104862], orientation: [0.741413221, 0.327518236, 0.585694665, 0]}
      - {id: v12_cane5_0, shape: cylinder, radius: 0.006089966, length: 0.06, position: [0.037016547, 0.274832756, 0.566258514], orientation: [0.785621651, 0.008880224, 0.618643486, 0]}
      - {id: v12_cane5_1, shape: cylinder, radius: 0.005683968, length: 0.06, position: [0.095574903, 0.272390262, 0.578921763], orientation: [0.770618429, 0.043772294, 0.635791808, 0]}
      - {id: v12_cane5_2, shape: cylinder, radius: 0.00527797, length: 0.06, position: [0.1537697, 0.2668493, 0.59219015], orientation: [0.792014542, 0.074010817, 0.605999476, 0]}
      - {id: v12_cane5_3, shape: cylinder, radius: 0.004871973, length: 0.06, position: [0.210493793, 0.25692857, 0.608721489], orientation: [0.805130599, 0.132559674, 0.578093981, 0]}
      - {id: v12_cane5_4, shape: cylinder, radius: 0.004465975, length: 0.06, position: [0.266198767, 0.242272807, 0.625378187], orientation: [0.793332428, 0.173363483, 0.583582694, 0]}
      - {id: v12_cane5_5, shape: cylinder, radius: 0.004059977, length: 0.06, position: [0.320994059, 0.222176028, 0.638599392], orientation: [0.768750333, 0.256795251, 0.585729566, 0]}
      - {id: v12_cane5_6, shape: cylinder, radius: 0.003653979, length: 0.06, position: [0.375294807, 0.199037478, 0.649352743], orientation: [0.766971613, 0.24542117, 0.592893747, 0]}
      - {id: v12_cane6_0, shape: cylinder, radius: 0.005684416, length: 0.06, position: [0.037328917, 0.348441466, 0.578649735], orientation: [0.754384755, -0.083024448, 0.651160949, 0]}
      - {id: v12_cane6_1, shape: cylinder, radius: 0.005494936, length: 0.06, position: [0.096347854, 0.352224544, 0.587998371], orientation: [0.765972732, -0.00054692, 0.642872829, 0]}
      - {id: v12_cane6_2, shape: cylinder, radius: 0.005305455, length: 0.06, position: [0.155658669, 0.352811376, 0.596903066], orientation: [0.749464719, -0.01249107, 0.661926437, 0]}
      - {id: v12_cane6_3, shape: cylinder, radius: 0.005115975, length: 0.06, position: [0.215181698, 0.349800036, 0.601915911], orientation: [0.7223919, 0.08243535, 0.686552515, 0]}
      - {id: v12_cane6_4, shape: cylinder, radius: 0.004926494, length: 0.06, position: [0.274933603, 0.346374967, 0.603792304], orientation: [0.713738857, -0.00345525, 0.700403388, 0]}
      - {id: v12_cane6_5, shape: cylinder, radius: 0.004737014, length: 0.06, position: [0.334672203, 0.350298056, 0.603345026], orientation: [0.695069927, -0.090521365, 0.713220638, 0]}
      - {id: v12_cane6_6, shape: cylinder, radius: 0.004547533, length: 0.06, position: [0.394277075, 0.353959318, 0.599445687], orientation: [0.672226756, 0.002822932, 0.740339935, 0]}
      - {id: v12_cane6_7, shape: cylinder, radius: 0.004358053, length: 0.06, position: [0.453553463, 0.357710599, 0.592112577], orientation: [0.652604544, -0.098710628, 0.75124132, 0]}
      - {id: v12_cane6_8, shape: cylinder, radius: 0.004168572, length: 0.06, position: [0.511803491, 0.368145875, 0.582624194], orientation: [0.644955502, -0.169782664, 0.745121633, 0]}
      - {id: v12_cane6_9, shape: cylinder, radius: 0.003979092, length: 0.06, position: [0.569638004, 0.379572878, 0.571632985], orientation: [0.633123678, -0.127854627, 0.763418367, 0]}
      - {id: v12_cane6_10, shape: cylinder, radius: 0.003789611, length: 0.06, position: [0.627933154, 0.389298582, 0.56142862], orientation: [0.655043238, -0.12388078, 0.745366962, 0]}
      - {id: v12_cane6_11, shape: cylinder, radius: 0.00360013, length: 0.06, position: [0.686509257, 0.400280042, 0.554883472], orientation: [0.67958264, -0.149911227, 0.718118416, 0]}
      - {id: v12_cane6_12, shape: cylinder, radius: 0.00341065, length: 0.06, position: [0.743735312, 0.416480559, 0.548431429], orientation: [0.656226621, -0.256209582, 0.709734649, 0]}
  - name: vine_13
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v13_trunk, shape: cylinder, radius: 0.03, length: 0.80161329, position: [-0.499668188, -0.076415435, 0.520522401], orientation: [0.711705317, 0.043595764, 0.701124062, 0]}
      - {id: v13_cordonL1, shape: cylinder, radius: 0.018, length: 0.133528819, position: [-0.105919847, -0.167714259, 0.52332961], orientation: [0.694157742, 0.716656083, -0.067446927, 0]}
      - {id: v13_cordonL2, shape: cylinder, radius: 0.018, length: 0.132886463, position: [-0.111634316, -0.300568054, 0.51953498], orientation: [0.69976947, 0.714345376, 0.005776883, 0]}
      - {id: v13_cordonL3, shape: cylinder, radius: 0.018, length: 0.132889354, position: [-0.109986354, -0.433421849, 0.519225569], orientation: [0.712737069, 0.701333256, 0.011727481, 0]}
      - {id: v13_cordonR1, shape: cylinder, radius: 0.018, length: 0.140143649, position: [-0.104749531, -0.03140175, 0.526244284], orientation: [0.709583808, -0.702765852, -0.051097714, 0]}
      - {id: v13_cordonR2, shape: cylinder, radius: 0.018, length: 0.140351656, position: [-0.114097946, 0.108369473, 0.521998957], orientation: [0.682823723, -0.72922513, -0.044524973, 0]}
      - {id: v13_cordonR3, shape: cylinder, radius: 0.018, length: 0.140591579, position: [-0.113221573, 0.248140696, 0.522833585], orientation: [0.734595611, -0.676675, 0.049801943, 0]}
      - {id: v13_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.119668188, 0, 0.525752494], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v13_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.200331812, 0, 0.555752494], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v13_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.450331812, 0, 0.555752494], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v13_cane0_0, shape: cylinder, radius: 0.005571455, length: 0.06, position: [-0.051160358, -0.407169919, 0.512211309], orientation: [0.752922729, 0.186776867, 0.631048149, 0]}
      - {id: v13_cane0_1, shape: cylinder, radius: 0.005253086, length: 0.06, position: [0.006536567, -0.422001529, 0.518892226], orientation: [0.737872605, 0.14442189, 0.659307467, 0]}
      - {id: v13_cane0_2, shape: cylinder, radius: 0.004934717, length: 0.06, position: [0.065540521, -0.430761579, 0.523899559], orientation: [0.7341659, 0.053715207, 0.676842011, 0]}
      - {id: v13_cane0_3, shape: cylinder, radius: 0.004616349, length: 0.06, position: [0.125330679, -0.432203482, 0.527031522], orientation: [0.71637965, -0.021502792, 0.697379256, 0]}
      - {id: v13_cane0_4, shape: cylinder, radius: 0.00429798, length: 0.06, position: [0.185187324, -0.431065481, 0.53048047], orientation: [0.737755154, -0.004828852, 0.675051121, 0]}
      - {id: v13_cane0_5, shape: cylinder, radius: 0.003979611, length: 0.06, position: [0.244629109, -0.427760191, 0.537214544], orientation: [0.753625838, -0.068370355, 0.653738167, 0]}
      - {id: v13_cane0_6, shape: cylinder, radius: 0.003661242, length: 0.06, position: [0.303498912, -0.422127333, 0.547165572], orientation: [0.773239012, -0.054776464, 0.631744386, 0]}
      - {id: v13_cane0_7, shape: cylinder, radius: 0.003342873, length: 0.06, position: [0.362452299, -0.417874563, 0.557317669], orientation: [0.755845917, -0.03773812, 0.653661062, 0]}
      - {id: v13_cane1_0, shape: cylinder, radius: 0.00608432, length: 0.06, position: [-0.051198943, -0.399654404, 0.509425401], orientation: [0.71797493, 0.218550004, 0.660869045, 0]}
      - {id: v13_cane1_1, shape: cylinder, radius: 0.005863072, length: 0.06, position: [0.005246966, -0.419836407, 0.511526714], orientation: [0.720786986, 0.248968568, 0.646900899, 0]}
      - {id: v13_cane1_2, shape: cylinder, radius: 0.005641824, length: 0.06, position: [0.0610619, -0.441781641, 0.512985615], orientation: [0.710479515, 0.2622181, 0.653039453, 0]}
      - {id: v13_cane1_3, shape: cylinder, radius: 0.005420576, length: 0.06, position: [0.116674497, -0.464278834, 0.513953197], orientation: [0.715084064, 0.263818823, 0.64734412, 0]}
      - {id: v13_cane1_4, shape: cylinder, radius: 0.005199328, length: 0.06, position: [0.1720245, -0.4873643, 0.513567979], orientation: [0.694431051, 0.282396816, 0.661828946, 0]}
      - {id: v13_cane1_5, shape: cylinder, radius: 0.00497808, length: 0.06, position: [0.226075937, -0.512964918, 0.50973695], orientation: [0.673732169, 0.342230737, 0.654952737, 0]}
      - {id: v13_cane1_6, shape: cylinder, radius: 0.004756832, length: 0.06, position: [0.278025615, -0.542468509, 0.504615287], orientation: [0.678766465, 0.384748915, 0.625495291, 0]}
      - {id: v13_cane1_7, shape: cylinder, radius: 0.004535584, length: 0.06, position: [0.330879717, -0.570389559, 0.501790315], orientation: [0.701564829, 0.291058161, 0.650455178, 0]}
      - {id: v13_cane1_8, shape: cylinder, radius: 0.004314336, length: 0.06, position: [0.386318505, -0.593126744, 0.499657251], orientation: [0.687208655, 0.254299645, 0.680496844, 0]}
      - {id: v13_cane1_9, shape: cylinder, radius: 0.004093088, length: 0.06, position: [0.442044433, -0.614541777, 0.494111571], orientation: [0.659785016, 0.276090383, 0.698897584, 0]}
      - {id: v13_cane1_10, shape: cylinder, radius: 0.00387184, length: 0.06, position: [0.496083828, -0.638695508, 0.484786559], orientation: [0.639739681, 0.344518066, 0.687051994, 0]}
      - {id: v13_cane1_11, shape: cylinder, radius: 0.003650592, length: 0.06, position: [0.54793127, -0.666144557, 0.472367162], orientation: [0.619470081, 0.382717881, 0.685407793, 0]}
      - {id: v13_cane2_0, shape: cylinder, radius: 0.006038712, length: 0.06, position: [-0.052384837, -0.325177305, 0.508982238], orientation: [0.740375406, -0.273183609, 0.614178291, 0]}
      - {id: v13_cane2_1, shape: cylinder, radius: 0.005770325, length: 0.06, position: [0.001795986, -0.300761801, 0.516943817], orientation: [0.764550361, -0.267695434, 0.586346229, 0]}
      - {id: v13_cane2_2, shape: cylinder, radius: 0.005501938, length: 0.06, position: [0.056370405, -0.278234794, 0.527399869], orientation: [0.767938984, -0.222391992, 0.600675885, 0]}
      - {id: v13_cane2_3, shape: cylinder, radius: 0.005233551, length: 0.06, position: [0.11206995, -0.259252988, 0.538983464], orientation: [0.776742956, -0.187423594, 0.601284273, 0]}
      - {id: v13_cane2_4, shape: cylinder, radius: 0.004965164, length: 0.06, position: [0.168483443, -0.24587756, 0.553693334], orientation: [0.801145986, -0.096541501, 0.590630889, 0]}
      - {id: v13_cane2_5, shape: cylinder, radius: 0.004696776, length: 0.06, position: [0.225835699, -0.240080962, 0.569943147], orientation: [0.793092251, -0.024292426, 0.608616924, 0]}
      - {id: v13_cane2_6, shape: cylinder, radius: 0.004428389, length: 0.06, position: [0.283211419, -0.239862697, 0.587261227], orientation: [0.812181851, 0.019242477, 0.58308693, 0]}
      - {id: v13_cane2_7, shape: cylinder, radius: 0.004160002, length: 0.06, position: [0.339773932, -0.243014858, 0.606977512], orientation: [0.817903036, 0.045124689, 0.57358381, 0]}
      - {id: v13_cane2_8, shape: cylinder, radius: 0.003891615, length: 0.06, position: [0.396713995, -0.244095464, 0.625466511], orientation: [0.799490222, -0.023636957, 0.600213861, 0]}
      - {id: v13_cane2_9, shape: cylinder, radius: 0.003623227, length: 0.06, position: [0.454446192, -0.241307429, 0.641545673], orientation: [0.792969998, -0.034767696, 0.60826786, 0]}
      - {id: v13_cane3_0, shape: cylinder, radius: 0.005265692, length: 0.06, position: [-0.049936074, -0.32522003, 0.519618004], orientation: [0.725888063, 0.08402934, 0.68266067, 0]}
      - {id: v13_cane3_1, shape: cylinder, radius: 0.005103671, length: 0.06, position: [0.009746022, -0.329102136, 0.522950129], orientation: [0.727063919, 0.005097037, 0.686550856, 0]}
      - {id: v13_cane3_2, shape: cylinder, radius: 0.004941649, length: 0.06, position: [0.069537579, -0.326381271, 0.525571787], orientation: [0.717685416, -0.068349765, 0.693005017, 0]}
      - {id: v13_cane3_3, shape: cylinder, radius: 0.004779628, length: 0.06, position: [0.129318723, -0.322428277, 0.528089368], orientation: [0.725870046, -0.023185418, 0.687440989, 0]}
      - {id: v13_cane3_4, shape: cylinder, radius: 0.004617607, length: 0.06, position: [0.18915446, -0.319523205, 0.531323415], orientation: [0.725956927, -0.043512589, 0.686362291, 0]}
      - {id: v13_cane3_5, shape: cylinder, radius: 0.004455585, length: 0.06, position: [0.248943142, -0.316817101, 0.535348422], orientation: [0.734894544, -0.018388306, 0.677932061, 0]}
      - {id: v13_cane3_6, shape: cylinder, radius: 0.004293564, length: 0.06, position: [0.308475072, -0.318700875, 0.541526782], orientation: [0.750268401, 0.05985818, 0.658418047, 0]}
      - {id: v13_cane3_7, shape: cylinder, radius: 0.004131543, length: 0.06, position: [0.367890781, -0.324063465, 0.547801757], orientation: [0.735989297, 0.060417716, 0.674291817, 0]}
      - {id: v13_cane3_8, shape: cylinder, radius: 0.003969522, length: 0.06, position: [0.427619117, -0.325914119, 0.551788193], orientation: [0.724403447, -0.018805206, 0.689119736, 0]}
      - {id: v13_cane3_9, shape: cylinder, radius: 0.0038075, length: 0.06, position: [0.487558554, -0.324451479, 0.553856735], orientation: [0.713943517, -0.015063901, 0.700041237, 0]}
      - {id: v13_cane3_10, shape: cylinder, radius: 0.003645479, length: 0.06, position: [0.54746987, -0.322413273, 0.552821415], orientation: [0.687771273, -0.033754436, 0.725142272, 0]}
      - {id: v13_cane3_11, shape: cylinder, radius: 0.003483458, length: 0.06, position: [0.607114535, -0.32241877, 0.547366274], orientation: [0.66034208, 0.035295272, 0.750135042, 0]}
      - {id: v13_cane3_12, shape: cylinder, radius: 0.003321436, length: 0.06, position: [0.666617826, -0.3218918, 0.540480963], orientation: [0.670218738, -0.047879565, 0.740617574, 0]}
      - {id: v13_cane3_13, shape: cylinder, radius: 0.003159415, length: 0.06, position: [0.726006683, -0.321829309, 0.532960863], orientation: [0.652282032, 0.047599425, 0.756480301, 0]}
      - {id: v13_cane4_0, shape: cylinder, radius: 0.006887044, length: 0.06, position: [-0.049980297, -0.283172331, 0.544851499], orientation: [0.736021784, 0.079612347, 0.672260223, 0]}
      - {id: v13_cane4_1, shape: cylinder, radius: 0.006690272, length: 0.06, position: [0.00910945, -0.29176522, 0.550478295], orientation: [0.743001927, 0.113887185, 0.659528502, 0]}
      - {id: v13_cane4_2, shape: cylinder, radius: 0.006493499, length: 0.06, position: [0.067583089, -0.303680806, 0.556441592], orientation: [0.739821885, 0.154056934, 0.654927507, 0]}
      - {id: v13_cane4_3, shape: cylinder, radius: 0.006296726, length: 0.06, position: [0.125433239, -0.318648665, 0.561673172], orientation: [0.734749328, 0.184402511, 0.652793335, 0]}
      - {id: v13_cane4_4, shape: cylinder, radius: 0.006099953, length: 0.06, position: [0.182621325, -0.336334522, 0.565314197], orientation: [0.721683572, 0.220698753, 0.656098226, 0]}
      - {id: v13_cane4_5, shape: cylinder, radius: 0.005903181, length: 0.06, position: [0.238433452, -0.357947358, 0.56850091], orientation: [0.729578437, 0.275418321, 0.625987262, 0]}
      - {id: v13_cane4_6, shape: cylinder, radius: 0.005706408, length: 0.06, position: [0.292623709, -0.383221422, 0.573213491], orientation: [0.739092909, 0.298061491, 0.604070377, 0]}
      - {id: v13_cane4_7, shape: cylinder, radius: 0.005509635, length: 0.06, position: [0.347725644, -0.406255369, 0.577386814], orientation: [0.72339274, 0.226162051, 0.652344748, 0]}
      - {id: v13_cane4_8, shape: cylinder, radius: 0.005312863, length: 0.06, position: [0.405223448, -0.422909272, 0.580032461], orientation: [0.7216627, 0.157914582, 0.673992532, 0]}
      - {id: v13_cane4_9, shape: cylinder, radius: 0.00511609, length: 0.06, position: [0.463091847, -0.438528381, 0.581554501], orientation: [0.710331109, 0.206041114, 0.673035493, 0]}
      - {id: v13_cane4_10, shape: cylinder, radius: 0.004919317, length: 0.06, position: [0.519941422, -0.457445674, 0.583829561], orientation: [0.730306364, 0.231315003, 0.64276433, 0]}
      - {id: v13_cane4_11, shape: cylinder, radius: 0.004722545, length: 0.06, position: [0.577144582, -0.475105239, 0.58541478], orientation: [0.702191515, 0.178577009, 0.689229518, 0]}
      - {id: v13_cane4_12, shape: cylinder, radius: 0.004525772, length: 0.06, position: [0.635572448, -0.488586675, 0.584129071], orientation: [0.696777299, 0.142506555, 0.702988817, 0]}
      - {id: v13_cane4_13, shape: cylinder, radius: 0.004328999, length: 0.06, position: [0.69443508, -0.500003921, 0.584497507], orientation: [0.721555256, 0.126105526, 0.680775594, 0]}
      - {id: v13_cane4_14, shape: cylinder, radius: 0.004132227, length: 0.06, position: [0.753789986, -0.506871966, 0.587992067], orientation: [0.733212573, 0.032017059, 0.679245339, 0]}
      - {id: v13_cane5_0, shape: cylinder, radius: 0.006151183, length: 0.06, position: [-0.051576751, -0.253017085, 0.53429255], orientation: [0.784555972, -0.16837744, 0.596758715, 0]}
      - {id: v13_cane5_1, shape: cylinder, radius: 0.005843624, length: 0.06, position: [0.003233615, -0.233742797, 0.54879505], orientation: [0.791315526, -0.239015423, 0.56275338, 0]}
      - {id: v13_cane5_2, shape: cylinder, radius: 0.005536065, length: 0.06, position: [0.058085092, -0.213614944, 0.561976341], orientation: [0.770394654, -0.189938496, 0.608617651, 0]}
      - {id: v13_cane5_3, shape: cylinder, radius: 0.005228505, length: 0.06, position: [0.113361093, -0.193623546, 0.573712968], orientation: [0.775952655, -0.240816703, 0.583013545, 0]}
      - {id: v13_cane5_4, shape: cylinder, radius: 0.004920946, length: 0.06, position: [0.167816318, -0.170924366, 0.584540816], orientation: [0.760500894, -0.251751589, 0.598547849, 0]}
      - {id: v13_cane5_5, shape: cylinder, radius: 0.004613387, length: 0.06, position: [0.222084547, -0.148016294, 0.595793731], orientation: [0.780504309, -0.243872956, 0.57562054, 0]}
      - {id: v13_cane5_6, shape: cylinder, radius: 0.004305828, length: 0.06, position: [0.276131882, -0.124576279, 0.606994565], orientation: [0.759929989, -0.263607191, 0.594152893, 0]}
      - {id: v13_cane5_7, shape: cylinder, radius: 0.003998269, length: 0.06, position: [0.328933253, -0.098018895, 0.616899354], orientation: [0.766541739, -0.31609508, 0.559014904, 0]}
      - {id: v13_cane5_8, shape: cylinder, radius: 0.00369071, length: 0.06, position: [0.379736548, -0.068305591, 0.628483959], orientation: [0.778132709, -0.325036665, 0.537457584, 0]}
      - {id: v13_cane6_0, shape: cylinder, radius: 0.004668042, length: 0.06, position: [-0.054397347, 0.275833481, 0.524273217], orientation: [0.653123893, 0.396951555, 0.644871028, 0]}
      - {id: v13_cane6_1, shape: cylinder, radius: 0.00452441, length: 0.06, position: [-0.004323163, 0.243920613, 0.515716433], orientation: [0.656365836, 0.415351586, 0.629815012, 0]}
      - {id: v13_cane6_2, shape: cylinder, radius: 0.004380778, length: 0.06, position: [0.045614994, 0.212005252, 0.506447819], orientation: [0.643977482, 0.402653975, 0.65050963, 0]}
      - {id: v13_cane6_3, shape: cylinder, radius: 0.004237146, length: 0.06, position: [0.096538378, 0.182818476, 0.494315525], orientation: [0.618941112, 0.36699159, 0.694427155, 0]}
      - {id: v13_cane6_4, shape: cylinder, radius: 0.004093513, length: 0.06, position: [0.147510324, 0.155174765, 0.478971401], orientation: [0.600979621, 0.388669314, 0.698397924, 0]}
      - {id: v13_cane6_5, shape: cylinder, radius: 0.003949881, length: 0.06, position: [0.196864985, 0.12461001, 0.464172634], orientation: [0.626240663, 0.440454058, 0.643290646, 0]}
      - {id: v13_cane6_6, shape: cylinder, radius: 0.003806249, length: 0.06, position: [0.24679406, 0.095063221, 0.449480447], orientation: [0.602455691, 0.359555484, 0.712577711, 0]}
      - {id: v13_cane6_7, shape: cylinder, radius: 0.003662617, length: 0.06, position: [0.298960991, 0.071536717, 0.431682324], orientation: [0.583448153, 0.300784476, 0.754398403, 0]}
      - {id: v13_cane6_8, shape: cylinder, radius: 0.003518985, length: 0.06, position: [0.35241268, 0.05053491, 0.414423798], orientation: [0.609873888, 0.286186967, 0.739020203, 0]}
      - {id: v13_cane6_9, shape: cylinder, radius: 0.003375353, length: 0.06, position: [0.406391853, 0.029871746, 0.398340327], orientation: [0.599996654, 0.283081786, 0.748243756, 0]}
      - {id: v13_cane6_10, shape: cylinder, radius: 0.003231721, length: 0.06, position: [0.461554489, 0.012803203, 0.382457429], orientation: [0.612608398, 0.187113968, 0.76791882, 0]}
      - {id: v13_cane6_11, shape: cylinder, radius: 0.003088089, length: 0.06, position: [0.517704673, -0.000959508, 0.366440339], orientation: [0.598129963, 0.191849481, 0.778096603, 0]}
      - {id: v13_cane6_12, shape: cylinder, radius: 0.002944457, length: 0.06, position: [0.574078821, -0.011848355, 0.349270592], orientation: [0.596722803, 0.111827225, 0.794617246, 0]}
      - {id: v13_cane6_13, shape: cylinder, radius: 0.002800825, length: 0.06, position: [0.630828783, -0.016445229, 0.330697526], orientation: [0.578248036, 0.017094241, 0.815681921, 0]}
  - name: vine_14
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v14_trunk, shape: cylinder, radius: 0.03, length: 0.80011041, position: [-0.40463821, -0.073288968, 0.577852409], orientation: [0.712952319, 0.000409659, 0.701212395, 0]}
      - {id: v14_cordonL1, shape: cylinder, radius: 0.018, length: 0.129267969, position: [-0.014997991, -0.137221094, 0.580925439], orientation: [0.687308554, 0.716945471, -0.116602501, 0]}
      - {id: v14_cordonL2, shape: cylinder, radius: 0.018, length: 0.128573985, position: [-0.028279957, -0.264617976, 0.58552907], orientation: [0.750707177, 0.659941027, -0.030275004, 0]}
      - {id: v14_cordonL3, shape: cylinder, radius: 0.018, length: 0.128592274, position: [-0.0225504, -0.392014857, 0.592417171], orientation: [0.700009438, 0.707636179, 0.0961136, 0]}
      - {id: v14_cordonR1, shape: cylinder, radius: 0.018, length: 0.138134896, position: [-0.01816522, -0.005854798, 0.581596957], orientation: [0.692117383, -0.707781579, -0.141487684, 0]}
      - {id: v14_cordonR2, shape: cylinder, radius: 0.018, length: 0.13560714, position: [-0.029298242, 0.129480915, 0.582257052], orientation: [0.725418622, -0.687877589, 0.024336086, 0]}
      - {id: v14_cordonR3, shape: cylinder, radius: 0.018, length: 0.137731423, position: [-0.014194536, 0.264816627, 0.584396397], orientation: [0.699789355, -0.702072646, 0.13186682, 0]}
      - {id: v14_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.02463821, 0, 0.584494134], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v14_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.29536179, 0, 0.614494134], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v14_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.54536179, 0, 0.614494134], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v14_cane0_0, shape: cylinder, radius: 0.005484118, length: 0.06, position: [0.042179926, -0.21331471, 0.590278118], orientation: [0.809621319, 0.199324502, 0.55207161, 0]}
      - {id: v14_cane0_1, shape: cylinder, radius: 0.005209912, length: 0.06, position: [0.095804344, -0.233820723, 0.607624671], orientation: [0.796004105, 0.226618826, 0.561267648, 0]}
      - {id: v14_cane0_2, shape: cylinder, radius: 0.004935706, length: 0.06, position: [0.149908254, -0.251345103, 0.626127057], orientation: [0.821432023, 0.135961948, 0.5538626, 0]}
      - {id: v14_cane0_3, shape: cylinder, radius: 0.0046615, length: 0.06, position: [0.203093162, -0.268135013, 0.647928578], orientation: [0.829824147, 0.202631278, 0.519935044, 0]}
      - {id: v14_cane0_4, shape: cylinder, radius: 0.004387294, length: 0.06, position: [0.252972547, -0.292178779, 0.670631046], orientation: [0.830521734, 0.280042167, 0.481466546, 0]}
      - {id: v14_cane0_5, shape: cylinder, radius: 0.004113088, length: 0.06, position: [0.300090285, -0.3212792, 0.693671096], orientation: [0.833207341, 0.3029569, 0.46258258, 0]}
      - {id: v14_cane0_6, shape: cylinder, radius: 0.003838883, length: 0.06, position: [0.345757437, -0.353332614, 0.715620996], orientation: [0.819510346, 0.343860997, 0.458434736, 0]}
      - {id: v14_cane0_7, shape: cylinder, radius: 0.003564677, length: 0.06, position: [0.392116941, -0.385684149, 0.735622319], orientation: [0.813485203, 0.316409702, 0.4879823, 0]}
      - {id: v14_cane0_8, shape: cylinder, radius: 0.003290471, length: 0.06, position: [0.438073401, -0.418327478, 0.756007686], orientation: [0.823406298, 0.348140246, 0.448107618, 0]}
      - {id: v14_cane1_0, shape: cylinder, radius: 0.004587604, length: 0.06, position: [0.044516617, -0.179201023, 0.572812571], orientation: [0.785947221, 0.007133524, 0.61825244, 0]}
      - {id: v14_cane1_1, shape: cylinder, radius: 0.004325455, length: 0.06, position: [0.102565201, -0.182336776, 0.587445982], orientation: [0.791313558, 0.058960157, 0.608561051, 0]}
      - {id: v14_cane1_2, shape: cylinder, radius: 0.004063306, length: 0.06, position: [0.160927139, -0.183804321, 0.60048036], orientation: [0.768805888, -0.028871896, 0.638830119, 0]}
      - {id: v14_cane1_3, shape: cylinder, radius: 0.003801158, length: 0.06, position: [0.219826918, -0.179173158, 0.610729013], orientation: [0.761412107, -0.072219969, 0.644232783, 0]}
      - {id: v14_cane1_4, shape: cylinder, radius: 0.003539009, length: 0.06, position: [0.278380679, -0.17033401, 0.620119383], orientation: [0.75944569, -0.121575489, 0.639110041, 0]}
      - {id: v14_cane1_5, shape: cylinder, radius: 0.00327686, length: 0.06, position: [0.336474896, -0.157442563, 0.62728869], orientation: [0.736702581, -0.166318781, 0.655444407, 0]}
      - {id: v14_cane1_6, shape: cylinder, radius: 0.003014711, length: 0.06, position: [0.394650676, -0.143234614, 0.63021805], orientation: [0.711401419, -0.160628966, 0.684182984, 0]}
      - {id: v14_cane1_7, shape: cylinder, radius: 0.002752562, length: 0.06, position: [0.453611586, -0.133115114, 0.632548622], orientation: [0.729897869, -0.074512692, 0.679482862, 0]}
      - {id: v14_cane2_0, shape: cylinder, radius: 0.005046798, length: 0.06, position: [0.044965054, -0.15728548, 0.575038911], orientation: [0.758267202, -0.040608769, 0.650677938, 0]}
      - {id: v14_cane2_1, shape: cylinder, radius: 0.004822495, length: 0.06, position: [0.104222395, -0.155599497, 0.584076842], orientation: [0.758724608, 0.003548814, 0.651401854, 0]}
      - {id: v14_cane2_2, shape: cylinder, radius: 0.004598193, length: 0.06, position: [0.163345133, -0.157421331, 0.593987053], orientation: [0.767793688, 0.036040052, 0.639682708, 0]}
      - {id: v14_cane2_3, shape: cylinder, radius: 0.004373891, length: 0.06, position: [0.222073908, -0.163175222, 0.604562098], orientation: [0.765991908, 0.089069959, 0.636649778, 0]}
      - {id: v14_cane2_4, shape: cylinder, radius: 0.004149589, length: 0.06, position: [0.280430825, -0.174109884, 0.612331108], orientation: [0.736708825, 0.154766036, 0.658261028, 0]}
      - {id: v14_cane2_5, shape: cylinder, radius: 0.003925287, length: 0.06, position: [0.337622026, -0.19145199, 0.615553243], orientation: [0.714816319, 0.244842751, 0.655049355, 0]}
      - {id: v14_cane2_6, shape: cylinder, radius: 0.003700985, length: 0.06, position: [0.392854071, -0.214546164, 0.61843843], orientation: [0.732887488, 0.286381339, 0.617139902, 0]}
      - {id: v14_cane2_7, shape: cylinder, radius: 0.003476683, length: 0.06, position: [0.446717862, -0.240709021, 0.621921011], orientation: [0.721747155, 0.31335395, 0.617163144, 0]}
      - {id: v14_cane2_8, shape: cylinder, radius: 0.003252381, length: 0.06, position: [0.498942946, -0.269952603, 0.625209554], orientation: [0.730677826, 0.357518327, 0.58162751, 0]}
      - {id: v14_cane2_9, shape: cylinder, radius: 0.003028079, length: 0.06, position: [0.551000228, -0.299571335, 0.627684], orientation: [0.712285533, 0.32629445, 0.621434832, 0]}
      - {id: v14_cane3_0, shape: cylinder, radius: 0.005261013, length: 0.06, position: [0.042866368, -0.094016579, 0.574802363], orientation: [0.751482774, 0.251327022, 0.610006859, 0]}
      - {id: v14_cane3_1, shape: cylinder, radius: 0.005050573, length: 0.06, position: [0.098673443, -0.114331501, 0.582961125], orientation: [0.755812818, 0.198083581, 0.624107266, 0]}
      - {id: v14_cane3_2, shape: cylinder, radius: 0.004840132, length: 0.06, position: [0.154734805, -0.133640303, 0.592013338], orientation: [0.761325952, 0.226052, 0.607686834, 0]}
      - {id: v14_cane3_3, shape: cylinder, radius: 0.004629692, length: 0.06, position: [0.21083557, -0.152426193, 0.601806969], orientation: [0.763943696, 0.184567166, 0.618324341, 0]}
      - {id: v14_cane3_4, shape: cylinder, radius: 0.004419251, length: 0.06, position: [0.267948703, -0.168332782, 0.610917881], orientation: [0.753816006, 0.16464347, 0.636124168, 0]}
      - {id: v14_cane3_5, shape: cylinder, radius: 0.004208811, length: 0.06, position: [0.325221947, -0.184322611, 0.618839675], orientation: [0.750860392, 0.189630818, 0.632652215, 0]}
      - {id: v14_cane3_6, shape: cylinder, radius: 0.00399837, length: 0.06, position: [0.381017459, -0.204126097, 0.627984122], orientation: [0.767213212, 0.24461497, 0.59291433, 0]}
      - {id: v14_cane3_7, shape: cylinder, radius: 0.00378793, length: 0.06, position: [0.434553552, -0.229423887, 0.637079395], orientation: [0.750314449, 0.311813269, 0.582924277, 0]}
      - {id: v14_cane3_8, shape: cylinder, radius: 0.003577489, length: 0.06, position: [0.48629399, -0.259210564, 0.64220774], orientation: [0.722842062, 0.363131344, 0.587907289, 0]}
      - {id: v14_cane3_9, shape: cylinder, radius: 0.003367048, length: 0.06, position: [0.538615383, -0.288078665, 0.646454626], orientation: [0.74045985, 0.295287323, 0.603758733, 0]}
      - {id: v14_cane3_10, shape: cylinder, radius: 0.003156608, length: 0.06, position: [0.592771795, -0.313308312, 0.651850342], orientation: [0.73596726, 0.274259082, 0.61897831, 0]}
      - {id: v14_cane4_0, shape: cylinder, radius: 0.005261962, length: 0.06, position: [0.045083195, -0.065570135, 0.574245728], orientation: [0.657347373, 0.005274731, 0.753569246, 0]}
      - {id: v14_cane4_1, shape: cylinder, radius: 0.00511162, length: 0.06, position: [0.104264143, -0.061772428, 0.566160902], orientation: [0.658139303, -0.101441208, 0.746031058, 0]}
      - {id: v14_cane4_2, shape: cylinder, radius: 0.004961279, length: 0.06, position: [0.162396537, -0.049999457, 0.55796193], orientation: [0.65589871, -0.197368498, 0.728589431, 0]}
      - {id: v14_cane4_3, shape: cylinder, radius: 0.004810937, length: 0.06, position: [0.219890976, -0.034848694, 0.549927108], orientation: [0.660214502, -0.186392417, 0.72758139, 0]}
      - {id: v14_cane4_4, shape: cylinder, radius: 0.004660595, length: 0.06, position: [0.278112813, -0.023583053, 0.541546386], orientation: [0.65148914, -0.099313553, 0.752129456, 0]}
      - {id: v14_cane4_5, shape: cylinder, radius: 0.004510253, length: 0.06, position: [0.33731477, -0.02020328, 0.533605924], orientation: [0.665748355, 0.012575544, 0.746070361, 0]}
      - {id: v14_cane4_6, shape: cylinder, radius: 0.004359911, length: 0.06, position: [0.396788339, -0.021392384, 0.525827795], orientation: [0.653562275, 0.017513642, 0.75667009, 0]}
      - {id: v14_cane4_7, shape: cylinder, radius: 0.00420957, length: 0.06, position: [0.456030083, -0.022582868, 0.516419718], orientation: [0.645023313, 0.013015248, 0.764052046, 0]}
      - {id: v14_cane4_8, shape: cylinder, radius: 0.004059228, length: 0.06, position: [0.514790143, -0.025835869, 0.505028892], orientation: [0.627772107, 0.072990738, 0.774967441, 0]}
      - {id: v14_cane4_9, shape: cylinder, radius: 0.003908886, length: 0.06, position: [0.573588347, -0.029102904, 0.493868863], orientation: [0.647998226, 0.013316455, 0.761525424, 0]}
      - {id: v14_cane4_10, shape: cylinder, radius: 0.003758544, length: 0.06, position: [0.632637941, -0.034075094, 0.485408923], orientation: [0.662645677, 0.11203693, 0.740505525, 0]}
      - {id: v14_cane4_11, shape: cylinder, radius: 0.003608203, length: 0.06, position: [0.691803748, -0.039960455, 0.477957243], orientation: [0.660837379, 0.036088411, 0.74966098, 0]}
      - {id: v14_cane4_12, shape: cylinder, radius: 0.003457861, length: 0.06, position: [0.751350737, -0.043659539, 0.47182314], orientation: [0.679013186, 0.055673181, 0.732012015, 0]}
      - {id: v14_cane4_13, shape: cylinder, radius: 0.003307519, length: 0.06, position: [0.811085736, -0.048117494, 0.468806889], orientation: [0.699049538, 0.052208639, 0.713164778, 0]}
      - {id: v14_cane4_14, shape: cylinder, radius: 0.003157177, length: 0.06, position: [0.870456524, -0.055876351, 0.469213388], orientation: [0.719794912, 0.128950437, 0.682104881, 0]}
      - {id: v14_cane5_0, shape: cylinder, radius: 0.005406557, length: 0.06, position: [0.042914568, 0.06933926, 0.60532802], orientation: [0.76736031, 0.230298221, 0.598432022, 0]}
      - {id: v14_cane5_1, shape: cylinder, radius: 0.005166266, length: 0.06, position: [0.097542213, 0.047250913, 0.616578449], orientation: [0.773734649, 0.247394109, 0.58320738, 0]}
      - {id: v14_cane5_2, shape: cylinder, radius: 0.004925974, length: 0.06, position: [0.152425043, 0.025272219, 0.626572724], orientation: [0.753595347, 0.232079702, 0.615006557, 0]}
      - {id: v14_cane5_3, shape: cylinder, radius: 0.004685683, length: 0.06, position: [0.207814292, 0.003771393, 0.634903233], orientation: [0.755602981, 0.242790092, 0.608372506, 0]}
      - {id: v14_cane5_4, shape: cylinder, radius: 0.004445391, length: 0.06, position: [0.262440549, -0.019649776, 0.642962311], orientation: [0.750587837, 0.275650481, 0.600528693, 0]}
      - {id: v14_cane5_5, shape: cylinder, radius: 0.0042051, length: 0.06, position: [0.316726405, -0.043277058, 0.652439427], orientation: [0.771083544, 0.242370802, 0.588800953, 0]}
      - {id: v14_cane5_6, shape: cylinder, radius: 0.003964808, length: 0.06, position: [0.370646262, -0.066152538, 0.66534035], orientation: [0.787683664, 0.246761311, 0.564502702, 0]}
      - {id: v14_cane5_7, shape: cylinder, radius: 0.003724517, length: 0.06, position: [0.422870943, -0.09280484, 0.677332941], orientation: [0.761203621, 0.3282107, 0.559327082, 0]}
      - {id: v14_cane5_8, shape: cylinder, radius: 0.003484226, length: 0.06, position: [0.471349308, -0.126136465, 0.68823737], orientation: [0.776086033, 0.393889212, 0.492485286, 0]}
      - {id: v14_cane5_9, shape: cylinder, radius: 0.003243934, length: 0.06, position: [0.516371549, -0.163701224, 0.700896459], orientation: [0.780176448, 0.410660186, 0.471892913, 0]}
      - {id: v14_cane6_0, shape: cylinder, radius: 0.004771033, length: 0.06, position: [0.041072811, 0.214000205, 0.579223506], orientation: [0.63957317, -0.376881777, 0.670004691, 0]}
      - {id: v14_cane6_1, shape: cylinder, radius: 0.004498403, length: 0.06, position: [0.092989616, 0.242714121, 0.570579708], orientation: [0.66849298, -0.355309328, 0.653354741, 0]}
      - {id: v14_cane6_2, shape: cylinder, radius: 0.004225772, length: 0.06, position: [0.146291954, 0.269050383, 0.562950766], orientation: [0.652662312, -0.308606605, 0.691949326, 0]}
      - {id: v14_cane6_3, shape: cylinder, radius: 0.003953142, length: 0.06, position: [0.200519516, 0.29375878, 0.556374103], orientation: [0.68148431, -0.308724243, 0.663527299, 0]}
      - {id: v14_cane6_4, shape: cylinder, radius: 0.003680511, length: 0.06, position: [0.254834809, 0.319058316, 0.553663839], orientation: [0.700291418, -0.301686125, 0.646975588, 0]}
      - {id: v14_cane6_5, shape: cylinder, radius: 0.003407881, length: 0.06, position: [0.308748162, 0.345273177, 0.551585389], orientation: [0.68916695, -0.327418698, 0.646410017, 0]}
      - {id: v14_cane6_6, shape: cylinder, radius: 0.00313525, length: 0.06, position: [0.361537615, 0.37367246, 0.549936611], orientation: [0.705385908, -0.351120196, 0.61574778, 0]}
      - {id: v14_cane6_7, shape: cylinder, radius: 0.00286262, length: 0.06, position: [0.414216055, 0.402312838, 0.551053596], orientation: [0.721835948, -0.318167017, 0.61459142, 0]}
      - {id: v14_cane7_0, shape: cylinder, radius: 0.004301819, length: 0.06, position: [0.043697627, 0.235259451, 0.586669676], orientation: [0.785626676, -0.146400644, 0.601130249, 0]}
      - {id: v14_cane7_1, shape: cylinder, radius: 0.004086728, length: 0.06, position: [0.100040654, 0.249310503, 0.601731788], orientation: [0.796131854, -0.149683684, 0.586318059, 0]}
      - {id: v14_cane7_2, shape: cylinder, radius: 0.003871637, length: 0.06, position: [0.156319211, 0.263326152, 0.617082111], orientation: [0.788677874, -0.14508611, 0.597442241, 0]}
      - {id: v14_cane7_3, shape: cylinder, radius: 0.003656546, length: 0.06, position: [0.212855442, 0.274513497, 0.633481417], orientation: [0.807037166, -0.089251837, 0.583716645, 0]}
      - {id: v14_cane7_4, shape: cylinder, radius: 0.003441455, length: 0.06, position: [0.268159888, 0.286247544, 0.653233244], orientation: [0.823339614, -0.150044881, 0.547355838, 0]}
      - {id: v14_cane7_5, shape: cylinder, radius: 0.003226364, length: 0.06, position: [0.323243169, 0.296615527, 0.674144444], orientation: [0.818921167, -0.060154539, 0.570744736, 0]}
      - {id: v14_cane7_6, shape: cylinder, radius: 0.003011273, length: 0.06, position: [0.378551063, 0.305645807, 0.695325993], orientation: [0.82607139, -0.122559424, 0.55007749, 0]}
      - {id: v14_cane7_7, shape: cylinder, radius: 0.002796182, length: 0.06, position: [0.433134971, 0.320288997, 0.715225749], orientation: [0.805772086, -0.177234161, 0.565083532, 0]}
      - {id: v14_cane7_8, shape: cylinder, radius: 0.002581091, length: 0.06, position: [0.488377498, 0.336613655, 0.731938177], orientation: [0.793266553, -0.162955676, 0.586663126, 0]}
  - name: vine_15
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v15_trunk, shape: cylinder, radius: 0.03, length: 0.800837755, position: [-0.447105358, 0.02334959, 0.61009895], orientation: [0.697962144, 0.027096739, 0.715621836, 0]}
      - {id: v15_cordonL1, shape: cylinder, radius: 0.018, length: 0.156005088, position: [-0.052555849, -0.06959346, 0.598298021], orientation: [0.700224145, 0.712177368, -0.049895318, 0]}
      - {id: v15_cordonL2, shape: cylinder, radius: 0.018, length: 0.156150873, position: [-0.063974642, -0.225187877, 0.594003484], orientation: [0.694387948, 0.71749259, -0.055043263, 0]}
      - {id: v15_cordonL3, shape: cylinder, radius: 0.018, length: 0.160030778, position: [-0.053560722, -0.380782293, 0.600257719], orientation: [0.745972289, 0.651685114, 0.137229214, 0]}
      - {id: v15_cordonR1, shape: cylinder, radius: 0.018, length: 0.148730319, position: [-0.056223276, 0.081884278, 0.604077593], orientation: [0.727117246, -0.681316314, -0.084312455, 0]}
      - {id: v15_cordonR2, shape: cylinder, radius: 0.018, length: 0.148288569, position: [-0.062993051, 0.229245338, 0.600406265], orientation: [0.668174391, -0.743627156, 0.023698845, 0]}
      - {id: v15_cordonR3, shape: cylinder, radius: 0.018, length: 0.149645831, position: [-0.049096729, 0.376606399, 0.598490386], orientation: [0.735020136, -0.669867461, 0.104990404, 0]}
      - {id: v15_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.067105358, 0, 0.599809109], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v15_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.252894642, 0, 0.629809109], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v15_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.502894642, 0, 0.629809109], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v15_cane0_0, shape: cylinder, radius: 0.006489096, length: 0.06, position: [0.001359152, -0.373163242, 0.590449714], orientation: [0.745348959, -0.198325745, 0.636491814, 0]}
      - {id: v15_cane0_1, shape: cylinder, radius: 0.006289432, length: 0.06, position: [0.058369178, -0.35655646, 0.598810855], orientation: [0.764072822, -0.168776852, 0.622661302, 0]}
      - {id: v15_cane0_2, shape: cylinder, radius: 0.006089767, length: 0.06, position: [0.115097138, -0.338829576, 0.606280879], orientation: [0.735318377, -0.226419287, 0.638781019, 0]}
      - {id: v15_cane0_3, shape: cylinder, radius: 0.005890103, length: 0.06, position: [0.17068189, -0.317413864, 0.613029824], orientation: [0.756167506, -0.251846666, 0.603973476, 0]}
      - {id: v15_cane0_4, shape: cylinder, radius: 0.005690438, length: 0.06, position: [0.225592191, -0.294152573, 0.619138064], orientation: [0.728021089, -0.270939842, 0.629743516, 0]}
      - {id: v15_cane0_5, shape: cylinder, radius: 0.005490774, length: 0.06, position: [0.279173503, -0.267479089, 0.620975396], orientation: [0.707536215, -0.349534263, 0.614181002, 0]}
      - {id: v15_cane0_6, shape: cylinder, radius: 0.005291109, length: 0.06, position: [0.332648, -0.240625356, 0.618818843], orientation: [0.680771592, -0.294157511, 0.670836342, 0]}
      - {id: v15_cane0_7, shape: cylinder, radius: 0.005091445, length: 0.06, position: [0.388107848, -0.218439595, 0.613580885], orientation: [0.670261696, -0.252899125, 0.697704301, 0]}
      - {id: v15_cane0_8, shape: cylinder, radius: 0.00489178, length: 0.06, position: [0.444919568, -0.201011014, 0.605999138], orientation: [0.651449766, -0.185690089, 0.735617015, 0]}
      - {id: v15_cane0_9, shape: cylinder, radius: 0.004692116, length: 0.06, position: [0.501122612, -0.182986365, 0.595932553], orientation: [0.638621015, -0.280985197, 0.716387129, 0]}
      - {id: v15_cane0_10, shape: cylinder, radius: 0.004492451, length: 0.06, position: [0.55554, -0.161239901, 0.583177681], orientation: [0.616102252, -0.297025384, 0.729516234, 0]}
      - {id: v15_cane0_11, shape: cylinder, radius: 0.004292787, length: 0.06, position: [0.608995606, -0.137710121, 0.569559262], orientation: [0.627251436, -0.33346276, 0.703816897, 0]}
      - {id: v15_cane0_12, shape: cylinder, radius: 0.004093122, length: 0.06, position: [0.661418107, -0.112703533, 0.55466631], orientation: [0.598614885, -0.346819757, 0.7220639, 0]}
      - {id: v15_cane0_13, shape: cylinder, radius: 0.003893458, length: 0.06, position: [0.712982829, -0.087475685, 0.537223626], orientation: [0.592409336, -0.359299977, 0.721078848, 0]}
      - {id: v15_cane1_0, shape: cylinder, radius: 0.005916499, length: 0.06, position: [0.002422249, -0.272553728, 0.609664846], orientation: [0.704619207, 0.125331963, 0.698429433, 0]}
      - {id: v15_cane1_1, shape: cylinder, radius: 0.005734453, length: 0.06, position: [0.061887035, -0.279754711, 0.609071263], orientation: [0.702580046, 0.045126658, 0.710172418, 0]}
      - {id: v15_cane1_2, shape: cylinder, radius: 0.005552407, length: 0.06, position: [0.12132371, -0.287076695, 0.609326206], orientation: [0.714584028, 0.126406368, 0.688034227, 0]}
      - {id: v15_cane1_3, shape: cylinder, radius: 0.005370361, length: 0.06, position: [0.180154257, -0.298400154, 0.612162852], orientation: [0.732562009, 0.134318108, 0.667316678, 0]}
      - {id: v15_cane1_4, shape: cylinder, radius: 0.005188315, length: 0.06, position: [0.238467468, -0.311938177, 0.615685568], orientation: [0.72254055, 0.176097209, 0.66852444, 0]}
      - {id: v15_cane1_5, shape: cylinder, radius: 0.005006269, length: 0.06, position: [0.29720816, -0.322974465, 0.61869941], orientation: [0.726750195, 0.078019602, 0.682456663, 0]}
      - {id: v15_cane1_6, shape: cylinder, radius: 0.004824223, length: 0.06, position: [0.356847606, -0.328131156, 0.62240235], orientation: [0.730444945, 0.040035996, 0.681797112, 0]}
      - {id: v15_cane1_7, shape: cylinder, radius: 0.004642176, length: 0.06, position: [0.416290191, -0.332667658, 0.628701239], orientation: [0.755930994, 0.06133399, 0.651771795, 0]}
      - {id: v15_cane1_8, shape: cylinder, radius: 0.00446013, length: 0.06, position: [0.475533618, -0.334431953, 0.637224816], orientation: [0.755399207, -0.022450835, 0.654880141, 0]}
      - {id: v15_cane1_9, shape: cylinder, radius: 0.004278084, length: 0.06, position: [0.535132669, -0.332577564, 0.643525296], orientation: [0.731013021, -0.019079184, 0.682096729, 0]}
      - {id: v15_cane1_10, shape: cylinder, radius: 0.004096038, length: 0.06, position: [0.594493993, -0.327180054, 0.649088012], orientation: [0.747216089, -0.101726091, 0.65674951, 0]}
      - {id: v15_cane1_11, shape: cylinder, radius: 0.003913992, length: 0.06, position: [0.653469493, -0.317545882, 0.654054849], orientation: [0.724188334, -0.116762666, 0.679645302, 0]}
      - {id: v15_cane1_12, shape: cylinder, radius: 0.003731946, length: 0.06, position: [0.712455374, -0.306777365, 0.655588624], orientation: [0.707894186, -0.134083771, 0.693474848, 0]}
      - {id: v15_cane1_13, shape: cylinder, radius: 0.0035499, length: 0.06, position: [0.771480812, -0.296033233, 0.655409002], orientation: [0.70419608, -0.119500451, 0.699876792, 0]}
      - {id: v15_cane2_0, shape: cylinder, radius: 0.006160295, length: 0.06, position: [0.001607507, -0.253126986, 0.610175248], orientation: [0.612941071, 0.121441126, 0.780740223, 0]}
      - {id: v15_cane2_1, shape: cylinder, radius: 0.005852281, length: 0.06, position: [0.059030422, -0.264037126, 0.596868264], orientation: [0.634444778, 0.169280943, 0.754204075, 0]}
      - {id: v15_cane2_2, shape: cylinder, radius: 0.005544266, length: 0.06, position: [0.115974794, -0.278973686, 0.585478818], orientation: [0.638479222, 0.221688122, 0.737020122, 0]}
      - {id: v15_cane2_3, shape: cylinder, radius: 0.005236251, length: 0.06, position: [0.171263181, -0.298342862, 0.572882837], orientation: [0.618394107, 0.293140467, 0.729148404, 0]}
      - {id: v15_cane2_4, shape: cylinder, radius: 0.004928236, length: 0.06, position: [0.224981889, -0.322068321, 0.560938434], orientation: [0.646927617, 0.331023097, 0.68695587, 0]}
      - {id: v15_cane2_5, shape: cylinder, radius: 0.004620222, length: 0.06, position: [0.279380004, -0.345234298, 0.5511085], orientation: [0.646260342, 0.266071762, 0.715229605, 0]}
      - {id: v15_cane2_6, shape: cylinder, radius: 0.004312207, length: 0.06, position: [0.334502406, -0.366066625, 0.539900553], orientation: [0.628926431, 0.278655519, 0.725811715, 0]}
      - {id: v15_cane2_7, shape: cylinder, radius: 0.004004192, length: 0.06, position: [0.390484018, -0.383638452, 0.527918306], orientation: [0.636197632, 0.184863893, 0.749051343, 0]}
      - {id: v15_cane2_8, shape: cylinder, radius: 0.003696177, length: 0.06, position: [0.448079403, -0.394066258, 0.515312715], orientation: [0.620612102, 0.090534472, 0.778873628, 0]}
      - {id: v15_cane3_0, shape: cylinder, radius: 0.005412489, length: 0.06, position: [0.00182091, -0.168684438, 0.5774527], orientation: [0.656315235, -0.17224529, 0.734562368, 0]}
      - {id: v15_cane3_1, shape: cylinder, radius: 0.005171934, length: 0.06, position: [0.059731327, -0.156643826, 0.567616578], orientation: [0.63664351, -0.137643216, 0.758774925, 0]}
      - {id: v15_cane3_2, shape: cylinder, radius: 0.004931379, length: 0.06, position: [0.117531243, -0.148002562, 0.554306352], orientation: [0.610612759, -0.092352168, 0.786525992, 0]}
      - {id: v15_cane3_3, shape: cylinder, radius: 0.004690824, length: 0.06, position: [0.175305659, -0.143430031, 0.538932368], orientation: [0.609031193, -0.032539288, 0.792478517, 0]}
      - {id: v15_cane3_4, shape: cylinder, radius: 0.004450269, length: 0.06, position: [0.232945168, -0.141393129, 0.522430261], orientation: [0.595017554, -0.02374873, 0.803361754, 0]}
      - {id: v15_cane3_5, shape: cylinder, radius: 0.004209714, length: 0.06, position: [0.289846174, -0.138939309, 0.503620935], orientation: [0.576598076, -0.04642072, 0.815708144, 0]}
      - {id: v15_cane3_6, shape: cylinder, radius: 0.003969159, length: 0.06, position: [0.345593751, -0.137046243, 0.481645851], orientation: [0.548892751, -0.00871756, 0.835847326, 0]}
      - {id: v15_cane3_7, shape: cylinder, radius: 0.003728604, length: 0.06, position: [0.400884264, -0.136256547, 0.458366846], orientation: [0.557434593, -0.015027032, 0.830084853, 0]}
      - {id: v15_cane3_8, shape: cylinder, radius: 0.003488049, length: 0.06, position: [0.455497098, -0.139079817, 0.434048231], orientation: [0.532875631, 0.104022553, 0.839775488, 0]}
      - {id: v15_cane3_9, shape: cylinder, radius: 0.003247493, length: 0.06, position: [0.50912741, -0.14379155, 0.407636413], orientation: [0.525211001, 0.043978125, 0.849834883, 0]}
      - {id: v15_cane4_0, shape: cylinder, radius: 0.006325338, length: 0.06, position: [-0.000352956, -0.159901058, 0.599590662], orientation: [0.662336224, 0.328839784, 0.67318283, 0]}
      - {id: v15_cane4_1, shape: cylinder, radius: 0.006044212, length: 0.06, position: [0.054263673, -0.183926532, 0.59403533], orientation: [0.684632648, 0.26674461, 0.678325475, 0]}
      - {id: v15_cane4_2, shape: cylinder, radius: 0.005763085, length: 0.06, position: [0.108983015, -0.207695093, 0.588327852], orientation: [0.660419182, 0.323310736, 0.677729055, 0]}
      - {id: v15_cane4_3, shape: cylinder, radius: 0.005481959, length: 0.06, position: [0.161446602, -0.235794855, 0.581261756], orientation: [0.667890886, 0.381512549, 0.639038292, 0]}
      - {id: v15_cane4_4, shape: cylinder, radius: 0.005200833, length: 0.06, position: [0.212293014, -0.26648266, 0.572936407], orientation: [0.644333729, 0.398325662, 0.652817519, 0]}
      - {id: v15_cane4_5, shape: cylinder, radius: 0.004919707, length: 0.06, position: [0.263539549, -0.294812444, 0.560339365], orientation: [0.612277178, 0.351978519, 0.70797442, 0]}
      - {id: v15_cane4_6, shape: cylinder, radius: 0.004638581, length: 0.06, position: [0.316337464, -0.319062535, 0.545470348], orientation: [0.614247264, 0.307139771, 0.726887515, 0]}
      - {id: v15_cane4_7, shape: cylinder, radius: 0.004357455, length: 0.06, position: [0.370407431, -0.340435652, 0.530712869], orientation: [0.613793391, 0.27298901, 0.740766274, 0]}
      - {id: v15_cane4_8, shape: cylinder, radius: 0.004076329, length: 0.06, position: [0.425791686, -0.359324615, 0.517649754], orientation: [0.63681951, 0.231238514, 0.735519994, 0]}
      - {id: v15_cane4_9, shape: cylinder, radius: 0.003795203, length: 0.06, position: [0.481539325, -0.377764425, 0.50538183], orientation: [0.624496202, 0.256323379, 0.737768812, 0]}
      - {id: v15_cane5_0, shape: cylinder, radius: 0.005455282, length: 0.06, position: [0.002110456, -0.134164003, 0.589746207], orientation: [0.669043386, 0.150622345, 0.727800699, 0]}
      - {id: v15_cane5_1, shape: cylinder, radius: 0.005299416, length: 0.06, position: [0.060170186, -0.147599854, 0.582939444], orientation: [0.662521618, 0.185892754, 0.725609392, 0]}
      - {id: v15_cane5_2, shape: cylinder, radius: 0.005143551, length: 0.06, position: [0.118645077, -0.158683083, 0.576383932], orientation: [0.672165585, 0.09158833, 0.734714233, 0]}
      - {id: v15_cane5_3, shape: cylinder, radius: 0.004987686, length: 0.06, position: [0.178167107, -0.164820455, 0.572748198], orientation: [0.69828208, 0.058324579, 0.713442626, 0]}
      - {id: v15_cane5_4, shape: cylinder, radius: 0.004831821, length: 0.06, position: [0.237978356, -0.16944975, 0.572072113], orientation: [0.707908215, 0.051458518, 0.704427413, 0]}
      - {id: v15_cane5_5, shape: cylinder, radius: 0.004675956, length: 0.06, position: [0.297626948, -0.175645759, 0.572513979], orientation: [0.711498695, 0.093941013, 0.696379704, 0]}
      - {id: v15_cane5_6, shape: cylinder, radius: 0.00452009, length: 0.06, position: [0.356534527, -0.186181522, 0.575336076], orientation: [0.735394154, 0.147889591, 0.661304852, 0]}
      - {id: v15_cane5_7, shape: cylinder, radius: 0.004364225, length: 0.06, position: [0.414152571, -0.20142087, 0.581695718], orientation: [0.751790842, 0.193181375, 0.630469258, 0]}
      - {id: v15_cane5_8, shape: cylinder, radius: 0.00420836, length: 0.06, position: [0.469727133, -0.222740749, 0.58778504], orientation: [0.732324534, 0.286893758, 0.617570035, 0]}
      - {id: v15_cane5_9, shape: cylinder, radius: 0.004052495, length: 0.06, position: [0.524625505, -0.245870459, 0.594262391], orientation: [0.756079783, 0.23198057, 0.611987235, 0]}
      - {id: v15_cane5_10, shape: cylinder, radius: 0.00389663, length: 0.06, position: [0.579223286, -0.269160396, 0.602672905], orientation: [0.754001715, 0.282187419, 0.593170864, 0]}
      - {id: v15_cane5_11, shape: cylinder, radius: 0.003740764, length: 0.06, position: [0.634324907, -0.291470104, 0.609934522], orientation: [0.74330906, 0.213987272, 0.633798934, 0]}
      - {id: v15_cane5_12, shape: cylinder, radius: 0.003584899, length: 0.06, position: [0.691739939, -0.30663841, 0.61741231], orientation: [0.756387099, 0.123939738, 0.642275251, 0]}
      - {id: v15_cane5_13, shape: cylinder, radius: 0.003429034, length: 0.06, position: [0.749481327, -0.320908099, 0.62451695], orientation: [0.73911381, 0.19493849, 0.644755582, 0]}
      - {id: v15_cane5_14, shape: cylinder, radius: 0.003273169, length: 0.06, position: [0.805932979, -0.339861984, 0.631491076], orientation: [0.754947818, 0.227587052, 0.615026768, 0]}
      - {id: v15_cane6_0, shape: cylinder, radius: 0.005890674, length: 0.06, position: [0.001168703, 0.247543241, 0.611340789], orientation: [0.650401914, 0.228115416, 0.72452792, 0]}
      - {id: v15_cane6_1, shape: cylinder, radius: 0.005596141, length: 0.06, position: [0.058403473, 0.231454021, 0.603620344], orientation: [0.669554526, 0.178905458, 0.720894981, 0]}
      - {id: v15_cane6_2, shape: cylinder, radius: 0.005301607, length: 0.06, position: [0.117225943, 0.221681622, 0.599256731], orientation: [0.692076478, 0.062256639, 0.719134382, 0]}
      - {id: v15_cane6_3, shape: cylinder, radius: 0.005007073, length: 0.06, position: [0.17691916, 0.218354971, 0.594907149], orientation: [0.66972914, 0.01845199, 0.742376187, 0]}
      - {id: v15_cane6_4, shape: cylinder, radius: 0.00471254, length: 0.06, position: [0.236567545, 0.214397335, 0.5910402], orientation: [0.697863687, 0.076809779, 0.712100086, 0]}
      - {id: v15_cane6_5, shape: cylinder, radius: 0.004418006, length: 0.06, position: [0.296378482, 0.210807525, 0.589792201], orientation: [0.701559896, 0.008876534, 0.712555204, 0]}
      - {id: v15_cane6_6, shape: cylinder, radius: 0.004123472, length: 0.06, position: [0.356061002, 0.206278761, 0.588171278], orientation: [0.693396229, 0.099873591, 0.713601384, 0]}
      - {id: v15_cane6_7, shape: cylinder, radius: 0.003828938, length: 0.06, position: [0.414933375, 0.195411831, 0.585215354], orientation: [0.685518985, 0.163180783, 0.709532066, 0]}
      - {id: v15_cane6_8, shape: cylinder, radius: 0.003534405, length: 0.06, position: [0.472555842, 0.179810549, 0.579915387], orientation: [0.664628422, 0.222918313, 0.713145488, 0]}
      - {id: v15_cane7_0, shape: cylinder, radius: 0.00695215, length: 0.06, position: [0.000568463, 0.275437085, 0.59014273], orientation: [0.63175212, -0.260520034, 0.730081208, 0]}
      - {id: v15_cane7_1, shape: cylinder, radius: 0.006674064, length: 0.06, position: [0.057059587, 0.292576346, 0.579991297], orientation: [0.657037828, -0.184266808, 0.730990449, 0]}
      - {id: v15_cane7_2, shape: cylinder, radius: 0.006395978, length: 0.06, position: [0.115152072, 0.305341987, 0.572329791], orientation: [0.663784253, -0.138132868, 0.735057668, 0]}
      - {id: v15_cane7_3, shape: cylinder, radius: 0.006117892, length: 0.06, position: [0.173025239, 0.319720481, 0.566935267], orientation: [0.68518737, -0.215927998, 0.695624445, 0]}
      - {id: v15_cane7_4, shape: cylinder, radius: 0.005839806, length: 0.06, position: [0.230813808, 0.334647625, 0.561741673], orientation: [0.666302002, -0.151334681, 0.730163993, 0]}
      - {id: v15_cane7_5, shape: cylinder, radius: 0.00556172, length: 0.06, position: [0.289536262, 0.343881852, 0.554168498], orientation: [0.655608165, -0.080946506, 0.750750023, 0]}
      - {id: v15_cane7_6, shape: cylinder, radius: 0.005283634, length: 0.06, position: [0.348960957, 0.346015772, 0.547652162], orientation: [0.679391154, 0.025764047, 0.733323853, 0]}
      - {id: v15_cane7_7, shape: cylinder, radius: 0.005005548, length: 0.06, position: [0.408709938, 0.343205974, 0.542998348], orientation: [0.67886971, 0.043198422, 0.732986912, 0]}
      - {id: v15_cane7_8, shape: cylinder, radius: 0.004727462, length: 0.06, position: [0.468279129, 0.340431806, 0.536636942], orientation: [0.658112825, 0.025694716, 0.752480758, 0]}
      - {id: v15_cane7_9, shape: cylinder, radius: 0.004449376, length: 0.06, position: [0.527664361, 0.341832114, 0.528918436], orientation: [0.662001306, -0.0607982, 0.747032696, 0]}
      - {id: v15_cane7_10, shape: cylinder, radius: 0.00417129, length: 0.06, position: [0.586737288, 0.349324297, 0.522079751], orientation: [0.66916082, -0.126458722, 0.732278628, 0]}
  - name: vine_16
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v16_trunk, shape: cylinder, radius: 0.03, length: 0.800329108, position: [-0.414884988, -0.053379361, 0.554424814], orientation: [0.698469006, -0.010918639, 0.715557007, 0]}
      - {id: v16_cordonL1, shape: cylinder, radius: 0.018, length: 0.158716033, position: [-0.021755076, -0.126295374, 0.547238099], orientation: [0.718290446, 0.693128676, -0.060261706, 0]}
      - {id: v16_cordonL2, shape: cylinder, radius: 0.018, length: 0.158311148, position: [-0.033246479, -0.284334548, 0.550159622], orientation: [0.708852859, 0.704153209, -0.041181104, 0]}
      - {id: v16_cordonL3, shape: cylinder, radius: 0.018, length: 0.160383205, position: [-0.024222514, -0.442373722, 0.549915152], orientation: [0.704297719, 0.699551328, 0.120800093, 0]}
      - {id: v16_cordonR1, shape: cylinder, radius: 0.018, length: 0.133670804, position: [-0.022276098, 0.01905563, 0.541174487], orientation: [0.688161104, -0.721095179, -0.080349474, 0]}
      - {id: v16_cordonR2, shape: cylinder, radius: 0.018, length: 0.13321449, position: [-0.032548758, 0.151718463, 0.542966866], orientation: [0.734833092, -0.677608899, -0.029436476, 0]}
      - {id: v16_cordonR3, shape: cylinder, radius: 0.018, length: 0.134643649, position: [-0.024713899, 0.284381296, 0.544105872], orientation: [0.684765726, -0.719434705, 0.116230831, 0]}
      - {id: v16_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.034884988, 0, 0.544707981], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v16_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.285115012, 0, 0.574707981], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v16_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.535115012, 0, 0.574707981], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v16_cane0_0, shape: cylinder, radius: 0.005348099, length: 0.06, position: [0.033403308, -0.289942342, 0.530763923], orientation: [0.719463515, 0.230089425, 0.655309932, 0]}
      - {id: v16_cane0_1, shape: cylinder, radius: 0.005110405, length: 0.06, position: [0.090812218, -0.306670739, 0.534230946], orientation: [0.734953028, 0.154112798, 0.6603736, 0]}
      - {id: v16_cane0_2, shape: cylinder, radius: 0.004872712, length: 0.06, position: [0.148889867, -0.319964628, 0.541029696], orientation: [0.757071038, 0.143050173, 0.637479484, 0]}
      - {id: v16_cane0_3, shape: cylinder, radius: 0.004635019, length: 0.06, position: [0.207293824, -0.33019707, 0.549770227], orientation: [0.756649821, 0.082259405, 0.648625037, 0]}
      - {id: v16_cane0_4, shape: cylinder, radius: 0.004397325, length: 0.06, position: [0.266427233, -0.334095954, 0.558444027], orientation: [0.756336158, 0.003622498, 0.654173137, 0]}
      - {id: v16_cane0_5, shape: cylinder, radius: 0.004159632, length: 0.06, position: [0.325922897, -0.332517536, 0.565660759], orientation: [0.740428578, -0.0392297, 0.670989233, 0]}
      - {id: v16_cane0_6, shape: cylinder, radius: 0.003921939, length: 0.06, position: [0.385650917, -0.330176611, 0.57067733], orientation: [0.73169327, -0.013624053, 0.681497868, 0]}
      - {id: v16_cane0_7, shape: cylinder, radius: 0.003684246, length: 0.06, position: [0.445385051, -0.332826111, 0.57350801], orientation: [0.715404054, 0.075659281, 0.694602557, 0]}
      - {id: v16_cane0_8, shape: cylinder, radius: 0.003446552, length: 0.06, position: [0.505083694, -0.336026742, 0.576858706], orientation: [0.737592007, -0.001061704, 0.67524581, 0]}
      - {id: v16_cane0_9, shape: cylinder, radius: 0.003208859, length: 0.06, position: [0.56453944, -0.333341024, 0.583803638], orientation: [0.75611302, -0.058164396, 0.651851213, 0]}
      - {id: v16_cane1_0, shape: cylinder, radius: 0.006957451, length: 0.06, position: [0.034932482, -0.167615727, 0.548609532], orientation: [0.74323671, 0.022796524, 0.668640046, 0]}
      - {id: v16_cane1_1, shape: cylinder, radius: 0.006725536, length: 0.06, position: [0.094517072, -0.171063573, 0.55458334], orientation: [0.739704445, 0.054779839, 0.670698519, 0]}
      - {id: v16_cane1_2, shape: cylinder, radius: 0.006493621, length: 0.06, position: [0.154036309, -0.173180428, 0.56124882], orientation: [0.750951837, -0.006977782, 0.660320111, 0]}
      - {id: v16_cane1_3, shape: cylinder, radius: 0.006261706, length: 0.06, position: [0.213718816, -0.172085221, 0.566971873], orientation: [0.729009981, -0.017850877, 0.684270264, 0]}
      - {id: v16_cane1_4, shape: cylinder, radius: 0.006029791, length: 0.06, position: [0.273447498, -0.17157066, 0.572322009], orientation: [0.746802107, 0.005941922, 0.665019779, 0]}
      - {id: v16_cane1_5, shape: cylinder, radius: 0.005797876, length: 0.06, position: [0.332928624, -0.170361908, 0.57987793], orientation: [0.753802775, -0.032612391, 0.656290948, 0]}
      - {id: v16_cane1_6, shape: cylinder, radius: 0.005565961, length: 0.06, position: [0.392028054, -0.167837165, 0.589764327], orientation: [0.772369508, -0.022652028, 0.634769429, 0]}
      - {id: v16_cane1_7, shape: cylinder, radius: 0.005334046, length: 0.06, position: [0.450475416, -0.169279755, 0.602699223], orientation: [0.786782657, 0.052795906, 0.614968002, 0]}
      - {id: v16_cane1_8, shape: cylinder, radius: 0.005102131, length: 0.06, position: [0.508134469, -0.177375952, 0.616842135], orientation: [0.785295009, 0.118933296, 0.607590833, 0]}
      - {id: v16_cane1_9, shape: cylinder, radius: 0.004870216, length: 0.06, position: [0.565609532, -0.189113423, 0.629342714], orientation: [0.769190961, 0.1329017, 0.625045921, 0]}
      - {id: v16_cane1_10, shape: cylinder, radius: 0.004638301, length: 0.06, position: [0.624056662, -0.198125497, 0.638783283], orientation: [0.752122383, 0.063785419, 0.655929373, 0]}
      - {id: v16_cane1_11, shape: cylinder, radius: 0.004406386, length: 0.06, position: [0.682929319, -0.204339599, 0.648381915], orientation: [0.770901502, 0.072115479, 0.632858777, 0]}
      - {id: v16_cane1_12, shape: cylinder, radius: 0.004174471, length: 0.06, position: [0.74177908, -0.207289475, 0.659041799], orientation: [0.76379029, -0.008417659, 0.645409587, 0]}
      - {id: v16_cane2_0, shape: cylinder, radius: 0.006070998, length: 0.06, position: [0.032559723, -0.113145802, 0.521804526], orientation: [0.650732168, -0.287146099, 0.702918745, 0]}
      - {id: v16_cane2_1, shape: cylinder, radius: 0.005724084, length: 0.06, position: [0.08865663, -0.0950805, 0.511548235], orientation: [0.636874764, -0.179365191, 0.749812418, 0]}
      - {id: v16_cane2_2, shape: cylinder, radius: 0.00537717, length: 0.06, position: [0.146730592, -0.083479667, 0.50244574], orientation: [0.66534373, -0.118907035, 0.737006674, 0]}
      - {id: v16_cane2_3, shape: cylinder, radius: 0.005030256, length: 0.06, position: [0.206066302, -0.078279246, 0.496781768], orientation: [0.680380909, -0.011110884, 0.732774431, 0]}
      - {id: v16_cane2_4, shape: cylinder, radius: 0.004683342, length: 0.06, position: [0.26557094, -0.081534048, 0.491295145], orientation: [0.667561309, 0.092585269, 0.738775925, 0]}
      - {id: v16_cane2_5, shape: cylinder, radius: 0.004336427, length: 0.06, position: [0.325038195, -0.087564661, 0.48661981], orientation: [0.690246087, 0.056072566, 0.721398785, 0]}
      - {id: v16_cane2_6, shape: cylinder, radius: 0.003989513, length: 0.06, position: [0.384894259, -0.090918323, 0.485613038], orientation: [0.711885382, 0.024147831, 0.701880392, 0]}
      - {id: v16_cane2_7, shape: cylinder, radius: 0.003642599, length: 0.06, position: [0.444861583, -0.092773956, 0.485793318], orientation: [0.704431594, 0.019500442, 0.709503955, 0]}
      - {id: v16_cane3_0, shape: cylinder, radius: 0.006969294, length: 0.06, position: [0.034482783, -0.122014258, 0.543346182], orientation: [0.707265846, 0.144370252, 0.692049314, 0]}
      - {id: v16_cane3_1, shape: cylinder, radius: 0.006690522, length: 0.06, position: [0.093111471, -0.134684629, 0.54434777], orientation: [0.71865719, 0.151761782, 0.678601654, 0]}
      - {id: v16_cane3_2, shape: cylinder, radius: 0.006411751, length: 0.06, position: [0.152169276, -0.144596154, 0.544438922], orientation: [0.696456056, 0.080589998, 0.713059755, 0]}
      - {id: v16_cane3_3, shape: cylinder, radius: 0.006132979, length: 0.06, position: [0.21193024, -0.149426606, 0.543661503], orientation: [0.708513923, 0.034410254, 0.704857401, 0]}
      - {id: v16_cane3_4, shape: cylinder, radius: 0.005854207, length: 0.06, position: [0.271596581, -0.155055958, 0.544425534], orientation: [0.714662077, 0.097168148, 0.692687857, 0]}
      - {id: v16_cane3_5, shape: cylinder, radius: 0.005575435, length: 0.06, position: [0.331202277, -0.161598281, 0.544695256], orientation: [0.702675939, 0.056350752, 0.709275065, 0]}
      - {id: v16_cane3_6, shape: cylinder, radius: 0.005296664, length: 0.06, position: [0.390943014, -0.165957509, 0.541911918], orientation: [0.678127986, 0.048748157, 0.733325338, 0]}
      - {id: v16_cane3_7, shape: cylinder, radius: 0.005017892, length: 0.06, position: [0.45065196, -0.170703418, 0.539271034], orientation: [0.704363322, 0.065365405, 0.706823652, 0]}
      - {id: v16_cane3_8, shape: cylinder, radius: 0.00473912, length: 0.06, position: [0.510382015, -0.175780929, 0.540803777], orientation: [0.727611177, 0.053028593, 0.68393709, 0]}
      - {id: v16_cane3_9, shape: cylinder, radius: 0.004460348, length: 0.06, position: [0.569787639, -0.182310637, 0.545601874], orientation: [0.74199075, 0.094670008, 0.663692185, 0]}
      - {id: v16_cane3_10, shape: cylinder, radius: 0.004181576, length: 0.06, position: [0.629115044, -0.189464305, 0.550756706], orientation: [0.731685438, 0.066946144, 0.678346986, 0]}
      - {id: v16_cane4_0, shape: cylinder, radius: 0.005954938, length: 0.06, position: [0.0330421, 0.006868008, 0.556441587], orientation: [0.657764005, -0.258090618, 0.707626842, 0]}
      - {id: v16_cane4_1, shape: cylinder, radius: 0.00575644, length: 0.06, position: [0.088824245, 0.027527716, 0.548607077], orientation: [0.660886782, -0.264138653, 0.702466677, 0]}
      - {id: v16_cane4_2, shape: cylinder, radius: 0.005557942, length: 0.06, position: [0.145084268, 0.046712915, 0.540657405], orientation: [0.65630339, -0.221220198, 0.721337289, 0]}
      - {id: v16_cane4_3, shape: cylinder, radius: 0.005359444, length: 0.06, position: [0.202089844, 0.062090929, 0.530372878], orientation: [0.630759123, -0.176157049, 0.755719275, 0]}
      - {id: v16_cane4_4, shape: cylinder, radius: 0.005160946, length: 0.06, position: [0.260198946, 0.072335949, 0.520189069], orientation: [0.657581008, -0.090692519, 0.747905131, 0]}
      - {id: v16_cane4_5, shape: cylinder, radius: 0.004962448, length: 0.06, position: [0.31897887, 0.080350519, 0.511285902], orientation: [0.647457414, -0.114198217, 0.753496957, 0]}
      - {id: v16_cane4_6, shape: cylinder, radius: 0.00476395, length: 0.06, position: [0.3779334, 0.086023409, 0.502268491], orientation: [0.656131627, -0.031410894, 0.753992469, 0]}
      - {id: v16_cane4_7, shape: cylinder, radius: 0.004565452, length: 0.06, position: [0.436448184, 0.092493396, 0.491668976], orientation: [0.626763676, -0.139164807, 0.766681454, 0]}
      - {id: v16_cane4_8, shape: cylinder, radius: 0.004366954, length: 0.06, position: [0.494414011, 0.102137124, 0.479604153], orientation: [0.63724948, -0.115347849, 0.76197636, 0]}
      - {id: v16_cane4_9, shape: cylinder, radius: 0.004168456, length: 0.06, position: [0.55256187, 0.110320727, 0.467338635], orientation: [0.624089577, -0.100767617, 0.774827779, 0]}
      - {id: v16_cane4_10, shape: cylinder, radius: 0.003969959, length: 0.06, position: [0.611166817, 0.114087887, 0.455772415], orientation: [0.646329541, 0.000157836, 0.763058385, 0]}
      - {id: v16_cane4_11, shape: cylinder, radius: 0.003771461, length: 0.06, position: [0.670187955, 0.116603863, 0.445591016], orientation: [0.64231467, -0.065442916, 0.763641991, 0]}
      - {id: v16_cane4_12, shape: cylinder, radius: 0.003572963, length: 0.06, position: [0.729427177, 0.117554065, 0.437356148], orientation: [0.670957577, 0.039046054, 0.740466971, 0]}
      - {id: v16_cane5_0, shape: cylinder, radius: 0.005452209, length: 0.06, position: [0.034015619, 0.022040805, 0.559267096], orientation: [0.743178178, 0.166169967, 0.648130957, 0]}
      - {id: v16_cane5_1, shape: cylinder, radius: 0.005234121, length: 0.06, position: [0.091549148, 0.006808746, 0.566760858], orientation: [0.756691634, 0.172294431, 0.630660289, 0]}
      - {id: v16_cane5_2, shape: cylinder, radius: 0.005016032, length: 0.06, position: [0.14785416, -0.011085212, 0.576844636], orientation: [0.771673983, 0.217525657, 0.597663662, 0]}
      - {id: v16_cane5_3, shape: cylinder, radius: 0.004797944, length: 0.06, position: [0.203497737, -0.028691961, 0.590371969], orientation: [0.793709533, 0.158227798, 0.587357762, 0]}
      - {id: v16_cane5_4, shape: cylinder, radius: 0.004579856, length: 0.06, position: [0.25992807, -0.039686722, 0.60700933], orientation: [0.80455859, 0.071665518, 0.589533315, 0]}
      - {id: v16_cane5_5, shape: cylinder, radius: 0.004361767, length: 0.06, position: [0.317123373, -0.047684645, 0.623170712], orientation: [0.788696289, 0.095904625, 0.607256508, 0]}
      - {id: v16_cane5_6, shape: cylinder, radius: 0.004143679, length: 0.06, position: [0.374694027, -0.055124808, 0.638250072], orientation: [0.79327223, 0.060966579, 0.605807103, 0]}
      - {id: v16_cane5_7, shape: cylinder, radius: 0.003925591, length: 0.06, position: [0.432096278, -0.057157183, 0.655123415], orientation: [0.807428981, -0.017946073, 0.589691767, 0]}
      - {id: v16_cane5_8, shape: cylinder, radius: 0.003707502, length: 0.06, position: [0.489064605, -0.057937643, 0.673763686], orientation: [0.811621604, 0.033880122, 0.583200231, 0]}
      - {id: v16_cane5_9, shape: cylinder, radius: 0.003489414, length: 0.06, position: [0.545546018, -0.063884209, 0.692930497], orientation: [0.81284514, 0.088099922, 0.575778761, 0]}
      - {id: v16_cane5_10, shape: cylinder, radius: 0.003271325, length: 0.06, position: [0.601873114, -0.072161578, 0.711864392], orientation: [0.809226601, 0.081985139, 0.581748009, 0]}
      - {id: v16_cane6_0, shape: cylinder, radius: 0.00543688, length: 0.06, position: [0.033930359, 0.06075415, 0.531139207], orientation: [0.754907892, 0.159347594, 0.636177977, 0]}
      - {id: v16_cane6_1, shape: cylinder, radius: 0.005255651, length: 0.06, position: [0.091455003, 0.045277, 0.538081084], orientation: [0.738790926, 0.186331126, 0.647664017, 0]}
      - {id: v16_cane6_2, shape: cylinder, radius: 0.005074422, length: 0.06, position: [0.149723099, 0.032539362, 0.543324707], orientation: [0.73592233, 0.101415894, 0.669427473, 0]}
      - {id: v16_cane6_3, shape: cylinder, radius: 0.004893192, length: 0.06, position: [0.208952673, 0.025363152, 0.54933599], orientation: [0.747399746, 0.060167641, 0.661644522, 0]}
      - {id: v16_cane6_4, shape: cylinder, radius: 0.004711963, length: 0.06, position: [0.267951486, 0.017682751, 0.556730972], orientation: [0.751427517, 0.110506215, 0.650496013, 0]}
      - {id: v16_cane6_5, shape: cylinder, radius: 0.004530734, length: 0.06, position: [0.326857704, 0.009074669, 0.564071433], orientation: [0.746791614, 0.08092032, 0.660116798, 0]}
      - {id: v16_cane6_6, shape: cylinder, radius: 0.004349504, length: 0.06, position: [0.38560743, 0.001220304, 0.573113666], orientation: [0.770068936, 0.091518383, 0.631362194, 0]}
      - {id: v16_cane6_7, shape: cylinder, radius: 0.004168275, length: 0.06, position: [0.443600226, -0.009811715, 0.583494869], orientation: [0.761586426, 0.148888569, 0.630728396, 0]}
      - {id: v16_cane6_8, shape: cylinder, radius: 0.003987046, length: 0.06, position: [0.501993716, -0.020788342, 0.591136057], orientation: [0.739823794, 0.094011951, 0.66620005, 0]}
      - {id: v16_cane6_9, shape: cylinder, radius: 0.003805816, length: 0.06, position: [0.561419753, -0.02657552, 0.596455441], orientation: [0.735742589, 0.036562642, 0.676273625, 0]}
      - {id: v16_cane6_10, shape: cylinder, radius: 0.003624587, length: 0.06, position: [0.621151235, -0.026076738, 0.600625637], orientation: [0.726764134, -0.048452767, 0.685176053, 0]}
      - {id: v16_cane6_11, shape: cylinder, radius: 0.003443357, length: 0.06, position: [0.680781189, -0.020234481, 0.603262136], orientation: [0.718161227, -0.086550507, 0.690473361, 0]}
      - {id: v16_cane6_12, shape: cylinder, radius: 0.003262128, length: 0.06, position: [0.740347499, -0.013225943, 0.603598712], orientation: [0.699895739, -0.078085562, 0.709963802, 0]}
      - {id: v16_cane7_0, shape: cylinder, radius: 0.006221437, length: 0.06, position: [0.031945535, 0.077032564, 0.541436666], orientation: [0.772299987, 0.261325878, 0.579017717, 0]}
      - {id: v16_cane7_1, shape: cylinder, radius: 0.006043681, length: 0.06, position: [0.084639077, 0.05067769, 0.552530891], orientation: [0.767109168, 0.309507354, 0.561915226, 0]}
      - {id: v16_cane7_2, shape: cylinder, radius: 0.005865926, length: 0.06, position: [0.137184699, 0.023571905, 0.562597816], orientation: [0.761134429, 0.28160223, 0.58427268, 0]}
      - {id: v16_cane7_3, shape: cylinder, radius: 0.005688171, length: 0.06, position: [0.191322177, -0.00027337, 0.572412905], orientation: [0.764368488, 0.239523356, 0.598639605, 0]}
      - {id: v16_cane7_4, shape: cylinder, radius: 0.005510415, length: 0.06, position: [0.247589314, -0.019088093, 0.580392454], orientation: [0.740765353, 0.176161863, 0.64825434, 0]}
      - {id: v16_cane7_5, shape: cylinder, radius: 0.00533266, length: 0.06, position: [0.305018529, -0.034785049, 0.587695473], orientation: [0.756956846, 0.173221681, 0.630087758, 0]}
      - {id: v16_cane7_6, shape: cylinder, radius: 0.005154905, length: 0.06, position: [0.361580803, -0.052486779, 0.596801304], orientation: [0.760776046, 0.215447747, 0.61221081, 0]}
      - {id: v16_cane7_7, shape: cylinder, radius: 0.004977149, length: 0.06, position: [0.417822239, -0.069925419, 0.607970635], orientation: [0.779342875, 0.162619714, 0.605127683, 0]}
      - {id: v16_cane7_8, shape: cylinder, radius: 0.004799394, length: 0.06, position: [0.473911579, -0.088023303, 0.61858678], orientation: [0.754692282, 0.231743305, 0.613787096, 0]}
      - {id: v16_cane7_9, shape: cylinder, radius: 0.004621639, length: 0.06, position: [0.530905336, -0.104780752, 0.62560543], orientation: [0.739876379, 0.141099161, 0.657779576, 0]}
      - {id: v16_cane7_10, shape: cylinder, radius: 0.004443883, length: 0.06, position: [0.589375776, -0.117235511, 0.630673993], orientation: [0.732843082, 0.140798747, 0.665670136, 0]}
      - {id: v16_cane7_11, shape: cylinder, radius: 0.004266128, length: 0.06, position: [0.648276583, -0.127082929, 0.635836966], orientation: [0.740938984, 0.082247324, 0.666516917, 0]}
      - {id: v16_cane7_12, shape: cylinder, radius: 0.004088373, length: 0.06, position: [0.706817831, -0.13801571, 0.64212997], orientation: [0.7455822, 0.162655129, 0.646258843, 0]}
      - {id: v16_cane7_13, shape: cylinder, radius: 0.003910617, length: 0.06, position: [0.765299232, -0.149157969, 0.648740457], orientation: [0.744501158, 0.086543245, 0.661988136, 0]}
      - {id: v16_cane7_14, shape: cylinder, radius: 0.003732862, length: 0.06, position: [0.8242716, -0.15621195, 0.657037113], orientation: [0.764196064, 0.069530331, 0.641225318, 0]}
  - name: vine_17
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v17_trunk, shape: cylinder, radius: 0.03, length: 0.800017585, position: [-0.438817137, 0.012473478, 0.566131694], orientation: [0.704782264, -0.000663649, 0.709423371, 0]}
      - {id: v17_cordonL1, shape: cylinder, radius: 0.018, length: 0.167103541, position: [-0.049537791, -0.069981533, 0.565805925], orientation: [0.716772668, 0.691538533, -0.089506424, 0]}
      - {id: v17_cordonL2, shape: cylinder, radius: 0.018, length: 0.165855204, position: [-0.056353711, -0.235639935, 0.567074418], orientation: [0.702695915, 0.710701021, 0.03350387, 0]}
      - {id: v17_cordonL3, shape: cylinder, radius: 0.018, length: 0.165998948, position: [-0.047146697, -0.401298337, 0.56569382], orientation: [0.705617572, 0.707145446, 0.045267647, 0]}
      - {id: v17_cordonR1, shape: cylinder, radius: 0.018, length: 0.121573751, position: [-0.045017573, 0.07322293, 0.560125734], orientation: [0.6871646, -0.72270062, -0.074220123, 0]}
      - {id: v17_cordonR2, shape: cylinder, radius: 0.018, length: 0.122036286, position: [-0.056206691, 0.193973452, 0.564036124], orientation: [0.748159259, -0.661265683, -0.054638991, 0]}
      - {id: v17_cordonR3, shape: cylinder, radius: 0.018, length: 0.124807946, position: [-0.045649283, 0.314723974, 0.568606041], orientation: [0.691520095, -0.699539082, 0.180125045, 0]}
      - {id: v17_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.058817137, 0, 0.563506069], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v17_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.261182863, 0, 0.593506069], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v17_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.511182863, 0, 0.593506069], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v17_cane0_0, shape: cylinder, radius: 0.005377473, length: 0.06, position: [0.009406725, -0.279493071, 0.558615743], orientation: [0.685320735, -0.243317576, 0.686390594, 0]}
      - {id: v17_cane0_1, shape: cylinder, radius: 0.005181929, length: 0.06, position: [0.064973959, -0.257447175, 0.554083098], orientation: [0.674382244, -0.297577556, 0.67576341, 0]}
      - {id: v17_cane0_2, shape: cylinder, radius: 0.004986384, length: 0.06, position: [0.118268196, -0.230360421, 0.550953926], orientation: [0.702179256, -0.357123739, 0.615960167, 0]}
      - {id: v17_cane0_3, shape: cylinder, radius: 0.00479084, length: 0.06, position: [0.168997959, -0.198519013, 0.548558129], orientation: [0.683384486, -0.409616052, 0.604318074, 0]}
      - {id: v17_cane0_4, shape: cylinder, radius: 0.004595295, length: 0.06, position: [0.217261556, -0.163058771, 0.546267851], orientation: [0.703430404, -0.442231064, 0.556432704, 0]}
      - {id: v17_cane0_5, shape: cylinder, radius: 0.004399751, length: 0.06, position: [0.264875369, -0.12656762, 0.546023987], orientation: [0.707899191, -0.419702514, 0.568092013, 0]}
      - {id: v17_cane0_6, shape: cylinder, radius: 0.004204206, length: 0.06, position: [0.312461795, -0.090108894, 0.547701175], orientation: [0.725831853, -0.427837879, 0.538630551, 0]}
      - {id: v17_cane0_7, shape: cylinder, radius: 0.004008662, length: 0.06, position: [0.361975644, -0.056609163, 0.549183046], orientation: [0.70559618, -0.351178914, 0.615473314, 0]}
      - {id: v17_cane0_8, shape: cylinder, radius: 0.003813117, length: 0.06, position: [0.415572941, -0.029873893, 0.548242028], orientation: [0.69745996, -0.283596682, 0.658120449, 0]}
      - {id: v17_cane0_9, shape: cylinder, radius: 0.003617573, length: 0.06, position: [0.470822762, -0.006625037, 0.545791857], orientation: [0.687541583, -0.275886728, 0.67169419, 0]}
      - {id: v17_cane0_10, shape: cylinder, radius: 0.003422028, length: 0.06, position: [0.525261867, 0.017967092, 0.540842372], orientation: [0.666929642, -0.330147596, 0.667987587, 0]}
      - {id: v17_cane0_11, shape: cylinder, radius: 0.003226484, length: 0.06, position: [0.580019655, 0.040958641, 0.533195502], orientation: [0.654031356, -0.249234643, 0.71423041, 0]}
      - {id: v17_cane1_0, shape: cylinder, radius: 0.005747361, length: 0.06, position: [0.009414999, -0.241458875, 0.550792529], orientation: [0.639838412, 0.223153018, 0.735397536, 0]}
      - {id: v17_cane1_1, shape: cylinder, radius: 0.005517467, length: 0.06, position: [0.066145586, -0.256646731, 0.538722768], orientation: [0.624054583, 0.176825959, 0.761110017, 0]}
      - {id: v17_cane1_2, shape: cylinder, radius: 0.005287572, length: 0.06, position: [0.122339758, -0.27173274, 0.52426064], orientation: [0.607881914, 0.23209184, 0.759350352, 0]}
      - {id: v17_cane1_3, shape: cylinder, radius: 0.005057678, length: 0.06, position: [0.177037146, -0.291418358, 0.509722978], orientation: [0.623045106, 0.30015357, 0.722303697, 0]}
      - {id: v17_cane1_4, shape: cylinder, radius: 0.004827783, length: 0.06, position: [0.231313073, -0.313109797, 0.496196813], orientation: [0.621593689, 0.280753758, 0.731299263, 0]}
      - {id: v17_cane1_5, shape: cylinder, radius: 0.004597889, length: 0.06, position: [0.285612088, -0.335875729, 0.48507901], orientation: [0.65446511, 0.313106735, 0.688214787, 0]}
      - {id: v17_cane1_6, shape: cylinder, radius: 0.004367995, length: 0.06, position: [0.340750252, -0.357474341, 0.47597434], orientation: [0.648020772, 0.239281575, 0.72305837, 0]}
      - {id: v17_cane1_7, shape: cylinder, radius: 0.0041381, length: 0.06, position: [0.397174307, -0.376338261, 0.468504294], orientation: [0.674958001, 0.236072816, 0.699071757, 0]}
      - {id: v17_cane1_8, shape: cylinder, radius: 0.003908206, length: 0.06, position: [0.452583071, -0.39874996, 0.465107037], orientation: [0.698434503, 0.306670249, 0.64663947, 0]}
      - {id: v17_cane1_9, shape: cylinder, radius: 0.003678311, length: 0.06, position: [0.505891376, -0.426127127, 0.465799281], orientation: [0.723689601, 0.334531603, 0.603624028, 0]}
      - {id: v17_cane1_10, shape: cylinder, radius: 0.003448417, length: 0.06, position: [0.559174016, -0.45353649, 0.468270081], orientation: [0.719342308, 0.298502766, 0.627250144, 0]}
      - {id: v17_cane2_0, shape: cylinder, radius: 0.005015764, length: 0.06, position: [0.009683166, -0.0706995, 0.577830798], orientation: [0.653408446, -0.211138241, 0.726964955, 0]}
      - {id: v17_cane2_1, shape: cylinder, radius: 0.004833372, length: 0.06, position: [0.067518996, -0.058639743, 0.568435179], orientation: [0.645340033, -0.097679419, 0.757624559, 0]}
      - {id: v17_cane2_2, shape: cylinder, radius: 0.004650981, length: 0.06, position: [0.12580029, -0.048204403, 0.559194751], orientation: [0.655384703, -0.169192075, 0.73610117, 0]}
      - {id: v17_cane2_3, shape: cylinder, radius: 0.00446859, length: 0.06, position: [0.183554141, -0.033776753, 0.551859814], orientation: [0.669493782, -0.193541652, 0.717160864, 0]}
      - {id: v17_cane2_4, shape: cylinder, radius: 0.004286198, length: 0.06, position: [0.242061952, -0.022602653, 0.54622945], orientation: [0.676711665, -0.083728518, 0.731471706, 0]}
      - {id: v17_cane2_5, shape: cylinder, radius: 0.004103807, length: 0.06, position: [0.301682207, -0.01948768, 0.541542232], orientation: [0.681132162, 0.006964647, 0.73212736, 0]}
      - {id: v17_cane2_6, shape: cylinder, radius: 0.003921415, length: 0.06, position: [0.361461827, -0.01696282, 0.538642848], orientation: [0.698380921, -0.067047711, 0.712578904, 0]}
      - {id: v17_cane2_7, shape: cylinder, radius: 0.003739024, length: 0.06, position: [0.421318122, -0.014313028, 0.538284141], orientation: [0.71153752, 0.00374069, 0.702638147, 0]}
      - {id: v17_cane2_8, shape: cylinder, radius: 0.003556633, length: 0.06, position: [0.481014785, -0.018236649, 0.536718333], orientation: [0.683825686, 0.091736873, 0.723855495, 0]}
      - {id: v17_cane2_9, shape: cylinder, radius: 0.003374241, length: 0.06, position: [0.540458771, -0.025064233, 0.532351118], orientation: [0.677934741, 0.075318532, 0.731253448, 0]}
      - {id: v17_cane2_10, shape: cylinder, radius: 0.00319185, length: 0.06, position: [0.599659593, -0.033075643, 0.527125686], orientation: [0.673285928, 0.122477588, 0.729167539, 0]}
      - {id: v17_cane2_11, shape: cylinder, radius: 0.003009458, length: 0.06, position: [0.658970704, -0.038684534, 0.521451755], orientation: [0.672399096, 0.016387719, 0.740007364, 0]}
      - {id: v17_cane3_0, shape: cylinder, radius: 0.004337184, length: 0.06, position: [0.008960803, 0.030008048, 0.558616632], orientation: [0.783779605, -0.191787768, 0.590683488, 0]}
      - {id: v17_cane3_1, shape: cylinder, radius: 0.004192612, length: 0.06, position: [0.065269813, 0.04691988, 0.570341861], orientation: [0.762305715, -0.172561392, 0.623788877, 0]}
      - {id: v17_cane3_2, shape: cylinder, radius: 0.004048039, length: 0.06, position: [0.122716065, 0.060510521, 0.580816081], orientation: [0.770363765, -0.123274414, 0.625574207, 0]}
      - {id: v17_cane3_3, shape: cylinder, radius: 0.003903466, length: 0.06, position: [0.180740827, 0.069189455, 0.59303779], orientation: [0.781175287, -0.063600006, 0.621063773, 0]}
      - {id: v17_cane3_4, shape: cylinder, radius: 0.003758893, length: 0.06, position: [0.239117043, 0.074551277, 0.605799689], orientation: [0.776185208, -0.051123057, 0.628428958, 0]}
      - {id: v17_cane3_5, shape: cylinder, radius: 0.00361432, length: 0.06, position: [0.297701355, 0.079327961, 0.617841044], orientation: [0.773450572, -0.051626347, 0.631750689, 0]}
      - {id: v17_cane3_6, shape: cylinder, radius: 0.003469748, length: 0.06, position: [0.356418927, 0.08200647, 0.629698333], orientation: [0.774206486, -0.006085451, 0.632903851, 0]}
      - {id: v17_cane3_7, shape: cylinder, radius: 0.003325175, length: 0.06, position: [0.415533333, 0.081198149, 0.639644232], orientation: [0.752575112, 0.024161589, 0.658063005, 0]}
      - {id: v17_cane3_8, shape: cylinder, radius: 0.003180602, length: 0.06, position: [0.47469833, 0.080177942, 0.649341616], orientation: [0.771526916, -0.001529378, 0.636194844, 0]}
      - {id: v17_cane3_9, shape: cylinder, radius: 0.003036029, length: 0.06, position: [0.533559617, 0.080596155, 0.660963122], orientation: [0.773587735, -0.007484933, 0.633645004, 0]}
      - {id: v17_cane3_10, shape: cylinder, radius: 0.002891456, length: 0.06, position: [0.592708132, 0.081043982, 0.670826454], orientation: [0.752297067, -0.002224571, 0.65882029, 0]}
      - {id: v17_cane3_11, shape: cylinder, radius: 0.002746883, length: 0.06, position: [0.652177373, 0.083802702, 0.677778454], orientation: [0.741563074, -0.059745592, 0.668217533, 0]}
      - {id: v17_cane3_12, shape: cylinder, radius: 0.002602311, length: 0.06, position: [0.711094891, 0.092756651, 0.683696208], orientation: [0.740751934, -0.141649793, 0.656674888, 0]}
      - {id: v17_cane4_0, shape: cylinder, radius: 0.005722407, length: 0.06, position: [0.010388503, 0.02819895, 0.587453329], orientation: [0.770059917, -0.08630066, 0.632107522, 0]}
      - {id: v17_cane4_1, shape: cylinder, radius: 0.00549351, length: 0.06, position: [0.068804831, 0.032849754, 0.599836955], orientation: [0.78319952, -0.014117358, 0.621610177, 0]}
      - {id: v17_cane4_2, shape: cylinder, radius: 0.005264614, length: 0.06, position: [0.126749714, 0.030661243, 0.614778155], orientation: [0.797256865, 0.059619298, 0.600688797, 0]}
      - {id: v17_cane4_3, shape: cylinder, radius: 0.005035718, length: 0.06, position: [0.184216007, 0.024967307, 0.631063243], orientation: [0.797370445, 0.059404042, 0.600559351, 0]}
      - {id: v17_cane4_4, shape: cylinder, radius: 0.004806822, length: 0.06, position: [0.241920478, 0.021490483, 0.646969993], orientation: [0.79329243, 0.013336876, 0.608694709, 0]}
      - {id: v17_cane4_5, shape: cylinder, radius: 0.004577925, length: 0.06, position: [0.300386367, 0.021412414, 0.660189774], orientation: [0.768776175, -0.012069691, 0.639404032, 0]}
      - {id: v17_cane4_6, shape: cylinder, radius: 0.004349029, length: 0.06, position: [0.359117425, 0.019866105, 0.672033832], orientation: [0.778706722, 0.045011434, 0.625771374, 0]}
      - {id: v17_cane4_7, shape: cylinder, radius: 0.004120133, length: 0.06, position: [0.417743469, 0.018821517, 0.684349472], orientation: [0.77387112, -0.022795668, 0.632932735, 0]}
      - {id: v17_cane4_8, shape: cylinder, radius: 0.003891237, length: 0.06, position: [0.476496948, 0.019904751, 0.696421895], orientation: [0.776099561, -0.000532123, 0.630610171, 0]}
      - {id: v17_cane4_9, shape: cylinder, radius: 0.00366234, length: 0.06, position: [0.535264508, 0.023206933, 0.707536332], orientation: [0.763485489, -0.071544762, 0.641849869, 0]}
      - {id: v17_cane4_10, shape: cylinder, radius: 0.003433444, length: 0.06, position: [0.593750864, 0.030616775, 0.718598396], orientation: [0.775537006, -0.088808127, 0.625024374, 0]}
      - {id: v17_cane5_0, shape: cylinder, radius: 0.004217799, length: 0.06, position: [0.010353484, 0.095359252, 0.586065898], orientation: [0.766153768, 0.101642867, 0.634568461, 0]}
      - {id: v17_cane5_1, shape: cylinder, radius: 0.004064425, length: 0.06, position: [0.068929717, 0.088994284, 0.596981474], orientation: [0.771320084, 0.036572016, 0.635395794, 0]}
      - {id: v17_cane5_2, shape: cylinder, radius: 0.00391105, length: 0.06, position: [0.127466762, 0.088342069, 0.609768211], orientation: [0.786242724, -0.022052314, 0.617524148, 0]}
      - {id: v17_cane5_3, shape: cylinder, radius: 0.003757676, length: 0.06, position: [0.185051033, 0.094186591, 0.625065906], orientation: [0.797987436, -0.100340222, 0.594262477, 0]}
      - {id: v17_cane5_4, shape: cylinder, radius: 0.003604301, length: 0.06, position: [0.242034742, 0.10191403, 0.642073186], orientation: [0.804158392, -0.06058559, 0.591319428, 0]}
      - {id: v17_cane5_5, shape: cylinder, radius: 0.003450927, length: 0.06, position: [0.29906681, 0.105421928, 0.660219004], orientation: [0.809789834, -0.012033429, 0.586596642, 0]}
      - {id: v17_cane5_6, shape: cylinder, radius: 0.003297552, length: 0.06, position: [0.356181644, 0.107317708, 0.678483151], orientation: [0.805383682, -0.027132146, 0.592132563, 0]}
      - {id: v17_cane5_7, shape: cylinder, radius: 0.003144178, length: 0.06, position: [0.413798859, 0.110196672, 0.694907331], orientation: [0.790628522, -0.033050866, 0.611403451, 0]}
      - {id: v17_cane5_8, shape: cylinder, radius: 0.002990803, length: 0.06, position: [0.471975243, 0.115107876, 0.708558631], orientation: [0.776162492, -0.071792233, 0.626432487, 0]}
      - {id: v17_cane5_9, shape: cylinder, radius: 0.002837429, length: 0.06, position: [0.53044302, 0.122019351, 0.720096265], orientation: [0.768027141, -0.077430603, 0.63571913, 0]}
      - {id: v17_cane5_10, shape: cylinder, radius: 0.002684054, length: 0.06, position: [0.588689407, 0.131537305, 0.730627778], orientation: [0.765283952, -0.129577741, 0.630515727, 0]}
      - {id: v17_cane5_11, shape: cylinder, radius: 0.00253068, length: 0.06, position: [0.646413929, 0.144225883, 0.740934307], orientation: [0.765582104, -0.146702151, 0.626388475, 0]}
      - {id: v17_cane6_0, shape: cylinder, radius: 0.00646531, length: 0.06, position: [0.010119227, 0.111720973, 0.57481207], orientation: [0.762867179, -0.135560142, 0.6321844, 0]}
      - {id: v17_cane6_1, shape: cylinder, radius: 0.006095864, length: 0.06, position: [0.068417223, 0.122857883, 0.583413722], orientation: [0.749262664, -0.109708913, 0.653122818, 0]}
      - {id: v17_cane6_2, shape: cylinder, radius: 0.005726418, length: 0.06, position: [0.127337765, 0.128847589, 0.592112596], orientation: [0.763928457, -0.023074981, 0.644888252, 0]}
      - {id: v17_cane6_3, shape: cylinder, radius: 0.005356971, length: 0.06, position: [0.185865022, 0.127579674, 0.604572696], orientation: [0.789988389, 0.049063448, 0.611155564, 0]}
      - {id: v17_cane6_4, shape: cylinder, radius: 0.004987525, length: 0.06, position: [0.244025555, 0.126017005, 0.618890319], orientation: [0.783929458, -0.016219661, 0.620638001, 0]}
      - {id: v17_cane6_5, shape: cylinder, radius: 0.004618079, length: 0.06, position: [0.302045697, 0.132159737, 0.632088096], orientation: [0.778085825, -0.1152364, 0.617497385, 0]}
      - {id: v17_cane6_6, shape: cylinder, radius: 0.004248632, length: 0.06, position: [0.360567638, 0.139279766, 0.642316874], orientation: [0.751706118, -0.038583341, 0.658368619, 0]}
      - {id: v17_cane6_7, shape: cylinder, radius: 0.003879186, length: 0.06, position: [0.420131166, 0.138878644, 0.648016441], orientation: [0.727963382, 0.049025397, 0.683860969, 0]}
  - name: vine_18
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v18_trunk, shape: cylinder, radius: 0.03, length: 0.800741387, position: [-0.420836552, 0.080242953, 0.582354346], orientation: [0.708561432, -0.030219267, 0.705001768, 0]}
      - {id: v18_cordonL1, shape: cylinder, radius: 0.018, length: 0.130147218, position: [-0.026005427, 0.032698144, 0.588799471], orientation: [0.732701698, 0.678387877, -0.05420433, 0]}
      - {id: v18_cordonL2, shape: cylinder, radius: 0.018, length: 0.129691252, position: [-0.035566769, -0.096682753, 0.592697154], orientation: [0.702191009, 0.710352999, -0.048232805, 0]}
      - {id: v18_cordonL3, shape: cylinder, radius: 0.018, length: 0.131547956, position: [-0.029750463, -0.226063651, 0.58570418], orientation: [0.67355095, 0.730105481, 0.115217635, 0]}
      - {id: v18_cordonR1, shape: cylinder, radius: 0.018, length: 0.150606077, position: [-0.029947477, 0.172056846, 0.58749483], orientation: [0.723313966, -0.685435576, -0.083635982, 0]}
      - {id: v18_cordonR2, shape: cylinder, radius: 0.018, length: 0.149389171, position: [-0.039052408, 0.321393352, 0.589003141], orientation: [0.697656495, -0.716432419, 5.7525e-05, 0]}
      - {id: v18_cordonR3, shape: cylinder, radius: 0.018, length: 0.149783253, position: [-0.033961724, 0.470729858, 0.589768329], orientation: [0.719964666, -0.692407159, 0.047150888, 0]}
      - {id: v18_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.040836552, 0, 0.584003315], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v18_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.279163448, 0, 0.614003315], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v18_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.529163448, 0, 0.614003315], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v18_cane0_0, shape: cylinder, radius: 0.004458741, length: 0.06, position: [0.02720069, -0.178867617, 0.569675756], orientation: [0.739543152, 0.232011896, 0.631859483, 0]}
      - {id: v18_cane0_1, shape: cylinder, radius: 0.004321549, length: 0.06, position: [0.084130191, -0.197110224, 0.573930762], orientation: [0.723873392, 0.182988686, 0.665223612, 0]}
      - {id: v18_cane0_2, shape: cylinder, radius: 0.004184357, length: 0.06, position: [0.141508905, -0.214439522, 0.574658674], orientation: [0.698669574, 0.223798209, 0.679540424, 0]}
      - {id: v18_cane0_3, shape: cylinder, radius: 0.004047165, length: 0.06, position: [0.198632617, -0.232687494, 0.575085406], orientation: [0.720397823, 0.205125365, 0.662533442, 0]}
      - {id: v18_cane0_4, shape: cylinder, radius: 0.003909973, length: 0.06, position: [0.25522735, -0.252318235, 0.577807041], orientation: [0.725525712, 0.247278824, 0.642234867, 0]}
      - {id: v18_cane0_5, shape: cylinder, radius: 0.003772781, length: 0.06, position: [0.311914201, -0.270871761, 0.58312565], orientation: [0.749837273, 0.173128618, 0.638569139, 0]}
      - {id: v18_cane0_6, shape: cylinder, radius: 0.003635589, length: 0.06, position: [0.369163427, -0.286598103, 0.591720878], orientation: [0.762232157, 0.173552644, 0.623603735, 0]}
      - {id: v18_cane0_7, shape: cylinder, radius: 0.003498397, length: 0.06, position: [0.426178742, -0.302620243, 0.601339206], orientation: [0.761122595, 0.177038842, 0.623978881, 0]}
      - {id: v18_cane0_8, shape: cylinder, radius: 0.003361205, length: 0.06, position: [0.484259851, -0.31484406, 0.608847029], orientation: [0.738798202, 0.093370594, 0.667427261, 0]}
      - {id: v18_cane0_9, shape: cylinder, radius: 0.003224013, length: 0.06, position: [0.542869374, -0.325974066, 0.614552602], orientation: [0.741127578, 0.157217282, 0.652696437, 0]}
      - {id: v18_cane0_10, shape: cylinder, radius: 0.003086821, length: 0.06, position: [0.601524462, -0.336264493, 0.620841349], orientation: [0.745347146, 0.073776448, 0.662581819, 0]}
      - {id: v18_cane0_11, shape: cylinder, radius: 0.002949629, length: 0.06, position: [0.660695616, -0.344272659, 0.626458315], orientation: [0.733535094, 0.106989232, 0.671177749, 0]}
      - {id: v18_cane0_12, shape: cylinder, radius: 0.002812437, length: 0.06, position: [0.719324968, -0.355898684, 0.631183797], orientation: [0.735312386, 0.156786067, 0.65934348, 0]}
      - {id: v18_cane0_13, shape: cylinder, radius: 0.002675245, length: 0.06, position: [0.778090072, -0.366363412, 0.636226386], orientation: [0.737128779, 0.0802104, 0.670975003, 0]}
      - {id: v18_cane1_0, shape: cylinder, radius: 0.005847807, length: 0.06, position: [0.028417067, -0.102382373, 0.581370898], orientation: [0.748925656, -0.123662735, 0.651012972, 0]}
      - {id: v18_cane1_1, shape: cylinder, radius: 0.00565288, length: 0.06, position: [0.086531377, -0.089244946, 0.588121922], orientation: [0.742716254, -0.170109275, 0.647638325, 0]}
      - {id: v18_cane1_2, shape: cylinder, radius: 0.005457953, length: 0.06, position: [0.144851163, -0.076565649, 0.59370246], orientation: [0.735786338, -0.1154937, 0.667292792, 0]}
      - {id: v18_cane1_3, shape: cylinder, radius: 0.005263026, length: 0.06, position: [0.203520932, -0.064675969, 0.596972386], orientation: [0.716322014, -0.158005267, 0.67964484, 0]}
      - {id: v18_cane1_4, shape: cylinder, radius: 0.005068099, length: 0.06, position: [0.262374314, -0.053913545, 0.600112565], orientation: [0.734315385, -0.090139847, 0.67279694, 0]}
      - {id: v18_cane1_5, shape: cylinder, radius: 0.004873172, length: 0.06, position: [0.321812115, -0.04781319, 0.605244253], orientation: [0.73912723, -0.048004616, 0.67185303, 0]}
      - {id: v18_cane1_6, shape: cylinder, radius: 0.004678245, length: 0.06, position: [0.381454552, -0.045869358, 0.611039708], orientation: [0.741809845, 0.00415783, 0.670597395, 0]}
      - {id: v18_cane1_7, shape: cylinder, radius: 0.004483318, length: 0.06, position: [0.441192141, -0.045364995, 0.616526038], orientation: [0.735633734, -0.01561968, 0.677199406, 0]}
      - {id: v18_cane1_8, shape: cylinder, radius: 0.004288392, length: 0.06, position: [0.501046914, -0.043982756, 0.620278791], orientation: [0.722072633, -0.015991396, 0.691632408, 0]}
      - {id: v18_cane1_9, shape: cylinder, radius: 0.004093465, length: 0.06, position: [0.561003525, -0.04375965, 0.622066589], orientation: [0.713027172, 0.010979266, 0.701050431, 0]}
      - {id: v18_cane1_10, shape: cylinder, radius: 0.003898538, length: 0.06, position: [0.620873704, -0.04690269, 0.622180487], orientation: [0.702488831, 0.063425193, 0.708862954, 0]}
      - {id: v18_cane1_11, shape: cylinder, radius: 0.003703611, length: 0.06, position: [0.680442777, -0.053436616, 0.619907952], orientation: [0.684568366, 0.093990997, 0.722863642, 0]}
      - {id: v18_cane1_12, shape: cylinder, radius: 0.003508684, length: 0.06, position: [0.73973744, -0.062136969, 0.617580538], orientation: [0.701837535, 0.11493063, 0.703004285, 0]}
      - {id: v18_cane2_0, shape: cylinder, radius: 0.004769609, length: 0.06, position: [0.025979637, 0.116379588, 0.566173063], orientation: [0.654333023, 0.32450406, 0.683041295, 0]}
      - {id: v18_cane2_1, shape: cylinder, radius: 0.004633335, length: 0.06, position: [0.081108883, 0.094230942, 0.558723924], orientation: [0.669100871, 0.234359845, 0.705251365, 0]}
      - {id: v18_cane2_2, shape: cylinder, radius: 0.00449706, length: 0.06, position: [0.136640225, 0.072702645, 0.552081602], orientation: [0.664528899, 0.30396656, 0.682646081, 0]}
      - {id: v18_cane2_3, shape: cylinder, radius: 0.004360786, length: 0.06, position: [0.191327065, 0.049481844, 0.54386124], orientation: [0.649149683, 0.285017136, 0.705244582, 0]}
      - {id: v18_cane2_4, shape: cylinder, radius: 0.004224511, length: 0.06, position: [0.246371635, 0.027681025, 0.534136949], orientation: [0.645393811, 0.276309148, 0.712123644, 0]}
      - {id: v18_cane2_5, shape: cylinder, radius: 0.004088237, length: 0.06, position: [0.300744691, 0.004171174, 0.524907772], orientation: [0.655474799, 0.325722106, 0.681364732, 0]}
      - {id: v18_cane2_6, shape: cylinder, radius: 0.003951962, length: 0.06, position: [0.355668283, -0.018627386, 0.517665158], orientation: [0.670553913, 0.248262453, 0.699087408, 0]}
      - {id: v18_cane2_7, shape: cylinder, radius: 0.003815687, length: 0.06, position: [0.413004918, -0.035402884, 0.51380338], orientation: [0.697133043, 0.162262118, 0.698338403, 0]}
      - {id: v18_cane2_8, shape: cylinder, radius: 0.003679413, length: 0.06, position: [0.472008105, -0.045566674, 0.51197864], orientation: [0.695408649, 0.080928271, 0.714043014, 0]}
      - {id: v18_cane2_9, shape: cylinder, radius: 0.003543138, length: 0.06, position: [0.531800495, -0.048969074, 0.510789219], orientation: [0.704686546, 0.000607982, 0.7095185, 0]}
      - {id: v18_cane2_10, shape: cylinder, radius: 0.003406864, length: 0.06, position: [0.591656644, -0.046080278, 0.510855497], orientation: [0.710296781, -0.068386958, 0.700572414, 0]}
      - {id: v18_cane2_11, shape: cylinder, radius: 0.003270589, length: 0.06, position: [0.650945367, -0.037459102, 0.512221905], orientation: [0.719897175, -0.1321178, 0.681390449, 0]}
      - {id: v18_cane2_12, shape: cylinder, radius: 0.003134315, length: 0.06, position: [0.710234122, -0.028906509, 0.514000244], orientation: [0.715113307, -0.066327935, 0.695854556, 0]}
      - {id: v18_cane2_13, shape: cylinder, radius: 0.00299804, length: 0.06, position: [0.770019532, -0.024105938, 0.515363985], orientation: [0.715081793, -0.045557756, 0.697554672, 0]}
      - {id: v18_cane2_14, shape: cylinder, radius: 0.002861766, length: 0.06, position: [0.829910816, -0.023618018, 0.515759281], orientation: [0.703737375, 0.034736701, 0.709610505, 0]}
      - {id: v18_cane3_0, shape: cylinder, radius: 0.006869168, length: 0.06, position: [0.026954241, 0.287303, 0.569138865], orientation: [0.614093395, 0.232371287, 0.754249884, 0]}
      - {id: v18_cane3_1, shape: cylinder, radius: 0.006476644, length: 0.06, position: [0.082841603, 0.272835438, 0.55306462], orientation: [0.595806365, 0.165201938, 0.785953622, 0]}
      - {id: v18_cane3_2, shape: cylinder, radius: 0.006084121, length: 0.06, position: [0.13842771, 0.258341677, 0.5359631], orientation: [0.5999912, 0.238560678, 0.76360943, 0]}
      - {id: v18_cane3_3, shape: cylinder, radius: 0.005691597, length: 0.06, position: [0.193295155, 0.242884162, 0.51740074], orientation: [0.575011212, 0.19911081, 0.793547094, 0]}
      - {id: v18_cane3_4, shape: cylinder, radius: 0.005299073, length: 0.06, position: [0.24876346, 0.229549192, 0.498924765], orientation: [0.601189803, 0.179242135, 0.778744553, 0]}
      - {id: v18_cane3_5, shape: cylinder, radius: 0.004906549, length: 0.06, position: [0.305202687, 0.217021725, 0.482890636], orientation: [0.609372913, 0.165797623, 0.775355274, 0]}
      - {id: v18_cane3_6, shape: cylinder, radius: 0.004514025, length: 0.06, position: [0.36162125, 0.203954895, 0.467232126], orientation: [0.606374047, 0.192534495, 0.771518622, 0]}
      - {id: v18_cane3_7, shape: cylinder, radius: 0.004121501, length: 0.06, position: [0.418366135, 0.191262329, 0.452556597], orientation: [0.622670354, 0.152239206, 0.767531663, 0]}
      - {id: v18_cane4_0, shape: cylinder, radius: 0.004243447, length: 0.06, position: [0.02862378, 0.391661062, 0.581811268], orientation: [0.665488759, -0.112952674, 0.737811904, 0]}
      - {id: v18_cane4_1, shape: cylinder, radius: 0.004054849, length: 0.06, position: [0.086756938, 0.40374709, 0.573858888], orientation: [0.651601907, -0.193776409, 0.733393249, 0]}
      - {id: v18_cane4_2, shape: cylinder, radius: 0.003866251, length: 0.06, position: [0.143075518, 0.422353031, 0.565585575], orientation: [0.661457778, -0.277922395, 0.696586499, 0]}
      - {id: v18_cane4_3, shape: cylinder, radius: 0.003677654, length: 0.06, position: [0.19936605, 0.440461469, 0.556417482], orientation: [0.640056295, -0.184317185, 0.74589216, 0]}
      - {id: v18_cane4_4, shape: cylinder, radius: 0.003489056, length: 0.06, position: [0.256550665, 0.454538585, 0.544956639], orientation: [0.631912888, -0.184590679, 0.752736596, 0]}
      - {id: v18_cane4_5, shape: cylinder, radius: 0.003300459, length: 0.06, position: [0.313955214, 0.466186584, 0.532191444], orientation: [0.622842551, -0.124410396, 0.772391876, 0]}
      - {id: v18_cane4_6, shape: cylinder, radius: 0.003111861, length: 0.06, position: [0.371034018, 0.478873503, 0.519193544], orientation: [0.628836621, -0.213029199, 0.74778544, 0]}
      - {id: v18_cane4_7, shape: cylinder, radius: 0.002923263, length: 0.06, position: [0.426585122, 0.497385328, 0.50636383], orientation: [0.625088735, -0.27927211, 0.728883504, 0]}
      - {id: v18_cane4_8, shape: cylinder, radius: 0.002734666, length: 0.06, position: [0.481749869, 0.516105326, 0.492216946], orientation: [0.611132297, -0.224877855, 0.758911896, 0]}
      - {id: v18_cane4_9, shape: cylinder, radius: 0.002546068, length: 0.06, position: [0.537940448, 0.529254948, 0.476170043], orientation: [0.599223606, -0.136393559, 0.7888776, 0]}
  - name: vine_19
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v19_trunk, shape: cylinder, radius: 0.03, length: 0.801765963, position: [-0.460395395, -0.016301085, 0.583294053], orientation: [0.698700127, -0.044354592, 0.714038376, 0]}
      - {id: v19_cordonL1, shape: cylinder, radius: 0.018, length: 0.156012382, position: [-0.064347595, -0.069274991, 0.570182012], orientation: [0.690427329, 0.722470664, -0.036691193, 0]}
      - {id: v19_cordonL2, shape: cylinder, radius: 0.018, length: 0.156302119, position: [-0.072752628, -0.224917152, 0.572170267], orientation: [0.732111662, 0.680072272, -0.038912959, 0]}
      - {id: v19_cordonL3, shape: cylinder, radius: 0.018, length: 0.157307481, position: [-0.065996816, -0.380559314, 0.575637286], orientation: [0.697339424, 0.709420384, 0.102178502, 0]}
      - {id: v19_cordonR1, shape: cylinder, radius: 0.018, length: 0.128139873, position: [-0.067967921, 0.072163148, 0.573123285], orientation: [0.703258974, -0.705950107, -0.084031317, 0]}
      - {id: v19_cordonR2, shape: cylinder, radius: 0.018, length: 0.127618826, position: [-0.080397718, 0.199397264, 0.573386036], orientation: [0.712395848, -0.699741217, -0.053426445, 0]}
      - {id: v19_cordonR3, shape: cylinder, radius: 0.018, length: 0.130681724, position: [-0.070589418, 0.32663138, 0.571657321], orientation: [0.692415833, -0.70305894, 0.162075417, 0]}
      - {id: v19_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.080395395, 0, 0.573818676], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v19_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.239604605, 0, 0.603818676], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v19_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.489604605, 0, 0.603818676], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v19_cane0_0, shape: cylinder, radius: 0.00605416, length: 0.06, position: [-0.010595916, -0.317618547, 0.557411249], orientation: [0.673805248, 0.051754366, 0.737094277, 0]}
      - {id: v19_cane0_1, shape: cylinder, radius: 0.005785086, length: 0.06, position: [0.048656795, -0.325382364, 0.554067676], orientation: [0.70018588, 0.134999281, 0.701081256, 0]}
      - {id: v19_cane0_2, shape: cylinder, radius: 0.005516012, length: 0.06, position: [0.107459474, -0.337266915, 0.553395898], orientation: [0.706076076, 0.14665737, 0.692782932, 0]}
      - {id: v19_cane0_3, shape: cylinder, radius: 0.005246939, length: 0.06, position: [0.165254149, -0.352951989, 0.554381031], orientation: [0.719635643, 0.219370225, 0.658787709, 0]}
      - {id: v19_cane0_4, shape: cylinder, radius: 0.004977865, length: 0.06, position: [0.221399484, -0.373849661, 0.556922567], orientation: [0.724212314, 0.262944855, 0.637476688, 0]}
      - {id: v19_cane0_5, shape: cylinder, radius: 0.004708791, length: 0.06, position: [0.274803519, -0.400713271, 0.559380633], orientation: [0.718668415, 0.358021771, 0.596100764, 0]}
      - {id: v19_cane0_6, shape: cylinder, radius: 0.004439717, length: 0.06, position: [0.326933323, -0.430142926, 0.562799687], orientation: [0.735187014, 0.317191826, 0.599073785, 0]}
      - {id: v19_cane0_7, shape: cylinder, radius: 0.004170643, length: 0.06, position: [0.381228669, -0.455053979, 0.567244826], orientation: [0.730469508, 0.249139623, 0.635880292, 0]}
      - {id: v19_cane0_8, shape: cylinder, radius: 0.00390157, length: 0.06, position: [0.436679856, -0.477683163, 0.570718816], orientation: [0.724095387, 0.26952827, 0.634854615, 0]}
      - {id: v19_cane0_9, shape: cylinder, radius: 0.003632496, length: 0.06, position: [0.493159974, -0.497103469, 0.574508189], orientation: [0.734058644, 0.175064474, 0.656132866, 0]}
      - {id: v19_cane1_0, shape: cylinder, radius: 0.004557278, length: 0.06, position: [-0.010948893, -0.250305266, 0.558451752], orientation: [0.731455204, -0.121613758, 0.670957061, 0]}
      - {id: v19_cane1_1, shape: cylinder, radius: 0.004391558, length: 0.06, position: [0.047397792, -0.237251045, 0.562839958], orientation: [0.733559844, -0.175330388, 0.656619532, 0]}
      - {id: v19_cane1_2, shape: cylinder, radius: 0.004225839, length: 0.06, position: [0.106018739, -0.225479575, 0.565613194], orientation: [0.712818737, -0.094800861, 0.694911682, 0]}
      - {id: v19_cane1_3, shape: cylinder, radius: 0.00406012, length: 0.06, position: [0.164788569, -0.213932477, 0.566216052], orientation: [0.708475184, -0.17625996, 0.683370573, 0]}
      - {id: v19_cane1_4, shape: cylinder, radius: 0.003894401, length: 0.06, position: [0.223374438, -0.201221974, 0.566924032], orientation: [0.714046623, -0.121793044, 0.689422857, 0]}
      - {id: v19_cane1_5, shape: cylinder, radius: 0.003728682, length: 0.06, position: [0.282749424, -0.192968638, 0.566830678], orientation: [0.698986072, -0.072375822, 0.711463429, 0]}
      - {id: v19_cane1_6, shape: cylinder, radius: 0.003562962, length: 0.06, position: [0.342374025, -0.187066682, 0.564012041], orientation: [0.68149922, -0.070104619, 0.728453263, 0]}
      - {id: v19_cane1_7, shape: cylinder, radius: 0.003397243, length: 0.06, position: [0.40211128, -0.182953336, 0.56069824], orientation: [0.693057569, -0.029982393, 0.720258469, 0]}
      - {id: v19_cane1_8, shape: cylinder, radius: 0.003231524, length: 0.06, position: [0.461906367, -0.182472547, 0.556562655], orientation: [0.671375293, 0.019015259, 0.740873562, 0]}
      - {id: v19_cane1_9, shape: cylinder, radius: 0.003065805, length: 0.06, position: [0.521391049, -0.186181964, 0.550032269], orientation: [0.663638045, 0.07392169, 0.744392457, 0]}
      - {id: v19_cane1_10, shape: cylinder, radius: 0.002900086, length: 0.06, position: [0.580578061, -0.188834807, 0.54126923], orientation: [0.643066009, -0.007531425, 0.765773717, 0]}
      - {id: v19_cane1_11, shape: cylinder, radius: 0.002734367, length: 0.06, position: [0.639415016, -0.185613933, 0.53029442], orientation: [0.635257903, -0.076879046, 0.768464058, 0]}
      - {id: v19_cane2_0, shape: cylinder, radius: 0.006280899, length: 0.06, position: [-0.011979017, -0.214286176, 0.561573642], orientation: [0.719724399, 0.221319314, 0.658038411, 0]}
      - {id: v19_cane2_1, shape: cylinder, radius: 0.006101445, length: 0.06, position: [0.043794325, -0.236133858, 0.561916341], orientation: [0.698361253, 0.293313969, 0.652884735, 0]}
      - {id: v19_cane2_2, shape: cylinder, radius: 0.00592199, length: 0.06, position: [0.097239688, -0.263230396, 0.561593715], orientation: [0.711979251, 0.346596989, 0.610701296, 0]}
      - {id: v19_cane2_3, shape: cylinder, radius: 0.005742536, length: 0.06, position: [0.149215123, -0.293178985, 0.562763022], orientation: [0.715942737, 0.352504846, 0.602632832, 0]}
      - {id: v19_cane2_4, shape: cylinder, radius: 0.005563082, length: 0.06, position: [0.201910186, -0.321766128, 0.562763483], orientation: [0.698164505, 0.320954578, 0.639964439, 0]}
      - {id: v19_cane2_5, shape: cylinder, radius: 0.005383628, length: 0.06, position: [0.256836643, -0.345609889, 0.563111497], orientation: [0.719976772, 0.240725719, 0.650910575, 0]}
      - {id: v19_cane2_6, shape: cylinder, radius: 0.005204173, length: 0.06, position: [0.312910788, -0.366893509, 0.564155496], orientation: [0.706422985, 0.256800925, 0.659560347, 0]}
      - {id: v19_cane2_7, shape: cylinder, radius: 0.005024719, length: 0.06, position: [0.369360444, -0.386929982, 0.562014554], orientation: [0.682117436, 0.2236142, 0.696212965, 0]}
      - {id: v19_cane2_8, shape: cylinder, radius: 0.004845265, length: 0.06, position: [0.425299895, -0.408194241, 0.560115747], orientation: [0.709273589, 0.284619609, 0.644920657, 0]}
      - {id: v19_cane2_9, shape: cylinder, radius: 0.004665811, length: 0.06, position: [0.481373332, -0.42926743, 0.56068199], orientation: [0.711595642, 0.209875712, 0.670510125, 0]}
      - {id: v19_cane2_10, shape: cylinder, radius: 0.004486356, length: 0.06, position: [0.539612361, -0.442815857, 0.56252566], orientation: [0.724126703, 0.105589906, 0.681535978, 0]}
      - {id: v19_cane2_11, shape: cylinder, radius: 0.004306902, length: 0.06, position: [0.598958523, -0.451278717, 0.563087867], orientation: [0.696427042, 0.092740809, 0.711609807, 0]}
      - {id: v19_cane2_12, shape: cylinder, radius: 0.004127448, length: 0.06, position: [0.657491062, -0.463245477, 0.559901073], orientation: [0.67961471, 0.198434166, 0.706220736, 0]}
      - {id: v19_cane2_13, shape: cylinder, radius: 0.003947994, length: 0.06, position: [0.714264233, -0.482066298, 0.556115988], orientation: [0.689230797, 0.259450943, 0.676495466, 0]}
      - {id: v19_cane2_14, shape: cylinder, radius: 0.003768539, length: 0.06, position: [0.768780778, -0.506697624, 0.553096309], orientation: [0.688936076, 0.336316435, 0.642073468, 0]}
      - {id: v19_cane3_0, shape: cylinder, radius: 0.006407871, length: 0.06, position: [-0.01256355, -0.130914797, 0.567074277], orientation: [0.703526352, 0.265178295, 0.659341447, 0]}
      - {id: v19_cane3_1, shape: cylinder, radius: 0.006151556, length: 0.06, position: [0.042622306, -0.154217295, 0.564505724], orientation: [0.679883409, 0.296837733, 0.670556418, 0]}
      - {id: v19_cane3_2, shape: cylinder, radius: 0.005895241, length: 0.06, position: [0.097758476, -0.17708514, 0.558719302], orientation: [0.664317832, 0.269924556, 0.697009721, 0]}
      - {id: v19_cane3_3, shape: cylinder, radius: 0.005638926, length: 0.06, position: [0.152971262, -0.199113438, 0.550663824], orientation: [0.651478209, 0.288302216, 0.701753501, 0]}
      - {id: v19_cane3_4, shape: cylinder, radius: 0.005382612, length: 0.06, position: [0.209145145, -0.218570033, 0.543522662], orientation: [0.675689853, 0.201947638, 0.708985454, 0]}
      - {id: v19_cane3_5, shape: cylinder, radius: 0.005126297, length: 0.06, position: [0.267281248, -0.232575211, 0.539428737], orientation: [0.689355594, 0.14066131, 0.710635815, 0]}
      - {id: v19_cane3_6, shape: cylinder, radius: 0.004869982, length: 0.06, position: [0.326492685, -0.241626907, 0.5385695], orientation: [0.714470616, 0.075434799, 0.69558704, 0]}
      - {id: v19_cane3_7, shape: cylinder, radius: 0.004613667, length: 0.06, position: [0.386027984, -0.24894257, 0.538692365], orientation: [0.701127292, 0.09703198, 0.706403083, 0]}
      - {id: v19_cane3_8, shape: cylinder, radius: 0.004357352, length: 0.06, position: [0.445408022, -0.256769615, 0.535725257], orientation: [0.677472302, 0.092135108, 0.729755029, 0]}
      - {id: v19_cane3_9, shape: cylinder, radius: 0.004101037, length: 0.06, position: [0.503980266, -0.268460494, 0.532195756], orientation: [0.694410737, 0.190707016, 0.693847651, 0]}
      - {id: v19_cane3_10, shape: cylinder, radius: 0.003844723, length: 0.06, position: [0.561418738, -0.285274232, 0.528403602], orientation: [0.67423375, 0.21921175, 0.705234045, 0]}
      - {id: v19_cane4_0, shape: cylinder, radius: 0.006471258, length: 0.06, position: [-0.011044691, 0.01960356, 0.565788159], orientation: [0.697258566, -0.147052983, 0.701573883, 0]}
      - {id: v19_cane4_1, shape: cylinder, radius: 0.006255549, length: 0.06, position: [0.046775724, 0.035209967, 0.565258984], orientation: [0.710641202, -0.221733321, 0.667700095, 0]}
      - {id: v19_cane4_2, shape: cylinder, radius: 0.006039841, length: 0.06, position: [0.10456998, 0.050994004, 0.565479547], orientation: [0.706162255, -0.149391243, 0.692110632, 0]}
      - {id: v19_cane4_3, shape: cylinder, radius: 0.005824132, length: 0.06, position: [0.163829372, 0.059146293, 0.566162981], orientation: [0.716048489, -0.042423139, 0.696760245, 0]}
      - {id: v19_cane4_4, shape: cylinder, radius: 0.005608424, length: 0.06, position: [0.223179748, 0.06626693, 0.569506763], orientation: [0.736888223, -0.119828576, 0.665309597, 0]}
      - {id: v19_cane4_5, shape: cylinder, radius: 0.005392715, length: 0.06, position: [0.282329236, 0.075230241, 0.573654578], orientation: [0.725345435, -0.084219525, 0.683213782, 0]}
      - {id: v19_cane4_6, shape: cylinder, radius: 0.005177006, length: 0.06, position: [0.341486645, 0.084744399, 0.574995383], orientation: [0.704429382, -0.138382999, 0.696153282, 0]}
      - {id: v19_cane4_7, shape: cylinder, radius: 0.004961298, length: 0.06, position: [0.400382072, 0.095913201, 0.576529539], orientation: [0.727563409, -0.121866546, 0.67512964, 0]}
      - {id: v19_cane4_8, shape: cylinder, radius: 0.004745589, length: 0.06, position: [0.459237609, 0.106885259, 0.58044915], orientation: [0.732105411, -0.128672726, 0.668928245, 0]}
      - {id: v19_cane4_9, shape: cylinder, radius: 0.004529881, length: 0.06, position: [0.518128722, 0.116773903, 0.585977736], orientation: [0.745764551, -0.094679652, 0.659447494, 0]}
      - {id: v19_cane4_10, shape: cylinder, radius: 0.004314172, length: 0.06, position: [0.576843159, 0.127241144, 0.592200015], orientation: [0.739959378, -0.140339187, 0.657848791, 0]}
      - {id: v19_cane4_11, shape: cylinder, radius: 0.004098463, length: 0.06, position: [0.634397165, 0.143199238, 0.596401026], orientation: [0.722825685, -0.224290504, 0.653618236, 0]}
      - {id: v19_cane4_12, shape: cylinder, radius: 0.003882755, length: 0.06, position: [0.691999157, 0.159510256, 0.598648699], orientation: [0.717624027, -0.152903686, 0.679438164, 0]}
      - {id: v19_cane5_0, shape: cylinder, radius: 0.006616022, length: 0.06, position: [-0.011567691, 0.118768532, 0.568152955], orientation: [0.656929671, -0.18312413, 0.731374706, 0]}
      - {id: v19_cane5_1, shape: cylinder, radius: 0.006412453, length: 0.06, position: [0.046822773, 0.130772732, 0.562275647], orientation: [0.685921476, -0.116296574, 0.718322237, 0]}
      - {id: v19_cane5_2, shape: cylinder, radius: 0.006208883, length: 0.06, position: [0.105811979, 0.140880565, 0.558103979], orientation: [0.678221157, -0.130773821, 0.723128114, 0]}
      - {id: v19_cane5_3, shape: cylinder, radius: 0.006005313, length: 0.06, position: [0.164748411, 0.151224766, 0.553719481], orientation: [0.68333088, -0.122502533, 0.719758319, 0]}
      - {id: v19_cane5_4, shape: cylinder, radius: 0.005801743, length: 0.06, position: [0.224023718, 0.159732215, 0.550364326], orientation: [0.690752966, -0.084083703, 0.718185402, 0]}
      - {id: v19_cane5_5, shape: cylinder, radius: 0.005598173, length: 0.06, position: [0.283728507, 0.164938224, 0.548176648], orientation: [0.697423137, -0.041131057, 0.715478305, 0]}
      - {id: v19_cane5_6, shape: cylinder, radius: 0.005394603, length: 0.06, position: [0.343448928, 0.169851545, 0.545656223], orientation: [0.686726941, -0.077473193, 0.722775216, 0]}
      - {id: v19_cane5_7, shape: cylinder, radius: 0.005191033, length: 0.06, position: [0.402456614, 0.179224602, 0.541195997], orientation: [0.673846426, -0.152875598, 0.722883148, 0]}
      - {id: v19_cane5_8, shape: cylinder, radius: 0.004987463, length: 0.06, position: [0.46021401, 0.193743912, 0.53438158], orientation: [0.657538879, -0.211354545, 0.723167947, 0]}
      - {id: v19_cane5_9, shape: cylinder, radius: 0.004783893, length: 0.06, position: [0.51724032, 0.209935769, 0.525192551], orientation: [0.643810639, -0.203305829, 0.737681911, 0]}
      - {id: v19_cane5_10, shape: cylinder, radius: 0.004580323, length: 0.06, position: [0.574730267, 0.222825742, 0.51423423], orientation: [0.634719769, -0.132251164, 0.761341214, 0]}
      - {id: v19_cane5_11, shape: cylinder, radius: 0.004376753, length: 0.06, position: [0.632616884, 0.233967215, 0.503118296], orientation: [0.641767286, -0.158544669, 0.750332152, 0]}
      - {id: v19_cane5_12, shape: cylinder, radius: 0.004173183, length: 0.06, position: [0.690886856, 0.242817777, 0.492406661], orientation: [0.640005863, -0.071500259, 0.765036083, 0]}
      - {id: v19_cane5_13, shape: cylinder, radius: 0.003969613, length: 0.06, position: [0.749650114, 0.246055612, 0.480962807], orientation: [0.632187941, -0.012976101, 0.774706414, 0]}
      - {id: v19_cane6_0, shape: cylinder, radius: 0.004072004, length: 0.06, position: [-0.010968406, 0.329254431, 0.559565334], orientation: [0.672452544, 0.125950854, 0.729344883, 0]}
      - {id: v19_cane6_1, shape: cylinder, radius: 0.003936271, length: 0.06, position: [0.047105907, 0.316278462, 0.552572288], orientation: [0.65670146, 0.200350066, 0.727050922, 0]}
      - {id: v19_cane6_2, shape: cylinder, radius: 0.003800537, length: 0.06, position: [0.102832287, 0.296842236, 0.542659207], orientation: [0.635236314, 0.302827343, 0.710471974, 0]}
      - {id: v19_cane6_3, shape: cylinder, radius: 0.003664804, length: 0.06, position: [0.157500266, 0.274942332, 0.531252398], orientation: [0.637464787, 0.270809434, 0.721318859, 0]}
      - {id: v19_cane6_4, shape: cylinder, radius: 0.00352907, length: 0.06, position: [0.212873163, 0.255216323, 0.519286714], orientation: [0.627861907, 0.248677826, 0.737528823, 0]}
      - {id: v19_cane6_5, shape: cylinder, radius: 0.003393337, length: 0.06, position: [0.267803192, 0.234745556, 0.5066288], orientation: [0.628350376, 0.294491926, 0.720034937, 0]}
      - {id: v19_cane6_6, shape: cylinder, radius: 0.003257603, length: 0.06, position: [0.322316177, 0.21254265, 0.495042338], orientation: [0.641925302, 0.288202261, 0.710543006, 0]}
      - {id: v19_cane6_7, shape: cylinder, radius: 0.00312187, length: 0.06, position: [0.377613731, 0.191237438, 0.485799142], orientation: [0.658694654, 0.25821151, 0.70671647, 0]}
      - {id: v19_cane6_8, shape: cylinder, radius: 0.002986136, length: 0.06, position: [0.432960909, 0.170191692, 0.47628122], orientation: [0.638348906, 0.283042547, 0.715819524, 0]}
      - {id: v19_cane6_9, shape: cylinder, radius: 0.002850403, length: 0.06, position: [0.488840921, 0.152034879, 0.464705005], orientation: [0.632118458, 0.192896825, 0.750477894, 0]}
      - {id: v19_cane6_10, shape: cylinder, radius: 0.00271467, length: 0.06, position: [0.54612188, 0.138452604, 0.453176198], orientation: [0.638967502, 0.163447452, 0.751668452, 0]}
      - {id: v19_cane6_11, shape: cylinder, radius: 0.002578936, length: 0.06, position: [0.603556786, 0.124530021, 0.44293747], orientation: [0.648902977, 0.196647957, 0.735020072, 0]}
      - {id: v19_cane6_12, shape: cylinder, radius: 0.002443203, length: 0.06, position: [0.660528403, 0.108848257, 0.432577843], orientation: [0.63738879, 0.209851951, 0.741416003, 0]}
  - name: vine_20
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v20_trunk, shape: cylinder, radius: 0.03, length: 0.800325804, position: [-0.412615726, 0.059733456, 0.533531499], orientation: [0.716178106, -0.0084712, 0.697866147, 0]}
      - {id: v20_cordonL1, shape: cylinder, radius: 0.018, length: 0.133757227, position: [-0.021482792, -0.001697956, 0.543450857], orientation: [0.704916302, 0.703028431, -0.094042712, 0]}
      - {id: v20_cordonL2, shape: cylinder, radius: 0.018, length: 0.132649466, position: [-0.031855297, -0.134271753, 0.541378552], orientation: [0.698209439, 0.715709, -0.016254433, 0]}
      - {id: v20_cordonL3, shape: cylinder, radius: 0.018, length: 0.13304427, position: [-0.027826745, -0.26684555, 0.538934815], orientation: [0.702921498, 0.708801618, 0.059174612, 0]}
      - {id: v20_cordonR1, shape: cylinder, radius: 0.018, length: 0.123432364, position: [-0.022258128, 0.125543803, 0.543219449], orientation: [0.703401375, -0.702062995, -0.111058799, 0]}
      - {id: v20_cordonR2, shape: cylinder, radius: 0.018, length: 0.121925112, position: [-0.032834277, 0.247453525, 0.54231687], orientation: [0.705612062, -0.708515222, -0.010853514, 0]}
      - {id: v20_cordonR3, shape: cylinder, radius: 0.018, length: 0.123020261, position: [-0.025540055, 0.369363246, 0.5426086], orientation: [0.710256445, -0.697616135, 0.094167466, 0]}
      - {id: v20_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.032615726, 0, 0.543864569], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v20_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.287384274, 0, 0.573864569], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v20_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.537384274, 0, 0.573864569], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v20_cane0_0, shape: cylinder, radius: 0.006001922, length: 0.06, position: [0.037109023, -0.272391318, 0.539307669], orientation: [0.718448836, 0.091325705, 0.689558472, 0]}
      - {id: v20_cane0_1, shape: cylinder, radius: 0.005801858, length: 0.06, position: [0.095959204, -0.283307364, 0.542009536], orientation: [0.727229258, 0.159951293, 0.667497708, 0]}
      - {id: v20_cane0_2, shape: cylinder, radius: 0.005601794, length: 0.06, position: [0.15424381, -0.297273803, 0.54470153], orientation: [0.718334305, 0.162114923, 0.676546065, 0]}
      - {id: v20_cane0_3, shape: cylinder, radius: 0.00540173, length: 0.06, position: [0.212125125, -0.312875751, 0.546569621], orientation: [0.717726039, 0.200048147, 0.666970818, 0]}
      - {id: v20_cane0_4, shape: cylinder, radius: 0.005201666, length: 0.06, position: [0.269729819, -0.329491407, 0.54614177], orientation: [0.691186288, 0.192926044, 0.69644889, 0]}
      - {id: v20_cane0_5, shape: cylinder, radius: 0.005001602, length: 0.06, position: [0.326833293, -0.347626698, 0.545740574], orientation: [0.718035459, 0.235234912, 0.655049323, 0]}
      - {id: v20_cane0_6, shape: cylinder, radius: 0.004801538, length: 0.06, position: [0.383984319, -0.365685373, 0.546169985], orientation: [0.70112904, 0.188368911, 0.687702859, 0]}
      - {id: v20_cane0_7, shape: cylinder, radius: 0.004601474, length: 0.06, position: [0.442168968, -0.380245774, 0.54529984], orientation: [0.702791328, 0.157375923, 0.693770256, 0]}
      - {id: v20_cane0_8, shape: cylinder, radius: 0.004401409, length: 0.06, position: [0.501165294, -0.38951177, 0.542017537], orientation: [0.671847675, 0.065239235, 0.737810642, 0]}
      - {id: v20_cane0_9, shape: cylinder, radius: 0.004201345, length: 0.06, position: [0.560509908, -0.396588569, 0.537126226], orientation: [0.683446301, 0.108444247, 0.721900962, 0]}
      - {id: v20_cane0_10, shape: cylinder, radius: 0.004001281, length: 0.06, position: [0.619083062, -0.408826633, 0.535290064], orientation: [0.708730174, 0.183217701, 0.681272937, 0]}
      - {id: v20_cane0_11, shape: cylinder, radius: 0.003801217, length: 0.06, position: [0.677278015, -0.423289757, 0.536613371], orientation: [0.72094151, 0.154242965, 0.675612646, 0]}
      - {id: v20_cane0_12, shape: cylinder, radius: 0.003601153, length: 0.06, position: [0.734721647, -0.439658239, 0.540907867], orientation: [0.742844706, 0.217552716, 0.63312918, 0]}
      - {id: v20_cane1_0, shape: cylinder, radius: 0.004081209, length: 0.06, position: [0.036046071, -0.231887037, 0.537073933], orientation: [0.692739872, 0.211179475, 0.689575738, 0]}
      - {id: v20_cane1_1, shape: cylinder, radius: 0.003877149, length: 0.06, position: [0.094287941, -0.245626686, 0.536497131], orientation: [0.714491498, 0.115749051, 0.690002939, 0]}
      - {id: v20_cane1_2, shape: cylinder, radius: 0.003673088, length: 0.06, position: [0.153439052, -0.255592136, 0.537848335], orientation: [0.715557103, 0.116537325, 0.688764898, 0]}
      - {id: v20_cane1_3, shape: cylinder, radius: 0.003469028, length: 0.06, position: [0.21294758, -0.261861992, 0.537105893], orientation: [0.689640493, 0.030607958, 0.723504764, 0]}
      - {id: v20_cane1_4, shape: cylinder, radius: 0.003264967, length: 0.06, position: [0.272805463, -0.261066647, 0.536362467], orientation: [0.715545634, -0.048025209, 0.696913212, 0]}
      - {id: v20_cane1_5, shape: cylinder, radius: 0.003060907, length: 0.06, position: [0.332719643, -0.259063715, 0.536475138], orientation: [0.699908769, 0.001403069, 0.714230878, 0]}
      - {id: v20_cane1_6, shape: cylinder, radius: 0.002856846, length: 0.06, position: [0.392707715, -0.25894659, 0.536425967], orientation: [0.713658325, -0.004111348, 0.7004819, 0]}
      - {id: v20_cane1_7, shape: cylinder, radius: 0.002652786, length: 0.06, position: [0.452676104, -0.258442026, 0.535782336], orientation: [0.692794781, -0.007903219, 0.721091485, 0]}
      - {id: v20_cane1_8, shape: cylinder, radius: 0.002448726, length: 0.06, position: [0.512638959, -0.258272054, 0.535386295], orientation: [0.716543584, 0.00368778, 0.697532574, 0]}
      - {id: v20_cane2_0, shape: cylinder, radius: 0.00562936, length: 0.06, position: [0.035170603, -0.192528161, 0.562118704], orientation: [0.817899754, 0.102190092, 0.566213014, 0]}
      - {id: v20_cane2_1, shape: cylinder, radius: 0.005347892, length: 0.06, position: [0.090646442, -0.205015618, 0.581056963], orientation: [0.804162691, 0.154872934, 0.573878681, 0]}
      - {id: v20_cane2_2, shape: cylinder, radius: 0.005066424, length: 0.06, position: [0.145721454, -0.219496386, 0.599903494], orientation: [0.81696464, 0.142972028, 0.558683969, 0]}
      - {id: v20_cane2_3, shape: cylinder, radius: 0.004784956, length: 0.06, position: [0.200581294, -0.230534717, 0.621303607], orientation: [0.83020318, 0.080906824, 0.551558488, 0]}
      - {id: v20_cane2_4, shape: cylinder, radius: 0.004503488, length: 0.06, position: [0.255185955, -0.243158139, 0.642150006], orientation: [0.811296905, 0.176533719, 0.557344757, 0]}
      - {id: v20_cane2_5, shape: cylinder, radius: 0.00422202, length: 0.06, position: [0.310388638, -0.258963311, 0.659383692], orientation: [0.793111236, 0.151552857, 0.589920587, 0]}
      - {id: v20_cane2_6, shape: cylinder, radius: 0.003940552, length: 0.06, position: [0.365212231, -0.277405608, 0.674757362], orientation: [0.791961106, 0.236341573, 0.562974482, 0]}
      - {id: v20_cane2_7, shape: cylinder, radius: 0.003659084, length: 0.06, position: [0.417415559, -0.301680959, 0.691446], orientation: [0.80680951, 0.26947607, 0.525776628, 0]}
      - {id: v20_cane2_8, shape: cylinder, radius: 0.003377616, length: 0.06, position: [0.467704221, -0.32868723, 0.709895393], orientation: [0.810276679, 0.287171854, 0.510865961, 0]}
      - {id: v20_cane3_0, shape: cylinder, radius: 0.006898629, length: 0.06, position: [0.035121621, -0.192432997, 0.555758208], orientation: [0.651123689, 0.268247877, 0.709986632, 0]}
      - {id: v20_cane3_1, shape: cylinder, radius: 0.006668675, length: 0.06, position: [0.090162404, -0.214180848, 0.545946899], orientation: [0.642274187, 0.292401036, 0.708509353, 0]}
      - {id: v20_cane3_2, shape: cylinder, radius: 0.00643872, length: 0.06, position: [0.143209331, -0.240296405, 0.536595957], orientation: [0.656989219, 0.376654044, 0.653067299, 0]}
      - {id: v20_cane3_3, shape: cylinder, radius: 0.006208766, length: 0.06, position: [0.193668893, -0.27163227, 0.528340942], orientation: [0.656339526, 0.418696047, 0.627624129, 0]}
      - {id: v20_cane3_4, shape: cylinder, radius: 0.005978812, length: 0.06, position: [0.242314118, -0.305891094, 0.520780806], orientation: [0.665744818, 0.444875616, 0.599057196, 0]}
      - {id: v20_cane3_5, shape: cylinder, radius: 0.005748858, length: 0.06, position: [0.291042305, -0.340225914, 0.514113633], orientation: [0.667580922, 0.413542915, 0.61912678, 0]}
      - {id: v20_cane3_6, shape: cylinder, radius: 0.005518903, length: 0.06, position: [0.342229407, -0.37060192, 0.50726053], orientation: [0.663413391, 0.346983378, 0.662936805, 0]}
      - {id: v20_cane3_7, shape: cylinder, radius: 0.005288949, length: 0.06, position: [0.395817829, -0.395608614, 0.497767497], orientation: [0.633770824, 0.294404223, 0.715304618, 0]}
      - {id: v20_cane3_8, shape: cylinder, radius: 0.005058995, length: 0.06, position: [0.449283926, -0.42090044, 0.488492134], orientation: [0.666142, 0.352696008, 0.657160834, 0]}
      - {id: v20_cane3_9, shape: cylinder, radius: 0.00482904, length: 0.06, position: [0.501216449, -0.449715131, 0.480157162], orientation: [0.646017516, 0.379709858, 0.662179578, 0]}
      - {id: v20_cane3_10, shape: cylinder, radius: 0.004599086, length: 0.06, position: [0.551528908, -0.480365017, 0.468971422], orientation: [0.629469919, 0.42183465, 0.652551262, 0]}
      - {id: v20_cane3_11, shape: cylinder, radius: 0.004369132, length: 0.06, position: [0.59936947, -0.514644625, 0.457709445], orientation: [0.64503334, 0.474075602, 0.599319876, 0]}
      - {id: v20_cane3_12, shape: cylinder, radius: 0.004139177, length: 0.06, position: [0.643409121, -0.553747962, 0.446783038], orientation: [0.633896842, 0.545716123, 0.548059036, 0]}
      - {id: v20_cane4_0, shape: cylinder, radius: 0.004816874, length: 0.06, position: [0.035943362, -0.075934049, 0.541849179], orientation: [0.785770462, 0.125000135, 0.605755518, 0]}
      - {id: v20_cane4_1, shape: cylinder, radius: 0.004541625, length: 0.06, position: [0.092769425, -0.08766817, 0.557072257], orientation: [0.797673325, 0.122039015, 0.590613026, 0]}
      - {id: v20_cane4_2, shape: cylinder, radius: 0.004266375, length: 0.06, position: [0.149913914, -0.095850539, 0.573034235], orientation: [0.79356804, 0.049177322, 0.606491019, 0]}
      - {id: v20_cane4_3, shape: cylinder, radius: 0.003991125, length: 0.06, position: [0.207605207, -0.101635954, 0.588428832], orientation: [0.791723686, 0.072497546, 0.606562207, 0]}
      - {id: v20_cane4_4, shape: cylinder, radius: 0.003715875, length: 0.06, position: [0.265822664, -0.105221325, 0.601988521], orientation: [0.774059699, 0.003046491, 0.633105285, 0]}
      - {id: v20_cane4_5, shape: cylinder, radius: 0.003440625, length: 0.06, position: [0.323984387, -0.101268735, 0.615436181], orientation: [0.790543645, -0.086313609, 0.606292592, 0]}
      - {id: v20_cane4_6, shape: cylinder, radius: 0.003165375, length: 0.06, position: [0.381721967, -0.094097704, 0.63005546], orientation: [0.786571923, -0.065197483, 0.614047146, 0]}
      - {id: v20_cane4_7, shape: cylinder, radius: 0.002890125, length: 0.06, position: [0.439843397, -0.085979421, 0.642210559], orientation: [0.764126685, -0.109958475, 0.635625317, 0]}
      - {id: v20_cane5_0, shape: cylinder, radius: 0.00548797, length: 0.06, position: [0.034228738, 0.207916803, 0.563133279], orientation: [0.724971248, -0.305870348, 0.617138574, 0]}
      - {id: v20_cane5_1, shape: cylinder, radius: 0.005174372, length: 0.06, position: [0.087672052, 0.235090322, 0.565069096], orientation: [0.711814799, -0.324726001, 0.62279428, 0]}
      - {id: v20_cane5_2, shape: cylinder, radius: 0.004860774, length: 0.06, position: [0.138821398, 0.266174756, 0.566413963], orientation: [0.718146316, -0.399541318, 0.569765394, 0]}
      - {id: v20_cane5_3, shape: cylinder, radius: 0.004547176, length: 0.06, position: [0.189241429, 0.298445009, 0.56939], orientation: [0.730661675, -0.343398915, 0.590093807, 0]}
      - {id: v20_cane5_4, shape: cylinder, radius: 0.004233577, length: 0.06, position: [0.240003526, 0.329962481, 0.57447668], orientation: [0.742234138, -0.369671461, 0.558955719, 0]}
      - {id: v20_cane5_5, shape: cylinder, radius: 0.003919979, length: 0.06, position: [0.288695081, 0.364287067, 0.581348493], orientation: [0.750745435, -0.396530753, 0.528341418, 0]}
      - {id: v20_cane5_6, shape: cylinder, radius: 0.003606381, length: 0.06, position: [0.337902904, 0.39802281, 0.586715994], orientation: [0.725148009, -0.364847899, 0.58399176, 0]}
      - {id: v20_cane5_7, shape: cylinder, radius: 0.003292782, length: 0.06, position: [0.389208158, 0.429039868, 0.588008259], orientation: [0.704058329, -0.35846781, 0.613027486, 0]}
      - {id: v20_cane6_0, shape: cylinder, radius: 0.00577815, length: 0.06, position: [0.034805801, 0.354117437, 0.539718149], orientation: [0.593262558, 0.233635968, 0.770359508, 0]}
      - {id: v20_cane6_1, shape: cylinder, radius: 0.00561306, length: 0.06, position: [0.090215943, 0.339364883, 0.522163175], orientation: [0.596201838, 0.179919652, 0.782414396, 0]}
      - {id: v20_cane6_2, shape: cylinder, radius: 0.00544797, length: 0.06, position: [0.144843997, 0.322791416, 0.504132468], orientation: [0.586542058, 0.288054404, 0.75696306, 0]}
      - {id: v20_cane6_3, shape: cylinder, radius: 0.00528288, length: 0.06, position: [0.198279275, 0.303008382, 0.485343345], orientation: [0.585505228, 0.274568366, 0.762755426, 0]}
      - {id: v20_cane6_4, shape: cylinder, radius: 0.00511779, length: 0.06, position: [0.252704089, 0.283995055, 0.468920428], orientation: [0.61924821, 0.252124395, 0.743616127, 0]}
      - {id: v20_cane6_5, shape: cylinder, radius: 0.0049527, length: 0.06, position: [0.307008167, 0.262568868, 0.455368741], orientation: [0.625036157, 0.321542243, 0.711294867, 0]}
      - {id: v20_cane6_6, shape: cylinder, radius: 0.00478761, length: 0.06, position: [0.35968675, 0.236237208, 0.444326014], orientation: [0.652138298, 0.364777654, 0.664569713, 0]}
      - {id: v20_cane6_7, shape: cylinder, radius: 0.00462252, length: 0.06, position: [0.410486178, 0.206118474, 0.434005453], orientation: [0.634591433, 0.416162901, 0.651231259, 0]}
      - {id: v20_cane6_8, shape: cylinder, radius: 0.00445743, length: 0.06, position: [0.460242502, 0.175393673, 0.420712023], orientation: [0.612973526, 0.404563336, 0.678669259, 0]}
      - {id: v20_cane6_9, shape: cylinder, radius: 0.00429234, length: 0.06, position: [0.511405645, 0.148907574, 0.404385202], orientation: [0.593422091, 0.325987809, 0.735922666, 0]}
      - {id: v20_cane6_10, shape: cylinder, radius: 0.00412725, length: 0.06, position: [0.564455867, 0.127836256, 0.386046403], orientation: [0.584981688, 0.269649906, 0.764908722, 0]}
      - {id: v20_cane6_11, shape: cylinder, radius: 0.00396216, length: 0.06, position: [0.618241274, 0.107750668, 0.368734036], orientation: [0.607665174, 0.291311003, 0.738837557, 0]}
      - {id: v20_cane6_12, shape: cylinder, radius: 0.00379707, length: 0.06, position: [0.672223829, 0.085550026, 0.355015331], orientation: [0.634111946, 0.304348709, 0.710826212, 0]}
      - {id: v20_cane6_13, shape: cylinder, radius: 0.00363198, length: 0.06, position: [0.726271531, 0.061721956, 0.34458002], orientation: [0.65113761, 0.313517983, 0.691177464, 0]}
      - {id: v20_cane6_14, shape: cylinder, radius: 0.00346689, length: 0.06, position: [0.780073283, 0.037504391, 0.333807868], orientation: [0.629669714, 0.316805327, 0.709330978, 0]}
  - name: vine_21
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v21_trunk, shape: cylinder, radius: 0.03, length: 0.800127432, position: [-0.480057945, 0.126392662, 0.556116097], orientation: [0.701281566, -0.005004602, 0.712866831, 0]}
      - {id: v21_cordonL1, shape: cylinder, radius: 0.018, length: 0.155910404, position: [-0.091384568, 0.052119479, 0.546870604], orientation: [0.694840621, 0.711523013, -0.104553881, 0]}
      - {id: v21_cordonL2, shape: cylinder, radius: 0.018, length: 0.154266716, position: [-0.103066945, -0.102043199, 0.546999397], orientation: [0.719871247, 0.694100227, -0.003203478, 0]}
      - {id: v21_cordonL3, shape: cylinder, radius: 0.018, length: 0.157255421, position: [-0.088372042, -0.256205876, 0.553585786], orientation: [0.723888765, 0.677129583, 0.132214159, 0]}
      - {id: v21_cordonR1, shape: cylinder, radius: 0.018, length: 0.16771165, position: [-0.091507737, 0.212265654, 0.550518455], orientation: [0.711171058, -0.696433911, -0.095997578, 0]}
      - {id: v21_cordonR2, shape: cylinder, radius: 0.018, length: 0.16620297, position: [-0.102265413, 0.378395328, 0.553853875], orientation: [0.71711349, -0.696932221, 0.005806996, 0]}
      - {id: v21_cordonR3, shape: cylinder, radius: 0.018, length: 0.167236593, position: [-0.095250055, 0.544525002, 0.548992832], orientation: [0.675847219, -0.734915445, 0.055944839, 0]}
      - {id: v21_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.100057945, 0, 0.549551719], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v21_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.219942055, 0, 0.579551719], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v21_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.469942055, 0, 0.579551719], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v21_cane0_0, shape: cylinder, radius: 0.005195569, length: 0.06, position: [-0.033827546, -0.085015545, 0.56795458], orientation: [0.771983373, 0.288699242, 0.566298878, 0]}
      - {id: v21_cane0_1, shape: cylinder, radius: 0.005035705, length: 0.06, position: [0.019594868, -0.110282874, 0.578082624], orientation: [0.756863538, 0.261937753, 0.598787273, 0]}
      - {id: v21_cane0_2, shape: cylinder, radius: 0.004875841, length: 0.06, position: [0.073360864, -0.135616812, 0.586089148], orientation: [0.748732024, 0.299147294, 0.591532968, 0]}
      - {id: v21_cane0_3, shape: cylinder, radius: 0.004715978, length: 0.06, position: [0.125448616, -0.16434539, 0.593633106], orientation: [0.751753284, 0.338978869, 0.565650357, 0]}
      - {id: v21_cane0_4, shape: cylinder, radius: 0.004556114, length: 0.06, position: [0.175452007, -0.196163786, 0.602743102], orientation: [0.765963616, 0.359649096, 0.532871717, 0]}
      - {id: v21_cane0_5, shape: cylinder, radius: 0.00439625, length: 0.06, position: [0.225956124, -0.225754135, 0.615200392], orientation: [0.787985557, 0.276266938, 0.55023208, 0]}
      - {id: v21_cane0_6, shape: cylinder, radius: 0.004236387, length: 0.06, position: [0.278538989, -0.251275008, 0.628691839], orientation: [0.777133329, 0.267204495, 0.569794303, 0]}
      - {id: v21_cane0_7, shape: cylinder, radius: 0.004076523, length: 0.06, position: [0.330873421, -0.278546944, 0.639013734], orientation: [0.75372102, 0.327546606, 0.569752442, 0]}
      - {id: v21_cane0_8, shape: cylinder, radius: 0.003916659, length: 0.06, position: [0.383235171, -0.306976766, 0.645790951], orientation: [0.738145132, 0.307462022, 0.600507176, 0]}
      - {id: v21_cane0_9, shape: cylinder, radius: 0.003756796, length: 0.06, position: [0.436704982, -0.332969666, 0.653444393], orientation: [0.763347321, 0.270209114, 0.586760515, 0]}
      - {id: v21_cane0_10, shape: cylinder, radius: 0.003596932, length: 0.06, position: [0.489889309, -0.358824828, 0.66351321], orientation: [0.764927761, 0.293695668, 0.573261175, 0]}
      - {id: v21_cane0_11, shape: cylinder, radius: 0.003437068, length: 0.06, position: [0.542434492, -0.385655633, 0.674404948], orientation: [0.772278765, 0.288139632, 0.566181121, 0]}
      - {id: v21_cane0_12, shape: cylinder, radius: 0.003277205, length: 0.06, position: [0.595482607, -0.410987763, 0.686315092], orientation: [0.775943243, 0.257335892, 0.575925622, 0]}
      - {id: v21_cane0_13, shape: cylinder, radius: 0.003117341, length: 0.06, position: [0.647255173, -0.438647152, 0.698026514], orientation: [0.770131446, 0.339307996, 0.5401552, 0]}
      - {id: v21_cane1_0, shape: cylinder, radius: 0.004538409, length: 0.06, position: [-0.031619421, -0.034210174, 0.55555577], orientation: [0.793529936, -0.11637438, 0.597299962, 0]}
      - {id: v21_cane1_1, shape: cylinder, radius: 0.004336702, length: 0.06, position: [0.025485273, -0.025948955, 0.5717544], orientation: [0.800179604, -0.056662807, 0.597077824, 0]}
      - {id: v21_cane1_2, shape: cylinder, radius: 0.004134995, length: 0.06, position: [0.082693833, -0.022359855, 0.589368237], orientation: [0.808255258, -0.017912541, 0.58855975, 0]}
      - {id: v21_cane1_3, shape: cylinder, radius: 0.003933288, length: 0.06, position: [0.140449744, -0.023364089, 0.60512703], orientation: [0.780621532, 0.039987535, 0.623723513, 0]}
      - {id: v21_cane1_4, shape: cylinder, radius: 0.003731581, length: 0.06, position: [0.198834967, -0.030082263, 0.61674246], orientation: [0.764343204, 0.10565207, 0.636095202, 0]}
      - {id: v21_cane1_5, shape: cylinder, radius: 0.003529874, length: 0.06, position: [0.2565633, -0.043646112, 0.624712062], orientation: [0.740679531, 0.196184321, 0.642577268, 0]}
      - {id: v21_cane1_6, shape: cylinder, radius: 0.003328167, length: 0.06, position: [0.313727922, -0.061197687, 0.629515499], orientation: [0.729006932, 0.201941199, 0.654040248, 0]}
      - {id: v21_cane1_7, shape: cylinder, radius: 0.003126459, length: 0.06, position: [0.371265124, -0.07788409, 0.632596197], orientation: [0.721036664, 0.181530559, 0.668694837, 0]}
      - {id: v21_cane1_8, shape: cylinder, radius: 0.002924752, length: 0.06, position: [0.428282433, -0.095942198, 0.636420959], orientation: [0.737463324, 0.230626072, 0.63479088, 0]}
      - {id: v21_cane1_9, shape: cylinder, radius: 0.002723045, length: 0.06, position: [0.483195103, -0.118720972, 0.643778083], orientation: [0.760767102, 0.275469273, 0.587664952, 0]}
      - {id: v21_cane2_0, shape: cylinder, radius: 0.006009676, length: 0.06, position: [-0.03176503, -0.04807309, 0.551779012], orientation: [0.713453788, 0.232690561, 0.660937815, 0]}
      - {id: v21_cane2_1, shape: cylinder, radius: 0.005824763, length: 0.06, position: [0.025186991, -0.066852468, 0.553262862], orientation: [0.718132673, 0.204663664, 0.665130249, 0]}
      - {id: v21_cane2_2, shape: cylinder, radius: 0.00563985, length: 0.06, position: [0.081613494, -0.086737436, 0.556756392], orientation: [0.736553434, 0.250410179, 0.628318216, 0]}
      - {id: v21_cane2_3, shape: cylinder, radius: 0.005454936, length: 0.06, position: [0.135658404, -0.112229823, 0.560483495], orientation: [0.720838, 0.333545999, 0.607568633, 0]}
      - {id: v21_cane2_4, shape: cylinder, radius: 0.005270023, length: 0.06, position: [0.189013834, -0.139080433, 0.565183353], orientation: [0.747478119, 0.277034919, 0.603761638, 0]}
      - {id: v21_cane2_5, shape: cylinder, radius: 0.00508511, length: 0.06, position: [0.244770397, -0.159516489, 0.572360898], orientation: [0.748934047, 0.178284568, 0.638210314, 0]}
      - {id: v21_cane2_6, shape: cylinder, radius: 0.004900197, length: 0.06, position: [0.302257427, -0.175348976, 0.578999598], orientation: [0.741446424, 0.175806922, 0.647571715, 0]}
      - {id: v21_cane2_7, shape: cylinder, radius: 0.004715284, length: 0.06, position: [0.360759569, -0.187151053, 0.583543779], orientation: [0.725254131, 0.09148499, 0.682375954, 0]}
      - {id: v21_cane2_8, shape: cylinder, radius: 0.004530371, length: 0.06, position: [0.419736299, -0.19730716, 0.587195182], orientation: [0.7313434, 0.14072538, 0.6673329, 0]}
      - {id: v21_cane2_9, shape: cylinder, radius: 0.004345458, length: 0.06, position: [0.478462801, -0.209124753, 0.590400929], orientation: [0.720115224, 0.130592019, 0.681454173, 0]}
      - {id: v21_cane2_10, shape: cylinder, radius: 0.004160545, length: 0.06, position: [0.536711701, -0.223137896, 0.591087417], orientation: [0.702050949, 0.198719321, 0.683838502, 0]}
      - {id: v21_cane2_11, shape: cylinder, radius: 0.003975632, length: 0.06, position: [0.593928426, -0.241139514, 0.590461111], orientation: [0.704759553, 0.227759772, 0.671892446, 0]}
      - {id: v21_cane2_12, shape: cylinder, radius: 0.003790719, length: 0.06, position: [0.651650501, -0.257148914, 0.589818169], orientation: [0.70185346, 0.151466755, 0.69603128, 0]}
      - {id: v21_cane2_13, shape: cylinder, radius: 0.003605805, length: 0.06, position: [0.71051867, -0.268535122, 0.590505172], orientation: [0.720313665, 0.115869899, 0.683902325, 0]}
      - {id: v21_cane3_0, shape: cylinder, radius: 0.00428706, length: 0.06, position: [-0.032906759, 0.418072628, 0.532534872], orientation: [0.671174616, 0.308141534, 0.674220609, 0]}
      - {id: v21_cane3_1, shape: cylinder, radius: 0.004001256, length: 0.06, position: [0.021686412, 0.393841459, 0.526884988], orientation: [0.674803609, 0.291990214, 0.677777105, 0]}
      - {id: v21_cane3_2, shape: cylinder, radius: 0.003715452, length: 0.06, position: [0.077709774, 0.373045454, 0.522601864], orientation: [0.687935088, 0.217410078, 0.692443625, 0]}
      - {id: v21_cane3_3, shape: cylinder, radius: 0.003429648, length: 0.06, position: [0.135347652, 0.356704702, 0.519793692], orientation: [0.692778792, 0.17723097, 0.69903271, 0]}
      - {id: v21_cane3_4, shape: cylinder, radius: 0.003143844, length: 0.06, position: [0.192603838, 0.339153926, 0.517557394], orientation: [0.694827968, 0.244277823, 0.676418835, 0]}
      - {id: v21_cane3_5, shape: cylinder, radius: 0.00285804, length: 0.06, position: [0.249902586, 0.321697374, 0.517118204], orientation: [0.714068807, 0.169747613, 0.679184428, 0]}
      - {id: v21_cane3_6, shape: cylinder, radius: 0.002572236, length: 0.06, position: [0.308822815, 0.311422767, 0.519010576], orientation: [0.722250143, 0.069272362, 0.688154104, 0]}
      - {id: v21_cane4_0, shape: cylinder, radius: 0.004467333, length: 0.06, position: [-0.033354005, 0.495691052, 0.545287226], orientation: [0.793691474, 0.235815202, 0.560753988, 0]}
      - {id: v21_cane4_1, shape: cylinder, radius: 0.00416951, length: 0.06, position: [0.018742112, 0.470075407, 0.560032867], orientation: [0.784738514, 0.305532224, 0.539291688, 0]}
      - {id: v21_cane4_2, shape: cylinder, radius: 0.003871688, length: 0.06, position: [0.067689459, 0.438852452, 0.574834337], orientation: [0.794277431, 0.353301839, 0.494268321, 0]}
      - {id: v21_cane4_3, shape: cylinder, radius: 0.003573866, length: 0.06, position: [0.115333608, 0.405564104, 0.589692664], orientation: [0.785342057, 0.349129558, 0.511220505, 0]}
      - {id: v21_cane4_4, shape: cylinder, radius: 0.003276044, length: 0.06, position: [0.162931418, 0.371334902, 0.602290912], orientation: [0.770200394, 0.384705822, 0.508716801, 0]}
      - {id: v21_cane4_5, shape: cylinder, radius: 0.002978222, length: 0.06, position: [0.211687123, 0.338603349, 0.614127446], orientation: [0.777217427, 0.320663564, 0.541394449, 0]}
      - {id: v21_cane4_6, shape: cylinder, radius: 0.0026804, length: 0.06, position: [0.263306731, 0.311441813, 0.627817476], orientation: [0.790000141, 0.257553052, 0.556386739, 0]}
  - name: vine_22
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v22_trunk, shape: cylinder, radius: 0.03, length: 0.801964466, position: [-0.45841257, -0.031068076, 0.595119463], orientation: [0.695177587, 0.044183945, 0.717478851, 0]}
      - {id: v22_cordonL1, shape: cylinder, radius: 0.018, length: 0.164352135, position: [-0.070861421, -0.136828769, 0.577677696], orientation: [0.689566052, 0.715844159, -0.109844431, 0]}
      - {id: v22_cordonL2, shape: cylinder, radius: 0.018, length: 0.16245555, position: [-0.080084958, -0.299084373, 0.576065526], orientation: [0.717538087, 0.695969485, 0.027668939, 0]}
      - {id: v22_cordonL3, shape: cylinder, radius: 0.018, length: 0.163407162, position: [-0.067458374, -0.461339977, 0.576162221], orientation: [0.697006013, 0.712298613, 0.082542741, 0]}
      - {id: v22_cordonR1, shape: cylinder, radius: 0.018, length: 0.146017264, position: [-0.064780829, 0.01696728, 0.58470936], orientation: [0.721513351, -0.689756977, -0.060446635, 0]}
      - {id: v22_cordonR2, shape: cylinder, radius: 0.018, length: 0.145742755, position: [-0.076583461, 0.162303772, 0.587891401], orientation: [0.707963975, -0.704281928, -0.052668547, 0]}
      - {id: v22_cordonR3, shape: cylinder, radius: 0.018, length: 0.146254098, position: [-0.074497054, 0.307640265, 0.584854292], orientation: [0.691393722, -0.718639699, 0.074375425, 0]}
      - {id: v22_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.07841257, 0, 0.581704103], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v22_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.24158743, 0, 0.611704103], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v22_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.49158743, 0, 0.611704103], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v22_cane0_0, shape: cylinder, radius: 0.004263629, length: 0.06, position: [-0.010178431, -0.370972184, 0.568974532], orientation: [0.781578714, 0.163218994, 0.602074973, 0]}
      - {id: v22_cane0_1, shape: cylinder, radius: 0.004108588, length: 0.06, position: [0.047327451, -0.381708271, 0.581428728], orientation: [0.7724666, 0.066496453, 0.631564386, 0]}
      - {id: v22_cane0_2, shape: cylinder, radius: 0.003953547, length: 0.06, position: [0.106233075, -0.38723528, 0.591212836], orientation: [0.752571475, 0.054148387, 0.656280525, 0]}
      - {id: v22_cane0_3, shape: cylinder, radius: 0.003798506, length: 0.06, position: [0.165613592, -0.390296857, 0.599036213], orientation: [0.751016501, 0.013682461, 0.660141655, 0]}
      - {id: v22_cane0_4, shape: cylinder, radius: 0.003643465, length: 0.06, position: [0.224963197, -0.389244923, 0.607447274], orientation: [0.759051097, -0.036635199, 0.649999458, 0]}
      - {id: v22_cane0_5, shape: cylinder, radius: 0.003488424, length: 0.06, position: [0.283979804, -0.382225824, 0.614508516], orientation: [0.735886396, -0.121183091, 0.666172553, 0]}
      - {id: v22_cane0_6, shape: cylinder, radius: 0.003333383, length: 0.06, position: [0.342806501, -0.37132402, 0.619014276], orientation: [0.730456854, -0.126660126, 0.671111017, 0]}
      - {id: v22_cane0_7, shape: cylinder, radius: 0.003178342, length: 0.06, position: [0.402076694, -0.362927278, 0.621702368], orientation: [0.715006514, -0.06632938, 0.69596415, 0]}
      - {id: v22_cane0_8, shape: cylinder, radius: 0.003023301, length: 0.06, position: [0.461921477, -0.360477402, 0.623140856], orientation: [0.716058993, 0.009209688, 0.697979011, 0]}
      - {id: v22_cane0_9, shape: cylinder, radius: 0.00286826, length: 0.06, position: [0.521900708, -0.361336857, 0.623366865], orientation: [0.700732713, 0.011030702, 0.713338621, 0]}
      - {id: v22_cane0_10, shape: cylinder, radius: 0.002713219, length: 0.06, position: [0.581883369, -0.36251405, 0.622666472], orientation: [0.705195329, 0.016861, 0.708812567, 0]}
      - {id: v22_cane0_11, shape: cylinder, radius: 0.002558178, length: 0.06, position: [0.641870432, -0.362901282, 0.622871335], orientation: [0.711416848, -0.007641683, 0.702728734, 0]}
      - {id: v22_cane1_0, shape: cylinder, radius: 0.005747687, length: 0.06, position: [-0.00876417, -0.213257861, 0.579972192], orientation: [0.692622907, -0.10623996, 0.713432953, 0]}
      - {id: v22_cane1_1, shape: cylinder, radius: 0.005570835, length: 0.06, position: [0.050799175, -0.208886607, 0.576498755], orientation: [0.679987417, 0.001073535, 0.733222994, 0]}
      - {id: v22_cane1_2, shape: cylinder, radius: 0.005393984, length: 0.06, position: [0.110491756, -0.208140726, 0.570682401], orientation: [0.663835731, -0.019826187, 0.747615573, 0]}
      - {id: v22_cane1_3, shape: cylinder, radius: 0.005217132, length: 0.06, position: [0.169876314, -0.204020471, 0.563610609], orientation: [0.664423755, -0.083545457, 0.742671684, 0]}
      - {id: v22_cane1_4, shape: cylinder, radius: 0.00504028, length: 0.06, position: [0.228474736, -0.193352338, 0.557720502], orientation: [0.678507642, -0.180237658, 0.712138867, 0]}
      - {id: v22_cane1_5, shape: cylinder, radius: 0.004863428, length: 0.06, position: [0.28609251, -0.177220372, 0.553555459], orientation: [0.685718595, -0.213751657, 0.695773123, 0]}
      - {id: v22_cane1_6, shape: cylinder, radius: 0.004686576, length: 0.06, position: [0.34360487, -0.160330054, 0.551992396], orientation: [0.709745704, -0.190112884, 0.678320077, 0]}
      - {id: v22_cane1_7, shape: cylinder, radius: 0.004509724, length: 0.06, position: [0.400366868, -0.141152589, 0.552580846], orientation: [0.711384947, -0.259624022, 0.653090211, 0]}
      - {id: v22_cane1_8, shape: cylinder, radius: 0.004332872, length: 0.06, position: [0.457093042, -0.121853395, 0.552580428], orientation: [0.702797611, -0.194879168, 0.684176606, 0]}
      - {id: v22_cane1_9, shape: cylinder, radius: 0.00415602, length: 0.06, position: [0.515246331, -0.107248086, 0.551487737], orientation: [0.698472623, -0.15242, 0.699216804, 0]}
      - {id: v22_cane1_10, shape: cylinder, radius: 0.003979168, length: 0.06, position: [0.573354151, -0.092638569, 0.549120923], orientation: [0.687523891, -0.199310539, 0.698273734, 0]}
      - {id: v22_cane1_11, shape: cylinder, radius: 0.003802316, length: 0.06, position: [0.631633882, -0.078854309, 0.546946045], orientation: [0.700758816, -0.132295017, 0.701024329, 0]}
      - {id: v22_cane1_12, shape: cylinder, radius: 0.003625464, length: 0.06, position: [0.6905195, -0.067399866, 0.546953798], orientation: [0.713488824, -0.137634247, 0.687015657, 0]}
      - {id: v22_cane1_13, shape: cylinder, radius: 0.003448612, length: 0.06, position: [0.748364469, -0.052086981, 0.549152672], orientation: [0.726348124, -0.216169414, 0.652448609, 0]}
      - {id: v22_cane2_0, shape: cylinder, radius: 0.006383371, length: 0.06, position: [-0.009400186, -0.144992065, 0.580441832], orientation: [0.686680728, -0.180595298, 0.704169664, 0]}
      - {id: v22_cane2_1, shape: cylinder, radius: 0.006151248, length: 0.06, position: [0.049256086, -0.132954366, 0.578406029], orientation: [0.70323504, -0.108949357, 0.702559973, 0]}
      - {id: v22_cane2_2, shape: cylinder, radius: 0.005919126, length: 0.06, position: [0.108777888, -0.126123425, 0.576555316], orientation: [0.688923266, -0.054043774, 0.722816716, 0]}
      - {id: v22_cane2_3, shape: cylinder, radius: 0.005687003, length: 0.06, position: [0.168615277, -0.125284462, 0.575727942], orientation: [0.715258819, 0.032504734, 0.698103334, 0]}
      - {id: v22_cane2_4, shape: cylinder, radius: 0.005454881, length: 0.06, position: [0.228518638, -0.127061729, 0.578217384], orientation: [0.727939221, 0.008753231, 0.685585788, 0]}
      - {id: v22_cane2_5, shape: cylinder, radius: 0.005222758, length: 0.06, position: [0.288454492, -0.128126595, 0.580137826], orientation: [0.70859852, 0.016054147, 0.705429232, 0]}
      - {id: v22_cane2_6, shape: cylinder, radius: 0.004990636, length: 0.06, position: [0.348374764, -0.128255529, 0.578267033], orientation: [0.683160492, -0.013506417, 0.730143355, 0]}
      - {id: v22_cane2_7, shape: cylinder, radius: 0.004758513, length: 0.06, position: [0.408112644, -0.129232419, 0.573261738], orientation: [0.670723604, 0.038031398, 0.740731706, 0]}
      - {id: v22_cane2_8, shape: cylinder, radius: 0.00452639, length: 0.06, position: [0.467568351, -0.129829879, 0.565755476], orientation: [0.651939785, -0.023853255, 0.757895467, 0]}
      - {id: v22_cane2_9, shape: cylinder, radius: 0.004294268, length: 0.06, position: [0.526893669, -0.125371444, 0.558665169], orientation: [0.675871835, -0.08693419, 0.731874108, 0]}
      - {id: v22_cane2_10, shape: cylinder, radius: 0.004062145, length: 0.06, position: [0.586531135, -0.120350502, 0.555558807], orientation: [0.701016799, -0.035556921, 0.712257785, 0]}
      - {id: v22_cane2_11, shape: cylinder, radius: 0.003830023, length: 0.06, position: [0.646170658, -0.114571181, 0.55422375], orientation: [0.6973697, -0.102379012, 0.709361713, 0]}
      - {id: v22_cane3_0, shape: cylinder, radius: 0.005141343, length: 0.06, position: [-0.009868295, -0.085802566, 0.596072315], orientation: [0.699982108, -0.219340985, 0.67964298, 0]}
      - {id: v22_cane3_1, shape: cylinder, radius: 0.004798587, length: 0.06, position: [0.046616382, -0.065667013, 0.595579546], orientation: [0.708387059, -0.25700327, 0.657371352, 0]}
      - {id: v22_cane3_2, shape: cylinder, radius: 0.004455831, length: 0.06, position: [0.10346235, -0.046719543, 0.595977421], orientation: [0.710506177, -0.188222677, 0.678051028, 0]}
      - {id: v22_cane3_3, shape: cylinder, radius: 0.004113075, length: 0.06, position: [0.161849438, -0.033249504, 0.595179998], orientation: [0.694183401, -0.130754023, 0.707822571, 0]}
      - {id: v22_cane3_4, shape: cylinder, radius: 0.003770318, length: 0.06, position: [0.221008709, -0.023621242, 0.592774307], orientation: [0.691385972, -0.100817433, 0.71541686, 0]}
      - {id: v22_cane3_5, shape: cylinder, radius: 0.003427562, length: 0.06, position: [0.28051016, -0.019657104, 0.588214905], orientation: [0.667828871, 0.005442691, 0.744294952, 0]}
      - {id: v22_cane3_6, shape: cylinder, radius: 0.003084806, length: 0.06, position: [0.340160706, -0.019008524, 0.581874932], orientation: [0.669580746, -0.021572377, 0.742425927, 0]}
      - {id: v22_cane4_0, shape: cylinder, radius: 0.004895602, length: 0.06, position: [-0.009631867, -0.035658245, 0.580169181], orientation: [0.771165402, 0.135639716, 0.622017516, 0]}
      - {id: v22_cane4_1, shape: cylinder, radius: 0.004615853, length: 0.06, position: [0.047623309, -0.050170653, 0.590473348], orientation: [0.759631522, 0.180709742, 0.624743099, 0]}
      - {id: v22_cane4_2, shape: cylinder, radius: 0.004336104, length: 0.06, position: [0.103691819, -0.069196512, 0.599802776], orientation: [0.760559274, 0.236437628, 0.604687389, 0]}
      - {id: v22_cane4_3, shape: cylinder, radius: 0.004056356, length: 0.06, position: [0.159623933, -0.088493878, 0.609466549], orientation: [0.763290559, 0.185771908, 0.618770007, 0]}
      - {id: v22_cane4_4, shape: cylinder, radius: 0.003776607, length: 0.06, position: [0.216946089, -0.102126008, 0.620225476], orientation: [0.772465509, 0.110560557, 0.625358617, 0]}
      - {id: v22_cane4_5, shape: cylinder, radius: 0.003496858, length: 0.06, position: [0.27420121, -0.115117922, 0.632260472], orientation: [0.777097364, 0.168740365, 0.606338499, 0]}
      - {id: v22_cane4_6, shape: cylinder, radius: 0.00321711, length: 0.06, position: [0.330902472, -0.126819296, 0.647269696], orientation: [0.80391132, 0.07948041, 0.5894145, 0]}
      - {id: v22_cane4_7, shape: cylinder, radius: 0.002937361, length: 0.06, position: [0.388058748, -0.130190933, 0.664683237], orientation: [0.802466371, -0.009596976, 0.596620165, 0]}
      - {id: v22_cane5_0, shape: cylinder, radius: 0.005573781, length: 0.06, position: [-0.009749623, -0.004531955, 0.565871965], orientation: [0.601653806, 0.087003796, 0.794004432, 0]}
      - {id: v22_cane5_1, shape: cylinder, radius: 0.005255279, length: 0.06, position: [0.046831422, -0.013434452, 0.548243353], orientation: [0.58668773, 0.163679557, 0.793099306, 0]}
      - {id: v22_cane5_2, shape: cylinder, radius: 0.004936778, length: 0.06, position: [0.102962596, -0.021659681, 0.528998357], orientation: [0.578832939, 0.07093299, 0.812355181, 0]}
      - {id: v22_cane5_3, shape: cylinder, radius: 0.004618276, length: 0.06, position: [0.159062972, -0.026646257, 0.508334009], orientation: [0.566168383, 0.074273395, 0.820936554, 0]}
      - {id: v22_cane5_4, shape: cylinder, radius: 0.004299774, length: 0.06, position: [0.21555296, -0.029665634, 0.488531328], orientation: [0.59110801, 0.013993558, 0.806471017, 0]}
      - {id: v22_cane5_5, shape: cylinder, radius: 0.003981272, length: 0.06, position: [0.272229085, -0.030764732, 0.468935602], orientation: [0.569206366, 0.017650186, 0.822005222, 0]}
      - {id: v22_cane5_6, shape: cylinder, radius: 0.00366277, length: 0.06, position: [0.32823921, -0.03409846, 0.44778841], orientation: [0.568815362, 0.08001811, 0.818563489, 0]}
      - {id: v22_cane5_7, shape: cylinder, radius: 0.003344269, length: 0.06, position: [0.383865647, -0.035154465, 0.425779008], orientation: [0.556440218, -0.050167911, 0.829371729, 0]}
      - {id: v22_cane6_0, shape: cylinder, radius: 0.004446291, length: 0.06, position: [-0.008657557, 0.128797959, 0.588041327], orientation: [0.700560226, 0.090069672, 0.707886166, 0]}
      - {id: v22_cane6_1, shape: cylinder, radius: 0.004248678, length: 0.06, position: [0.050896674, 0.121564141, 0.587143567], orientation: [0.703031078, 0.081738081, 0.706446168, 0]}
      - {id: v22_cane6_2, shape: cylinder, radius: 0.004051065, length: 0.06, position: [0.109945725, 0.111518917, 0.587758932], orientation: [0.718333753, 0.153070888, 0.678650073, 0]}
      - {id: v22_cane6_3, shape: cylinder, radius: 0.003853452, length: 0.06, position: [0.168183761, 0.097766582, 0.591632988], orientation: [0.74065121, 0.16100642, 0.652313358, 0]}
      - {id: v22_cane6_4, shape: cylinder, radius: 0.003655839, length: 0.06, position: [0.225980559, 0.083900533, 0.599549468], orientation: [0.763791279, 0.146442114, 0.628631521, 0]}
      - {id: v22_cane6_5, shape: cylinder, radius: 0.003458226, length: 0.06, position: [0.284197963, 0.071980447, 0.607378435], orientation: [0.739665915, 0.117373117, 0.662659706, 0]}
      - {id: v22_cane6_6, shape: cylinder, radius: 0.003260613, length: 0.06, position: [0.342747125, 0.06120794, 0.614664294], orientation: [0.757842549, 0.122353758, 0.640862098, 0]}
      - {id: v22_cane6_7, shape: cylinder, radius: 0.003063, length: 0.06, position: [0.401211212, 0.050038796, 0.622072604], orientation: [0.741044193, 0.126075502, 0.659513815, 0]}
      - {id: v22_cane6_8, shape: cylinder, radius: 0.002865387, length: 0.06, position: [0.460013479, 0.04142726, 0.62970975], orientation: [0.760354707, 0.065887773, 0.646157505, 0]}
      - {id: v22_cane6_9, shape: cylinder, radius: 0.002667774, length: 0.06, position: [0.518599532, 0.032449164, 0.638531506], orientation: [0.754247955, 0.131968362, 0.643190775, 0]}
  - name: vine_23
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v23_trunk, shape: cylinder, radius: 0.03, length: 0.800451505, position: [-0.423704877, 0.011380586, 0.524162909], orientation: [0.718150216, -0.008144732, 0.695840449, 0]}
      - {id: v23_cordonL1, shape: cylinder, radius: 0.018, length: 0.153310071, position: [-0.035932738, -0.059512179, 0.540626488], orientation: [0.724712563, 0.680205382, -0.110056075, 0]}
      - {id: v23_cordonL2, shape: cylinder, radius: 0.018, length: 0.151232959, position: [-0.046625818, -0.210661616, 0.542501631], orientation: [0.697742443, 0.716201043, 0.014544703, 0]}
      - {id: v23_cordonL3, shape: cylinder, radius: 0.018, length: 0.152321586, position: [-0.035713734, -0.361811054, 0.541509309], orientation: [0.711721019, 0.697116393, 0.086498125, 0]}
      - {id: v23_cordonR1, shape: cylinder, radius: 0.018, length: 0.118689322, position: [-0.031336307, 0.074867646, 0.539109058], orientation: [0.720955252, -0.68721887, -0.089183801, 0]}
      - {id: v23_cordonR2, shape: cylinder, radius: 0.018, length: 0.118209122, position: [-0.0413173, 0.192477857, 0.535998452], orientation: [0.673668136, -0.738444799, -0.029504615, 0]}
      - {id: v23_cordonR3, shape: cylinder, radius: 0.018, length: 0.118866725, position: [-0.035060763, 0.310088069, 0.530072416], orientation: [0.704316228, -0.702404107, 0.102796504, 0]}
      - {id: v23_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.043704877, 0, 0.536761802], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v23_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.276295123, 0, 0.566761802], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v23_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.526295123, 0, 0.566761802], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v23_cane0_0, shape: cylinder, radius: 0.005599882, length: 0.06, position: [0.025279894, -0.343528031, 0.540532655], orientation: [0.789961399, -0.044729003, 0.611522938, 0]}
      - {id: v23_cane0_1, shape: cylinder, radius: 0.005427578, length: 0.06, position: [0.08328995, -0.339209613, 0.555234474], orientation: [0.788030015, -0.046494999, 0.61387858, 0]}
      - {id: v23_cane0_2, shape: cylinder, radius: 0.005255274, length: 0.06, position: [0.141006429, -0.331767747, 0.569516848], orientation: [0.785524194, -0.111252644, 0.60874838, 0]}
      - {id: v23_cane0_3, shape: cylinder, radius: 0.00508297, length: 0.06, position: [0.198442696, -0.321101812, 0.583196922], orientation: [0.781634812, -0.115621687, 0.612926298, 0]}
      - {id: v23_cane0_4, shape: cylinder, radius: 0.004910666, length: 0.06, position: [0.254788293, -0.306459093, 0.597147754], orientation: [0.788391328, -0.19491765, 0.583477697, 0]}
      - {id: v23_cane0_5, shape: cylinder, radius: 0.004738362, length: 0.06, position: [0.309410063, -0.287356977, 0.612938569], orientation: [0.801011458, -0.205611556, 0.562231742, 0]}
      - {id: v23_cane0_6, shape: cylinder, radius: 0.004566058, length: 0.06, position: [0.363429675, -0.267046039, 0.629330149], orientation: [0.794716086, -0.218717639, 0.566205738, 0]}
      - {id: v23_cane0_7, shape: cylinder, radius: 0.004393754, length: 0.06, position: [0.415506752, -0.242709701, 0.646036338], orientation: [0.804277821, -0.288192953, 0.519694148, 0]}
      - {id: v23_cane0_8, shape: cylinder, radius: 0.00422145, length: 0.06, position: [0.46492165, -0.213188306, 0.662844845], orientation: [0.795788268, -0.327016696, 0.50968727, 0]}
      - {id: v23_cane0_9, shape: cylinder, radius: 0.004049146, length: 0.06, position: [0.513901683, -0.182042261, 0.678013861], orientation: [0.787107349, -0.32888106, 0.521823025, 0]}
      - {id: v23_cane0_10, shape: cylinder, radius: 0.003876842, length: 0.06, position: [0.562075738, -0.148985981, 0.691449098], orientation: [0.777420504, -0.375695395, 0.504450524, 0]}
      - {id: v23_cane0_11, shape: cylinder, radius: 0.003704537, length: 0.06, position: [0.609615263, -0.114353557, 0.703267981], orientation: [0.769804353, -0.37039771, 0.519814192, 0]}
      - {id: v23_cane0_12, shape: cylinder, radius: 0.003532233, length: 0.06, position: [0.656091279, -0.07807358, 0.714085425], orientation: [0.766610714, -0.416811942, 0.488442237, 0]}
      - {id: v23_cane0_13, shape: cylinder, radius: 0.003359929, length: 0.06, position: [0.701941467, -0.040758371, 0.724249476], orientation: [0.762698405, -0.396470807, 0.51098145, 0]}
      - {id: v23_cane1_0, shape: cylinder, radius: 0.006898972, length: 0.06, position: [0.023570633, -0.297354783, 0.520150579], orientation: [0.671071838, -0.301290763, 0.677411591, 0]}
      - {id: v23_cane1_1, shape: cylinder, radius: 0.006669007, length: 0.06, position: [0.076975814, -0.270830669, 0.513994939], orientation: [0.668631875, -0.358763669, 0.651321768, 0]}
      - {id: v23_cane1_2, shape: cylinder, radius: 0.006439041, length: 0.06, position: [0.127808769, -0.240164158, 0.505827496], orientation: [0.645606201, -0.42011319, 0.637728422, 0]}
      - {id: v23_cane1_3, shape: cylinder, radius: 0.006209075, length: 0.06, position: [0.178239339, -0.210269864, 0.493584376], orientation: [0.615743968, -0.368676875, 0.696373985, 0]}
      - {id: v23_cane1_4, shape: cylinder, radius: 0.005979109, length: 0.06, position: [0.230060916, -0.185520561, 0.476573683], orientation: [0.580816512, -0.319339797, 0.74878186, 0]}
      - {id: v23_cane1_5, shape: cylinder, radius: 0.005749144, length: 0.06, position: [0.283534008, -0.165209474, 0.458685313], orientation: [0.603748853, -0.253483341, 0.755799919, 0]}
      - {id: v23_cane1_6, shape: cylinder, radius: 0.005519178, length: 0.06, position: [0.336292489, -0.142931087, 0.441370904], orientation: [0.588993919, -0.370574594, 0.718164768, 0]}
      - {id: v23_cane1_7, shape: cylinder, radius: 0.005289212, length: 0.06, position: [0.385715568, -0.11509345, 0.421958404], orientation: [0.574059652, -0.427994589, 0.698051679, 0]}
      - {id: v23_cane1_8, shape: cylinder, radius: 0.005059246, length: 0.06, position: [0.433924703, -0.085268151, 0.402323567], orientation: [0.585839778, -0.429117157, 0.687495615, 0]}
      - {id: v23_cane1_9, shape: cylinder, radius: 0.004829281, length: 0.06, position: [0.483392556, -0.056904841, 0.383780795], orientation: [0.589699542, -0.375323227, 0.715113226, 0]}
      - {id: v23_cane1_10, shape: cylinder, radius: 0.004599315, length: 0.06, position: [0.53527867, -0.032660659, 0.366097386], orientation: [0.59793893, -0.30561944, 0.74098974, 0]}
      - {id: v23_cane1_11, shape: cylinder, radius: 0.004369349, length: 0.06, position: [0.588212197, -0.008833146, 0.351205327], orientation: [0.627907678, -0.341425112, 0.699400344, 0]}
      - {id: v23_cane1_12, shape: cylinder, radius: 0.004139383, length: 0.06, position: [0.641084915, 0.015475013, 0.336766409], orientation: [0.604221243, -0.315699814, 0.731608035, 0]}
      - {id: v23_cane2_0, shape: cylinder, radius: 0.006647456, length: 0.06, position: [0.025730317, -0.053681824, 0.530176913], orientation: [0.714556598, 0.134324554, 0.686560837, 0]}
      - {id: v23_cane2_1, shape: cylinder, radius: 0.006457528, length: 0.06, position: [0.083716978, -0.068481077, 0.532569283], orientation: [0.727517496, 0.207103899, 0.654084298, 0]}
      - {id: v23_cane2_2, shape: cylinder, radius: 0.006267601, length: 0.06, position: [0.140201735, -0.08837823, 0.53569002], orientation: [0.723001084, 0.250272822, 0.643919985, 0]}
      - {id: v23_cane2_3, shape: cylinder, radius: 0.006077674, length: 0.06, position: [0.197170904, -0.106745515, 0.536338881], orientation: [0.698629935, 0.179170517, 0.692686176, 0]}
      - {id: v23_cane2_4, shape: cylinder, radius: 0.005887747, length: 0.06, position: [0.254555118, -0.123997782, 0.534412096], orientation: [0.692678226, 0.234400175, 0.682094886, 0]}
      - {id: v23_cane2_5, shape: cylinder, radius: 0.005697819, length: 0.06, position: [0.309956882, -0.146418832, 0.530489278], orientation: [0.674400908, 0.313345173, 0.668579253, 0]}
      - {id: v23_cane2_6, shape: cylinder, radius: 0.005507892, length: 0.06, position: [0.365788731, -0.16756145, 0.527361999], orientation: [0.702183798, 0.200882877, 0.683069531, 0]}
      - {id: v23_cane2_7, shape: cylinder, radius: 0.005317965, length: 0.06, position: [0.423956097, -0.181937749, 0.52809794], orientation: [0.720557846, 0.136766647, 0.679772958, 0]}
      - {id: v23_cane2_8, shape: cylinder, radius: 0.005128037, length: 0.06, position: [0.48215045, -0.195897199, 0.531595661], orientation: [0.734228667, 0.182653193, 0.653870075, 0]}
      - {id: v23_cane2_9, shape: cylinder, radius: 0.00493811, length: 0.06, position: [0.539582274, -0.212868041, 0.534882132], orientation: [0.718110557, 0.207124323, 0.66439201, 0]}
      - {id: v23_cane2_10, shape: cylinder, radius: 0.004748183, length: 0.06, position: [0.596032172, -0.233006217, 0.535502844], orientation: [0.70332243, 0.26573602, 0.659334458, 0]}
      - {id: v23_cane2_11, shape: cylinder, radius: 0.004558255, length: 0.06, position: [0.652931257, -0.251360562, 0.533279124], orientation: [0.684306627, 0.173909834, 0.708152392, 0]}
      - {id: v23_cane2_12, shape: cylinder, radius: 0.004368328, length: 0.06, position: [0.711795168, -0.262007119, 0.53077235], orientation: [0.699960624, 0.083483199, 0.709285331, 0]}
      - {id: v23_cane2_13, shape: cylinder, radius: 0.004178401, length: 0.06, position: [0.770841355, -0.271589269, 0.527512331], orientation: [0.675071457, 0.150010134, 0.722340285, 0]}
      - {id: v23_cane2_14, shape: cylinder, radius: 0.003988473, length: 0.06, position: [0.828532645, -0.286777021, 0.52193705], orientation: [0.671831207, 0.226041352, 0.705370921, 0]}
      - {id: v23_cane3_0, shape: cylinder, radius: 0.006846291, length: 0.06, position: [0.024944812, 0.00859894, 0.51844983], orientation: [0.659048673, 0.201801098, 0.724521334, 0]}
      - {id: v23_cane3_1, shape: cylinder, radius: 0.006542012, length: 0.06, position: [0.082084317, -0.008561734, 0.512500046], orientation: [0.683002045, 0.224032254, 0.695210584, 0]}
      - {id: v23_cane3_2, shape: cylinder, radius: 0.006237732, length: 0.06, position: [0.139573029, -0.025427622, 0.510556312], orientation: [0.7078931, 0.180936406, 0.682751328, 0]}
      - {id: v23_cane3_3, shape: cylinder, radius: 0.005933452, length: 0.06, position: [0.197906588, -0.039299068, 0.509525015], orientation: [0.694045436, 0.148559629, 0.704436633, 0]}
      - {id: v23_cane3_4, shape: cylinder, radius: 0.005629173, length: 0.06, position: [0.25687891, -0.05012317, 0.508744849], orientation: [0.710843283, 0.108736455, 0.694894388, 0]}
      - {id: v23_cane3_5, shape: cylinder, radius: 0.005324893, length: 0.06, position: [0.315187532, -0.063339413, 0.511156572], orientation: [0.731366665, 0.195491738, 0.653364968, 0]}
      - {id: v23_cane3_6, shape: cylinder, radius: 0.005020614, length: 0.06, position: [0.371557921, -0.083407893, 0.514101097], orientation: [0.71706222, 0.267059833, 0.643817379, 0]}
      - {id: v23_cane3_7, shape: cylinder, radius: 0.004716334, length: 0.06, position: [0.427570131, -0.104690293, 0.516530869], orientation: [0.725477751, 0.224966445, 0.650439952, 0]}
      - {id: v23_cane3_8, shape: cylinder, radius: 0.004412054, length: 0.06, position: [0.484282702, -0.123749173, 0.520864222], orientation: [0.73885356, 0.209026331, 0.640627357, 0]}
      - {id: v23_cane3_9, shape: cylinder, radius: 0.004107775, length: 0.06, position: [0.541265887, -0.142051112, 0.524779654], orientation: [0.720661237, 0.208964296, 0.661045614, 0]}
      - {id: v23_cane4_0, shape: cylinder, radius: 0.006769629, length: 0.06, position: [0.025962631, 0.066122094, 0.532864851], orientation: [0.706696448, 0.105041783, 0.699675892, 0]}
      - {id: v23_cane4_1, shape: cylinder, radius: 0.006543974, length: 0.06, position: [0.084475715, 0.053569074, 0.534359081], orientation: [0.724902728, 0.186210294, 0.663205671, 0]}
      - {id: v23_cane4_2, shape: cylinder, radius: 0.00631832, length: 0.06, position: [0.140684157, 0.033698518, 0.539452588], orientation: [0.747935708, 0.262310759, 0.609741948, 0]}
      - {id: v23_cane4_3, shape: cylinder, radius: 0.006092666, length: 0.06, position: [0.19400183, 0.00723257, 0.546245228], orientation: [0.744179308, 0.329097494, 0.581284781, 0]}
      - {id: v23_cane4_4, shape: cylinder, radius: 0.005867012, length: 0.06, position: [0.244347486, -0.024628586, 0.552696869], orientation: [0.744126672, 0.384493309, 0.54629698, 0]}
      - {id: v23_cane4_5, shape: cylinder, radius: 0.005641357, length: 0.06, position: [0.292187208, -0.05984352, 0.560861166], orientation: [0.763116705, 0.394178028, 0.512129453, 0]}
      - {id: v23_cane4_6, shape: cylinder, radius: 0.005415703, length: 0.06, position: [0.340672223, -0.093873811, 0.570016882], orientation: [0.75514777, 0.352735833, 0.552566085, 0]}
      - {id: v23_cane4_7, shape: cylinder, radius: 0.005190049, length: 0.06, position: [0.389573478, -0.12731375, 0.579299206], orientation: [0.764498038, 0.380595668, 0.520278471, 0]}
      - {id: v23_cane4_8, shape: cylinder, radius: 0.004964394, length: 0.06, position: [0.43942698, -0.159252487, 0.588227775], orientation: [0.751233805, 0.32126834, 0.576571265, 0]}
      - {id: v23_cane4_9, shape: cylinder, radius: 0.00473874, length: 0.06, position: [0.491619211, -0.18796364, 0.595383963], orientation: [0.744927897, 0.318381937, 0.586272437, 0]}
      - {id: v23_cane4_10, shape: cylinder, radius: 0.004513086, length: 0.06, position: [0.542406939, -0.218927689, 0.602630476], orientation: [0.752235097, 0.370756294, 0.544685349, 0]}
      - {id: v23_cane4_11, shape: cylinder, radius: 0.004287431, length: 0.06, position: [0.593086655, -0.249848373, 0.610793663], orientation: [0.755112893, 0.313130455, 0.575980761, 0]}
      - {id: v23_cane4_12, shape: cylinder, radius: 0.004061777, length: 0.06, position: [0.646674491, -0.275215014, 0.619387592], orientation: [0.756991861, 0.246143331, 0.60529066, 0]}
      - {id: v23_cane5_0, shape: cylinder, radius: 0.005123739, length: 0.06, position: [0.026050797, 0.082759034, 0.5159354], orientation: [0.67502022, -0.067706701, 0.734685991, 0]}
      - {id: v23_cane5_1, shape: cylinder, radius: 0.004937421, length: 0.06, position: [0.085500475, 0.085524156, 0.509000714], orientation: [0.654805012, -0.000583339, 0.755797629, 0]}
      - {id: v23_cane5_2, shape: cylinder, radius: 0.004751103, length: 0.06, position: [0.14482389, 0.084831395, 0.50008083], orientation: [0.650050507, 0.018349319, 0.759669428, 0]}
      - {id: v23_cane5_3, shape: cylinder, radius: 0.004564785, length: 0.06, position: [0.203814783, 0.079742929, 0.491100947], orientation: [0.654040999, 0.111429997, 0.748207008, 0]}
      - {id: v23_cane5_4, shape: cylinder, radius: 0.004378468, length: 0.06, position: [0.262468647, 0.072530806, 0.480945215], orientation: [0.634797739, 0.074546971, 0.769073846, 0]}
      - {id: v23_cane5_5, shape: cylinder, radius: 0.00419215, length: 0.06, position: [0.3207997, 0.069048502, 0.467617169], orientation: [0.612288925, 0.017501804, 0.790440357, 0]}
      - {id: v23_cane5_6, shape: cylinder, radius: 0.004005832, length: 0.06, position: [0.378920658, 0.071278747, 0.453331261], orientation: [0.622096301, -0.076976694, 0.77914747, 0]}
      - {id: v23_cane5_7, shape: cylinder, radius: 0.003819514, length: 0.06, position: [0.43619536, 0.08048386, 0.438483359], orientation: [0.604591723, -0.174550231, 0.777175054, 0]}
      - {id: v23_cane5_8, shape: cylinder, radius: 0.003633196, length: 0.06, position: [0.492609453, 0.089666724, 0.420647476], orientation: [0.580692808, -0.081826583, 0.810000169, 0]}
      - {id: v23_cane5_9, shape: cylinder, radius: 0.003446879, length: 0.06, position: [0.548820804, 0.091046376, 0.400183308], orientation: [0.567209297, 0.043232539, 0.82243818, 0]}
      - {id: v23_cane5_10, shape: cylinder, radius: 0.003260561, length: 0.06, position: [0.604487417, 0.085903987, 0.378509174], orientation: [0.563061318, 0.108664166, 0.819239923, 0]}
      - {id: v23_cane5_11, shape: cylinder, radius: 0.003074243, length: 0.06, position: [0.659854109, 0.076293473, 0.357631928], orientation: [0.578798639, 0.171027786, 0.797334078, 0]}
      - {id: v23_cane6_0, shape: cylinder, radius: 0.005408805, length: 0.06, position: [0.026159474, 0.120627601, 0.518270896], orientation: [0.673514237, 0.015194567, 0.739018063, 0]}
      - {id: v23_cane6_1, shape: cylinder, radius: 0.005212122, length: 0.06, position: [0.085609108, 0.117377765, 0.511273501], orientation: [0.655557269, 0.067011967, 0.752166247, 0]}
      - {id: v23_cane6_2, shape: cylinder, radius: 0.005015438, length: 0.06, position: [0.144624738, 0.112421104, 0.501723245], orientation: [0.641150316, 0.060330351, 0.765040209, 0]}
      - {id: v23_cane6_3, shape: cylinder, radius: 0.004818754, length: 0.06, position: [0.203657312, 0.107698689, 0.492152035], orientation: [0.65529086, 0.061081436, 0.752903013, 0]}
      - {id: v23_cane6_4, shape: cylinder, radius: 0.00462207, length: 0.06, position: [0.262633566, 0.102095039, 0.482728606], orientation: [0.643068211, 0.082989712, 0.76129888, 0]}
      - {id: v23_cane6_5, shape: cylinder, radius: 0.004425386, length: 0.06, position: [0.321292444, 0.097887691, 0.471107541], orientation: [0.626720718, 0.026733482, 0.778785248, 0]}
      - {id: v23_cane6_6, shape: cylinder, radius: 0.004228702, length: 0.06, position: [0.379077538, 0.092290089, 0.456510538], orientation: [0.603272546, 0.126872913, 0.787378879, 0]}
      - {id: v23_cane6_7, shape: cylinder, radius: 0.004032019, length: 0.06, position: [0.436706449, 0.08441011, 0.441966196], orientation: [0.627420539, 0.087332238, 0.773767761, 0]}
      - {id: v23_cane6_8, shape: cylinder, radius: 0.003835335, length: 0.06, position: [0.495244338, 0.08109442, 0.429661326], orientation: [0.633452688, 0.000737954, 0.773781072, 0]}
      - {id: v23_cane6_9, shape: cylinder, radius: 0.003638651, length: 0.06, position: [0.554234799, 0.077553128, 0.420186374], orientation: [0.663944135, 0.088191271, 0.742563456, 0]}
      - {id: v23_cane6_10, shape: cylinder, radius: 0.003441967, length: 0.06, position: [0.613248681, 0.072699489, 0.410985649], orientation: [0.637050053, 0.035067735, 0.77002434, 0]}
      - {id: v23_cane6_11, shape: cylinder, radius: 0.003245283, length: 0.06, position: [0.672069055, 0.066252412, 0.402128898], orientation: [0.668247499, 0.127365063, 0.732955265, 0]}
      - {id: v23_cane7_0, shape: cylinder, radius: 0.006862572, length: 0.06, position: [0.023647413, 0.412296793, 0.546537588], orientation: [0.741524987, -0.268684918, 0.614775657, 0]}
      - {id: v23_cane7_1, shape: cylinder, radius: 0.006405068, length: 0.06, position: [0.078066597, 0.43700373, 0.551708797], orientation: [0.732343837, -0.290226655, 0.615987819, 0]}
      - {id: v23_cane7_2, shape: cylinder, radius: 0.005947563, length: 0.06, position: [0.133537554, 0.459135633, 0.556177654], orientation: [0.733589441, -0.213088327, 0.645321545, 0]}
      - {id: v23_cane7_3, shape: cylinder, radius: 0.005490058, length: 0.06, position: [0.189197892, 0.480687064, 0.561455412], orientation: [0.741491174, -0.273598899, 0.612645478, 0]}
      - {id: v23_cane7_4, shape: cylinder, radius: 0.005032553, length: 0.06, position: [0.241717692, 0.509000871, 0.565541658], orientation: [0.719927038, -0.373684565, 0.584863152, 0]}
      - {id: v23_cane7_5, shape: cylinder, radius: 0.004575048, length: 0.06, position: [0.29325751, 0.539616424, 0.566395479], orientation: [0.704226819, -0.342550988, 0.621870894, 0]}
      - {id: v23_cane7_6, shape: cylinder, radius: 0.004117543, length: 0.06, position: [0.344462784, 0.570754206, 0.565221745], orientation: [0.696062032, -0.399000989, 0.596905233, 0]}
  - name: vine_24
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v24_trunk, shape: cylinder, radius: 0.03, length: 0.800664272, position: [-0.475463733, -0.149242498, 0.549745398], orientation: [0.697188813, -0.021306989, 0.716570842, 0]}
      - {id: v24_cordonL1, shape: cylinder, radius: 0.018, length: 0.125950893, position: [-0.088656788, -0.198741753, 0.543362083], orientation: [0.733387464, 0.664637679, -0.142827111, 0]}
      - {id: v24_cordonL2, shape: cylinder, radius: 0.018, length: 0.123125716, position: [-0.09760933, -0.32152799, 0.546430654], orientation: [0.697277878, 0.715097133, 0.049392821, 0]}
      - {id: v24_cordonL3, shape: cylinder, radius: 0.018, length: 0.123122158, position: [-0.08882751, -0.444314226, 0.544898513], orientation: [0.708067714, 0.704220528, 0.052091849, 0]}
      - {id: v24_cordonR1, shape: cylinder, radius: 0.018, length: 0.147827956, position: [-0.086906695, -0.064428828, 0.542471629], orientation: [0.725417885, -0.67998711, -0.106707178, 0]}
      - {id: v24_cordonR2, shape: cylinder, radius: 0.018, length: 0.145965937, position: [-0.099223398, 0.081410786, 0.543442079], orientation: [0.692880034, -0.721001126, -0.008639187, 0]}
      - {id: v24_cordonR3, shape: cylinder, radius: 0.018, length: 0.14802137, position: [-0.087608193, 0.2272504, 0.542610774], orientation: [0.716955069, -0.687114559, 0.117681828, 0]}
      - {id: v24_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.095463733, 0, 0.538593938], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v24_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.224536267, 0, 0.568593938], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v24_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.474536267, 0, 0.568593938], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v24_cane0_0, shape: cylinder, radius: 0.00448627, length: 0.06, position: [-0.025653587, -0.29567673, 0.517530557], orientation: [0.673429362, -0.046784397, 0.737769689, 0]}
      - {id: v24_cane0_1, shape: cylinder, radius: 0.004323133, length: 0.06, position: [0.033521517, -0.288102834, 0.512417904], orientation: [0.679177457, -0.13947108, 0.720600999, 0]}
      - {id: v24_cane0_2, shape: cylinder, radius: 0.004159996, length: 0.06, position: [0.09139401, -0.273673242, 0.506804399], orientation: [0.667202784, -0.218475703, 0.712115729, 0]}
      - {id: v24_cane0_3, shape: cylinder, radius: 0.003996859, length: 0.06, position: [0.148659537, -0.256605763, 0.501582168], orientation: [0.683961457, -0.202775137, 0.700770268, 0]}
      - {id: v24_cane0_4, shape: cylinder, radius: 0.003833721, length: 0.06, position: [0.206484186, -0.241826194, 0.495986794], orientation: [0.662525832, -0.162462766, 0.731208159, 0]}
      - {id: v24_cane0_5, shape: cylinder, radius: 0.003670584, length: 0.06, position: [0.264924965, -0.230647754, 0.488465786], orientation: [0.660082871, -0.119184352, 0.741677621, 0]}
      - {id: v24_cane0_6, shape: cylinder, radius: 0.003507447, length: 0.06, position: [0.323726772, -0.221861337, 0.480427685], orientation: [0.655989517, -0.103307639, 0.74766656, 0]}
      - {id: v24_cane0_7, shape: cylinder, radius: 0.00334431, length: 0.06, position: [0.382361915, -0.212580181, 0.471805409], orientation: [0.652666192, -0.133172534, 0.745849796, 0]}
      - {id: v24_cane0_8, shape: cylinder, radius: 0.003181173, length: 0.06, position: [0.440561928, -0.201353997, 0.462537028], orientation: [0.647729743, -0.154672323, 0.746004459, 0]}
      - {id: v24_cane0_9, shape: cylinder, radius: 0.003018036, length: 0.06, position: [0.498317471, -0.189155038, 0.451844963], orientation: [0.634227963, -0.162607338, 0.755852992, 0]}
      - {id: v24_cane0_10, shape: cylinder, radius: 0.002854899, length: 0.06, position: [0.556383446, -0.179079845, 0.440858822], orientation: [0.643935201, -0.100615331, 0.758435239, 0]}
      - {id: v24_cane0_11, shape: cylinder, radius: 0.002691762, length: 0.06, position: [0.61539682, -0.175207871, 0.431579521], orientation: [0.656271617, 0.00039139, 0.754524626, 0]}
      - {id: v24_cane1_0, shape: cylinder, radius: 0.006613264, length: 0.06, position: [-0.0279047, -0.039202085, 0.541791612], orientation: [0.695796425, -0.28300813, 0.660131603, 0]}
      - {id: v24_cane1_1, shape: cylinder, radius: 0.006424313, length: 0.06, position: [0.028646564, -0.019884715, 0.5390607], orientation: [0.685822224, -0.182321494, 0.704561388, 0]}
      - {id: v24_cane1_2, shape: cylinder, radius: 0.006235363, length: 0.06, position: [0.087029499, -0.006947179, 0.534703857], orientation: [0.676042779, -0.133993681, 0.724577018, 0]}
      - {id: v24_cane1_3, shape: cylinder, radius: 0.006046412, length: 0.06, position: [0.14500321, 0.007583507, 0.531594376], orientation: [0.700814867, -0.216309121, 0.67975649, 0]}
      - {id: v24_cane1_4, shape: cylinder, radius: 0.005857462, length: 0.06, position: [0.202530332, 0.024531469, 0.530302609], orientation: [0.698089588, -0.18747362, 0.691031525, 0]}
      - {id: v24_cane1_5, shape: cylinder, radius: 0.005668512, length: 0.06, position: [0.260751448, 0.038864789, 0.528617732], orientation: [0.696124734, -0.15516656, 0.700951991, 0]}
      - {id: v24_cane1_6, shape: cylinder, radius: 0.005479561, length: 0.06, position: [0.318981345, 0.053169504, 0.528412837], orientation: [0.715538556, -0.182235649, 0.674384714, 0]}
      - {id: v24_cane1_7, shape: cylinder, radius: 0.005290611, length: 0.06, position: [0.37750496, 0.065760038, 0.527444134], orientation: [0.686920318, -0.115654757, 0.717470873, 0]}
      - {id: v24_cane1_8, shape: cylinder, radius: 0.005101661, length: 0.06, position: [0.437056063, 0.071129045, 0.524853591], orientation: [0.696394116, -0.014414032, 0.717514788, 0]}
      - {id: v24_cane1_9, shape: cylinder, radius: 0.00491271, length: 0.06, position: [0.497012468, 0.070732395, 0.523287848], orientation: [0.699242106, 0.023809605, 0.714488335, 0]}
      - {id: v24_cane1_10, shape: cylinder, radius: 0.00472376, length: 0.06, position: [0.556522119, 0.064487722, 0.52312091], orientation: [0.712936309, 0.122632564, 0.690422388, 0]}
      - {id: v24_cane1_11, shape: cylinder, radius: 0.004534809, length: 0.06, position: [0.616021924, 0.057862427, 0.523971535], orientation: [0.711265702, 0.032325989, 0.702179558, 0]}
      - {id: v24_cane1_12, shape: cylinder, radius: 0.004345859, length: 0.06, position: [0.675878464, 0.058235789, 0.526194533], orientation: [0.728801112, -0.040086477, 0.683551032, 0]}
      - {id: v24_cane1_13, shape: cylinder, radius: 0.004156909, length: 0.06, position: [0.735343953, 0.064982577, 0.528674465], orientation: [0.714269658, -0.116526573, 0.690101741, 0]}
      - {id: v24_cane1_14, shape: cylinder, radius: 0.003967958, length: 0.06, position: [0.794617185, 0.073363961, 0.531844085], orientation: [0.736644998, -0.076642518, 0.671922667, 0]}
      - {id: v24_cane2_0, shape: cylinder, radius: 0.004297803, length: 0.06, position: [-0.027308223, 0.056049286, 0.541134299], orientation: [0.726618403, 0.234421084, 0.645811468, 0]}
      - {id: v24_cane2_1, shape: cylinder, radius: 0.004165563, length: 0.06, position: [0.027770594, 0.032747263, 0.544812337], orientation: [0.730291942, 0.298555093, 0.614441645, 0]}
      - {id: v24_cane2_2, shape: cylinder, radius: 0.004033323, length: 0.06, position: [0.079881417, 0.003543327, 0.549193171], orientation: [0.734634321, 0.365760043, 0.57142979, 0]}
      - {id: v24_cane2_3, shape: cylinder, radius: 0.003901082, length: 0.06, position: [0.131626146, -0.026488247, 0.552687077], orientation: [0.720100115, 0.321936276, 0.614664834, 0]}
      - {id: v24_cane2_4, shape: cylinder, radius: 0.003768842, length: 0.06, position: [0.18364462, -0.05625239, 0.553202216], orientation: [0.700029629, 0.377473605, 0.606194849, 0]}
      - {id: v24_cane2_5, shape: cylinder, radius: 0.003636602, length: 0.06, position: [0.233624996, -0.089359272, 0.551522794], orientation: [0.694239261, 0.414178037, 0.588632654, 0]}
      - {id: v24_cane2_6, shape: cylinder, radius: 0.003504362, length: 0.06, position: [0.283292618, -0.122632716, 0.547142991], orientation: [0.667109532, 0.400262237, 0.628295323, 0]}
      - {id: v24_cane2_7, shape: cylinder, radius: 0.003372122, length: 0.06, position: [0.334940897, -0.151722535, 0.538651701], orientation: [0.642995627, 0.338745016, 0.686883132, 0]}
      - {id: v24_cane2_8, shape: cylinder, radius: 0.003239882, length: 0.06, position: [0.388484626, -0.177323953, 0.530059016], orientation: [0.665841727, 0.313706272, 0.676936606, 0]}
      - {id: v24_cane2_9, shape: cylinder, radius: 0.003107642, length: 0.06, position: [0.442829515, -0.201993936, 0.523949359], orientation: [0.674408758, 0.299948141, 0.674688032, 0]}
      - {id: v24_cane2_10, shape: cylinder, radius: 0.002975402, length: 0.06, position: [0.496170901, -0.228796832, 0.518628664], orientation: [0.675643828, 0.361769438, 0.642361496, 0]}
      - {id: v24_cane2_11, shape: cylinder, radius: 0.002843162, length: 0.06, position: [0.549894004, -0.254075837, 0.51143277], orientation: [0.650825517, 0.271792442, 0.708911147, 0]}
      - {id: v24_cane2_12, shape: cylinder, radius: 0.002710922, length: 0.06, position: [0.603777622, -0.27821008, 0.501306886], orientation: [0.638483682, 0.352942351, 0.68393734, 0]}
      - {id: v24_cane2_13, shape: cylinder, radius: 0.002578682, length: 0.06, position: [0.656634312, -0.304159978, 0.489851169], orientation: [0.63356923, 0.326957748, 0.70120515, 0]}
      - {id: v24_cane3_0, shape: cylinder, radius: 0.004638037, length: 0.06, position: [-0.026437645, 0.108922993, 0.530589339], orientation: [0.705754309, 0.179030649, 0.685462531, 0]}
      - {id: v24_cane3_1, shape: cylinder, radius: 0.004373007, length: 0.06, position: [0.031347067, 0.092997134, 0.532293084], orientation: [0.728221544, 0.190984918, 0.65819309, 0]}
      - {id: v24_cane3_2, shape: cylinder, radius: 0.004107976, length: 0.06, position: [0.089744017, 0.080098409, 0.535023063], orientation: [0.717769479, 0.105743451, 0.688204401, 0]}
      - {id: v24_cane3_3, shape: cylinder, radius: 0.003842945, length: 0.06, position: [0.149290558, 0.073399825, 0.53498632], orientation: [0.695840919, 0.051367555, 0.716356608, 0]}
      - {id: v24_cane3_4, shape: cylinder, radius: 0.003577915, length: 0.06, position: [0.208733488, 0.066605289, 0.531572457], orientation: [0.677427264, 0.114401373, 0.72663927, 0]}
      - {id: v24_cane3_5, shape: cylinder, radius: 0.003312884, length: 0.06, position: [0.267264132, 0.054626478, 0.526756725], orientation: [0.678844685, 0.179935482, 0.711894034, 0]}
      - {id: v24_cane3_6, shape: cylinder, radius: 0.003047853, length: 0.06, position: [0.325752383, 0.043967472, 0.520034659], orientation: [0.653556009, 0.08492289, 0.752098827, 0]}
      - {id: v24_cane3_7, shape: cylinder, radius: 0.002782822, length: 0.06, position: [0.384158073, 0.033924222, 0.511309516], orientation: [0.653793167, 0.17113306, 0.737067141, 0]}
      - {id: v24_cane4_0, shape: cylinder, radius: 0.006412345, length: 0.06, position: [-0.025791618, 0.125286046, 0.519209357], orientation: [0.672325611, -0.083252787, 0.735559138, 0]}
      - {id: v24_cane4_1, shape: cylinder, radius: 0.006179169, length: 0.06, position: [0.033122563, 0.133366737, 0.511576576], orientation: [0.648664209, -0.121334275, 0.751340627, 0]}
      - {id: v24_cane4_2, shape: cylinder, radius: 0.005945992, length: 0.06, position: [0.091607022, 0.140853121, 0.500719839], orientation: [0.631101523, -0.072995986, 0.772258023, 0]}
      - {id: v24_cane4_3, shape: cylinder, radius: 0.005712816, length: 0.06, position: [0.149586991, 0.14603251, 0.486351717], orientation: [0.601865574, -0.066884157, 0.795791644, 0]}
      - {id: v24_cane4_4, shape: cylinder, radius: 0.00547964, length: 0.06, position: [0.206642068, 0.148053564, 0.468188588], orientation: [0.578825551, 0.011352366, 0.815372372, 0]}
      - {id: v24_cane4_5, shape: cylinder, radius: 0.005246464, length: 0.06, position: [0.262886465, 0.151649355, 0.448084657], orientation: [0.574365266, -0.115781527, 0.810369779, 0]}
      - {id: v24_cane4_6, shape: cylinder, radius: 0.005013288, length: 0.06, position: [0.317482596, 0.162800532, 0.426153616], orientation: [0.551894186, -0.216258961, 0.80538492, 0]}
      - {id: v24_cane4_7, shape: cylinder, radius: 0.004780112, length: 0.06, position: [0.370303036, 0.180004129, 0.403692777], orientation: [0.566626408, -0.295387839, 0.769207734, 0]}
      - {id: v24_cane4_8, shape: cylinder, radius: 0.004546935, length: 0.06, position: [0.422230817, 0.199956017, 0.381236143], orientation: [0.551957679, -0.299220263, 0.778337944, 0]}
      - {id: v24_cane4_9, shape: cylinder, radius: 0.004313759, length: 0.06, position: [0.474159456, 0.220606511, 0.359480698], orientation: [0.57684658, -0.310338966, 0.755604228, 0]}
      - {id: v24_cane4_10, shape: cylinder, radius: 0.004080583, length: 0.06, position: [0.525634471, 0.243405157, 0.338798603], orientation: [0.567931718, -0.353844423, 0.743133694, 0]}
      - {id: v24_cane4_11, shape: cylinder, radius: 0.003847407, length: 0.06, position: [0.577301975, 0.266206756, 0.318636643], orientation: [0.584312329, -0.30645796, 0.751440364, 0]}
      - {id: v24_cane5_0, shape: cylinder, radius: 0.004258815, length: 0.06, position: [-0.025944028, 0.122862005, 0.561853028], orientation: [0.763774159, 0.041267716, 0.644163031, 0]}
      - {id: v24_cane5_1, shape: cylinder, radius: 0.003974894, length: 0.06, position: [0.033229978, 0.120794259, 0.571391841], orientation: [0.758702345, 0.003879271, 0.651425899, 0]}
      - {id: v24_cane5_2, shape: cylinder, radius: 0.003690973, length: 0.06, position: [0.092132514, 0.123520287, 0.581939216], orientation: [0.77470016, -0.062446096, 0.629237751, 0]}
      - {id: v24_cane5_3, shape: cylinder, radius: 0.003407052, length: 0.06, position: [0.150290542, 0.128969715, 0.595547366], orientation: [0.791607325, -0.05362103, 0.608672841, 0]}
      - {id: v24_cane5_4, shape: cylinder, radius: 0.003123131, length: 0.06, position: [0.208504698, 0.13345221, 0.609270225], orientation: [0.775933087, -0.041577622, 0.629443521, 0]}
      - {id: v24_cane5_5, shape: cylinder, radius: 0.00283921, length: 0.06, position: [0.26740883, 0.136547995, 0.620138801], orientation: [0.760967009, -0.025408423, 0.648292853, 0]}
      - {id: v24_cane5_6, shape: cylinder, radius: 0.002555289, length: 0.06, position: [0.3262567, 0.136275519, 0.631401965], orientation: [0.780159344, 0.030604316, 0.624831797, 0]}
      - {id: v24_cane6_0, shape: cylinder, radius: 0.00613483, length: 0.06, position: [-0.027188206, 0.135888911, 0.551001067], orientation: [0.808706219, 0.080112266, 0.582731737, 0]}
      - {id: v24_cane6_1, shape: cylinder, radius: 0.005930335, length: 0.06, position: [0.030221122, 0.13062129, 0.567263959], orientation: [0.785520498, 0.029288094, 0.61814218, 0]}
      - {id: v24_cane6_2, shape: cylinder, radius: 0.005725841, length: 0.06, position: [0.088330193, 0.132422459, 0.581379563], orientation: [0.786268157, -0.067439937, 0.614193976, 0]}
      - {id: v24_cane6_3, shape: cylinder, radius: 0.005521347, length: 0.06, position: [0.145933037, 0.141703031, 0.595050155], orientation: [0.780785239, -0.130189886, 0.611085104, 0]}
      - {id: v24_cane6_4, shape: cylinder, radius: 0.005316853, length: 0.06, position: [0.202389029, 0.156637323, 0.608520955], orientation: [0.784147777, -0.187789244, 0.591479047, 0]}
      - {id: v24_cane6_5, shape: cylinder, radius: 0.005112358, length: 0.06, position: [0.257591044, 0.175793923, 0.622059249], orientation: [0.781505272, -0.220116437, 0.583779293, 0]}
      - {id: v24_cane6_6, shape: cylinder, radius: 0.004907864, length: 0.06, position: [0.312754299, 0.194618518, 0.636149364], orientation: [0.789990354, -0.179395966, 0.586286899, 0]}
      - {id: v24_cane6_7, shape: cylinder, radius: 0.00470337, length: 0.06, position: [0.367147527, 0.214388634, 0.6516758], orientation: [0.79667382, -0.235706077, 0.556555001, 0]}
      - {id: v24_cane6_8, shape: cylinder, radius: 0.004498875, length: 0.06, position: [0.421621497, 0.234736288, 0.666143052], orientation: [0.778737238, -0.19434886, 0.596487078, 0]}
      - {id: v24_cane6_9, shape: cylinder, radius: 0.004294381, length: 0.06, position: [0.478043045, 0.250801808, 0.678532762], orientation: [0.774637647, -0.150279269, 0.614290369, 0]}
      - {id: v24_cane6_10, shape: cylinder, radius: 0.004089887, length: 0.06, position: [0.535760801, 0.263924699, 0.687947107], orientation: [0.746218653, -0.137095023, 0.651431253, 0]}
      - {id: v24_cane6_11, shape: cylinder, radius: 0.003885392, length: 0.06, position: [0.594002947, 0.275224379, 0.696646502], orientation: [0.766907838, -0.112171417, 0.631878106, 0]}
      - {id: v24_cane6_12, shape: cylinder, radius: 0.003680898, length: 0.06, position: [0.651884826, 0.286291893, 0.707877893], orientation: [0.773978178, -0.12717855, 0.620309114, 0]}
      - {id: v24_cane7_0, shape: cylinder, radius: 0.006455126, length: 0.06, position: [-0.026307182, 0.172909237, 0.527630173], orientation: [0.760193427, 0.116121168, 0.639235347, 0]}
      - {id: v24_cane7_1, shape: cylinder, radius: 0.006132369, length: 0.06, position: [0.032286661, 0.162401548, 0.53481161], orientation: [0.736068316, 0.117996653, 0.66654349, 0]}
      - {id: v24_cane7_2, shape: cylinder, radius: 0.005809613, length: 0.06, position: [0.091623079, 0.15478534, 0.53782763], orientation: [0.713071131, 0.056212074, 0.698834576, 0]}
      - {id: v24_cane7_3, shape: cylinder, radius: 0.005486857, length: 0.06, position: [0.15130709, 0.14987164, 0.540898473], orientation: [0.736688719, 0.056756393, 0.673846008, 0]}
      - {id: v24_cane7_4, shape: cylinder, radius: 0.0051641, length: 0.06, position: [0.211000081, 0.148741777, 0.54535951], orientation: [0.729136717, -0.031517763, 0.683641923, 0]}
      - {id: v24_cane7_5, shape: cylinder, radius: 0.004841344, length: 0.06, position: [0.270536979, 0.154815875, 0.547556737], orientation: [0.710619519, -0.110121098, 0.694905204, 0]}
      - {id: v24_cane7_6, shape: cylinder, radius: 0.004518588, length: 0.06, position: [0.329763931, 0.164315252, 0.548787896], orientation: [0.718010596, -0.111514713, 0.68704094, 0]}
      - {id: v24_cane7_7, shape: cylinder, radius: 0.004195832, length: 0.06, position: [0.38925993, 0.169938247, 0.552054494], orientation: [0.734100862, -0.018591229, 0.678785894, 0]}
      - {id: v24_cane7_8, shape: cylinder, radius: 0.003873075, length: 0.06, position: [0.449091969, 0.169349706, 0.555789747], orientation: [0.723429437, 0.032424507, 0.689636499, 0]}
  - name: vine_25
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v25_trunk, shape: cylinder, radius: 0.03, length: 0.800629224, position: [-0.425166724, 0.126195848, 0.565920431], orientation: [0.700725358, -0.025211119, 0.712985535, 0]}
      - {id: v25_cordonL1, shape: cylinder, radius: 0.018, length: 0.128511487, position: [-0.034693116, 0.0768097, 0.557323215], orientation: [0.699336765, 0.706889231, -0.105998603, 0]}
      - {id: v25_cordonL2, shape: cylinder, radius: 0.018, length: 0.12732391, position: [-0.041005719, -0.050250539, 0.553381124], orientation: [0.692870041, 0.720141641, 0.036429705, 0]}
      - {id: v25_cordonL3, shape: cylinder, radius: 0.018, length: 0.127837238, position: [-0.030776098, -0.177310778, 0.551383649], orientation: [0.710088679, 0.699857637, 0.07728749, 0]}
      - {id: v25_cordonR1, shape: cylinder, radius: 0.018, length: 0.14426357, position: [-0.031465527, 0.212132106, 0.561758636], orientation: [0.721810504, -0.689442273, -0.06048924, 0]}
      - {id: v25_cordonR2, shape: cylinder, radius: 0.018, length: 0.144149542, position: [-0.042751672, 0.355716677, 0.560818935], orientation: [0.687352928, -0.724577304, -0.0503357, 0]}
      - {id: v25_cordonR3, shape: cylinder, radius: 0.018, length: 0.144872932, position: [-0.03894354, 0.499301249, 0.552904985], orientation: [0.687591134, -0.720709528, 0.088296139, 0]}
      - {id: v25_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.045166724, 0, 0.5587276], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v25_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.274833276, 0, 0.5887276], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v25_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.524833276, 0, 0.5887276], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v25_cane0_0, shape: cylinder, radius: 0.00466063, length: 0.06, position: [0.022253894, -0.179417752, 0.531997672], orientation: [0.596795383, 0.239636569, 0.765773848, 0]}
      - {id: v25_cane0_1, shape: cylinder, radius: 0.004474205, length: 0.06, position: [0.07672723, -0.198749875, 0.516117704], orientation: [0.61576711, 0.290999714, 0.732222666, 0]}
      - {id: v25_cane0_2, shape: cylinder, radius: 0.00428778, length: 0.06, position: [0.131588652, -0.218185108, 0.501707895], orientation: [0.616982473, 0.234581199, 0.751201897, 0]}
      - {id: v25_cane0_3, shape: cylinder, radius: 0.004101354, length: 0.06, position: [0.187218269, -0.236341104, 0.488524889], orientation: [0.632151779, 0.249730308, 0.733497718, 0]}
      - {id: v25_cane0_4, shape: cylinder, radius: 0.003914929, length: 0.06, position: [0.243716828, -0.251238291, 0.475562063], orientation: [0.619949212, 0.145849008, 0.770967601, 0]}
      - {id: v25_cane0_5, shape: cylinder, radius: 0.003728504, length: 0.06, position: [0.301576462, -0.26093435, 0.463129491], orientation: [0.639103623, 0.111377897, 0.761013484, 0]}
      - {id: v25_cane0_6, shape: cylinder, radius: 0.003542079, length: 0.06, position: [0.359937663, -0.27149712, 0.454639001], orientation: [0.670849009, 0.156315576, 0.724932444, 0]}
      - {id: v25_cane0_7, shape: cylinder, radius: 0.003355654, length: 0.06, position: [0.41754653, -0.285779299, 0.44635837], orientation: [0.641834161, 0.207486884, 0.738239868, 0]}
      - {id: v25_cane0_8, shape: cylinder, radius: 0.003169228, length: 0.06, position: [0.474880149, -0.297725899, 0.434081957], orientation: [0.619226964, 0.106484099, 0.777958291, 0]}
      - {id: v25_cane0_9, shape: cylinder, radius: 0.002982803, length: 0.06, position: [0.531529985, -0.309521328, 0.418799074], orientation: [0.601534083, 0.217199086, 0.768753084, 0]}
      - {id: v25_cane0_10, shape: cylinder, radius: 0.002796378, length: 0.06, position: [0.587747766, -0.322370408, 0.402493998], orientation: [0.605314364, 0.137942677, 0.783942816, 0]}
      - {id: v25_cane1_0, shape: cylinder, radius: 0.006737803, length: 0.06, position: [0.024054429, 0.011663006, 0.551499984], orientation: [0.627792127, 0.063761783, 0.775765094, 0]}
      - {id: v25_cane1_1, shape: cylinder, radius: 0.006352785, length: 0.06, position: [0.082812995, 0.008246668, 0.539998396], orientation: [0.643571213, 0.026274962, 0.764935108, 0]}
      - {id: v25_cane1_2, shape: cylinder, radius: 0.005967768, length: 0.06, position: [0.141688265, 0.006627954, 0.528610425], orientation: [0.629298483, 0.015999978, 0.776998983, 0]}
      - {id: v25_cane1_3, shape: cylinder, radius: 0.005582751, length: 0.06, position: [0.200555343, 0.006297992, 0.51708465], orientation: [0.64178436, -0.007119828, 0.7668521, 0]}
      - {id: v25_cane1_4, shape: cylinder, radius: 0.005197733, length: 0.06, position: [0.259768909, 0.007703423, 0.507607429], orientation: [0.6558652, -0.02874744, 0.754330447, 0]}
      - {id: v25_cane1_5, shape: cylinder, radius: 0.004812716, length: 0.06, position: [0.319339509, 0.010154266, 0.5011652], orientation: [0.68005173, -0.032340118, 0.732450518, 0]}
      - {id: v25_cane1_6, shape: cylinder, radius: 0.004427699, length: 0.06, position: [0.378658749, 0.015168924, 0.494436174], orientation: [0.65221101, -0.094424451, 0.752133513, 0]}
      - {id: v25_cane1_7, shape: cylinder, radius: 0.004042682, length: 0.06, position: [0.436839911, 0.024703478, 0.483678566], orientation: [0.628750622, -0.154790409, 0.762045002, 0]}
      - {id: v25_cane2_0, shape: cylinder, radius: 0.006461103, length: 0.06, position: [0.02408655, 0.031832989, 0.548373299], orientation: [0.644097748, 0.110243173, 0.756957418, 0]}
      - {id: v25_cane2_1, shape: cylinder, radius: 0.006138048, length: 0.06, position: [0.082675659, 0.026275438, 0.537122841], orientation: [0.630579459, 0.034283508, 0.775367131, 0]}
      - {id: v25_cane2_2, shape: cylinder, radius: 0.005814993, length: 0.06, position: [0.140341265, 0.020091864, 0.52240474], orientation: [0.597551552, 0.136291301, 0.79016253, 0]}
      - {id: v25_cane2_3, shape: cylinder, radius: 0.005491937, length: 0.06, position: [0.196275326, 0.008797255, 0.503983057], orientation: [0.579572339, 0.184277974, 0.793812026, 0]}
      - {id: v25_cane2_4, shape: cylinder, radius: 0.005168882, length: 0.06, position: [0.251645782, -0.005146664, 0.485637181], orientation: [0.598607808, 0.209813875, 0.773076212, 0]}
      - {id: v25_cane2_5, shape: cylinder, radius: 0.004845827, length: 0.06, position: [0.306953863, -0.020378779, 0.468070124], orientation: [0.590664374, 0.217166246, 0.777145043, 0]}
      - {id: v25_cane2_6, shape: cylinder, radius: 0.004522772, length: 0.06, position: [0.36109096, -0.038424756, 0.449752172], orientation: [0.588061558, 0.293326295, 0.753752804, 0]}
      - {id: v25_cane2_7, shape: cylinder, radius: 0.004199717, length: 0.06, position: [0.414692691, -0.058069755, 0.43132278], orientation: [0.589090044, 0.262986504, 0.764075271, 0]}
      - {id: v25_cane2_8, shape: cylinder, radius: 0.003876662, length: 0.06, position: [0.467948411, -0.079447985, 0.414083059], orientation: [0.604685238, 0.333034591, 0.723494108, 0]}
      - {id: v25_cane3_0, shape: cylinder, radius: 0.004234551, length: 0.06, position: [0.02308179, 0.3013033, 0.568668287], orientation: [0.761183619, 0.195013963, 0.618521667, 0]}
      - {id: v25_cane3_1, shape: cylinder, radius: 0.004104257, length: 0.06, position: [0.080068477, 0.286794503, 0.579969249], orientation: [0.780351754, 0.119653547, 0.613786746, 0]}
      - {id: v25_cane3_2, shape: cylinder, radius: 0.003973963, length: 0.06, position: [0.136952997, 0.271696641, 0.590703527], orientation: [0.754954154, 0.209627522, 0.62136988, 0]}
      - {id: v25_cane3_3, shape: cylinder, radius: 0.00384367, length: 0.06, position: [0.1929967, 0.253197766, 0.601278777], orientation: [0.778651648, 0.192711871, 0.597129589, 0]}
      - {id: v25_cane3_4, shape: cylinder, radius: 0.003713376, length: 0.06, position: [0.248202496, 0.233028327, 0.613094236], orientation: [0.768521911, 0.242155623, 0.592228609, 0]}
      - {id: v25_cane3_5, shape: cylinder, radius: 0.003583082, length: 0.06, position: [0.301428935, 0.208068277, 0.624694958], orientation: [0.776350074, 0.296127926, 0.556407058, 0]}
      - {id: v25_cane3_6, shape: cylinder, radius: 0.003452788, length: 0.06, position: [0.354324331, 0.182524187, 0.636702267], orientation: [0.772918101, 0.253372103, 0.581721743, 0]}
      - {id: v25_cane3_7, shape: cylinder, radius: 0.003322494, length: 0.06, position: [0.406493022, 0.156058462, 0.649535731], orientation: [0.785167921, 0.312365705, 0.534732646, 0]}
      - {id: v25_cane3_8, shape: cylinder, radius: 0.0031922, length: 0.06, position: [0.458002722, 0.128365358, 0.662764059], orientation: [0.777163744, 0.278309689, 0.564411404, 0]}
      - {id: v25_cane3_9, shape: cylinder, radius: 0.003061906, length: 0.06, position: [0.511890896, 0.104424253, 0.673442423], orientation: [0.757620778, 0.241184282, 0.606498886, 0]}
      - {id: v25_cane3_10, shape: cylinder, radius: 0.002931612, length: 0.06, position: [0.56608915, 0.080579134, 0.682880735], orientation: [0.763751237, 0.281102559, 0.581089838, 0]}
      - {id: v25_cane3_11, shape: cylinder, radius: 0.002801318, length: 0.06, position: [0.619921718, 0.056499463, 0.693756756], orientation: [0.773272952, 0.24135775, 0.586340668, 0]}
      - {id: v25_cane3_12, shape: cylinder, radius: 0.002671025, length: 0.06, position: [0.675241115, 0.037231414, 0.706297559], orientation: [0.781704763, 0.172058232, 0.599444433, 0]}
      - {id: v25_cane3_13, shape: cylinder, radius: 0.002540731, length: 0.06, position: [0.731867688, 0.022939859, 0.719918267], orientation: [0.784824477, 0.132123611, 0.605469976, 0]}
      - {id: v25_cane4_0, shape: cylinder, radius: 0.005528516, length: 0.06, position: [0.024432817, 0.329073156, 0.573027221], orientation: [0.672407273, -0.097955997, 0.733670963, 0]}
      - {id: v25_cane4_1, shape: cylinder, radius: 0.005307375, length: 0.06, position: [0.083703007, 0.3367267, 0.567715634], orientation: [0.677747754, -0.091026114, 0.729638423, 0]}
      - {id: v25_cane4_2, shape: cylinder, radius: 0.005086235, length: 0.06, position: [0.143279495, 0.340414934, 0.562901173], orientation: [0.678540313, 0.000327442, 0.734563092, 0]}
      - {id: v25_cane4_3, shape: cylinder, radius: 0.004865094, length: 0.06, position: [0.203146826, 0.339002149, 0.559934072], orientation: [0.700093832, 0.033315876, 0.713273215, 0]}
      - {id: v25_cane4_4, shape: cylinder, radius: 0.004643953, length: 0.06, position: [0.262950633, 0.334770439, 0.560531276], orientation: [0.720986836, 0.065471725, 0.68984885, 0]}
      - {id: v25_cane4_5, shape: cylinder, radius: 0.004422813, length: 0.06, position: [0.322736409, 0.330906977, 0.563245673], orientation: [0.724857186, 0.023710579, 0.688491008, 0]}
      - {id: v25_cane4_6, shape: cylinder, radius: 0.004201672, length: 0.06, position: [0.382514271, 0.328478651, 0.567591474], orientation: [0.739602645, 0.031483538, 0.672307009, 0]}
      - {id: v25_cane4_7, shape: cylinder, radius: 0.003980532, length: 0.06, position: [0.442339018, 0.32687606, 0.571145024], orientation: [0.7156911, 0.004784951, 0.698400568, 0]}
      - {id: v25_cane4_8, shape: cylinder, radius: 0.003759391, length: 0.06, position: [0.502302751, 0.327657868, 0.572666019], orientation: [0.71633524, -0.022970642, 0.69737807, 0]}
      - {id: v25_cane4_9, shape: cylinder, radius: 0.00353825, length: 0.06, position: [0.562091481, 0.325453968, 0.572525854], orientation: [0.696080261, 0.076408354, 0.713886569, 0]}
      - {id: v25_cane4_10, shape: cylinder, radius: 0.00331711, length: 0.06, position: [0.62107128, 0.315514672, 0.569623339], orientation: [0.683444966, 0.164561285, 0.711212037, 0]}
      - {id: v25_cane5_0, shape: cylinder, radius: 0.00494263, length: 0.06, position: [0.023979698, 0.403888034, 0.561947507], orientation: [0.639005481, 0.11731935, 0.760202714, 0]}
      - {id: v25_cane5_1, shape: cylinder, radius: 0.004744925, length: 0.06, position: [0.082426523, 0.39370165, 0.553425703], orientation: [0.670553448, 0.141383732, 0.728264179, 0]}
      - {id: v25_cane5_2, shape: cylinder, radius: 0.00454722, length: 0.06, position: [0.140149609, 0.37850713, 0.549068806], orientation: [0.69118965, 0.229223138, 0.685356565, 0]}
      - {id: v25_cane5_3, shape: cylinder, radius: 0.004349515, length: 0.06, position: [0.197133844, 0.359865609, 0.546848201], orientation: [0.696596567, 0.218570347, 0.683359515, 0]}
      - {id: v25_cane5_4, shape: cylinder, radius: 0.004151809, length: 0.06, position: [0.254957211, 0.344192753, 0.546966449], orientation: [0.71883519, 0.151577045, 0.678454398, 0]}
      - {id: v25_cane5_5, shape: cylinder, radius: 0.003954104, length: 0.06, position: [0.312613964, 0.328292448, 0.550432808], orientation: [0.735560065, 0.212146058, 0.643385919, 0]}
      - {id: v25_cane5_6, shape: cylinder, radius: 0.003756399, length: 0.06, position: [0.368892138, 0.307885195, 0.553633717], orientation: [0.715751272, 0.257176921, 0.649276635, 0]}
      - {id: v25_cane5_7, shape: cylinder, radius: 0.003558694, length: 0.06, position: [0.423777532, 0.283770277, 0.554154773], orientation: [0.704545513, 0.309193092, 0.638760716, 0]}
      - {id: v25_cane5_8, shape: cylinder, radius: 0.003360989, length: 0.06, position: [0.476773548, 0.255858239, 0.551926291], orientation: [0.68298921, 0.36217267, 0.634315927, 0]}
      - {id: v25_cane5_9, shape: cylinder, radius: 0.003163283, length: 0.06, position: [0.528017613, 0.224944494, 0.547886646], orientation: [0.682787171, 0.392317052, 0.616351369, 0]}
      - {id: v25_cane5_10, shape: cylinder, radius: 0.002965578, length: 0.06, position: [0.579888866, 0.195217688, 0.543651708], orientation: [0.680602212, 0.334376989, 0.65189927, 0]}
      - {id: v25_cane6_0, shape: cylinder, radius: 0.00694383, length: 0.06, position: [0.024825934, 0.46249315, 0.573882823], orientation: [0.699511624, -0.004096109, 0.714609481, 0]}
      - {id: v25_cane6_1, shape: cylinder, radius: 0.00654704, length: 0.06, position: [0.08469289, 0.46067907, 0.571349152], orientation: [0.684438197, 0.048360769, 0.727465182, 0]}
      - {id: v25_cane6_2, shape: cylinder, radius: 0.00615025, length: 0.06, position: [0.144153141, 0.455493578, 0.565657206], orientation: [0.66081661, 0.080695455, 0.746196791, 0]}
      - {id: v25_cane6_3, shape: cylinder, radius: 0.005753459, length: 0.06, position: [0.203351251, 0.448158273, 0.559405304], orientation: [0.67758619, 0.101729032, 0.72837364, 0]}
      - {id: v25_cane6_4, shape: cylinder, radius: 0.005356669, length: 0.06, position: [0.262474876, 0.43939854, 0.554179153], orientation: [0.673627809, 0.114403475, 0.730162598, 0]}
      - {id: v25_cane6_5, shape: cylinder, radius: 0.004959879, length: 0.06, position: [0.321845839, 0.432503751, 0.549601792], orientation: [0.685518952, 0.055210413, 0.725958385, 0]}
      - {id: v25_cane6_6, shape: cylinder, radius: 0.004563089, length: 0.06, position: [0.381332711, 0.425529994, 0.548116302], orientation: [0.71084851, 0.110264706, 0.694648178, 0]}
      - {id: v25_cane6_7, shape: cylinder, radius: 0.004166298, length: 0.06, position: [0.440149912, 0.414018956, 0.549700855], orientation: [0.721875066, 0.157186672, 0.673935264, 0]}
      - {id: v25_cane7_0, shape: cylinder, radius: 0.005820609, length: 0.06, position: [0.023461655, 0.498095602, 0.544157507], orientation: [0.659280311, -0.203880329, 0.723728045, 0]}
      - {id: v25_cane7_1, shape: cylinder, radius: 0.005561915, length: 0.06, position: [0.081427993, 0.510430124, 0.535648062], orientation: [0.650788277, -0.109345979, 0.751344179, 0]}
      - {id: v25_cane7_2, shape: cylinder, radius: 0.005303221, length: 0.06, position: [0.139688345, 0.521826377, 0.527494911], orientation: [0.663768609, -0.178942598, 0.726216759, 0]}
      - {id: v25_cane7_3, shape: cylinder, radius: 0.005044527, length: 0.06, position: [0.196563859, 0.539329302, 0.520620451], orientation: [0.666960952, -0.259293943, 0.698519677, 0]}
      - {id: v25_cane7_4, shape: cylinder, radius: 0.004785834, length: 0.06, position: [0.251648466, 0.5619832, 0.513685205], orientation: [0.663005007, -0.308634225, 0.682033192, 0]}
      - {id: v25_cane7_5, shape: cylinder, radius: 0.00452714, length: 0.06, position: [0.305879476, 0.586545889, 0.506226807], orientation: [0.660392111, -0.310046277, 0.683925117, 0]}
      - {id: v25_cane7_6, shape: cylinder, radius: 0.004268446, length: 0.06, position: [0.359611616, 0.611275037, 0.496406372], orientation: [0.632620218, -0.32784338, 0.701648329, 0]}
      - {id: v25_cane7_7, shape: cylinder, radius: 0.004009753, length: 0.06, position: [0.413807106, 0.63493561, 0.486614018], orientation: [0.660746359, -0.282926318, 0.695245962, 0]}
      - {id: v25_cane7_8, shape: cylinder, radius: 0.003751059, length: 0.06, position: [0.468994711, 0.657248387, 0.479101331], orientation: [0.661968884, -0.279374276, 0.695519382, 0]}
      - {id: v25_cane7_9, shape: cylinder, radius: 0.003492365, length: 0.06, position: [0.522352248, 0.682995005, 0.470578032], orientation: [0.647875149, -0.37688315, 0.661979519, 0]}
  - name: vine_26
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v26_trunk, shape: cylinder, radius: 0.03, length: 0.801459811, position: [-0.48403058, 0.060148456, 0.542512923], orientation: [0.71654387, 0.037690915, 0.696522991, 0]}
      - {id: v26_cordonL1, shape: cylinder, radius: 0.018, length: 0.137128857, position: [-0.094195615, -0.029128157, 0.558153241], orientation: [0.73180126, 0.673948286, -0.101294736, 0]}
      - {id: v26_cordonL2, shape: cylinder, radius: 0.018, length: 0.135742708, position: [-0.1072896, -0.16439102, 0.558133884], orientation: [0.681147174, 0.731460899, -0.031677762, 0]}
      - {id: v26_cordonL3, shape: cylinder, radius: 0.018, length: 0.138405971, position: [-0.096261761, -0.299653884, 0.55774199], orientation: [0.729735278, 0.669619997, 0.138186412, 0]}
      - {id: v26_cordonR1, shape: cylinder, radius: 0.018, length: 0.130751919, position: [-0.096504779, 0.102641231, 0.551105051], orientation: [0.695241698, -0.705555572, -0.137223596, 0]}
      - {id: v26_cordonR2, shape: cylinder, radius: 0.018, length: 0.128324697, position: [-0.107490688, 0.230917141, 0.54988584], orientation: [0.712357156, -0.701628259, 0.01628095, 0]}
      - {id: v26_cordonR3, shape: cylinder, radius: 0.018, length: 0.131104231, position: [-0.093844693, 0.359193051, 0.556808179], orientation: [0.738583486, -0.662367184, 0.125555357, 0]}
      - {id: v26_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.10403058, 0, 0.553280629], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v26_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.21596942, 0, 0.583280629], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v26_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.46596942, 0, 0.583280629], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v26_cane0_0, shape: cylinder, radius: 0.006672318, length: 0.06, position: [-0.034484383, -0.305795687, 0.537258777], orientation: [0.687917563, 0.119780279, 0.715836651, 0]}
      - {id: v26_cane0_1, shape: cylinder, radius: 0.006481681, length: 0.06, position: [0.025044303, -0.311721597, 0.53594589], orientation: [0.710554696, 0.023032995, 0.70326489, 0]}
      - {id: v26_cane0_2, shape: cylinder, radius: 0.006291043, length: 0.06, position: [0.084792936, -0.315893807, 0.538188305], orientation: [0.729716111, 0.072864808, 0.679856688, 0]}
      - {id: v26_cane0_3, shape: cylinder, radius: 0.006100405, length: 0.06, position: [0.144409294, -0.319945555, 0.543004916], orientation: [0.740129218, 0.019400008, 0.672184781, 0]}
      - {id: v26_cane0_4, shape: cylinder, radius: 0.005909768, length: 0.06, position: [0.203980821, -0.318733585, 0.549385849], orientation: [0.747367121, -0.046239673, 0.662800331, 0]}
      - {id: v26_cane0_5, shape: cylinder, radius: 0.00571913, length: 0.06, position: [0.263553608, -0.317112831, 0.555846228], orientation: [0.741023198, 0.010182472, 0.671402217, 0]}
      - {id: v26_cane0_6, shape: cylinder, radius: 0.005528492, length: 0.06, position: [0.323088006, -0.315191179, 0.562438222], orientation: [0.748833217, -0.052846195, 0.660648237, 0]}
      - {id: v26_cane0_7, shape: cylinder, radius: 0.005337855, length: 0.06, position: [0.381896755, -0.306777389, 0.569983505], orientation: [0.751667164, -0.133911445, 0.645805078, 0]}
      - {id: v26_cane0_8, shape: cylinder, radius: 0.005147217, length: 0.06, position: [0.439792019, -0.293148777, 0.577720853], orientation: [0.750967562, -0.168431638, 0.638497066, 0]}
      - {id: v26_cane0_9, shape: cylinder, radius: 0.004956579, length: 0.06, position: [0.496089937, -0.274053064, 0.584685739], orientation: [0.743053931, -0.25809055, 0.61746265, 0]}
      - {id: v26_cane0_10, shape: cylinder, radius: 0.004765942, length: 0.06, position: [0.552606336, -0.255134298, 0.589995048], orientation: [0.732365586, -0.168682921, 0.659686836, 0]}
      - {id: v26_cane0_11, shape: cylinder, radius: 0.004575304, length: 0.06, position: [0.610871094, -0.242278254, 0.595814148], orientation: [0.748749383, -0.121175169, 0.651683159, 0]}
      - {id: v26_cane0_12, shape: cylinder, radius: 0.004384666, length: 0.06, position: [0.669515684, -0.231580617, 0.602603259], orientation: [0.743321068, -0.117801214, 0.658480572, 0]}
      - {id: v26_cane0_13, shape: cylinder, radius: 0.004194029, length: 0.06, position: [0.728200929, -0.220107774, 0.607099655], orientation: [0.722781938, -0.143404135, 0.676033671, 0]}
      - {id: v26_cane0_14, shape: cylinder, radius: 0.004003391, length: 0.06, position: [0.787120442, -0.209091786, 0.60760219], orientation: [0.697109646, -0.114687667, 0.70773221, 0]}
      - {id: v26_cane1_0, shape: cylinder, radius: 0.004157833, length: 0.06, position: [-0.036386786, 0.000701818, 0.532142444], orientation: [0.672607676, 0.279976558, 0.684990541, 0]}
      - {id: v26_cane1_1, shape: cylinder, radius: 0.004039038, length: 0.06, position: [0.017427085, -0.024991865, 0.526472935], orientation: [0.673132301, 0.356413833, 0.647967658, 0]}
      - {id: v26_cane1_2, shape: cylinder, radius: 0.003920242, length: 0.06, position: [0.067723984, -0.056570068, 0.51890249], orientation: [0.648628416, 0.441531267, 0.619944609, 0]}
      - {id: v26_cane1_3, shape: cylinder, radius: 0.003801447, length: 0.06, position: [0.116986337, -0.088412652, 0.506844049], orientation: [0.615066795, 0.397225154, 0.68110573, 0]}
      - {id: v26_cane1_4, shape: cylinder, radius: 0.003682652, length: 0.06, position: [0.167026026, -0.117665983, 0.491369705], orientation: [0.603147666, 0.403276896, 0.688171954, 0]}
      - {id: v26_cane1_5, shape: cylinder, radius: 0.003563857, length: 0.06, position: [0.218592406, -0.143928022, 0.475917791], orientation: [0.615370612, 0.316013014, 0.722118262, 0]}
      - {id: v26_cane1_6, shape: cylinder, radius: 0.003445061, length: 0.06, position: [0.270787816, -0.168545283, 0.459673689], orientation: [0.592101319, 0.364502768, 0.718716746, 0]}
      - {id: v26_cane1_7, shape: cylinder, radius: 0.003326266, length: 0.06, position: [0.32298935, -0.191434861, 0.441222354], orientation: [0.584716844, 0.283334381, 0.760149881, 0]}
      - {id: v26_cane1_8, shape: cylinder, radius: 0.003207471, length: 0.06, position: [0.376698903, -0.211883226, 0.424097127], orientation: [0.610479936, 0.286882003, 0.738249933, 0]}
      - {id: v26_cane1_9, shape: cylinder, radius: 0.003088676, length: 0.06, position: [0.431614499, -0.230847546, 0.409281126], orientation: [0.616750278, 0.228514356, 0.753259772, 0]}
      - {id: v26_cane1_10, shape: cylinder, radius: 0.002969881, length: 0.06, position: [0.486858967, -0.248074729, 0.39350466], orientation: [0.597225249, 0.244771012, 0.76381225, 0]}
      - {id: v26_cane1_11, shape: cylinder, radius: 0.002851085, length: 0.06, position: [0.541692667, -0.265938058, 0.376963104], orientation: [0.606324496, 0.24993007, 0.7549209, 0]}
      - {id: v26_cane1_12, shape: cylinder, radius: 0.00273229, length: 0.06, position: [0.597147504, -0.281523161, 0.360399052], orientation: [0.596911282, 0.181288217, 0.781557102, 0]}
      - {id: v26_cane1_13, shape: cylinder, radius: 0.002613495, length: 0.06, position: [0.652665377, -0.295339159, 0.342361635], orientation: [0.585724595, 0.208380623, 0.783265099, 0]}
      - {id: v26_cane1_14, shape: cylinder, radius: 0.0024947, length: 0.06, position: [0.706943703, -0.312523413, 0.323612852], orientation: [0.586896053, 0.280033542, 0.759693516, 0]}
      - {id: v26_cane2_0, shape: cylinder, radius: 0.00470817, length: 0.06, position: [-0.034403608, 0.031260106, 0.540492654], orientation: [0.650909926, -0.028918397, 0.758603978, 0]}
      - {id: v26_cane2_1, shape: cylinder, radius: 0.004498918, length: 0.06, position: [0.024576047, 0.031667978, 0.529757434], orientation: [0.630393478, 0.019076028, 0.776041344, 0]}
      - {id: v26_cane2_2, shape: cylinder, radius: 0.004289666, length: 0.06, position: [0.082790628, 0.026644406, 0.516638196], orientation: [0.619637063, 0.115714176, 0.776311883, 0]}
      - {id: v26_cane2_3, shape: cylinder, radius: 0.004080414, length: 0.06, position: [0.14015163, 0.015585779, 0.503182925], orientation: [0.625935609, 0.179906148, 0.758840162, 0]}
      - {id: v26_cane2_4, shape: cylinder, radius: 0.003871162, length: 0.06, position: [0.197017195, 0.000443196, 0.491688759], orientation: [0.64547284, 0.216533839, 0.732446523, 0]}
      - {id: v26_cane2_5, shape: cylinder, radius: 0.00366191, length: 0.06, position: [0.252957264, -0.017760807, 0.48010637], orientation: [0.62475995, 0.261913943, 0.735578746, 0]}
      - {id: v26_cane2_6, shape: cylinder, radius: 0.003452658, length: 0.06, position: [0.307077748, -0.03964774, 0.46648284], orientation: [0.618559749, 0.325189065, 0.715287291, 0]}
      - {id: v26_cane2_7, shape: cylinder, radius: 0.003243406, length: 0.06, position: [0.358742215, -0.065867631, 0.451141802], orientation: [0.60141489, 0.392157451, 0.696069439, 0]}
      - {id: v26_cane2_8, shape: cylinder, radius: 0.003034154, length: 0.06, position: [0.409394664, -0.094561986, 0.436805524], orientation: [0.631951079, 0.383558044, 0.673439723, 0]}
      - {id: v26_cane2_9, shape: cylinder, radius: 0.002824902, length: 0.06, position: [0.461386706, -0.121405214, 0.423786456], orientation: [0.619397584, 0.330962235, 0.711906336, 0]}
      - {id: v26_cane3_0, shape: cylinder, radius: 0.004897759, length: 0.06, position: [-0.035367844, 0.246655541, 0.559902855], orientation: [0.77713033, 0.13489305, 0.614713198, 0]}
      - {id: v26_cane3_1, shape: cylinder, radius: 0.004719659, length: 0.06, position: [0.020957069, 0.230568514, 0.572369134], orientation: [0.777071271, 0.210132137, 0.593299861, 0]}
      - {id: v26_cane3_2, shape: cylinder, radius: 0.004541558, length: 0.06, position: [0.077510207, 0.214476673, 0.583668107], orientation: [0.764510603, 0.137224657, 0.629835639, 0]}
      - {id: v26_cane3_3, shape: cylinder, radius: 0.004363458, length: 0.06, position: [0.135744409, 0.202527498, 0.591382415], orientation: [0.737628189, 0.127765193, 0.663008831, 0]}
      - {id: v26_cane3_4, shape: cylinder, radius: 0.004185358, length: 0.06, position: [0.194082796, 0.190788036, 0.598745741], orientation: [0.760675191, 0.133321675, 0.635294093, 0]}
      - {id: v26_cane3_5, shape: cylinder, radius: 0.004007257, length: 0.06, position: [0.252751408, 0.182557614, 0.607321083], orientation: [0.751196127, 0.047603028, 0.658360335, 0]}
      - {id: v26_cane3_6, shape: cylinder, radius: 0.003829157, length: 0.06, position: [0.31213288, 0.177623931, 0.614286967], orientation: [0.742834059, 0.062556143, 0.66654654, 0]}
      - {id: v26_cane3_7, shape: cylinder, radius: 0.003651057, length: 0.06, position: [0.371615154, 0.171249002, 0.618187577], orientation: [0.716385188, 0.083446702, 0.692696839, 0]}
      - {id: v26_cane3_8, shape: cylinder, radius: 0.003472956, length: 0.06, position: [0.430951218, 0.163097443, 0.621274164], orientation: [0.733645263, 0.103700439, 0.671573412, 0]}
      - {id: v26_cane3_9, shape: cylinder, radius: 0.003294856, length: 0.06, position: [0.4901799, 0.15747368, 0.627898945], orientation: [0.756424255, 0.023333538, 0.653664969, 0]}
      - {id: v26_cane3_10, shape: cylinder, radius: 0.003116756, length: 0.06, position: [0.549292927, 0.154521892, 0.637646421], orientation: [0.768296992, 0.041060168, 0.63877523, 0]}
      - {id: v26_cane3_11, shape: cylinder, radius: 0.002938655, length: 0.06, position: [0.607866417, 0.149192048, 0.649370725], orientation: [0.777897684, 0.073639927, 0.624061179, 0]}
      - {id: v26_cane4_0, shape: cylinder, radius: 0.004802785, length: 0.06, position: [-0.036380593, 0.242460728, 0.557979955], orientation: [0.656955371, 0.276319395, 0.701467913, 0]}
      - {id: v26_cane4_1, shape: cylinder, radius: 0.004562646, length: 0.06, position: [0.0196204, 0.222383946, 0.550432123], orientation: [0.665291243, 0.23010001, 0.710240486, 0]}
      - {id: v26_cane4_2, shape: cylinder, radius: 0.004322506, length: 0.06, position: [0.076335253, 0.204128933, 0.543351932], orientation: [0.662860756, 0.228051951, 0.71316753, 0]}
      - {id: v26_cane4_3, shape: cylinder, radius: 0.004082367, length: 0.06, position: [0.133629889, 0.187263219, 0.538219588], orientation: [0.689257971, 0.188504967, 0.699563669, 0]}
      - {id: v26_cane4_4, shape: cylinder, radius: 0.003842228, length: 0.06, position: [0.191409108, 0.171545283, 0.534486648], orientation: [0.680226271, 0.194107542, 0.706834127, 0]}
      - {id: v26_cane4_5, shape: cylinder, radius: 0.003602089, length: 0.06, position: [0.249196421, 0.155765224, 0.531357281], orientation: [0.696517124, 0.188026869, 0.692466456, 0]}
      - {id: v26_cane4_6, shape: cylinder, radius: 0.003361949, length: 0.06, position: [0.307861795, 0.144417487, 0.528426717], orientation: [0.682657433, 0.0852038, 0.725754189, 0]}
      - {id: v26_cane4_7, shape: cylinder, radius: 0.00312181, length: 0.06, position: [0.367503735, 0.141316213, 0.524171048], orientation: [0.680478514, -0.009518461, 0.732706211, 0]}
      - {id: v26_cane4_8, shape: cylinder, radius: 0.002881671, length: 0.06, position: [0.427375107, 0.14327055, 0.521516769], orientation: [0.70193377, -0.037176116, 0.71127134, 0]}
  - name: vine_27
    objects:
      - {id: wall, shape: box, size: [3, 3, 0.02], position: [0, 0, -0.011], orientation: [1, 0, 0, 0]}
      - {id: v27_trunk, shape: cylinder, radius: 0.03, length: 0.800105176, position: [-0.418275301, -0.003293978, 0.575286629], orientation: [0.705759717, 0.011165742, 0.708363288, 0]}
      - {id: v27_cordonL1, shape: cylinder, radius: 0.018, length: 0.13253749, position: [-0.025342421, -0.075367157, 0.577783976], orientation: [0.728238957, 0.681400654, -0.073220013, 0]}
      - {id: v27_cordonL2, shape: cylinder, radius: 0.018, length: 0.131539925, position: [-0.031977904, -0.206903326, 0.582050358], orientation: [0.708429327, 0.705766557, 0.004631955, 0]}
      - {id: v27_cordonL3, shape: cylinder, radius: 0.018, length: 0.132338378, position: [-0.025489824, -0.338439496, 0.578266718], orientation: [0.685236116, 0.725252348, 0.066786948, 0]}
      - {id: v27_cordonR1, shape: cylinder, radius: 0.018, length: 0.125874386, position: [-0.02930519, 0.052350259, 0.572455309], orientation: [0.699717357, -0.70335828, -0.125230789, 0]}
      - {id: v27_cordonR2, shape: cylinder, radius: 0.018, length: 0.123899554, position: [-0.040515794, 0.17624892, 0.57099629], orientation: [0.706247473, -0.707962034, -0.002065234, 0]}
      - {id: v27_cordonR3, shape: cylinder, radius: 0.018, length: 0.125286922, position: [-0.03139738, 0.300147581, 0.570746611], orientation: [0.706546673, -0.699825916, 0.10504992, 0]}
      - {id: v27_wire0, shape: cylinder, radius: 0.002, length: 2.4, position: [-0.038275301, 0, 0.573763852], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v27_wire1, shape: cylinder, radius: 0.002, length: 2.4, position: [0.281724699, 0, 0.603763852], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v27_wire2, shape: cylinder, radius: 0.002, length: 2.4, position: [0.531724699, 0, 0.603763852], orientation: [0.707106781, -0.707106781, 0, 0]}
      - {id: v27_cane0_0, shape: cylinder, radius: 0.006088574, length: 0.06, position: [0.030086184, -0.372757568, 0.580550268], orientation: [0.766346758, 0.179600522, 0.616811396, 0]}
      - {id: v27_cane0_1, shape: cylinder, radius: 0.005885621, length: 0.06, position: [0.086996504, -0.386698877, 0.593044646], orientation: [0.788005258, 0.120200808, 0.603820734, 0]}
      - {id: v27_cane0_2, shape: cylinder, radius: 0.005682669, length: 0.06, position: [0.143066042, -0.400893181, 0.608678587], orientation: [0.799758336, 0.177369659, 0.573521236, 0]}
      - {id: v27_cane0_3, shape: cylinder, radius: 0.005479716, length: 0.06, position: [0.198990766, -0.41550706, 0.624536605], orientation: [0.790371367, 0.1286886, 0.598959386, 0]}
      - {id: v27_cane0_4, shape: cylinder, radius: 0.005276764, length: 0.06, position: [0.255868359, -0.426515564, 0.640091779], orientation: [0.796596515, 0.102640777, 0.595733887, 0]}
      - {id: v27_cane0_5, shape: cylinder, radius: 0.005073811, length: 0.06, position: [0.313384206, -0.435218165, 0.654656544], orientation: [0.779859012, 0.081142953, 0.62067362, 0]}
      - {id: v27_cane0_6, shape: cylinder, radius: 0.004870859, length: 0.06, position: [0.372060367, -0.438482104, 0.665789424], orientation: [0.759847295, -0.011687979, 0.649996522, 0]}
      - {id: v27_cane0_7, shape: cylinder, radius: 0.004667906, length: 0.06, position: [0.431343895, -0.439761359, 0.674628517], orientation: [0.75495054, 0.040005266, 0.654560357, 0]}
      - {id: v27_cane0_8, shape: cylinder, radius: 0.004464954, length: 0.06, position: [0.490651634, -0.441731774, 0.683339097], orientation: [0.75843655, 0.003478552, 0.6517376, 0]}
      - {id: v27_cane0_9, shape: cylinder, radius: 0.004262001, length: 0.06, position: [0.549730889, -0.438969059, 0.692938238], orientation: [0.764695815, -0.063663897, 0.641238816, 0]}
      - {id: v27_cane0_10, shape: cylinder, radius: 0.004059049, length: 0.06, position: [0.607780112, -0.429518846, 0.704172269], orientation: [0.776192093, -0.140197298, 0.614711763, 0]}
      - {id: v27_cane0_11, shape: cylinder, radius: 0.003856097, length: 0.06, position: [0.665003465, -0.415375534, 0.715253751], orientation: [0.763031583, -0.1663127, 0.624598183, 0]}
      - {id: v27_cane0_12, shape: cylinder, radius: 0.003653144, length: 0.06, position: [0.722951424, -0.404615611, 0.725527626], orientation: [0.767472506, -0.068315412, 0.637431531, 0]}
      - {id: v27_cane1_0, shape: cylinder, radius: 0.006711974, length: 0.06, position: [0.030189821, -0.332133908, 0.573230216], orientation: [0.787480214, 0.130103863, 0.602451573, 0]}
      - {id: v27_cane1_1, shape: cylinder, radius: 0.006467902, length: 0.06, position: [0.086448585, -0.345773618, 0.588886185], orientation: [0.800504669, 0.155994437, 0.578669172, 0]}
      - {id: v27_cane1_2, shape: cylinder, radius: 0.00622383, length: 0.06, position: [0.142987207, -0.3585795, 0.604079548], orientation: [0.782569474, 0.113161956, 0.612192282, 0]}
      - {id: v27_cane1_3, shape: cylinder, radius: 0.005979759, length: 0.06, position: [0.199836135, -0.372245394, 0.617180885], orientation: [0.778421894, 0.178833374, 0.601729158, 0]}
      - {id: v27_cane1_4, shape: cylinder, radius: 0.005735687, length: 0.06, position: [0.256748924, -0.385007277, 0.630651241], orientation: [0.786489221, 0.093440874, 0.610494479, 0]}
      - {id: v27_cane1_5, shape: cylinder, radius: 0.005491615, length: 0.06, position: [0.314263898, -0.395823711, 0.643673456], orientation: [0.773609475, 0.138033012, 0.618445849, 0]}
      - {id: v27_cane1_6, shape: cylinder, radius: 0.005247543, length: 0.06, position: [0.372302573, -0.405102851, 0.655181122], orientation: [0.770274505, 0.062144981, 0.634677232, 0]}
      - {id: v27_cane1_7, shape: cylinder, radius: 0.005003472, length: 0.06, position: [0.430642474, -0.414239328, 0.665177189], orientation: [0.757151437, 0.137893043, 0.638519546, 0]}
      - {id: v27_cane1_8, shape: cylinder, radius: 0.0047594, length: 0.06, position: [0.488076906, -0.427937492, 0.675626987], orientation: [0.775167731, 0.159832286, 0.611202609, 0]}
      - {id: v27_cane1_9, shape: cylinder, radius: 0.004515328, length: 0.06, position: [0.545260344, -0.441191707, 0.687940626], orientation: [0.777394558, 0.124784447, 0.616511592, 0]}
      - {id: v27_cane1_10, shape: cylinder, radius: 0.004271256, length: 0.06, position: [0.602306292, -0.453128158, 0.702093787], orientation: [0.794697251, 0.128267841, 0.593298947, 0]}
      - {id: v27_cane1_11, shape: cylinder, radius: 0.004027184, length: 0.06, position: [0.65833757, -0.465749622, 0.719371391], orientation: [0.810195252, 0.133824073, 0.570679219, 0]}
      - {id: v27_cane2_0, shape: cylinder, radius: 0.005265099, length: 0.06, position: [0.028785267, -0.293636517, 0.575404424], orientation: [0.664641298, 0.31270897, 0.678575748, 0]}
      - {id: v27_cane2_1, shape: cylinder, radius: 0.00507364, length: 0.06, position: [0.084235502, -0.314139698, 0.566477865], orientation: [0.639903091, 0.20921978, 0.739426208, 0]}
      - {id: v27_cane2_2, shape: cylinder, radius: 0.004882182, length: 0.06, position: [0.142208557, -0.325980058, 0.557833039], orientation: [0.668164348, 0.094975079, 0.73792692, 0]}
      - {id: v27_cane2_3, shape: cylinder, radius: 0.004690724, length: 0.06, position: [0.201534409, -0.329846622, 0.550697631], orientation: [0.659266967, 0.001492211, 0.751907467, 0]}
      - {id: v27_cane2_4, shape: cylinder, radius: 0.004499266, length: 0.06, position: [0.260969555, -0.333189117, 0.544025411], orientation: [0.673916471, 0.081203668, 0.734331366, 0]}
      - {id: v27_cane2_5, shape: cylinder, radius: 0.004307808, length: 0.06, position: [0.32043867, -0.335915169, 0.537662291], orientation: [0.663162565, -0.014009067, 0.748344278, 0]}
      - {id: v27_cane2_6, shape: cylinder, radius: 0.00411635, length: 0.06, position: [0.379938404, -0.33376895, 0.530307552], orientation: [0.661540954, -0.0400278, 0.748839997, 0]}
      - {id: v27_cane2_7, shape: cylinder, radius: 0.003924892, length: 0.06, position: [0.438798683, -0.327783732, 0.520934756], orientation: [0.637299219, -0.114975204, 0.761991082, 0]}
      - {id: v27_cane2_8, shape: cylinder, radius: 0.003733434, length: 0.06, position: [0.496689451, -0.317519424, 0.509075813], orientation: [0.629444721, -0.15537216, 0.761353292, 0]}
      - {id: v27_cane2_9, shape: cylinder, radius: 0.003541975, length: 0.06, position: [0.554500837, -0.308254707, 0.496205748], orientation: [0.623937701, -0.090736268, 0.776188556, 0]}
      - {id: v27_cane2_10, shape: cylinder, radius: 0.003350517, length: 0.06, position: [0.612727747, -0.302469288, 0.482972295], orientation: [0.624615235, -0.063735017, 0.778327474, 0]}
      - {id: v27_cane2_11, shape: cylinder, radius: 0.003159059, length: 0.06, position: [0.670761675, -0.294138709, 0.470766078], orientation: [0.637509901, -0.155343662, 0.75461876, 0]}
      - {id: v27_cane3_0, shape: cylinder, radius: 0.006193, length: 0.06, position: [0.029925024, -0.203348616, 0.550691482], orientation: [0.650328555, 0.233984314, 0.72271994, 0]}
      - {id: v27_cane3_1, shape: cylinder, radius: 0.005986567, length: 0.06, position: [0.085432, -0.223784071, 0.540916047], orientation: [0.643543982, 0.292791535, 0.707194641, 0]}
      - {id: v27_cane3_2, shape: cylinder, radius: 0.005780133, length: 0.06, position: [0.13981546, -0.247367479, 0.531752715], orientation: [0.65812532, 0.310932539, 0.68570549, 0]}
      - {id: v27_cane3_3, shape: cylinder, radius: 0.0055737, length: 0.06, position: [0.195753327, -0.267209118, 0.524605166], orientation: [0.669137696, 0.188393813, 0.718861959, 0]}
      - {id: v27_cane3_4, shape: cylinder, radius: 0.005367267, length: 0.06, position: [0.253707097, -0.281285455, 0.51812332], orientation: [0.666501291, 0.162856715, 0.727498261, 0]}
      - {id: v27_cane3_5, shape: cylinder, radius: 0.005160833, length: 0.06, position: [0.31124948, -0.295885088, 0.509755109], orientation: [0.645217682, 0.208895399, 0.734885607, 0]}
      - {id: v27_cane3_6, shape: cylinder, radius: 0.0049544, length: 0.06, position: [0.366790447, -0.315360598, 0.49870328], orientation: [0.632057745, 0.300302996, 0.714367635, 0]}
      - {id: v27_cane3_7, shape: cylinder, radius: 0.004747967, length: 0.06, position: [0.420915901, -0.338444001, 0.486982383], orientation: [0.636517648, 0.30622017, 0.707866154, 0]}
      - {id: v27_cane3_8, shape: cylinder, radius: 0.004541533, length: 0.06, position: [0.476101318, -0.359483519, 0.476798983], orientation: [0.652013762, 0.238866271, 0.719597776, 0]}
      - {id: v27_cane3_9, shape: cylinder, radius: 0.0043351, length: 0.06, position: [0.533211291, -0.373459019, 0.465985853], orientation: [0.628219088, 0.12285666, 0.768275353, 0]}
      - {id: v27_cane3_10, shape: cylinder, radius: 0.004128667, length: 0.06, position: [0.591170453, -0.384134649, 0.454928873], orientation: [0.648889655, 0.155259493, 0.744873617, 0]}
      - {id: v27_cane3_11, shape: cylinder, radius: 0.003922233, length: 0.06, position: [0.649224364, -0.395672163, 0.445120253], orientation: [0.644565906, 0.142026763, 0.7512411, 0]}
      - {id: v27_cane3_12, shape: cylinder, radius: 0.0037158, length: 0.06, position: [0.707339721, -0.405173412, 0.433776147], orientation: [0.628861166, 0.106237354, 0.77022546, 0]}
      - {id: v27_cane4_0, shape: cylinder, radius: 0.004701985, length: 0.06, position: [0.031327563, 0.092487933, 0.569006936], orientation: [0.652360428, 0.049337365, 0.756301326, 0]}
      - {id: v27_cane4_1, shape: cylinder, radius: 0.004493008, length: 0.06, position: [0.090584171, 0.086624765, 0.562262216], orientation: [0.679716016, 0.096413378, 0.727111132, 0]}
      - {id: v27_cane4_2, shape: cylinder, radius: 0.004284031, length: 0.06, position: [0.149845464, 0.077865137, 0.559687527], orientation: [0.703615418, 0.114352349, 0.701319388, 0]}
      - {id: v27_cane4_3, shape: cylinder, radius: 0.004075054, length: 0.06, position: [0.20877401, 0.066796058, 0.560542237], orientation: [0.720534877, 0.144371338, 0.678222978, 0]}
      - {id: v27_cane4_4, shape: cylinder, radius: 0.003866077, length: 0.06, position: [0.267108884, 0.053642116, 0.564919366], orientation: [0.744165069, 0.154814821, 0.649808219, 0]}
      - {id: v27_cane4_5, shape: cylinder, radius: 0.0036571, length: 0.06, position: [0.325170746, 0.040586871, 0.572445183], orientation: [0.756074484, 0.135409461, 0.640324646, 0]}
      - {id: v27_cane4_6, shape: cylinder, radius: 0.003448122, length: 0.06, position: [0.383406439, 0.031253634, 0.582900303], orientation: [0.776275326, 0.068499289, 0.626661365, 0]}
      - {id: v27_cane4_7, shape: cylinder, radius: 0.003239145, length: 0.06, position: [0.442194566, 0.025828055, 0.593394626], orientation: [0.756506443, 0.04924214, 0.652129751, 0]}
      - {id: v27_cane4_8, shape: cylinder, radius: 0.003030168, length: 0.06, position: [0.500567373, 0.017720419, 0.603869796], orientation: [0.776069697, 0.126116604, 0.617908106, 0]}
      - {id: v27_cane4_9, shape: cylinder, radius: 0.002821191, length: 0.06, position: [0.558487737, 0.006716252, 0.614912099], orientation: [0.76272813, 0.11213368, 0.63692373, 0]}
      - {id: v27_cane5_0, shape: cylinder, radius: 0.004825811, length: 0.06, position: [0.028493783, 0.283796897, 0.592605716], orientation: [0.729587012, -0.306195275, 0.61151226, 0]}
      - {id: v27_cane5_1, shape: cylinder, radius: 0.004611331, length: 0.06, position: [0.082566181, 0.309025292, 0.598378551], orientation: [0.750943871, -0.262439262, 0.60597767, 0]}
      - {id: v27_cane5_2, shape: cylinder, radius: 0.00439685, length: 0.06, position: [0.136520075, 0.334551827, 0.603629285], orientation: [0.723599021, -0.315596201, 0.613843217, 0]}
      - {id: v27_cane5_3, shape: cylinder, radius: 0.00418237, length: 0.06, position: [0.191292819, 0.35810454, 0.608524322], orientation: [0.746986219, -0.219790014, 0.627458316, 0]}
      - {id: v27_cane5_4, shape: cylinder, radius: 0.003967889, length: 0.06, position: [0.248721515, 0.374264594, 0.61315275], orientation: [0.720522065, -0.145941569, 0.677900445, 0]}
      - {id: v27_cane5_5, shape: cylinder, radius: 0.003753409, length: 0.06, position: [0.306544941, 0.38984884, 0.613429374], orientation: [0.696748412, -0.2218639, 0.682142258, 0]}
      - {id: v27_cane5_6, shape: cylinder, radius: 0.003538928, length: 0.06, position: [0.364345974, 0.405490855, 0.611178409], orientation: [0.690670381, -0.153643382, 0.706659845, 0]}
      - {id: v27_cane5_7, shape: cylinder, radius: 0.003324448, length: 0.06, position: [0.423102589, 0.417357344, 0.610862565], orientation: [0.719520925, -0.127387358, 0.68268741, 0]}
      - {id: v27_cane5_8, shape: cylinder, radius: 0.003109967, length: 0.06, position: [0.482365136, 0.426353846, 0.611357566], orientation: [0.700385353, -0.083216822, 0.708897254, 0]}
      - {id: v27_cane5_9, shape: cylinder, radius: 0.002895487, length: 0.06, position: [0.541142392, 0.437579915, 0.610716857], orientation: [0.706244919, -0.182397479, 0.68406818, 0]}
queries:
  - id: "vine0_cane0_0"
    scene: 0
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.012110915, -0.301480164, 0.507196557], orientation: [0.139455668, -0.835364157, -0.526401874, -0.074966047], branch: 2}
        - {position: [0.012110915, -0.301480164, 0.507196557], orientation: [0.261660068, 0.657046227, 0.477578083, -0.521290168], branch: 0}
        - {position: [0.012110915, -0.301480164, 0.507196557], orientation: [0.054659072, 0.80833181, 0.541811039, -0.223724984], branch: 2}
        - {position: [0.012110915, -0.301480164, 0.507196557], orientation: [0.236392146, 0.683343563, 0.490576773, -0.486307268], branch: 0}
        - {position: [0.012110915, -0.301480164, 0.507196557], orientation: [0.533853976, -0.301809398, -0.107455801, -0.782537073], branch: 4}
      region: {position: [0.012110915, -0.301480164, 0.507196557], orientation: [0.540677918, -0.041900724, 0.064916914, -0.83767387], free_axis: [0.900383396, -0.406906367, -0.154067998]}
    allowed_contacts:
      - [cutter_disc, v0_cane0_0]
      - [cutter_disc, v0_cane0_1]
      - [cutter_disc, v0_cane0_2]
  - id: "vine0_cane0_1"
    scene: 0
    start: [-0.918260356, -2.503494457, 0.922554656, 0.098490569, -1.113884087, -0.54902277]
    goal:
      poses:
        - {position: [0.055857441, -0.324180553, 0.49934012], orientation: [0.43928976, 0.316406652, 0.274274605, -0.794785995], branch: 3}
        - {position: [0.055857441, -0.324180553, 0.49934012], orientation: [0.398067852, 0.421196164, 0.331276376, -0.744574871], branch: 3}
        - {position: [0.055857441, -0.324180553, 0.49934012], orientation: [0.509276658, 0.002811471, 0.094017751, -0.855447277], branch: 6}
        - {position: [0.055857441, -0.324180553, 0.49934012], orientation: [0.511993292, -0.024222159, 0.077877601, -0.855108902], branch: 6}
        - {position: [0.055857441, -0.324180553, 0.49934012], orientation: [0.45900036, 0.254624197, 0.239834781, -0.816678925], branch: 2}
      region: {position: [0.055857441, -0.324180553, 0.49934012], orientation: [0.513408277, -0.040813194, 0.067926381, -0.854477753], free_axis: [0.871847317, -0.463595896, -0.157990826]}
    allowed_contacts:
      - [cutter_disc, v0_cane0_0]
      - [cutter_disc, v0_cane0_1]
      - [cutter_disc, v0_cane0_2]
      - [cutter_disc, v0_cane0_3]
  - id: "vine0_cane1_2"
    scene: 0
    start: [1.336576224, -1.509317032, 2.169355496, 0.988943675, -1.427287594, 1.307591737]
    goal:
      poses:
        - {position: [0.060624902, -0.205619138, 0.550998616], orientation: [0.255956395, 0.479796937, 0.834213446, -0.09148306], branch: 5}
        - {position: [0.060624902, -0.205619138, 0.550998616], orientation: [0.224189777, 0.482916478, 0.843305812, -0.07325248], branch: 5}
        - {position: [0.060624902, -0.205619138, 0.550998616], orientation: [0.23435022, 0.481997324, 0.840538948, -0.07907484], branch: 5}
        - {position: [0.060624902, -0.205619138, 0.550998616], orientation: [0.341628899, 0.467627834, 0.802941744, -0.141061899], branch: 0}
        - {position: [0.060624902, -0.205619138, 0.550998616], orientation: [0.124101876, 0.48816807, 0.863727083, -0.016315197], branch: 4}
      region: {position: [0.060624902, -0.205619138, 0.550998616], orientation: [0.87230238, 0.040641978, -0.022678322, -0.486746834], free_axis: [0.84733746, 0.522851499, 0.092981391]}
    allowed_contacts:
      - [cutter_disc, v0_cane1_0]
      - [cutter_disc, v0_cane1_1]
      - [cutter_disc, v0_cane1_2]
      - [cutter_disc, v0_cane1_3]
      - [cutter_disc, v0_cane0_0]
      - [cutter_disc, v0_cane0_1]
      - [cutter_disc, v0_cane0_2]
      - [cutter_disc, v0_cane0_3]
  - id: "vine0_cane2_3"
    scene: 0
    start: [-0.456979813, -2.224095386, 1.511340002, 2.985724594, 1.259649297, 2.053798948]
    goal:
      poses:
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.075345086, 0.636160576, 0.767071963, -0.03497777], branch: 4}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.192576142, 0.623185005, 0.7463181, -0.132529893], branch: 4}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.349935175, -0.554718931, -0.686747152, -0.313385752], branch: 7}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.665654638, -0.29724914, -0.388561682, -0.563530541], branch: 4}
        - {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.304417104, -0.573970411, -0.708100632, -0.27655323], branch: 5}
      region: {position: [0.074828877, -0.2330355, 0.544303912], orientation: [0.770646154, 0.016268733, -0.013445573, -0.636913692], free_axis: [0.981232689, 0.188152555, 0.042202213]}
    allowed_contacts:
      - [cutter_disc, v0_cane2_0]
      - [cutter_disc, v0_cane2_1]
      - [cutter_disc, v0_cane2_2]
      - [cutter_disc, v0_cane2_3]
      - [cutter_disc, v0_cane1_0]
      - [cutter_disc, v0_cane1_1]
      - [cutter_disc, v0_cane1_2]
      - [cutter_disc, v0_cane1_3]
  - id: "vine0_cane3_4"
    scene: 0
    start: [1.231848625, -1.64787895, 0.824802192, 1.997980889, 1.30685423, 4.247338409]
    goal:
      poses:
        - {position: [0.09725583, -0.15047048, 0.519392783], orientation: [0.640823197, -0.271769708, -0.117851449, -0.70823576], branch: 4}
        - {position: [0.09725583, -0.15047048, 0.519392783], orientation: [0.562317284, 0.256590787, 0.329154381, -0.713875223], branch: 6}
        - {position: [0.09725583, -0.15047048, 0.519392783], orientation: [0.651302145, -0.160505395, -0.018677535, -0.741413976], branch: 4}
        - {position: [0.09725583, -0.15047048, 0.519392783], orientation: [0.550362893, 0.281599933, 0.348775027, -0.70438494], branch: 3}
        - {position: [0.09725583, -0.15047048, 0.519392783], orientation: [0.648556711, -0.210176132, -0.062590146, -0.728891391], branch: 4}
      region: {position: [0.09725583, -0.15047048, 0.519392783], orientation: [0.647889098, -0.059248252, 0.069159605, -0.756271321], free_axis: [0.971764716, -0.150913332, -0.181379445]}
    allowed_contacts:
      - [cutter_disc, v0_cane3_0]
      - [cutter_disc, v0_cane3_1]
      - [cutter_disc, v0_cane3_2]
      - [cutter_disc, v0_cane3_3]
      - [cutter_disc, v0_cane2_0]
      - [cutter_disc, v0_cane2_1]
      - [cutter_disc, v0_cane2_2]
      - [cutter_disc, v0_cane2_3]
  - id: "vine0_cane4_5"
    scene: 0
    start: [1.282562474, -2.086742156, 2.625635399, 3.576469419, 1.492920344, 4.924739787]
    goal:
      poses:
        - {position: [0.013412302, 0.082220159, 0.536686602], orientation: [0.524449184, 0.481412366, 0.380014447, -0.590579552], branch: 7}
        - {position: [0.013412302, 0.082220159, 0.536686602], orientation: [0.581099451, 0.374745992, 0.285974397, -0.663405995], branch: 7}
        - {position: [0.013412302, 0.082220159, 0.536686602], orientation: [0.641684543, 0.145965471, 0.087743232, -0.747820937], branch: 2}
        - {position: [0.013412302, 0.082220159, 0.536686602], orientation: [0.512577371, -0.430707218, -0.395881757, -0.628516798], branch: 5}
        - {position: [0.013412302, 0.082220159, 0.536686602], orientation: [0.135353644, 0.752954001, 0.633354023, -0.116629096], branch: 1}
      region: {position: [0.013412302, 0.082220159, 0.536686602], orientation: [0.647302692, 0.018169566, -0.021381121, -0.761716443], free_axis: [0.985345237, -0.161084146, 0.056095121]}
    allowed_contacts:
      - [cutter_disc, v0_cane4_0]
      - [cutter_disc, v0_cane4_1]
      - [cutter_disc, v0_cane4_2]
      - [cutter_disc, v0_cane3_0]
      - [cutter_disc, v0_cane3_1]
      - [cutter_disc, v0_cane3_2]
      - [cutter_disc, v0_cane3_3]
  - id: "vine0_cane4_6"
    scene: 0
    start: [2.664846374, -0.965262957, -1.132996408, 3.50225373, 1.890495347, 5.951603896]
    goal:
      poses:
        - {position: [0.099255479, 0.070523969, 0.539928715], orientation: [0.528268081, -0.473580526, -0.426136006, -0.561304217], branch: 2}
        - {position: [0.099255479, 0.070523969, 0.539928715], orientation: [0.341863157, 0.626129087, 0.586334924, -0.383801127], branch: 2}
        - {position: [0.099255479, 0.070523969, 0.539928715], orientation: [0.367760235, 0.608325974, 0.570448482, -0.411437052], branch: 0}
        - {position: [0.099255479, 0.070523969, 0.539928715], orientation: [0.610371281, -0.335654846, -0.296826482, -0.653204993], branch: 1}
        - {position: [0.099255479, 0.070523969, 0.539928715], orientation: [0.667291236, 0.118250589, 0.124022045, -0.724815658], branch: 5}
      region: {position: [0.099255479, 0.070523969, 0.539928715], orientation: [0.678670732, -0.007456464, 0.008068319, -0.734360497], free_axis: [0.996657631, -0.078681878, -0.021971077]}
    allowed_contacts:
      - [cutter_disc, v0_cane4_0]
      - [cutter_disc, v0_cane4_1]
      - [cutter_disc, v0_cane4_2]
      - [cutter_disc, v0_cane4_3]
  - id: "vine1_cane0_0"
    scene: 1
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.023160319, -0.408376396, 0.577876707], orientation: [0.57648315, -0.439160676, -0.54185937, -0.425668301], branch: 2}
        - {position: [0.023160319, -0.408376396, 0.577876707], orientation: [0.490001561, -0.497287619, -0.621162514, -0.356034584], branch: 3}
        - {position: [0.023160319, -0.408376396, 0.577876707], orientation: [0.7702652, -0.167208893, -0.180654148, -0.588299913], branch: 1}
        - {position: [0.023160319, -0.408376396, 0.577876707], orientation: [0.186373619, 0.587041002, 0.768901341, -0.171576406], branch: 0}
        - {position: [0.023160319, -0.408376396, 0.577876707], orientation: [0.657456771, -0.363501041, -0.440107933, -0.491856274], branch: 0}
      region: {position: [0.023160319, -0.408376396, 0.577876707], orientation: [0.791046602, -0.017820539, 0.013772171, -0.611341173], free_axis: [0.96670786, 0.251888797, -0.045032745]}
    allowed_contacts:
      - [cutter_disc, v1_cane0_0]
      - [cutter_disc, v1_cane0_1]
      - [cutter_disc, v1_cane0_2]
  - id: "vine1_cane0_1"
    scene: 1
    start: [-1.273599696, -3.139226427, 1.057232821, -1.086680628, -1.614301139, -1.526909938]
    goal:
      poses:
        - {position: [0.102967567, -0.398563967, 0.578170197], orientation: [0.133021714, 0.669770499, 0.724621399, -0.092932939], branch: 0}
        - {position: [0.102967567, -0.398563967, 0.578170197], orientation: [0.39893791, -0.551941239, -0.619370238, -0.390627598], branch: 4}
        - {position: [0.102967567, -0.398563967, 0.578170197], orientation: [0.551881292, -0.42540286, -0.488055313, -0.525605801], branch: 3}
        - {position: [0.102967567, -0.398563967, 0.578170197], orientation: [0.70686509, -0.162061867, -0.207635962, -0.656479248], branch: 6}
        - {position: [0.102967567, -0.398563967, 0.578170197], orientation: [0.003297715, 0.67566759, 0.736722521, 0.02650206], branch: 0}
      region: {position: [0.102967567, -0.398563967, 0.578170197], orientation: [0.736582997, 0.016030349, -0.014711811, -0.6759971], free_axis: [0.995384269, 0.085541896, 0.043505648]}
    allowed_contacts:
      - [cutter_disc, v1_cane0_0]
      - [cutter_disc, v1_cane0_1]
      - [cutter_disc, v1_cane0_2]
      - [cutter_disc, v1_cane0_3]
  - id: "vine1_cane1_2"
    scene: 1
    start: [-1.193484947, -2.086692755, -1.194350707, -0.029602684, -1.851401631, -1.662129432]
    goal:
      poses:
        - {position: [0.010729412, -0.305749832, 0.566534977], orientation: [0.540739966, 0.316508275, 0.133910085, -0.767783101], branch: 5}
        - {position: [0.010729412, -0.305749832, 0.566534977], orientation: [0.120935285, -0.775135386, -0.543788818, -0.298049513], branch: 2}
        - {position: [0.010729412, -0.305749832, 0.566534977], orientation: [0.552154451, 0.23050137, 0.073872081, -0.797833], branch: 2}
        - {position: [0.010729412, -0.305749832, 0.566534977], orientation: [0.422440908, -0.442403897, -0.363146391, -0.702813752], branch: 0}
        - {position: [0.010729412, -0.305749832, 0.566534977], orientation: [0.51602591, -0.19581717, -0.209878256, -0.807046476], branch: 4}
      region: {position: [0.010729412, -0.305749832, 0.566534977], orientation: [0.554154769, 0.038046542, -0.05695712, -0.829590766], free_axis: [0.915109316, -0.379336757, 0.136669547]}
    allowed_contacts:
      - [cutter_disc, v1_cane1_0]
      - [cutter_disc, v1_cane1_1]
      - [cutter_disc, v1_cane1_2]
      - [cutter_disc, v1_cane0_0]
      - [cutter_disc, v1_cane0_1]
      - [cutter_disc, v1_cane0_2]
      - [cutter_disc, v1_cane0_3]
  - id: "vine1_cane1_3"
    scene: 1
    start: [-1.492150316, -2.586094429, 0.574248045, -0.106969834, -1.949488698, -1.252501546]
    goal:
      poses:
        - {position: [0.054940487, -0.324593048, 0.575684945], orientation: [0.392249809, -0.441393797, -0.390658299, -0.706185313], branch: 0}
        - {position: [0.054940487, -0.324593048, 0.575684945], orientation: [0.362848305, -0.491505501, -0.41810875, -0.672271168], branch: 4}
        - {position: [0.054940487, -0.324593048, 0.575684945], orientation: [0.49125235, -0.209610435, -0.255235084, -0.805971244], branch: 4}
        - {position: [0.054940487, -0.324593048, 0.575684945], orientation: [0.548591036, 0.074935762, -0.074308107, -0.82940389], branch: 3}
        - {position: [0.054940487, -0.324593048, 0.575684945], orientation: [0.552891785, 0.144274144, -0.028008802, -0.820189705], branch: 4}
      region: {position: [0.054940487, -0.324593048, 0.575684945], orientation: [0.546835673, 0.056788079, -0.086281897, -0.830843725], free_axis: [0.898870409, -0.387052361, 0.20548104]}
    allowed_contacts:
      - [cutter_disc, v1_cane1_0]
      - [cutter_disc, v1_cane1_1]
      - [cutter_disc, v1_cane1_2]
  - id: "vine1_cane2_4"
    scene: 1
    start: [-1.36232163, -2.922124824, 1.032519945, 1.530569841, -4.193471148, 1.169294483]
    goal:
      poses:
        - {position: [0.015849029, -0.174634481, 0.595379896], orientation: [0.163185566, 0.776733059, 0.607479412, 0.03201545], branch: 5}
        - {position: [0.015849029, -0.174634481, 0.595379896], orientation: [0.109950663, -0.689784605, -0.619331589, -0.358519781], branch: 5}
        - {position: [0.015849029, -0.174634481, 0.595379896], orientation: [0.581942803, -0.066542318, -0.23875372, -0.774539447], branch: 4}
        - {position: [0.015849029, -0.174634481, 0.595379896], orientation: [0.008652856, -0.738565926, -0.628956193, -0.24260999], branch: 5}
        - {position: [0.015849029, -0.174634481, 0.595379896], orientation: [0.597073904, -0.012767501, -0.197897748, -0.777287737], branch: 4}
      region: {position: [0.015849029, -0.174634481, 0.595379896], orientation: [0.618344977, 0.09242186, -0.115370077, -0.771879158], free_axis: [0.933249766, -0.208678469, 0.292400702]}
    allowed_contacts:
      - [cutter_disc, v1_cane2_0]
      - [cutter_disc, v1_cane2_1]
      - [cutter_disc, v1_cane2_2]
      - [cutter_disc, v1_cane1_0]
      - [cutter_disc, v1_cane1_1]
      - [cutter_disc, v1_cane1_2]
  - id: "vine1_cane2_5"
    scene: 1
    start: [0.612866078, -0.874485934, -0.795255799, 3.324409892, -5.036219707, 3.984091558]
    goal:
      poses:
        - {position: [0.080613331, -0.189509901, 0.613511747], orientation: [0.514759885, 0.612692149, 0.33950722, -0.494333328], branch: 0}
        - {position: [0.080613331, -0.189509901, 0.613511747], orientation: [0.428934707, -0.372362643, -0.443010055, -0.693616011], branch: 4}
        - {position: [0.080613331, -0.189509901, 0.613511747], orientation: [0.61427667, 0.17280268, -0.053917203, -0.768047096], branch: 2}
        - {position: [0.080613331, -0.189509901, 0.613511747], orientation: [0.493160222, -0.258862524, -0.370183586, -0.743469772], branch: 7}
        - {position: [0.080613331, -0.189509901, 0.613511747], orientation: [0.436528301, -0.360317463, -0.435529487, -0.699948879], branch: 4}
      region: {position: [0.080613331, -0.189509901, 0.613511747], orientation: [0.605241038, 0.091343325, -0.118009226, -0.781929348], free_axis: [0.924952751, -0.239514217, 0.295119212]}
    allowed_contacts:
      - [cutter_disc, v1_cane2_0]
      - [cutter_disc, v1_cane2_1]
      - [cutter_disc, v1_cane2_2]
      - [cutter_disc, v1_cane2_3]
  - id: "vine1_cane4_6"
    scene: 1
    start: [1.457923569, -1.648655062, 1.914191576, 3.212708675, -4.742834611, 4.383751026]
    goal:
      poses:
        - {position: [0.014754905, -0.049072133, 0.586777045], orientation: [0.690178352, -0.211411261, -0.414681952, -0.554074002], branch: 0}
        - {position: [0.014754905, -0.049072133, 0.586777045], orientation: [0.482228805, 0.529904955, 0.644796603, -0.266258257], branch: 2}
        - {position: [0.014754905, -0.049072133, 0.586777045], orientation: [0.563441789, 0.489936579, 0.575187474, -0.334147975], branch: 0}
        - {position: [0.014754905, -0.049072133, 0.586777045], orientation: [0.452162223, 0.541553986, 0.66622564, -0.241685747], branch: 5}
        - {position: [0.014754905, -0.049072133, 0.586777045], orientation: [0.581274481, 0.479171617, 0.557159993, -0.349409905], branch: 0}
      region: {position: [0.014754905, -0.049072133, 0.586777045], orientation: [0.80363665, 0.06786796, -0.049753544, -0.589140612], free_axis: [0.940156632, 0.296614559, 0.167706026]}
    allowed_contacts:
      - [cutter_disc, v1_cane4_0]
      - [cutter_disc, v1_cane4_1]
      - [cutter_disc, v1_cane4_2]
      - [cutter_disc, v1_cane2_0]
      - [cutter_disc, v1_cane2_1]
      - [cutter_disc, v1_cane2_2]
      - [cutter_disc, v1_cane2_3]
  - id: "vine1_cane4_7"
    scene: 1
    start: [2.685472494, -2.299738695, 1.20287989, 1.296540702, -3.937721544, 5.023252248]
    goal:
      poses:
        - {position: [0.090689455, -0.024738038, 0.599433732], orientation: [0.7065366, -0.206611129, -0.393932747, -0.55039519], branch: 7}
        - {position: [0.090689455, -0.024738038, 0.599433732], orientation: [0.775368531, -0.081787894, -0.230609231, -0.582180182], branch: 2}
        - {position: [0.090689455, -0.024738038, 0.599433732], orientation: [0.769649209, -0.095646685, -0.249032269, -0.580064424], branch: 3}
        - {position: [0.090689455, -0.024738038, 0.599433732], orientation: [0.744379564, -0.146985481, -0.316663923, -0.569226047], branch: 0}
        - {position: [0.090689455, -0.024738038, 0.599433732], orientation: [0.417749878, 0.543044829, 0.692720734, -0.225222862], branch: 2}
      region: {position: [0.090689455, -0.024738038, 0.599433732], orientation: [0.807862401, 0.057519383, -0.041657145, -0.585076529], free_axis: [0.940530472, 0.308753952, 0.141680729]}
    allowed_contacts:
      - [cutter_disc, v1_cane4_0]
      - [cutter_disc, v1_cane4_1]
      - [cutter_disc, v1_cane4_2]
      - [cutter_disc, v1_cane4_3]
  - id: "vine1_cane5_8"
    scene: 1
    start: [0.272542208, -2.761676965, 2.451378993, 2.045767751, -2.039107718, 3.191129381]
    goal:
      poses:
        - {position: [0.102748061, -0.08747962, 0.548007439], orientation: [0.585425104, -0.394042826, -0.230257424, -0.670066577], branch: 3}
        - {position: [0.102748061, -0.08747962, 0.548007439], orientation: [0.628947905, -0.137118122, -0.012867243, -0.765152003], branch: 3}
        - {position: [0.102748061, -0.08747962, 0.548007439], orientation: [0.625391593, -0.203743014, -0.068017568, -0.750165149], branch: 5}
        - {position: [0.102748061, -0.08747962, 0.548007439], orientation: [0.547221843, -0.484366872, -0.310305153, -0.607986595], branch: 4}
        - {position: [0.102748061, -0.08747962, 0.548007439], orientation: [0.622698984, -0.229284119, -0.089370065, -0.742756864], branch: 5}
      region: {position: [0.102748061, -0.08747962, 0.548007439], orientation: [0.626247862, -0.048124576, 0.059620874, -0.775849851], free_axis: [0.966010163, -0.208517933, -0.152789518]}
    allowed_contacts:
      - [cutter_disc, v1_cane5_0]
      - [cutter_disc, v1_cane5_1]
      - [cutter_disc, v1_cane5_2]
      - [cutter_disc, v1_cane5_3]
      - [cutter_disc, v1_cane4_0]
      - [cutter_disc, v1_cane4_1]
      - [cutter_disc, v1_cane4_2]
      - [cutter_disc, v1_cane4_3]
  - id: "vine1_cane6_9"
    scene: 1
    start: [1.325445147, -1.905301967, 2.295333732, 3.096646211, -4.733875023, 4.867744462]
    goal:
      poses:
        - {position: [0.003013853, 0.121313021, 0.574735516], orientation: [0.633027899, -0.020977536, 0.120697321, -0.764374109], branch: 3}
        - {position: [0.003013853, 0.121313021, 0.574735516], orientation: [0.617130839, 0.058269134, 0.185584729, -0.762438551], branch: 4}
        - {position: [0.003013853, 0.121313021, 0.574735516], orientation: [0.293985161, 0.589959094, 0.573467426, -0.486473127], branch: 5}
        - {position: [0.003013853, 0.121313021, 0.574735516], orientation: [0.643879647, -0.132718956, 0.026667651, -0.753056117], branch: 6}
        - {position: [0.003013853, 0.121313021, 0.574735516], orientation: [0.273510081, 0.606802552, 0.583510411, -0.465293992], branch: 5}
      region: {position: [0.003013853, 0.121313021, 0.574735516], orientation: [0.639283525, -0.06823693, 0.081294144, -0.761611159], free_axis: [0.962676408, -0.169415672, -0.211074545]}
    allowed_contacts:
      - [cutter_disc, v1_cane6_0]
      - [cutter_disc, v1_cane6_1]
      - [cutter_disc, v1_cane5_0]
      - [cutter_disc, v1_cane5_1]
      - [cutter_disc, v1_cane5_2]
      - [cutter_disc, v1_cane5_3]
  - id: "vine1_cane6_10"
    scene: 1
    start: [4.150071572, -2.009937166, 2.387543452, 1.432941215, -1.699610168, 5.134252179]
    goal:
      poses:
        - {position: [0.085376477, 0.09805929, 0.557902588], orientation: [0.06961016, 0.785017018, 0.564540824, -0.245349475], branch: 2}
        - {position: [0.085376477, 0.09805929, 0.557902588], orientation: [0.544412573, 0.093350266, 0.164823746, -0.81714981], branch: 5}
        - {position: [0.085376477, 0.09805929, 0.557902588], orientation: [0.459223838, 0.358441173, 0.335656644, -0.740248613], branch: 0}
        - {position: [0.085376477, 0.09805929, 0.557902588], orientation: [0.094707503, 0.773299229, 0.560876462, -0.280100671], branch: 2}
        - {position: [0.085376477, 0.09805929, 0.557902588], orientation: [0.436703422, 0.40527263, 0.364475016, -0.715683016], branch: 0}
      region: {position: [0.085376477, 0.09805929, 0.557902588], orientation: [0.56457273, -0.047685463, 0.069350911, -0.821081104], free_axis: [0.920505941, -0.352896167, -0.167729269]}
    allowed_contacts:
      - [cutter_disc, v1_cane6_0]
      - [cutter_disc, v1_cane6_1]
      - [cutter_disc, v1_cane6_2]
      - [cutter_disc, v1_cane6_3]
  - id: "vine1_cane7_11"
    scene: 1
    start: [1.420971756, -2.868367956, 1.403981475, 1.042813247, -4.583915614, 4.470428039]
    goal:
      poses:
        - {position: [0.022511226, 0.230287386, 0.602536579], orientation: [0.069235838, 0.824719614, 0.561279866, 0.002978078], branch: 2}
        - {position: [0.022511226, 0.230287386, 0.602536579], orientation: [0.553333475, 0.270706392, 0.116836448, -0.779031039], branch: 0}
        - {position: [0.022511226, 0.230287386, 0.602536579], orientation: [0.506355391, 0.457409069, 0.251858904, -0.686256697], branch: 0}
        - {position: [0.022511226, 0.230287386, 0.602536579], orientation: [0.5257251, 0.398136014, 0.208426988, -0.722259666], branch: 0}
        - {position: [0.022511226, 0.230287386, 0.602536579], orientation: [0.312061621, 0.73966332, 0.471642061, -0.364786901], branch: 5}
      region: {position: [0.022511226, 0.230287386, 0.602536579], orientation: [0.563441897, 0.03322961, -0.048599573, -0.824055279], free_axis: [0.92538465, -0.360342621, 0.117543378]}
    allowed_contacts:
      - [cutter_disc, v1_cane7_0]
      - [cutter_disc, v1_cane7_1]
      - [cutter_disc, v1_cane7_2]
      - [cutter_disc, v1_cane6_0]
      - [cutter_disc, v1_cane6_1]
      - [cutter_disc, v1_cane6_2]
      - [cutter_disc, v1_cane6_3]
  - id: "vine1_cane7_12"
    scene: 1
    start: [1.573463913, -2.899617016, 1.160854941, 1.046378614, -4.346389071, 4.570784235]
    goal:
      poses:
        - {position: [0.062387218, 0.217414254, 0.60832959], orientation: [0.403849205, 0.662192656, 0.430598497, -0.461510174], branch: 2}
        - {position: [0.062387218, 0.217414254, 0.60832959], orientation: [0.590307899, 0.107206062, -0.006769769, -0.799998509], branch: 3}
        - {position: [0.062387218, 0.217414254, 0.60832959], orientation: [0.567857904, -0.106414326, -0.161389735, -0.800104209], branch: 3}
        - {position: [0.062387218, 0.217414254, 0.60832959], orientation: [0.3941229, 0.672343572, 0.439518356, -0.446592516], branch: 2}
        - {position: [0.062387218, 0.217414254, 0.60832959], orientation: [0.57515971, 0.29338186, 0.133043427, -0.75194271], branch: 7}
      region: {position: [0.062387218, 0.217414254, 0.60832959], orientation: [0.587718339, 0.040568866, -0.055645301, -0.806129593], free_axis: [0.943039358, -0.302981509, 0.137400781]}
    allowed_contacts:
      - [cutter_disc, v1_cane7_0]
      - [cutter_disc, v1_cane7_1]
      - [cutter_disc, v1_cane7_2]
      - [cutter_disc, v1_cane7_3]
  - id: "vine2_cane0_0"
    scene: 2
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.017051675, -0.491061652, 0.59396456], orientation: [0.840209264, -0.067001229, -0.112787556, -0.526154155], branch: 1}
        - {position: [-0.017051675, -0.491061652, 0.59396456], orientation: [0.627088953, -0.354251482, -0.570466551, -0.3947572], branch: 4}
        - {position: [-0.017051675, -0.491061652, 0.59396456], orientation: [0.579997421, -0.384368428, -0.618284427, -0.365497293], branch: 3}
        - {position: [-0.017051675, -0.491061652, 0.59396456], orientation: [0.570536627, -0.38987721, -0.627025197, -0.35961524], branch: 2}
        - {position: [-0.017051675, -0.491061652, 0.59396456], orientation: [0.839031977, -0.072291502, -0.121235235, -0.525453422], branch: 4}
      region: {position: [-0.017051675, -0.491061652, 0.59396456], orientation: [0.84774408, 0.002584446, -0.001616976, -0.53039672], free_axis: [0.899273001, 0.437345281, 0.006097176]}
    allowed_contacts:
      - [cutter_disc, v2_cane0_0]
      - [cutter_disc, v2_cane0_1]
      - [cutter_disc, v2_cane0_2]
  - id: "vine2_cane0_1"
    scene: 2
    start: [-1.296306759, -2.838701839, 0.418950469, -0.629950683, -1.393919112, -1.593131549]
    goal:
      poses:
        - {position: [0.03048494, -0.468294299, 0.594146053], orientation: [0.154207828, 0.524381926, 0.831982306, -0.095126146], branch: 7}
        - {position: [0.03048494, -0.468294299, 0.594146053], orientation: [0.605993166, -0.370491383, -0.590547961, -0.383094666], branch: 2}
        - {position: [0.03048494, -0.468294299, 0.594146053], orientation: [0.820143764, -0.129148, -0.208179772, -0.517055299], branch: 1}
        - {position: [0.03048494, -0.468294299, 0.594146053], orientation: [0.546385649, -0.405619388, -0.646093905, -0.345685262], branch: 3}
        - {position: [0.03048494, -0.468294299, 0.594146053], orientation: [0.638294765, -0.348324685, -0.555476737, -0.403355057], branch: 2}
      region: {position: [0.03048494, -0.468294299, 0.594146053], orientation: [0.846152333, 0.001455833, -0.000916938, -0.532938335], free_axis: [0.901891361, 0.431949223, 0.003441056]}
    allowed_contacts:
      - [cutter_disc, v2_cane0_0]
      - [cutter_disc, v2_cane0_1]
      - [cutter_disc, v2_cane0_2]
      - [cutter_disc, v2_cane0_3]
  - id: "vine2_cane1_2"
    scene: 2
    start: [-1.222503449, -3.0115235, 0.756699853, -0.91488725, -1.472375817, -1.571475069]
    goal:
      poses:
        - {position: [-0.031761897, -0.457774941, 0.594547026], orientation: [0.491881389, -0.425470876, -0.512278131, -0.560890675], branch: 4}
        - {position: [-0.031761897, -0.457774941, 0.594547026], orientation: [0.699541921, 0.228240004, 0.122545034, -0.665980718], branch: 1}
        - {position: [-0.031761897, -0.457774941, 0.594547026], orientation: [0.697319724, -0.023898303, -0.134615698, -0.703599806], branch: 4}
        - {position: [-0.031761897, -0.457774941, 0.594547026], orientation: [0.445918872, 0.610220181, 0.552749983, -0.351077123], branch: 2}
        - {position: [-0.031761897, -0.457774941, 0.594547026], orientation: [0.705468368, 0.029080278, -0.08179588, -0.703404687], branch: 1}
      region: {position: [-0.031761897, -0.457774941, 0.594547026], orientation: [0.708052675, 0.055604923, -0.055114372, -0.701806176], free_axis: [0.987702219, 0.008752368, 0.156101643]}
    allowed_contacts:
      - [cutter_disc, v2_cane1_0]
      - [cutter_disc, v2_cane1_1]
      - [cutter_disc, v2_cane1_2]
      - [cutter_disc, v2_cane0_0]
      - [cutter_disc, v2_cane0_1]
      - [cutter_disc, v2_cane0_2]
      - [cutter_disc, v2_cane0_3]
  - id: "vine2_cane1_3"
    scene: 2
    start: [-1.351208722, -2.279766285, 0.696554653, 1.215641788, -1.430191955, -1.349065683]
    goal:
      poses:
        - {position: [0.030138038, -0.451353854, 0.603041754], orientation: [0.390081696, 0.597917554, 0.648881282, -0.263218446], branch: 0}
        - {position: [0.030138038, -0.451353854, 0.603041754], orientation: [0.117195208, 0.653019468, 0.747981238, -0.018839485], branch: 1}
        - {position: [0.030138038, -0.451353854, 0.603041754], orientation: [0.684873477, -0.201652188, -0.322736688, -0.621390173], branch: 1}
        - {position: [0.030138038, -0.451353854, 0.603041754], orientation: [0.428475545, 0.580968872, 0.624194966, -0.298771687], branch: 2}
        - {position: [0.030138038, -0.451353854, 0.603041754], orientation: [0.489482911, 0.547726758, 0.577595991, -0.356068463], branch: 0}
      region: {position: [0.030138038, -0.451353854, 0.603041754], orientation: [0.756004278, 0.047389762, -0.040843355, -0.651570074], free_axis: [0.981308414, 0.146421297, 0.124878342]}
    allowed_contacts:
      - [cutter_disc, v2_cane1_0]
      - [cutter_disc, v2_cane1_1]
      - [cutter_disc, v2_cane1_2]
      - [cutter_disc, v2_cane1_3]
  - id: "vine2_cane2_4"
    scene: 2
    start: [-1.216790022, -2.166331631, 0.440618669, 1.250053276, -1.444684678, -1.365456553]
    goal:
      poses:
        - {position: [-0.02598424, -0.3580019, 0.599177599], orientation: [0.470236235, 0.408031194, 0.653405175, -0.430639182], branch: 2}
        - {position: [-0.02598424, -0.3580019, 0.599177599], orientation: [0.482151641, 0.400057139, 0.644662885, -0.438056897], branch: 2}
        - {position: [-0.02598424, -0.3580019, 0.599177599], orientation: [0.782785432, -0.244136371, -0.187902655, -0.54068197], branch: 1}
        - {position: [-0.02598424, -0.3580019, 0.599177599], orientation: [0.804072194, -0.082760281, 0.039094078, -0.587443866], branch: 6}
        - {position: [-0.02598424, -0.3580019, 0.599177599], orientation: [0.687878013, -0.397727087, -0.418191678, -0.440173516], branch: 1}
      region: {position: [-0.02598424, -0.3580019, 0.599177599], orientation: [0.803266649, -0.07248656, 0.053133135, -0.588799846], free_axis: [0.938223683, 0.29612088, -0.179021635]}
    allowed_contacts:
      - [cutter_disc, v2_cane2_0]
      - [cutter_disc, v2_cane2_1]
      - [cutter_disc, v2_cane2_2]
      - [cutter_disc, v2_cane1_0]
      - [cutter_disc, v2_cane1_1]
      - [cutter_disc, v2_cane1_2]
      - [cutter_disc, v2_cane1_3]
  - id: "vine2_cane2_5"
    scene: 2
    start: [-1.327493602, -2.291339053, 1.067169905, 1.036137826, -1.598110353, -1.759248096]
    goal:
      poses:
        - {position: [0.0483284, -0.331919416, 0.586253115], orientation: [0.716035009, 0.221937025, 0.380830686, -0.541300111], branch: 5}
        - {position: [0.0483284, -0.331919416, 0.586253115], orientation: [0.682322341, 0.265663252, 0.438376971, -0.521234007], branch: 1}
        - {position: [0.0483284, -0.331919416, 0.586253115], orientation: [0.800305082, 0.036806215, 0.13133896, -0.583872551], branch: 1}
        - {position: [0.0483284, -0.331919416, 0.586253115], orientation: [0.629482777, -0.412243686, -0.511360519, -0.415110825], branch: 3}
        - {position: [0.0483284, -0.331919416, 0.586253115], orientation: [0.208789502, -0.57749654, -0.783674097, -0.093592735], branch: 6}
      region: {position: [0.0483284, -0.331919416, 0.586253115], orientation: [0.810539683, -0.038366761, 0.027632755, -0.583772083], free_axis: [0.94422052, 0.315476293, -0.094458027]}
    allowed_contacts:
      - [cutter_disc, v2_cane2_0]
      - [cutter_disc, v2_cane2_1]
      - [cutter_disc, v2_cane2_2]
      - [cutter_disc, v2_cane2_3]
  - id: "vine2_cane3_6"
    scene: 2
    start: [-1.169654945, -1.907063433, -1.421500562, 0.0488321, -1.661751561, -1.487919243]
    goal:
      poses:
        - {position: [0.050785455, -0.099596276, 0.629189659], orientation: [0.638708237, -0.096286435, -0.317638665, -0.694180372], branch: 4}
        - {position: [0.050785455, -0.099596276, 0.629189659], orientation: [0.022738511, 0.671202899, 0.71296949, 0.201603905], branch: 2}
        - {position: [0.050785455, -0.099596276, 0.629189659], orientation: [0.659422505, -0.047338589, -0.272037669, -0.69922566], branch: 2}
        - {position: [0.050785455, -0.099596276, 0.629189659], orientation: [0.525960073, -0.284500514, -0.481880209, -0.64048179], branch: 3}
        - {position: [0.050785455, -0.099596276, 0.629189659], orientation: [0.701062266, 0.096357653, -0.131735466, -0.69417049], branch: 3}
      region: {position: [0.050785455, -0.099596276, 0.629189659], orientation: [0.704348884, 0.114975309, -0.11285027, -0.691330706], free_axis: [0.947926032, 0.017685068, 0.317999175]}
    allowed_contacts:
      - [cutter_disc, v2_cane3_0]
      - [cutter_disc, v2_cane3_1]
      - [cutter_disc, v2_cane3_2]
      - [cutter_disc, v2_cane3_3]
      - [cutter_disc, v2_cane2_0]
      - [cutter_disc, v2_cane2_1]
      - [cutter_disc, v2_cane2_2]
      - [cutter_disc, v2_cane2_3]
  - id: "vine2_cane4_7"
    scene: 2
    start: [-0.879823591, -1.223523782, -2.092676796, -0.263790118, -2.064980787, -2.139542798]
    goal:
      poses:
        - {position: [-0.020090978, -0.024328199, 0.622531684], orientation: [0.490174772, 0.454592023, 0.712364369, -0.213569172], branch: 2}
        - {position: [-0.020090978, -0.024328199, 0.622531684], orientation: [0.633913519, -0.27711899, -0.588122396, -0.418892306], branch: 2}
        - {position: [-0.020090978, -0.024328199, 0.622531684], orientation: [0.658246709, -0.259134169, -0.560754467, -0.430250137], branch: 4}
        - {position: [-0.020090978, -0.024328199, 0.622531684], orientation: [0.58756395, -0.308040095, -0.634431167, -0.396707698], branch: 2}
        - {position: [-0.020090978, -0.024328199, 0.622531684], orientation: [0.616740709, 0.40566191, 0.606106591, -0.296148803], branch: 0}
      region: {position: [-0.020090978, -0.024328199, 0.622531684], orientation: [0.863990715, 0.061384206, -0.035416752, -0.498495414], free_axis: [0.857042759, 0.495468603, 0.141380945]}
    allowed_contacts:
      - [cutter_disc, v2_cane4_0]
      - [cutter_disc, v2_cane4_1]
      - [cutter_disc, v2_cane4_2]
      - [cutter_disc, v2_cane3_0]
      - [cutter_disc, v2_cane3_1]
      - [cutter_disc, v2_cane3_2]
      - [cutter_disc, v2_cane3_3]
  - id: "vine2_cane4_8"
    scene: 2
    start: [-0.663050644, -2.992927031, 1.992965278, -2.14725481, -1.953619935, -1.714755285]
    goal:
      poses:
        - {position: [0.035045048, -0.002336586, 0.629894065], orientation: [0.351985171, 0.536517939, 0.747815047, -0.170374869], branch: 2}
        - {position: [0.035045048, -0.002336586, 0.629894065], orientation: [0.39619418, 0.525336023, 0.725362721, -0.202240346], branch: 2}
        - {position: [0.035045048, -0.002336586, 0.629894065], orientation: [0.513997815, 0.483192921, 0.64724582, -0.28879698], branch: 5}
        - {position: [0.035045048, -0.002336586, 0.629894065], orientation: [0.44279631, 0.510980899, 0.697891347, -0.236172851], branch: 5}
        - {position: [0.035045048, -0.002336586, 0.629894065], orientation: [0.626501908, -0.307601636, -0.539088364, -0.471444937], branch: 3}
      region: {position: [0.035045048, -0.002336586, 0.629894065], orientation: [0.82578785, 0.050927274, -0.034573561, -0.560611726], free_axis: [0.92237123, 0.36624181, 0.122874936]}
    allowed_contacts:
      - [cutter_disc, v2_cane4_0]
      - [cutter_disc, v2_cane4_1]
      - [cutter_disc, v2_cane4_2]
      - [cutter_disc, v2_cane4_3]
  - id: "vine2_cane5_9"
    scene: 2
    start: [-3.122020792, -2.264634073, 1.098893608, -0.850209415, -2.26414237, -3.611301158]
    goal:
      poses:
        - {position: [-0.024746038, 0.025831303, 0.597528569], orientation: [0.306374092, 0.464638291, 0.744047187, -0.369648424], branch: 5}
        - {position: [-0.024746038, 0.025831303, 0.597528569], orientation: [0.453112265, 0.378500682, 0.664951559, -0.457455935], branch: 7}
        - {position: [-0.024746038, 0.025831303, 0.597528569], orientation: [0.487599723, 0.353811548, 0.640092033, -0.476808229], branch: 0}
        - {position: [-0.024746038, 0.025831303, 0.597528569], orientation: [0.599892715, -0.503080186, -0.536283537, -0.315339539], branch: 5}
        - {position: [-0.024746038, 0.025831303, 0.597528569], orientation: [0.710777502, -0.413023576, -0.377182508, -0.426544516], branch: 3}
      region: {position: [-0.024746038, 0.025831303, 0.597528569], orientation: [0.800780966, -0.108189215, 0.078874238, -0.583801158], free_axis: [0.917927027, 0.294942603, -0.265365471]}
    allowed_contacts:
      - [cutter_disc, v2_cane5_0]
      - [cutter_disc, v2_cane5_1]
      - [cutter_disc, v2_cane5_2]
      - [cutter_disc, v2_cane4_0]
      - [cutter_disc, v2_cane4_1]
      - [cutter_disc, v2_cane4_2]
      - [cutter_disc, v2_cane4_3]
  - id: "vine2_cane5_10"
    scene: 2
    start: [-3.95594203, -2.41648525, 1.098735981, 1.39586615, -4.248799299, -1.805064477]
    goal:
      poses:
        - {position: [0.032084995, 0.038437317, 0.57901135], orientation: [0.527293481, -0.578158517, -0.562794811, -0.266376266], branch: 7}
        - {position: [0.032084995, 0.038437317, 0.57901135], orientation: [0.540399807, -0.571725647, -0.550222194, -0.279916721], branch: 2}
        - {position: [0.032084995, 0.038437317, 0.57901135], orientation: [0.290952787, -0.635196642, -0.714228878, -0.041818803], branch: 5}
        - {position: [0.032084995, 0.038437317, 0.57901135], orientation: [0.720888607, -0.402429242, -0.27403655, -0.493228437], branch: 0}
        - {position: [0.032084995, 0.038437317, 0.57901135], orientation: [0.706318792, -0.426535915, -0.309661392, -0.472536453], branch: 7}
      region: {position: [0.032084995, 0.038437317, 0.57901135], orientation: [0.764802742, -0.121491964, 0.099263188, -0.624870617], free_axis: [0.931686164, 0.189552828, -0.309888073]}
    allowed_contacts:
      - [cutter_disc, v2_cane5_0]
      - [cutter_disc, v2_cane5_1]
      - [cutter_disc, v2_cane5_2]
      - [cutter_disc, v2_cane5_3]
  - id: "vine2_cane6_11"
    scene: 2
    start: [-4.661245003, -0.627879032, -1.356331805, 4.050743871, -4.365404228, -1.548007346]
    goal:
      poses:
        - {position: [-0.01593567, 0.074832044, 0.609864112], orientation: [0.832739317, 0.021478896, 0.068038384, -0.549048874], branch: 6}
        - {position: [-0.01593567, 0.074832044, 0.609864112], orientation: [0.834637892, 0.001857945, 0.03825678, -0.549465701], branch: 1}
        - {position: [-0.01593567, 0.074832044, 0.609864112], orientation: [0.13628469, 0.537821037, 0.824324253, -0.112536844], branch: 2}
        - {position: [-0.01593567, 0.074832044, 0.609864112], orientation: [0.691039482, -0.32784118, -0.469625836, -0.440949169], branch: 5}
        - {position: [-0.01593567, 0.074832044, 0.609864112], orientation: [0.313105906, 0.500236508, 0.774628093, -0.227331133], branch: 2}
      region: {position: [-0.01593567, 0.074832044, 0.609864112], orientation: [0.835445721, -0.016272363, 0.010697565, -0.549227839], free_axis: [0.917351947, 0.396167983, -0.038940154]}
    allowed_contacts:
      - [cutter_disc, v2_cane6_0]
      - [cutter_disc, v2_cane6_1]
      - [cutter_disc, v2_cane6_2]
      - [cutter_disc, v2_cane5_0]
      - [cutter_disc, v2_cane5_1]
      - [cutter_disc, v2_cane5_2]
      - [cutter_disc, v2_cane5_3]
  - id: "vine2_cane6_12"
    scene: 2
    start: [-3.409321467, -1.042871355, -2.25186238, 1.79558435, -4.685204696, -2.46650843]
    goal:
      poses:
        - {position: [0.041303641, 0.099581657, 0.609559854], orientation: [0.801247637, 0.102916406, 0.215397002, -0.548647947], branch: 3}
        - {position: [0.041303641, 0.099581657, 0.609559854], orientation: [0.472218794, 0.433119249, 0.682204554, -0.352156319], branch: 5}
        - {position: [0.041303641, 0.099581657, 0.609559854], orientation: [0.623507888, 0.334834504, 0.547386113, -0.44664551], branch: 5}
        - {position: [0.041303641, 0.099581657, 0.609559854], orientation: [0.733527261, 0.222027233, 0.387725936, -0.512162342], branch: 4}
        - {position: [0.041303641, 0.099581657, 0.609559854], orientation: [0.365734003, 0.480589963, 0.744736385, -0.283971202], branch: 5}
      region: {position: [0.041303641, 0.099581657, 0.609559854], orientation: [0.829455403, -0.029662379, 0.019934351, -0.55742847], free_axis: [0.923541512, 0.376787287, -0.071431191]}
    allowed_contacts:
      - [cutter_disc, v2_cane6_0]
      - [cutter_disc, v2_cane6_1]
      - [cutter_disc, v2_cane6_2]
      - [cutter_disc, v2_cane6_3]
  - id: "vine3_cane0_0"
    scene: 3
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.030234963, -0.196757833, 0.608436931], orientation: [0.296317897, -0.483401481, -0.767112796, -0.300094435], branch: 2}
        - {position: [0.030234963, -0.196757833, 0.608436931], orientation: [0.253362117, -0.499285252, -0.782351568, -0.272851424], branch: 2}
        - {position: [0.030234963, -0.196757833, 0.608436931], orientation: [0.224700005, -0.508891512, -0.791060204, -0.254485935], branch: 2}
        - {position: [0.030234963, -0.196757833, 0.608436931], orientation: [0.176205133, -0.52341799, -0.803254685, -0.223085791], branch: 2}
        - {position: [0.030234963, -0.196757833, 0.608436931], orientation: [0.166693562, 0.568892147, 0.805282307, -0.009766622], branch: 5}
      region: {position: [0.030234963, -0.196757833, 0.608436931], orientation: [0.820865345, 0.071935416, -0.049461326, -0.564410275], free_axis: [0.919493628, 0.352532675, 0.173931541]}
    allowed_contacts:
      - [cutter_disc, v3_cane0_0]
      - [cutter_disc, v3_cane0_1]
      - [cutter_disc, v3_cane0_2]
  - id: "vine3_cane2_1"
    scene: 3
    start: [-1.082685599, -2.728952519, 1.015476849, -0.709617366, -1.777243801, -1.622869184]
    goal:
      poses:
        - {position: [0.11440786, -0.195261189, 0.56568771], orientation: [0.587473812, -0.133580408, 0.061379364, -0.795778467], branch: 4}
        - {position: [0.11440786, -0.195261189, 0.56568771], orientation: [0.517346347, -0.564027917, -0.28503625, -0.577043848], branch: 0}
        - {position: [0.11440786, -0.195261189, 0.56568771], orientation: [0.50737706, -0.583282484, -0.302425899, -0.557573886], branch: 4}
        - {position: [0.11440786, -0.195261189, 0.56568771], orientation: [0.574364156, -0.391053173, -0.137835851, -0.705821868], branch: 6}
        - {position: [0.11440786, -0.195261189, 0.56568771], orientation: [0.58548646, -0.110852562, 0.078092965, -0.799261411], branch: 3}
      region: {position: [0.11440786, -0.195261189, 0.56568771], orientation: [0.581443502, -0.075269603, 0.104001733, -0.803393789], free_axis: [0.918599858, -0.302214188, -0.254638735]}
    allowed_contacts:
      - [cutter_disc, v3_cane2_0]
      - [cutter_disc, v3_cane2_1]
      - [cutter_disc, v3_cane2_2]
      - [cutter_disc, v3_cane2_3]
      - [cutter_disc, v3_cane0_0]
      - [cutter_disc, v3_cane0_1]
      - [cutter_disc, v3_cane0_2]
  - id: "vine3_cane3_2"
    scene: 3
    start: [1.29997389, -1.65506118, 1.797217229, 0.59299634, -1.362173042, -4.553330549]
    goal:
      poses:
        - {position: [0.025636161, -0.125656985, 0.597990436], orientation: [0.778124157, -0.17701235, -0.286503231, -0.530193665], branch: 3}
        - {position: [0.025636161, -0.125656985, 0.597990436], orientation: [0.640645541, -0.341508423, -0.526435747, -0.442505019], branch: 0}
        - {position: [0.025636161, -0.125656985, 0.597990436], orientation: [0.725628346, -0.255428434, -0.401278966, -0.497187097], branch: 4}
        - {position: [0.025636161, -0.125656985, 0.597990436], orientation: [0.668099932, -0.317150856, -0.491125022, -0.460276036], branch: 3}
        - {position: [0.025636161, -0.125656985, 0.597990436], orientation: [0.738297945, -0.23911972, -0.377461852, -0.505233069], branch: 3}
      region: {position: [0.025636161, -0.125656985, 0.597990436], orientation: [0.829155366, 0.011747022, -0.007917323, -0.558838709], free_axis: [0.926542218, 0.375122611, 0.028329225]}
    allowed_contacts:
      - [cutter_disc, v3_cane3_0]
      - [cutter_disc, v3_cane3_1]
      - [cutter_disc, v3_cane2_0]
      - [cutter_disc, v3_cane2_1]
      - [cutter_disc, v3_cane2_2]
      - [cutter_disc, v3_cane2_3]
  - id: "vine3_cane3_3"
    scene: 3
    start: [-0.917076186, -2.8469959, 1.451138973, 1.174376268, -4.455662066, -4.798497522]
    goal:
      poses:
        - {position: [0.08607685, -0.099949313, 0.60095455], orientation: [0.81646457, -0.087626018, -0.183739383, -0.540321317], branch: 3}
        - {position: [0.08607685, -0.099949313, 0.60095455], orientation: [0.416107307, -0.457574746, -0.726105546, -0.300417704], branch: 5}
        - {position: [0.08607685, -0.099949313, 0.60095455], orientation: [0.745328317, -0.218970747, -0.380605117, -0.501674453], branch: 4}
        - {position: [0.08607685, -0.099949313, 0.60095455], orientation: [0.830431574, -0.034831041, -0.103720569, -0.546271218], branch: 4}
        - {position: [0.08607685, -0.099949313, 0.60095455], orientation: [0.789166904, -0.150606074, -0.27855009, -0.526253984], branch: 4}
      region: {position: [0.08607685, -0.099949313, 0.60095455], orientation: [0.836746161, 0.023224837, -0.015179485, -0.546887604], free_axis: [0.914507125, 0.40074911, 0.055469531]}
    allowed_contacts:
      - [cutter_disc, v3_cane3_0]
      - [cutter_disc, v3_cane3_1]
      - [cutter_disc, v3_cane3_2]
      - [cutter_disc, v3_cane3_3]
  - id: "vine3_cane4_4"
    scene: 3
    start: [1.75598324, -1.996631048, 2.31231348, 3.505628038, -4.499498759, -1.472028502]
    goal:
      poses:
        - {position: [0.03994282, -0.106917439, 0.613331111], orientation: [0.795950929, 0.011169195, -0.196843662, -0.572354734], branch: 5}
        - {position: [0.03994282, -0.106917439, 0.613331111], orientation: [0.735670228, -0.111134707, -0.362042295, -0.561572586], branch: 4}
        - {position: [0.03994282, -0.106917439, 0.613331111], orientation: [0.775328664, -0.039696015, -0.266741019, -0.571085737], branch: 0}
        - {position: [0.03994282, -0.106917439, 0.613331111], orientation: [0.750300057, -0.08732538, -0.330658634, -0.565764059], branch: 3}
        - {position: [0.03994282, -0.106917439, 0.613331111], orientation: [0.184215972, 0.572106129, 0.798967949, 0.020230406], branch: 4}
      region: {position: [0.03994282, -0.106917439, 0.613331111], orientation: [0.816975733, 0.100819448, -0.06954106, -0.563515866], free_axis: [0.906735393, 0.344570616, 0.243109066]}
    allowed_contacts:
      - [cutter_disc, v3_cane4_0]
      - [cutter_disc, v3_cane4_1]
      - [cutter_disc, v3_cane4_2]
      - [cutter_disc, v3_cane3_0]
      - [cutter_disc, v3_cane3_1]
      - [cutter_disc, v3_cane3_2]
      - [cutter_disc, v3_cane3_3]
  - id: "vine3_cane4_5"
    scene: 3
    start: [1.654544394, -2.191253242, 2.375527441, 3.826815301, -4.345465948, -1.523252926]
    goal:
      poses:
        - {position: [0.106535342, -0.091559677, 0.632614666], orientation: [0.73298659, 0.285844025, 0.082878303, -0.611682138], branch: 2}
        - {position: [0.106535342, -0.091559677, 0.632614666], orientation: [0.724502733, 0.331781875, 0.138686496, -0.58803285], branch: 5}
        - {position: [0.106535342, -0.091559677, 0.632614666], orientation: [0.719118994, 0.067336303, -0.164335108, -0.671809249], branch: 7}
        - {position: [0.106535342, -0.091559677, 0.632614666], orientation: [0.725898613, 0.325681205, 0.131184442, -0.591433511], branch: 5}
        - {position: [0.106535342, -0.091559677, 0.632614666], orientation: [0.730418206, 0.123765696, -0.103089278, -0.66373481], branch: 4}
      region: {position: [0.106535342, -0.091559677, 0.632614666], orientation: [0.729654471, 0.1189679, -0.10836285, -0.664611529], free_axis: [0.944090146, 0.088276309, 0.31764932]}
    allowed_contacts:
      - [cutter_disc, v3_cane4_0]
      - [cutter_disc, v3_cane4_1]
      - [cutter_disc, v3_cane4_2]
      - [cutter_disc, v3_cane4_3]
  - id: "vine3_cane5_6"
    scene: 3
    start: [2.264133858, -2.504727589, 2.344228484, 4.698081983, -4.438705397, -2.192676722]
    goal:
      poses:
        - {position: [0.042919187, 0.044540754, 0.591223641], orientation: [0.72100246, -0.186720817, -0.436385668, -0.504834962], branch: 3}
        - {position: [0.042919187, 0.044540754, 0.591223641], orientation: [0.420052515, 0.508908407, 0.730638681, -0.175314674], branch: 2}
        - {position: [0.042919187, 0.044540754, 0.591223641], orientation: [0.568985443, 0.458560393, 0.62171743, -0.281860547], branch: 0}
        - {position: [0.042919187, 0.044540754, 0.591223641], orientation: [0.29003249, 0.531271221, 0.791301556, -0.08645167], branch: 6}
        - {position: [0.042919187, 0.044540754, 0.591223641], orientation: [0.386878524, 0.516255543, 0.748733601, -0.152326019], branch: 5}
      region: {position: [0.042919187, 0.044540754, 0.591223641], orientation: [0.841521119, 0.0726358, -0.046034816, -0.533335769], free_axis: [0.890939075, 0.420553996, 0.171353148]}
    allowed_contacts:
      - [cutter_disc, v3_cane5_0]
      - [cutter_disc, v3_cane5_1]
      - [cutter_disc, v3_cane5_2]
      - [cutter_disc, v3_cane4_0]
      - [cutter_disc, v3_cane4_1]
      - [cutter_disc, v3_cane4_2]
      - [cutter_disc, v3_cane4_3]
  - id: "vine3_cane5_7"
    scene: 3
    start: [3.609923683, -2.191343463, 1.092443593, 5.657344673, -2.168571512, -3.109046165]
    goal:
      poses:
        - {position: [0.09649979, 0.074006963, 0.604699931], orientation: [0.427069511, 0.494157788, 0.744808106, -0.136676986], branch: 2}
        - {position: [0.09649979, 0.074006963, 0.604699931], orientation: [0.310575749, 0.509063911, 0.800418757, -0.061044681], branch: 2}
        - {position: [0.09649979, 0.074006963, 0.604699931], orientation: [0.760017161, 0.343670312, 0.39937626, -0.380477641], branch: 2}
        - {position: [0.09649979, 0.074006963, 0.604699931], orientation: [0.512665636, 0.474382261, 0.688695453, -0.194509612], branch: 5}
        - {position: [0.09649979, 0.074006963, 0.604699931], orientation: [0.63452132, 0.428617783, 0.578368546, -0.281352652], branch: 0}
      region: {position: [0.09649979, 0.074006963, 0.604699931], orientation: [0.856751417, 0.094737286, -0.05571796, -0.503882293], free_axis: [0.8528466, 0.474254963, 0.218483195]}
    allowed_contacts:
      - [cutter_disc, v3_cane5_0]
      - [cutter_disc, v3_cane5_1]
      - [cutter_disc, v3_cane5_2]
      - [cutter_disc, v3_cane5_3]
  - id: "vine3_cane6_8"
    scene: 3
    start: [2.44982865, -2.356168463, 1.178081886, 5.247498606, -1.61207922, -4.284967265]
    goal:
      poses:
        - {position: [0.125032678, 0.12371778, 0.573750897], orientation: [0.602593309, -0.129766907, -0.162349812, -0.770509178], branch: 6}
        - {position: [0.125032678, 0.12371778, 0.573750897], orientation: [0.61751046, -0.038201186, -0.090316052, -0.780425853], branch: 2}
        - {position: [0.125032678, 0.12371778, 0.573750897], orientation: [0.52822175, 0.477783632, 0.332352132, -0.618260983], branch: 3}
        - {position: [0.125032678, 0.12371778, 0.573750897], orientation: [0.58871671, 0.328971557, 0.207096093, -0.70873236], branch: 1}
        - {position: [0.125032678, 0.12371778, 0.573750897], orientation: [0.594242412, -0.166055874, -0.1906623, -0.763511159], branch: 5}
      region: {position: [0.125032678, 0.12371778, 0.573750897], orientation: [0.623000373, 0.029280356, -0.036697308, -0.780811439], free_axis: [0.970742615, -0.221047686, 0.093790701]}
    allowed_contacts:
      - [cutter_disc, v3_cane6_0]
      - [cutter_disc, v3_cane6_1]
      - [cutter_disc, v3_cane6_2]
      - [cutter_disc, v3_cane6_3]
      - [cutter_disc, v3_cane5_0]
      - [cutter_disc, v3_cane5_1]
      - [cutter_disc, v3_cane5_2]
      - [cutter_disc, v3_cane5_3]
  - id: "vine3_cane7_9"
    scene: 3
    start: [1.378799361, -1.459409995, -1.828384691, 6.100360335, -1.631372237, -4.633807536]
    goal:
      poses:
        - {position: [0.118907984, 0.120394645, 0.549287259], orientation: [0.499504977, -0.638891272, -0.364574492, -0.457600437], branch: 5}
        - {position: [0.118907984, 0.120394645, 0.549287259], orientation: [0.616602547, -0.188690342, 0.047128354, -0.762873628], branch: 3}
        - {position: [0.118907984, 0.120394645, 0.549287259], orientation: [0.615445787, -0.172232605, 0.060384318, -0.766756902], branch: 6}
        - {position: [0.118907984, 0.120394645, 0.549287259], orientation: [0.600868766, -0.062857933, 0.146207077, -0.783344814], branch: 2}
        - {position: [0.118907984, 0.120394645, 0.549287259], orientation: [0.609331084, -0.115323105, 0.105524466, -0.777355002], branch: 2}
      region: {position: [0.118907984, 0.120394645, 0.549287259], orientation: [0.606305885, -0.094587725, 0.121708492, -0.780149588], free_axis: [0.922994313, -0.235160435, -0.304599848]}
    allowed_contacts:
      - [cutter_disc, v3_cane7_0]
      - [cutter_disc, v3_cane7_1]
      - [cutter_disc, v3_cane7_2]
      - [cutter_disc, v3_cane7_3]
      - [cutter_disc, v3_cane6_0]
      - [cutter_disc, v3_cane6_1]
      - [cutter_disc, v3_cane6_2]
      - [cutter_disc, v3_cane6_3]
  - id: "vine4_cane0_0"
    scene: 4
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.104677268, -0.407000285, 0.541818417], orientation: [0.121209179, 0.7471608, 0.61040805, -0.233368992], branch: 0}
        - {position: [0.104677268, -0.407000285, 0.541818417], orientation: [0.462021444, -0.583321456, -0.416924259, -0.521964009], branch: 4}
        - {position: [0.104677268, -0.407000285, 0.541818417], orientation: [0.061622513, -0.782735934, -0.619267566, 0.005899565], branch: 0}
        - {position: [0.104677268, -0.407000285, 0.541818417], orientation: [0.200584381, 0.709895524, 0.589114216, -0.329785827], branch: 7}
        - {position: [0.104677268, -0.407000285, 0.541818417], orientation: [0.575454501, -0.373426681, -0.236942547, -0.68794103], branch: 6}
      region: {position: [0.104677268, -0.407000285, 0.541818417], orientation: [0.620994303, -0.032309104, 0.04069065, -0.782091087], free_axis: [0.968718862, -0.225420694, -0.103775129]}
    allowed_contacts:
      - [cutter_disc, v4_cane0_0]
      - [cutter_disc, v4_cane0_1]
      - [cutter_disc, v4_cane0_2]
      - [cutter_disc, v4_cane0_3]
  - id: "vine4_cane1_1"
    scene: 4
    start: [1.468403656, -1.063085571, 1.103615497, 0.624433792, -1.407494156, 1.575194289]
    goal:
      poses:
        - {position: [0.046869265, -0.3505372, 0.566819104], orientation: [0.632551599, -0.000467442, -0.054571876, -0.772593144], branch: 3}
        - {position: [0.046869265, -0.3505372, 0.566819104], orientation: [0.2771643, 0.721337887, 0.571208864, -0.276716529], branch: 2}
        - {position: [0.046869265, -0.3505372, 0.566819104], orientation: [0.224955578, 0.743199639, 0.593712559, -0.2110798], branch: 2}
        - {position: [0.046869265, -0.3505372, 0.566819104], orientation: [0.203131851, 0.750409837, 0.601528941, -0.183808219], branch: 2}
        - {position: [0.046869265, -0.3505372, 0.566819104], orientation: [0.626080091, 0.192896816, 0.105467224, -0.748125125], branch: 4}
      region: {position: [0.046869265, -0.3505372, 0.566819104], orientation: [0.634074871, 0.026592984, -0.03238322, -0.772135479], free_axis: [0.977461076, -0.193800769, 0.083732353]}
    allowed_contacts:
      - [cutter_disc, v4_cane1_0]
      - [cutter_disc, v4_cane1_1]
      - [cutter_disc, v4_cane1_2]
      - [cutter_disc, v4_cane0_0]
      - [cutter_disc, v4_cane0_1]
      - [cutter_disc, v4_cane0_2]
      - [cutter_disc, v4_cane0_3]
  - id: "vine4_cane1_2"
    scene: 4
    start: [-0.819394748, -2.268564859, 0.684519106, 0.605909692, -0.9894897, -0.770283316]
    goal:
      poses:
        - {position: [0.111510502, -0.361942933, 0.574824564], orientation: [0.536045139, -0.337966082, -0.359051104, -0.68521299], branch: 7}
        - {position: [0.111510502, -0.361942933, 0.574824564], orientation: [0.357469323, 0.686206311, 0.537101265, -0.335944658], branch: 5}
        - {position: [0.111510502, -0.361942933, 0.574824564], orientation: [0.644346652, 0.138970373, 0.032855411, -0.751282337], branch: 4}
        - {position: [0.111510502, -0.361942933, 0.574824564], orientation: [0.041912888, 0.762315491, 0.643820934, 0.051117569], branch: 0}
        - {position: [0.111510502, -0.361942933, 0.574824564], orientation: [0.632761992, 0.246500476, 0.125993441, -0.723170401], branch: 4}
      region: {position: [0.111510502, -0.361942933, 0.574824564], orientation: [0.643267336, 0.041900245, -0.049691253, -0.762877633], free_axis: [0.977304374, -0.167475828, 0.12972281]}
    allowed_contacts:
      - [cutter_disc, v4_cane1_0]
      - [cutter_disc, v4_cane1_1]
      - [cutter_disc, v4_cane1_2]
      - [cutter_disc, v4_cane1_3]
  - id: "vine4_cane2_3"
    scene: 4
    start: [1.558943777, -0.127864628, -1.031226697, 1.700002743, -1.502653177, 1.378137408]
    goal:
      poses:
        - {position: [0.122958457, -0.132029032, 0.515687249], orientation: [0.541484428, 0.238070059, 0.294041925, -0.750770676], branch: 1}
        - {position: [0.122958457, -0.132029032, 0.515687249], orientation: [0.578556212, -0.406034971, -0.211987615, -0.674884851], branch: 3}
        - {position: [0.122958457, -0.132029032, 0.515687249], orientation: [0.612308261, -0.23458193, -0.068881291, -0.75186786], branch: 3}
        - {position: [0.122958457, -0.132029032, 0.515687249], orientation: [0.538331531, 0.246028908, 0.299775253, -0.748200332], branch: 1}
        - {position: [0.122958457, -0.132029032, 0.515687249], orientation: [0.16360415, -0.785197451, -0.594053635, -0.061635406], branch: 7}
      region: {position: [0.122958457, -0.132029032, 0.515687249], orientation: [0.611858131, -0.056679468, 0.072771334, -0.785570747], free_axis: [0.953066417, -0.240667921, -0.183693649]}
    allowed_contacts:
      - [cutter_disc, v4_cane2_0]
      - [cutter_disc, v4_cane2_1]
      - [cutter_disc, v4_cane2_2]
      - [cutter_disc, v4_cane2_3]
      - [cutter_disc, v4_cane1_0]
      - [cutter_disc, v4_cane1_1]
      - [cutter_disc, v4_cane1_2]
      - [cutter_disc, v4_cane1_3]
  - id: "vine4_cane3_4"
    scene: 4
    start: [1.660867817, -0.75070847, -1.190450309, 0.715540055, -1.638342297, 1.948063163]
    goal:
      poses:
        - {position: [0.054210587, -0.009421727, 0.543949421], orientation: [0.317118736, 0.47585575, 0.760748272, -0.307016414], branch: 2}
        - {position: [0.054210587, -0.009421727, 0.543949421], orientation: [0.308099073, 0.479453596, 0.764445674, -0.301366923], branch: 2}
        - {position: [0.054210587, -0.009421727, 0.543949421], orientation: [0.730502144, -0.346984936, -0.38166588, -0.447548016], branch: 3}
        - {position: [0.054210587, -0.009421727, 0.543949421], orientation: [0.404254466, 0.436512878, 0.718248254, -0.360769012], branch: 0}
        - {position: [0.054210587, -0.009421727, 0.543949421], orientation: [0.295654431, 0.484280526, 0.769344321, -0.293547518], branch: 2}
      region: {position: [0.054210587, -0.009421727, 0.543949421], orientation: [0.822868801, -0.068489067, 0.046788489, -0.562145017], free_axis: [0.918734194, 0.358604454, -0.165318865]}
    allowed_contacts:
      - [cutter_disc, v4_cane3_0]
      - [cutter_disc, v4_cane3_1]
      - [cutter_disc, v4_cane3_2]
      - [cutter_disc, v4_cane2_0]
      - [cutter_disc, v4_cane2_1]
      - [cutter_disc, v4_cane2_2]
      - [cutter_disc, v4_cane2_3]
  - id: "vine4_cane3_5"
    scene: 4
    start: [-0.526477285, -0.909963862, -2.491854378, -0.371045492, -2.226266116, 4.481357868]
    goal:
      poses:
        - {position: [0.082605246, 0.004374175, 0.540999929], orientation: [0.816311265, 0.092274728, 0.23017521, -0.521671032], branch: 2}
        - {position: [0.082605246, 0.004374175, 0.540999929], orientation: [0.824124539, -0.175826456, -0.200408214, -0.499740281], branch: 4}
        - {position: [0.082605246, 0.004374175, 0.540999929], orientation: [0.75602808, -0.285946581, -0.38440376, -0.445970677], branch: 3}
        - {position: [0.082605246, 0.004374175, 0.540999929], orientation: [0.755308309, 0.19280329, 0.385816106, -0.493439138], branch: 4}
        - {position: [0.082605246, 0.004374175, 0.540999929], orientation: [0.498309841, 0.395558308, 0.686317718, -0.352404478], branch: 0}
      region: {position: [0.082605246, 0.004374175, 0.540999929], orientation: [0.847810888, -0.038016535, 0.023694037, -0.528403288], free_axis: [0.89417059, 0.438689417, -0.089501679]}
    allowed_contacts:
      - [cutter_disc, v4_cane3_0]
      - [cutter_disc, v4_cane3_1]
      - [cutter_disc, v4_cane3_2]
  - id: "vine4_cane4_6"
    scene: 4
    start: [-0.248940168, -0.865500515, -2.521223418, -0.572505157, -2.306311622, 4.197828171]
    goal:
      poses:
        - {position: [0.059000933, -0.024485118, 0.529094615], orientation: [0.622471994, -0.317621596, -0.367491903, -0.613673235], branch: 7}
        - {position: [0.059000933, -0.024485118, 0.529094615], orientation: [0.089355823, -0.67987907, -0.717312498, -0.123461603], branch: 6}
        - {position: [0.059000933, -0.024485118, 0.529094615], orientation: [0.608056613, -0.340713467, -0.390882127, -0.601159422], branch: 4}
        - {position: [0.059000933, -0.024485118, 0.529094615], orientation: [0.689156251, -0.17152513, -0.218140653, -0.669370934], branch: 4}
        - {position: [0.059000933, -0.024485118, 0.529094615], orientation: [0.204170612, -0.650967665, -0.693423423, -0.231774494], branch: 6}
      region: {position: [0.059000933, -0.024485118, 0.529094615], orientation: [0.722600969, 0.020110662, -0.019222977, -0.690705349], free_axis: [0.997435534, 0.045043365, 0.055618794]}
    allowed_contacts:
      - [cutter_disc, v4_cane4_0]
      - [cutter_disc, v4_cane4_1]
      - [cutter_disc, v4_cane4_2]
      - [cutter_disc, v4_cane3_0]
      - [cutter_disc, v4_cane3_1]
      - [cutter_disc, v4_cane3_2]
  - id: "vine4_cane4_7"
    scene: 4
    start: [1.384178935, -0.060761094, -2.045471771, -3.604321581, -1.796250574, 1.648384532]
    goal:
      poses:
        - {position: [0.114666658, -0.020823249, 0.533045475], orientation: [0.699788043, -0.147626811, -0.208024705, -0.66725463], branch: 3}
        - {position: [0.114666658, -0.020823249, 0.533045475], orientation: [0.643053678, -0.279888285, -0.345629209, -0.62344604], branch: 3}
        - {position: [0.114666658, -0.020823249, 0.533045475], orientation: [0.479992754, 0.545581617, 0.550076848, -0.411537503], branch: 5}
        - {position: [0.114666658, -0.020823249, 0.533045475], orientation: [0.625928792, -0.309156273, -0.37575355, -0.609462727], branch: 7}
        - {position: [0.114666658, -0.020823249, 0.533045475], orientation: [0.670160534, -0.225758598, -0.289590128, -0.645023622], branch: 3}
      region: {position: [0.114666658, -0.020823249, 0.533045475], orientation: [0.729649537, 0.025933798, -0.024272122, -0.682898129], free_axis: [0.995293671, 0.065955166, 0.070995941]}
    allowed_contacts:
      - [cutter_disc, v4_cane4_0]
      - [cutter_disc, v4_cane4_1]
      - [cutter_disc, v4_cane4_2]
      - [cutter_disc, v4_cane4_3]
  - id: "vine4_cane5_8"
    scene: 4
    start: [1.712216528, -0.03665007, -1.986333811, -3.705548673, -1.544303666, 1.47078429]
    goal:
      poses:
        - {position: [0.044723368, 0.242435146, 0.541074872], orientation: [0.222669025, -0.548775018, -0.786505392, -0.17513924], branch: 6}
        - {position: [0.044723368, 0.242435146, 0.541074872], orientation: [0.763986902, -0.186952817, -0.290682368, -0.54486367], branch: 4}
        - {position: [0.044723368, 0.242435146, 0.541074872], orientation: [0.41440203, 0.50590658, 0.704587243, -0.275474693], branch: 5}
        - {position: [0.044723368, 0.242435146, 0.541074872], orientation: [0.747574666, -0.21545846, -0.330612076, -0.534233494], branch: 4}
        - {position: [0.044723368, 0.242435146, 0.541074872], orientation: [0.728455057, -0.244240154, -0.370844246, -0.52170348], branch: 6}
      region: {position: [0.044723368, 0.242435146, 0.541074872], orientation: [0.817368926, 0.012715418, -0.008959073, -0.575904586], free_axis: [0.941225189, 0.336344452, 0.031105518]}
    allowed_contacts:
      - [cutter_disc, v4_cane5_0]
      - [cutter_disc, v4_cane5_1]
      - [cutter_disc, v4_cane5_2]
      - [cutter_disc, v4_cane4_0]
      - [cutter_disc, v4_cane4_1]
      - [cutter_disc, v4_cane4_2]
      - [cutter_disc, v4_cane4_3]
  - id: "vine4_cane5_9"
    scene: 4
    start: [4.479742556, -0.32576485, -1.146680357, -2.283631057, -4.208103316, 1.278256182]
    goal:
      poses:
        - {position: [0.097683593, 0.25534729, 0.543398372], orientation: [0.412528259, 0.549185715, 0.657586664, -0.309508102], branch: 5}
        - {position: [0.097683593, 0.25534729, 0.543398372], orientation: [0.261502912, 0.602885932, 0.730900822, -0.184197632], branch: 5}
        - {position: [0.097683593, 0.25534729, 0.543398372], orientation: [0.728984911, -0.188565532, -0.266797274, -0.601534084], branch: 3}
        - {position: [0.097683593, 0.25534729, 0.543398372], orientation: [0.715789003, -0.216335424, -0.300409534, -0.592114177], branch: 3}
        - {position: [0.097683593, 0.25534729, 0.543398372], orientation: [0.543689359, 0.47023266, 0.55407731, -0.419858858], branch: 5}
      region: {position: [0.097683593, 0.25534729, 0.543398372], orientation: [0.776137247, 0.017880998, -0.014517522, -0.630143225], free_axis: [0.977636081, 0.205199571, 0.046052453]}
    allowed_contacts:
      - [cutter_disc, v4_cane5_0]
      - [cutter_disc, v4_cane5_1]
      - [cutter_disc, v4_cane5_2]
      - [cutter_disc, v4_cane5_3]
  - id: "vine5_cane0_0"
    scene: 5
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.041874179, -0.477698231, 0.588844009], orientation: [0.654661907, -0.122647217, -0.22170303, -0.712196051], branch: 6}
        - {position: [0.041874179, -0.477698231, 0.588844009], orientation: [0.643855201, -0.155040863, -0.251366119, -0.705852595], branch: 1}
        - {position: [0.041874179, -0.477698231, 0.588844009], orientation: [0.444187778, -0.474811795, -0.529557989, -0.544811264], branch: 3}
        - {position: [0.041874179, -0.477698231, 0.588844009], orientation: [0.456978153, -0.461375529, -0.518560905, -0.55623572], branch: 4}
        - {position: [0.041874179, -0.477698231, 0.588844009], orientation: [0.470397868, -0.446654666, -0.506419086, -0.56812425], branch: 2}
      region: {position: [0.041874179, -0.477698231, 0.588844009], orientation: [0.68888923, 0.053786149, -0.056267883, -0.720675103], free_axis: [0.986877768, -0.044531109, 0.155207123]}
    allowed_contacts:
      - [cutter_disc, v5_cane0_0]
      - [cutter_disc, v5_cane0_1]
  - id: "vine5_cane0_1"
    scene: 5
    start: [-1.353525406, -3.032275595, 0.742151053, -0.94244013, -1.818281396, -1.749589512]
    goal:
      poses:
        - {position: [0.110670172, -0.475783304, 0.601228934], orientation: [0.462750915, -0.436824027, -0.565598336, -0.524542545], branch: 4}
        - {position: [0.110670172, -0.475783304, 0.601228934], orientation: [0.535783017, -0.360949727, -0.496967249, -0.579375014], branch: 4}
        - {position: [0.110670172, -0.475783304, 0.601228934], orientation: [0.639004119, -0.212067753, -0.354561171, -0.648835403], branch: 0}
        - {position: [0.110670172, -0.475783304, 0.601228934], orientation: [0.508544698, -0.39130495, -0.5248068, -0.559321507], branch: 5}
        - {position: [0.110670172, -0.475783304, 0.601228934], orientation: [0.133190265, 0.682594069, 0.718540355, 0.005044654], branch: 1}
      region: {position: [0.110670172, -0.475783304, 0.601228934], orientation: [0.727903146, 0.069442029, -0.064783473, -0.679071363], free_axis: [0.979598972, 0.068079776, 0.189079345]}
    allowed_contacts:
      - [cutter_disc, v5_cane0_0]
      - [cutter_disc, v5_cane0_1]
      - [cutter_disc, v5_cane0_2]
      - [cutter_disc, v5_cane0_3]
  - id: "vine5_cane1_2"
    scene: 5
    start: [-1.204136795, -1.927480286, -0.278919597, -2.267905902, -4.589555544, -4.382318468]
    goal:
      poses:
        - {position: [0.061960542, -0.456645377, 0.618823458], orientation: [0.583931116, 0.468729305, 0.554087984, -0.363735888], branch: 5}
        - {position: [0.061960542, -0.456645377, 0.618823458], orientation: [0.135196815, 0.593218655, 0.793543234, -0.010128411], branch: 1}
        - {position: [0.061960542, -0.456645377, 0.618823458], orientation: [0.610831155, 0.450010807, 0.524284601, -0.38665389], branch: 5}
        - {position: [0.061960542, -0.456645377, 0.618823458], orientation: [0.546335434, 0.491574961, 0.591190862, -0.332212305], branch: 5}
        - {position: [0.061960542, -0.456645377, 0.618823458], orientation: [0.15777554, 0.592688421, 0.789364251, -0.027044289], branch: 1}
      region: {position: [0.061960542, -0.456645377, 0.618823458], orientation: [0.803837327, 0.058313342, -0.042832162, -0.590432479], free_axis: [0.944227958, 0.295978085, 0.144327881]}
    allowed_contacts:
      - [cutter_disc, v5_cane1_0]
      - [cutter_disc, v5_cane1_1]
      - [cutter_disc, v5_cane1_2]
      - [cutter_disc, v5_cane0_0]
      - [cutter_disc, v5_cane0_1]
      - [cutter_disc, v5_cane0_2]
      - [cutter_disc, v5_cane0_3]
  - id: "vine5_cane1_3"
    scene: 5
    start: [-1.269635782, -1.842085634, -0.353847372, -2.225839475, -4.572818248, -4.673487026]
    goal:
      poses:
        - {position: [0.129354085, -0.435542743, 0.625522112], orientation: [0.538074112, 0.499754845, 0.59770765, -0.321662728], branch: 2}
        - {position: [0.129354085, -0.435542743, 0.625522112], orientation: [0.655858214, 0.417226425, 0.465433333, -0.423253973], branch: 1}
        - {position: [0.129354085, -0.435542743, 0.625522112], orientation: [0.438601844, 0.543688465, 0.674096882, -0.240051388], branch: 0}
        - {position: [0.129354085, -0.435542743, 0.625522112], orientation: [0.623245279, 0.444612144, 0.508275031, -0.394387953], branch: 0}
        - {position: [0.129354085, -0.435542743, 0.625522112], orientation: [0.529385371, 0.504348453, 0.605416645, -0.31441128], branch: 0}
      region: {position: [0.129354085, -0.435542743, 0.625522112], orientation: [0.802932902, 0.061906516, -0.045573457, -0.591091701], free_axis: [0.943571361, 0.293556369, 0.153289741]}
    allowed_contacts:
      - [cutter_disc, v5_cane1_0]
      - [cutter_disc, v5_cane1_1]
      - [cutter_disc, v5_cane1_2]
      - [cutter_disc, v5_cane1_3]
  - id: "vine5_cane2_4"
    scene: 5
    start: [-0.97930119, -2.548878091, 1.334055271, -2.459156678, -4.885467414, -4.433335782]
    goal:
      poses:
        - {position: [0.063552978, -0.404234028, 0.593505962], orientation: [0.59419972, -0.092890385, -0.069268677, -0.795927081], branch: 4}
        - {position: [0.063552978, -0.404234028, 0.593505962], orientation: [0.445793251, 0.534285634, 0.398923344, -0.597216379], branch: 7}
        - {position: [0.063552978, -0.404234028, 0.593505962], orientation: [0.586097135, 0.160424756, 0.119839917, -0.785106643], branch: 5}
        - {position: [0.063552978, -0.404234028, 0.593505962], orientation: [0.576707554, 0.212877078, 0.158996398, -0.772536014], branch: 2}
        - {position: [0.063552978, -0.404234028, 0.593505962], orientation: [0.554285744, -0.301528771, -0.2250306, -0.74243447], branch: 3}
      region: {position: [0.063552978, -0.404234028, 0.593505962], orientation: [0.598223583, -3.7464e-05, 5.0183e-05, -0.801329234], free_axis: [0.958748087, -0.284257085, -0.00012525]}
    allowed_contacts:
      - [cutter_disc, v5_cane2_0]
      - [cutter_disc, v5_cane2_1]
      - [cutter_disc, v5_cane2_2]
      - [cutter_disc, v5_cane1_0]
      - [cutter_disc, v5_cane1_1]
      - [cutter_disc, v5_cane1_2]
      - [cutter_disc, v5_cane1_3]
  - id: "vine5_cane2_5"
    scene: 5
    start: [1.453327499, -1.677058831, 2.119355194, -2.242081584, -4.751635719, -1.737030505]
    goal:
      poses:
        - {position: [0.110855274, -0.414635969, 0.59332954], orientation: [0.597798627, -0.239958081, -0.191137733, -0.740623581], branch: 4}
        - {position: [0.110855274, -0.414635969, 0.59332954], orientation: [0.625559429, 0.059917635, 0.050717175, -0.776217138], branch: 1}
        - {position: [0.110855274, -0.414635969, 0.59332954], orientation: [0.619557518, 0.121359901, 0.100226306, -0.769009066], branch: 6}
        - {position: [0.110855274, -0.414635969, 0.59332954], orientation: [0.623828993, -0.088336017, -0.068805654, -0.773498492], branch: 6}
        - {position: [0.110855274, -0.414635969, 0.59332954], orientation: [0.614469057, 0.155548057, 0.127767791, -0.762828926], branch: 2}
      region: {position: [0.110855274, -0.414635969, 0.59332954], orientation: [0.62761029, -0.001183363, 0.001467914, -0.778525381], free_axis: [0.977217606, -0.212206338, -0.003770998]}
    allowed_contacts:
      - [cutter_disc, v5_cane2_0]
      - [cutter_disc, v5_cane2_1]
      - [cutter_disc, v5_cane2_2]
      - [cutter_disc, v5_cane2_3]
  - id: "vine5_cane3_6"
    scene: 5
    start: [1.533062802, -1.392720172, 1.860113505, -2.653987349, -4.817904212, -1.712097904]
    goal:
      poses:
        - {position: [0.043955997, -0.308697033, 0.581704559], orientation: [0.156806587, -0.531772736, -0.818865048, -0.148625316], branch: 1}
        - {position: [0.043955997, -0.308697033, 0.581704559], orientation: [0.228129351, 0.541813065, 0.801925977, -0.106350033], branch: 0}
        - {position: [0.043955997, -0.308697033, 0.581704559], orientation: [0.177117071, -0.527913173, -0.814713334, -0.161800523], branch: 1}
        - {position: [0.043955997, -0.308697033, 0.581704559], orientation: [0.145803514, -0.533719363, -0.820895613, -0.141475683], branch: 1}
        - {position: [0.043955997, -0.308697033, 0.581704559], orientation: [0.52752047, 0.455174361, 0.645639548, -0.312550841], branch: 2}
      region: {position: [0.043955997, -0.308697033, 0.581704559], orientation: [0.833475142, 0.031984641, -0.021153271, -0.551224736], free_axis: [0.917511071, 0.390256545, 0.076637218]}
    allowed_contacts:
      - [cutter_disc, v5_cane3_0]
      - [cutter_disc, v5_cane3_1]
      - [cutter_disc, v5_cane2_0]
      - [cutter_disc, v5_cane2_1]
      - [cutter_disc, v5_cane2_2]
      - [cutter_disc, v5_cane2_3]
  - id: "vine5_cane3_7"
    scene: 5
    start: [-1.116095413, -2.348665238, 1.180512723, -3.036923797, -4.670686832, -4.62929398]
    goal:
      poses:
        - {position: [0.12896071, -0.283079289, 0.586916938], orientation: [0.789449388, -0.122889936, -0.165335208, -0.57821449], branch: 6}
        - {position: [0.12896071, -0.283079289, 0.586916938], orientation: [0.783703508, -0.141482982, -0.190721992, -0.573948167], branch: 4}
        - {position: [0.12896071, -0.283079289, 0.586916938], orientation: [0.122615717, 0.583989439, 0.797202266, -0.091598404], branch: 0}
        - {position: [0.12896071, -0.283079289, 0.586916938], orientation: [0.357889092, 0.528970202, 0.722828793, -0.263864471], branch: 2}
        - {position: [0.12896071, -0.283079289, 0.586916938], orientation: [0.783534101, 0.138580562, 0.191416768, -0.574655863], branch: 4}
      region: {position: [0.12896071, -0.283079289, 0.586916938], orientation: [0.806576324, -0.001142253, 0.000837141, -0.591128267], free_axis: [0.953578217, 0.301132134, -0.002832344]}
    allowed_contacts:
      - [cutter_disc, v5_cane3_0]
      - [cutter_disc, v5_cane3_1]
      - [cutter_disc, v5_cane3_2]
      - [cutter_disc, v5_cane3_3]
  - id: "vine5_cane4_8"
    scene: 5
    start: [-0.73981845, -2.283369968, 0.981486833, -3.14383428, -4.8669748, -4.20850618]
    goal:
      poses:
        - {position: [0.057478871, -0.287935298, 0.570975867], orientation: [0.511200253, 0.035323867, 0.145694764, -0.846285745], branch: 4}
        - {position: [0.057478871, -0.287935298, 0.570975867], orientation: [0.531387987, -0.177169159, 0.013396657, -0.82828644], branch: 3}
        - {position: [0.057478871, -0.287935298, 0.570975867], orientation: [0.486358215, 0.151172051, 0.214495572, -0.83342327], branch: 6}
        - {position: [0.057478871, -0.287935298, 0.570975867], orientation: [0.504869313, 0.069624697, 0.166311874, -0.844156229], branch: 3}
        - {position: [0.057478871, -0.287935298, 0.570975867], orientation: [0.522714284, -0.045102001, 0.096552785, -0.84582099], branch: 5}
      region: {position: [0.057478871, -0.287935298, 0.570975867], orientation: [0.523889774, -0.055759701, 0.08995648, -0.845185301], free_axis: [0.875535979, -0.434894674, -0.210483664]}
    allowed_contacts:
      - [cutter_disc, v5_cane4_0]
      - [cutter_disc, v5_cane4_1]
      - [cutter_disc, v5_cane4_2]
      - [cutter_disc, v5_cane3_0]
      - [cutter_disc, v5_cane3_1]
      - [cutter_disc, v5_cane3_2]
      - [cutter_disc, v5_cane3_3]
  - id: "vine5_cane4_9"
    scene: 5
    start: [1.284033849, -2.428012893, 2.369615823, -1.260352671, -4.878647995, -1.789155609]
    goal:
      poses:
        - {position: [0.125674797, -0.31103151, 0.558840817], orientation: [0.094343459, 0.763291393, 0.601373691, -0.216414523], branch: 3}
        - {position: [0.125674797, -0.31103151, 0.558840817], orientation: [0.578684421, -0.335170752, -0.18887918, -0.719103305], branch: 6}
        - {position: [0.125674797, -0.31103151, 0.558840817], orientation: [0.518141767, -0.49467704, -0.319499786, -0.620277053], branch: 4}
        - {position: [0.125674797, -0.31103151, 0.558840817], orientation: [0.608653932, -0.083120192, 0.00956008, -0.789012059], branch: 4}
        - {position: [0.125674797, -0.31103151, 0.558840817], orientation: [0.599205677, -0.23277965, -0.107254651, -0.758460698], branch: 6}
      region: {position: [0.125674797, -0.31103151, 0.558840817], orientation: [0.606970735, -0.035405976, 0.046233439, -0.792587795], free_axis: [0.958881313, -0.258897992, -0.116268901]}
    allowed_contacts:
      - [cutter_disc, v5_cane4_0]
      - [cutter_disc, v5_cane4_1]
      - [cutter_disc, v5_cane4_2]
      - [cutter_disc, v5_cane4_3]
  - id: "vine5_cane5_10"
    scene: 5
    start: [1.555429895, -1.980817052, 2.38588152, -2.06515719, -4.854328526, -1.805744029]
    goal:
      poses:
        - {position: [0.050488506, -0.028684322, 0.595145275], orientation: [0.524541129, -0.379722037, -0.590083143, -0.482151079], branch: 5}
        - {position: [0.050488506, -0.028684322, 0.595145275], orientation: [0.208962651, -0.55398482, -0.761364644, -0.264119875], branch: 2}
        - {position: [0.050488506, -0.028684322, 0.595145275], orientation: [0.585975798, -0.324668014, -0.529125576, -0.520815869], branch: 4}
        - {position: [0.050488506, -0.028684322, 0.595145275], orientation: [0.007735387, 0.605163764, 0.789481903, 0.102153351], branch: 6}
        - {position: [0.050488506, -0.028684322, 0.595145275], orientation: [0.651372044, -0.252228968, -0.446156891, -0.559498916], branch: 3}
      region: {position: [0.050488506, -0.028684322, 0.595145275], orientation: [0.787776761, 0.067717216, -0.052433631, -0.60997776], free_axis: [0.953951289, 0.246683022, 0.170658797]}
    allowed_contacts:
      - [cutter_disc, v5_cane5_0]
      - [cutter_disc, v5_cane5_1]
      - [cutter_disc, v5_cane5_2]
      - [cutter_disc, v5_cane4_0]
      - [cutter_disc, v5_cane4_1]
      - [cutter_disc, v5_cane4_2]
      - [cutter_disc, v5_cane4_3]
  - id: "vine5_cane5_11"
    scene: 5
    start: [1.61055252, -2.006538325, 2.174808635, -3.071183803, -4.465206329, -1.687571732]
    goal:
      poses:
        - {position: [0.098916374, -0.017664362, 0.605833957], orientation: [0.744381683, -0.03285342, -0.21903372, -0.629953008], branch: 5}
        - {position: [0.098916374, -0.017664362, 0.605833957], orientation: [0.733567295, -0.061674543, -0.252900937, -0.627786899], branch: 5}
        - {position: [0.098916374, -0.017664362, 0.605833957], orientation: [0.614152474, -0.259218776, -0.474232643, -0.575087616], branch: 0}
        - {position: [0.098916374, -0.017664362, 0.605833957], orientation: [0.518283129, -0.35892875, -0.577462084, -0.518739136], branch: 4}
        - {position: [0.098916374, -0.017664362, 0.605833957], orientation: [0.521059456, 0.55292243, 0.574958176, -0.303639466], branch: 5}
      region: {position: [0.098916374, -0.017664362, 0.605833957], orientation: [0.772605556, 0.088870933, -0.071836724, -0.624517491], free_axis: [0.952242974, 0.204159721, 0.227050934]}
    allowed_contacts:
      - [cutter_disc, v5_cane5_0]
      - [cutter_disc, v5_cane5_1]
      - [cutter_disc, v5_cane5_2]
  - id: "vine6_cane0_0"
    scene: 6
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.011940091, -0.298899473, 0.566546883], orientation: [0.467027329, -0.498837314, -0.430098438, -0.589967916], branch: 0}
        - {position: [0.011940091, -0.298899473, 0.566546883], orientation: [0.025486287, -0.769964813, -0.634389188, -0.063678836], branch: 1}
        - {position: [0.011940091, -0.298899473, 0.566546883], orientation: [0.597630503, -0.229778508, -0.214329127, -0.737633137], branch: 3}
        - {position: [0.011940091, -0.298899473, 0.566546883], orientation: [0.176355357, -0.73243623, -0.609916371, -0.245841366], branch: 2}
        - {position: [0.011940091, -0.298899473, 0.566546883], orientation: [0.191210405, -0.726208491, -0.605423631, -0.263670316], branch: 5}
      region: {position: [0.011940091, -0.298899473, 0.566546883], orientation: [0.634697925, 0.013190669, -0.016054157, -0.772480947], free_axis: [0.980160579, -0.193801615, 0.041547242]}
    allowed_contacts:
      - [cutter_disc, v6_cane0_0]
      - [cutter_disc, v6_cane0_1]
      - [cutter_disc, v6_cane0_2]
  - id: "vine6_cane0_1"
    scene: 6
    start: [-1.389434248, -2.570313332, 0.551277733, -0.121147017, -1.816573782, -1.279651384]
    goal:
      poses:
        - {position: [0.080856229, -0.306548844, 0.56958813], orientation: [0.646316244, -0.174146685, -0.187304093, -0.71893353], branch: 6}
        - {position: [0.080856229, -0.306548844, 0.56958813], orientation: [0.481027058, -0.493282461, -0.470553377, -0.551239424], branch: 4}
        - {position: [0.080856229, -0.306548844, 0.56958813], orientation: [0.573989299, -0.357673046, -0.351203355, -0.647504812], branch: 7}
        - {position: [0.080856229, -0.306548844, 0.56958813], orientation: [0.016705975, 0.7395826, 0.672702328, 0.014493652], branch: 1}
        - {position: [0.080856229, -0.306548844, 0.56958813], orientation: [0.238658881, 0.702605703, 0.629165677, -0.231382185], branch: 3}
      region: {position: [0.080856229, -0.306548844, 0.56958813], orientation: [0.672710914, 0.014877792, -0.016356569, -0.739574973], free_axis: [0.994553612, -0.094384978, 0.044210723]}
    allowed_contacts:
      - [cutter_disc, v6_cane0_0]
      - [cutter_disc, v6_cane0_1]
      - [cutter_disc, v6_cane0_2]
      - [cutter_disc, v6_cane0_3]
  - id: "vine6_cane1_2"
    scene: 6
    start: [-0.657696541, -1.615195175, -0.662167122, 1.142985358, -1.034438622, -0.669236216]
    goal:
      poses:
        - {position: [0.009259904, -0.22669951, 0.569969105], orientation: [0.582696254, -0.461796047, -0.327562129, -0.583020187], branch: 4}
        - {position: [0.009259904, -0.22669951, 0.569969105], orientation: [0.55706989, -0.503361157, -0.369465845, -0.547536001], branch: 0}
        - {position: [0.009259904, -0.22669951, 0.569969105], orientation: [0.551204759, -0.511889521, -0.378160266, -0.539571354], branch: 0}
        - {position: [0.009259904, -0.22669951, 0.569969105], orientation: [0.498401992, -0.576600701, -0.445451824, -0.469786929], branch: 0}
        - {position: [0.009259904, -0.22669951, 0.569969105], orientation: [0.484169112, -0.591067618, -0.460881919, -0.451450105], branch: 0}
      region: {position: [0.009259904, -0.22669951, 0.569969105], orientation: [0.665906799, -0.052336272, 0.058309592, -0.741909052], free_axis: [0.98198115, -0.106336254, -0.156222986]}
    allowed_contacts:
      - [cutter_disc, v6_cane1_0]
      - [cutter_disc, v6_cane1_1]
      - [cutter_disc, v6_cane1_2]
      - [cutter_disc, v6_cane0_0]
      - [cutter_disc, v6_cane0_1]
      - [cutter_disc, v6_cane0_2]
      - [cutter_disc, v6_cane0_3]
  - id: "vine6_cane1_3"
    scene: 6
    start: [-1.366893124, -2.735903639, 1.070459426, 1.794725129, 1.860571141, 1.766013432]
    goal:
      poses:
        - {position: [0.074111589, -0.226373969, 0.561709307], orientation: [0.713418471, -0.169353754, -0.091710084, -0.673752663], branch: 3}
        - {position: [0.074111589, -0.226373969, 0.561709307], orientation: [0.557727351, -0.499262668, -0.454221154, -0.483073631], branch: 0}
        - {position: [0.074111589, -0.226373969, 0.561709307], orientation: [0.700447229, -0.236778192, -0.163555295, -0.653115176], branch: 3}
        - {position: [0.074111589, -0.226373969, 0.561709307], orientation: [0.159373599, 0.654516144, 0.701410515, -0.23287757], branch: 0}
        - {position: [0.074111589, -0.226373969, 0.561709307], orientation: [0.716449628, -0.142978119, -0.063848144, -0.679838659], branch: 4}
      region: {position: [0.074111589, -0.226373969, 0.561709307], orientation: [0.718115207, -0.042539223, 0.041075596, -0.693407355], free_axis: [0.992398084, 0.03475331, -0.118060366]}
    allowed_contacts:
      - [cutter_disc, v6_cane1_0]
      - [cutter_disc, v6_cane1_1]
      - [cutter_disc, v6_cane1_2]
      - [cutter_disc, v6_cane1_3]
  - id: "vine6_cane2_4"
    scene: 6
    start: [-1.161723603, -2.875175679, 1.209456165, 1.569790392, 1.953868042, 1.653654224]
    goal:
      poses:
        - {position: [0.087706829, -0.154521901, 0.590501767], orientation: [0.798965411, -0.003922687, -0.129535381, -0.587247367], branch: 2}
        - {position: [0.087706829, -0.154521901, 0.590501767], orientation: [0.788557035, -0.04304847, -0.182490945, -0.585680533], branch: 2}
        - {position: [0.087706829, -0.154521901, 0.590501767], orientation: [0.74162892, -0.149879384, -0.324209327, -0.567812493], branch: 3}
        - {position: [0.087706829, -0.154521901, 0.590501767], orientation: [0.700765668, -0.21237682, -0.4050341, -0.547513419], branch: 0}
        - {position: [0.087706829, -0.154521901, 0.590501767], orientation: [0.777648865, -0.074361145, -0.224471348, -0.582533499], branch: 3}
      region: {position: [0.087706829, -0.154521901, 0.590501767], orientation: [0.808263367, 0.05926784, -0.042842411, -0.584262082], free_axis: [0.939396921, 0.310250285, 0.14587044]}
    allowed_contacts:
      - [cutter_disc, v6_cane2_0]
      - [cutter_disc, v6_cane2_1]
      - [cutter_disc, v6_cane2_2]
      - [cutter_disc, v6_cane2_3]
      - [cutter_disc, v6_cane1_0]
      - [cutter_disc, v6_cane1_1]
      - [cutter_disc, v6_cane1_2]
      - [cutter_disc, v6_cane1_3]
  - id: "vine6_cane3_5"
    scene: 6
    start: [-0.740493856, -3.092469281, 1.650971742, 0.780136327, 1.897587516, 1.145666191]
    goal:
      poses:
        - {position: [0.051125938, -0.200806781, 0.580741419], orientation: [0.250871126, 0.709031631, 0.552614041, -0.35910381], branch: 7}
        - {position: [0.051125938, -0.200806781, 0.580741419], orientation: [0.017386718, 0.792763849, 0.606643472, -0.056629316], branch: 3}
        - {position: [0.051125938, -0.200806781, 0.580741419], orientation: [0.490314224, -0.495328938, -0.357645861, -0.62155502], branch: 0}
        - {position: [0.051125938, -0.200806781, 0.580741419], orientation: [0.107418616, 0.775524361, 0.597310506, -0.173906195], branch: 0}
        - {position: [0.051125938, -0.200806781, 0.580741419], orientation: [0.090536612, 0.780118857, 0.600101427, -0.151973579], branch: 4}
      region: {position: [0.051125938, -0.200806781, 0.580741419], orientation: [0.606672196, -0.01248468, 0.016353803, -0.794685807], free_axis: [0.963819224, -0.2633628, -0.041140487]}
    allowed_contacts:
      - [cutter_disc, v6_cane3_0]
      - [cutter_disc, v6_cane3_1]
      - [cutter_disc, v6_cane3_2]
      - [cutter_disc, v6_cane2_0]
      - [cutter_disc, v6_cane2_1]
      - [cutter_disc, v6_cane2_2]
      - [cutter_disc, v6_cane2_3]
  - id: "vine6_cane4_6"
    scene: 6
    start: [-1.31006715, -2.928983693, 1.372181495, 1.260593107, 2.089664584, 1.463136697]
    goal:
      poses:
        - {position: [0.007173367, 0.014437791, 0.595647341], orientation: [0.253350188, 0.630442613, 0.655652017, -0.329357294], branch: 5}
        - {position: [0.007173367, 0.014437791, 0.595647341], orientation: [0.416295503, 0.522115893, 0.566360255, -0.483041519], branch: 5}
        - {position: [0.007173367, 0.014437791, 0.595647341], orientation: [0.675981544, 0.116794111, 0.192652115, -0.701636124], branch: 3}
        - {position: [0.007173367, 0.014437791, 0.595647341], orientation: [0.263995458, 0.624994606, 0.651438625, -0.339581886], branch: 5}
        - {position: [0.007173367, 0.014437791, 0.595647341], orientation: [0.329521852, 0.586802149, 0.620871351, -0.401991733], branch: 5}
      region: {position: [0.007173367, 0.014437791, 0.595647341], orientation: [0.701756026, -0.039578939, 0.040054526, -0.710188442], free_axis: [0.993587406, -0.011868231, -0.11244204]}
    allowed_contacts:
      - [cutter_disc, v6_cane4_0]
      - [cutter_disc, v6_cane4_1]
      - [cutter_disc, v6_cane4_2]
      - [cutter_disc, v6_cane3_0]
      - [cutter_disc, v6_cane3_1]
      - [cutter_disc, v6_cane3_2]
  - id: "vine6_cane4_7"
    scene: 6
    start: [-2.536685618, -0.674107, -1.276961168, 4.169837333, 2.178247208, 0.775443832]
    goal:
      poses:
        - {position: [0.091358973, 0.01851383, 0.585272339], orientation: [0.50538969, 0.418667647, 0.538366306, -0.528640126], branch: 5}
        - {position: [0.091358973, 0.01851383, 0.585272339], orientation: [0.24594593, 0.596036853, 0.696252553, -0.315409339], branch: 2}
        - {position: [0.091358973, 0.01851383, 0.585272339], orientation: [0.350603999, 0.540124413, 0.649872183, -0.403743236], branch: 0}
        - {position: [0.091358973, 0.01851383, 0.585272339], orientation: [0.06413486, 0.65594938, 0.735624727, -0.156439739], branch: 2}
        - {position: [0.091358973, 0.01851383, 0.585272339], orientation: [0.15897196, 0.630129084, 0.721099809, -0.240167273], branch: 2}
      region: {position: [0.091358973, 0.01851383, 0.585272339], orientation: [0.736764875, -0.054082321, 0.04934103, -0.672174147], free_axis: [0.985131648, 0.090514037, -0.146023438]}
    allowed_contacts:
      - [cutter_disc, v6_cane4_0]
      - [cutter_disc, v6_cane4_1]
      - [cutter_disc, v6_cane4_2]
      - [cutter_disc, v6_cane4_3]
  - id: "vine6_cane5_8"
    scene: 6
    start: [-2.30935985, -0.213228184, -1.875330984, 5.334597611, 2.408588354, 1.501635622]
    goal:
      poses:
        - {position: [0.081222723, 0.121101298, 0.576133013], orientation: [0.620210458, -0.135100901, -0.06932227, -0.769598049], branch: 5}
        - {position: [0.081222723, 0.121101298, 0.576133013], orientation: [0.21522246, 0.715178304, 0.58578655, -0.314727508], branch: 2}
        - {position: [0.081222723, 0.121101298, 0.576133013], orientation: [0.270934627, 0.681341345, 0.562193043, -0.38250148], branch: 2}
        - {position: [0.081222723, 0.121101298, 0.576133013], orientation: [0.430137881, 0.531399571, 0.452159256, -0.572841956], branch: 5}
        - {position: [0.081222723, 0.121101298, 0.576133013], orientation: [0.336505697, 0.630460022, 0.525576355, -0.461577265], branch: 2}
      region: {position: [0.081222723, 0.121101298, 0.576133013], orientation: [0.623618578, -0.019001014, 0.023800386, -0.78113531], free_axis: [0.973356519, -0.221066821, -0.060881415]}
    allowed_contacts:
      - [cutter_disc, v6_cane5_0]
      - [cutter_disc, v6_cane5_1]
      - [cutter_disc, v6_cane5_2]
      - [cutter_disc, v6_cane5_3]
      - [cutter_disc, v6_cane4_0]
      - [cutter_disc, v6_cane4_1]
      - [cutter_disc, v6_cane4_2]
      - [cutter_disc, v6_cane4_3]
  - id: "vine6_cane6_9"
    scene: 6
    start: [-2.248263516, -0.110126533, -1.657671327, 4.938718504, 2.026370774, 1.522762742]
    goal:
      poses:
        - {position: [0.067380927, 0.099901348, 0.557216632], orientation: [0.006510669, -0.891842929, -0.42280996, 0.160641026], branch: 2}
        - {position: [0.067380927, 0.099901348, 0.557216632], orientation: [0.41777179, -0.034717369, 0.0654017, -0.905529709], branch: 5}
        - {position: [0.067380927, 0.099901348, 0.557216632], orientation: [0.416372136, -0.016500871, 0.073789532, -0.90604474], branch: 3}
        - {position: [0.067380927, 0.099901348, 0.557216632], orientation: [0.42094317, -0.088985387, 0.040218132, -0.901815364], branch: 4}
        - {position: [0.067380927, 0.099901348, 0.557216632], orientation: [0.105244451, 0.817886599, 0.409553728, -0.390193362], branch: 2}
      region: {position: [0.067380927, 0.099901348, 0.557216632], orientation: [0.417496095, -0.030949944, 0.067139121, -0.905666302], free_axis: [0.752068384, -0.642378699, -0.14745424]}
    allowed_contacts:
      - [cutter_disc, v6_cane6_0]
      - [cutter_disc, v6_cane6_1]
      - [cutter_disc, v6_cane6_2]
      - [cutter_disc, v6_cane6_3]
      - [cutter_disc, v6_cane5_0]
      - [cutter_disc, v6_cane5_1]
      - [cutter_disc, v6_cane5_2]
      - [cutter_disc, v6_cane5_3]
  - id: "vine7_cane0_0"
    scene: 7
    start: [0, -2.6, 2.6, -1.6, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.001143259, -0.237412515, 0.538452056], orientation: [0.008592883, 0.619759368, 0.784729612, 0.004891175], branch: 2}
        - {position: [-0.001143259, -0.237412515, 0.538452056], orientation: [0.582548282, -0.406544551, -0.525843989, -0.467810994], branch: 0}
        - {position: [-0.001143259, -0.237412515, 0.538452056], orientation: [0.780513662, 0.076114762, 0.081687362, -0.6150871], branch: 5}
        - {position: [-0.001143259, -0.237412515, 0.538452056], orientation: [0.420356258, -0.517023151, -0.662702813, -0.34177867], branch: 2}
        - {position: [-0.001143259, -0.237412515, 0.538452056], orientation: [0.522190317, -0.454804831, -0.585825635, -0.421044136], branch: 0}
      region: {position: [-0.001143259, -0.237412515, 0.538452056], orientation: [0.784756105, 0.007191928, -0.005679603, -0.61973694], free_axis: [0.972602999, 0.231748804, 0.018327538]}
    allowed_contacts:
      - [cutter_disc, v7_cane0_0]
      - [cutter_disc, v7_cane0_1]
      - [cutter_disc, v7_cane0_2]
  - id: "vine7_cane0_1"
    scene: 7
    start: [-1.220861123, -3.078469463, 1.357670373, -0.992152299, -1.683980916, -1.539354736]
    goal:
      poses:
        - {position: [0.053666457, -0.223876369, 0.539707313], orientation: [0.142741473, -0.602741853, -0.774889068, -0.125992311], branch: 5}
        - {position: [0.053666457, -0.223876369, 0.539707313], orientation: [0.277487719, -0.57097302, -0.737447464, -0.230568025], branch: 5}
        - {position: [0.053666457, -0.223876369, 0.539707313], orientation: [0.046347194, -0.613662027, -0.786562225, -0.05089911], branch: 5}
        - {position: [0.053666457, -0.223876369, 0.539707313], orientation: [0.782502541, 0.086719849, 0.092292851, -0.609632243], branch: 3}
        - {position: [0.053666457, -0.223876369, 0.539707313], orientation: [0.773794784, -0.101616318, -0.148559179, -0.60732687], branch: 4}
      region: {position: [0.053666457, -0.223876369, 0.539707313], orientation: [0.787894173, 0.009135919, -0.007139282, -0.615701501], free_axis: [0.970084802, 0.241656393, 0.023187608]}
    allowed_contacts:
      - [cutter_disc, v7_cane0_0]
      - [cutter_disc, v7_cane0_1]
      - [cutter_disc, v7_cane0_2]
      - [cutter_disc, v7_cane0_3]
  - id: "vine7_cane1_2"
    scene: 7
    start: [1.406092531, -2.040001069, 2.52823673, -2.384572694, -4.551283265, -1.19270103]
    goal:
      poses:
        - {position: [0.009329495, -0.090822043, 0.522615996], orientation: [0.622961164, -0.482330937, -0.407818697, -0.461476073], branch: 0}
        - {position: [0.009329495, -0.090822043, 0.522615996], orientation: [0.662681833, -0.430694725, -0.339484151, -0.510005248], branch: 0}
        - {position: [0.009329495, -0.090822043, 0.522615996], orientation: [0.1885081, -0.667271657, -0.720320344, -0.018757266], branch: 0}
        - {position: [0.009329495, -0.090822043, 0.522615996], orientation: [0.696023467, -0.371939012, -0.264476907, -0.554314595], branch: 4}
        - {position: [0.009329495, -0.090822043, 0.522615996], orientation: [0.593051799, -0.513293747, -0.450206914, -0.426770229], branch: 0}
      region: {position: [0.009329495, -0.090822043, 0.522615996], orientation: [0.740759836, -0.084244406, 0.075309802, -0.662197991], free_axis: [0.968370491, 0.108793402, -0.224549743]}
    allowed_contacts:
      - [cutter_disc, v7_cane1_0]
      - [cutter_disc, v7_cane1_1]
      - [cutter_disc, v7_cane1_2]
      - [cutter_disc, v7_cane0_0]
      - [cutter_disc, v7_cane0_1]
      - [cutter_disc, v7_cane0_2]
      - [cutter_disc, v7_cane0_3]
  - id: "vine7_cane1_3"
    scene: 7
    start: [1.065447139, -2.009083163, 2.517782455, -2.976687351, -4.350606623, -1.015343929]
    goal:
      poses:
        - {position: [0.060733268, -0.084478376, 0.509822048], orientation: [0.313217043, -0.65202127, -0.679234114, -0.124114326], branch: 5}
        - {position: [0.060733268, -0.084478376, 0.509822048], orientation: [0.118247989, -0.661320635, -0.738567065, 0.056490001], branch: 5}
        - {position: [0.060733268, -0.084478376, 0.509822048], orientation: [0.720630593, -0.327020368, -0.200388235, -0.57757578], branch: 3}
        - {position: [0.060733268, -0.084478376, 0.509822048], orientation: [0.743093697, -0.232731611, -0.08529745, -0.621588369], branch: 3}
        - {position: [0.060733268, -0.084478376, 0.509822048], orientation: [0.618055584, -0.495235671, -0.421273298, -0.441902402], branch: 0}
      region: {position: [0.060733268, -0.084478376, 0.509822048], orientation: [0.743680535, -0.090504109, 0.080019744, -0.65752955], free_axis: [0.963499624, 0.118927794, -0.23984298]}
    allowed_contacts:
      - [cutter_disc, v7_cane1_0]
      - [cutter_disc, v7_cane1_1]
      - [cutter_disc, v7_cane1_2]
      - [cutter_disc, v7_cane1_3]
  - id: "vine7_cane2_4"
    scene: 7
    start: [1.64932261, -0.611075076, -1.216092963, -2.789932923, -4.467042403, -1.590762083]
    goal:
      poses:
        - {position: [-0.00466301, -0.090873803, 0.544854951], orientation: [0.707338685, -0.306865088, -0.267103352, -0.578067126], branch: 4}
        - {position: [-0.00466301, -0.090873803, 0.544854951], orientation: [0.149177573, -0.65278843, -0.741227541, -0.046851353], branch: 0}
        - {position: [-0.00466301, -0.090873803, 0.544854951], orientation: [0.367422488, -0.607660763, -0.660812327, -0.243055922], branch: 2}
        - {position: [-0.00466301, -0.090873803, 0.544854951], orientation: [0.662044527, 0.241010492, 0.365197563, -0.608474919], branch: 2}
        - {position: [-0.00466301, -0.090873803, 0.544854951], orientation: [0.030346198, -0.652003101, -0.755480856, 0.056742755], branch: 5}
      region: {position: [-0.00466301, -0.090873803, 0.544854951], orientation: [0.754974439, -0.047489235, 0.041058654, -0.652742336], free_axis: [0.981707868, 0.143344432, -0.125307761]}
    allowed_contacts:
      - [cutter_disc, v7_cane2_0]
      - [cutter_disc, v7_cane2_1]
      - [cutter_disc, v7_cane2_2]
      - [cutter_disc, v7_cane1_0]
      - [cutter_disc, v7_cane1_1]
      - [cutter_disc, v7_cane1_2]
      - [cutter_disc, v7_cane1_3]
  - id: "vine7_cane2_5"
    scene: 7
    start: [0.780003905, -0.842248084, -1.043542825, -2.944694198, -4.660900327, -2.511408534]
    goal:
      poses:
        - {position: [0.042595685, -0.085833639, 0.536755906], orientation: [0.003074707, 0.663193458, 0.737084448, -0.129890341], branch: 1}
        - {position: [0.042595685, -0.085833639, 0.536755906], orientation: [0.640278594, 0.218395757, 0.36516607, -0.639531357], branch: 4}
        - {position: [0.042595685, -0.085833639, 0.536755906], orientation: [0.268595441, -0.664416766, -0.686410538, -0.123480462], branch: 5}
        - {position: [0.042595685, -0.085833639, 0.536755906], orientation: [0.286170009, -0.6610192, -0.679271421, -0.140537115], branch: 5}
        - {position: [0.042595685, -0.085833639, 0.536755906], orientation: [0.303160749, -0.657276169, -0.671860474, -0.15711493], branch: 5}
      region: {position: [0.042595685, -0.085833639, 0.536755906], orientation: [0.734346153, -0.069423969, 0.063550491, -0.67221825], free_axis: [0.978457917, 0.086605874, -0.187402048]}
    allowed_contacts:
      - [cutter_disc, v7_cane2_0]
      - [cutter_disc, v7_cane2_1]
      - [cutter_disc, v7_cane2_2]
  - id: "vine7_cane3_6"
    scene: 7
    start: [0.330800083, -0.982549228, -1.113141012, -2.842707932, -4.843232017, -2.90136231]
    goal:
      poses:
        - {position: [-0.007992521, -0.062288533, 0.529251432], orientation: [0.639755276, -0.315837849, -0.342305629, -0.611380811], branch: 0}
        - {position: [-0.007992521, -0.062288533, 0.529251432], orientation: [0.654922892, -0.287182291, -0.312307481, -0.625353], branch: 4}
        - {position: [-0.007992521, -0.062288533, 0.529251432], orientation: [0.607455123, -0.367967928, -0.396810068, -0.581497761], branch: 0}
        - {position: [-0.007992521, -0.062288533, 0.529251432], orientation: [0.471476282, 0.529474302, 0.551516158, -0.439541814], branch: 0}
        - {position: [-0.007992521, -0.062288533, 0.529251432], orientation: [0.682817182, -0.223349731, -0.245398968, -0.650887809], branch: 4}
      region: {position: [-0.007992521, -0.062288533, 0.529251432], orientation: [0.725558592, 0.005238924, -0.004968616, -0.688122516], free_axis: [0.998494346, 0.052919914, 0.014440326]}
    allowed_contacts:
      - [cutter_disc, v7_cane3_0]
      - [cutter_disc, v7_cane3_1]
      - [cutter_disc, v7_cane3_2]
      - [cutter_disc, v7_cane2_0]
      - [cutter_disc, v7_cane2_1]
      - [cutter_disc, v7_cane2_2]
  - id: "vine7_cane3_7"
    scene: 7
    start: [1.020140501, -2.230301781, 2.594823179, -2.710725769, -4.252634679, -1.164507101]
    goal:
      poses:
        - {position: [0.049687804, -0.058681871, 0.530018218], orientation: [0.673481653, -0.256414663, -0.282830895, -0.632993419], branch: 3}
        - {position: [0.049687804, -0.058681871, 0.530018218], orientation: [0.71425889, -0.134540286, -0.152987222, -0.669573043], branch: 2}
        - {position: [0.049687804, -0.058681871, 0.530018218], orientation: [0.692599752, 0.225229704, 0.232112979, -0.644748578], branch: 7}
        - {position: [0.049687804, -0.058681871, 0.530018218], orientation: [0.618565846, -0.355874322, -0.38851917, -0.582908754], branch: 4}
        - {position: [0.049687804, -0.058681871, 0.530018218], orientation: [0.596980618, -0.38643468, -0.420933478, -0.563114008], branch: 0}
      region: {position: [0.049687804, -0.058681871, 0.530018218], orientation: [0.730446511, 0.004630869, -0.004329692, -0.682940483], free_axis: [0.997662886, 0.067141703, 0.012679048]}
    allowed_contacts:
      - [cutter_disc, v7_cane3_0]
      - [cutter_disc, v7_cane3_1]
      - [cutter_disc, v7_cane3_2]
  - id: "vine7_cane4_8"
    scene: 7
    start: [1.373289495, -1.995848094, 2.444961443, -3.114763765, -4.470274617, -1.461991413]
    goal:
      poses:
        - {position: [-0.005068543, 0.128017314, 0.547719402], orientation: [0.485091184, 0.466305457, 0.334957882, -0.65958243], branch: 7}
        - {position: [-0.005068543, 0.128017314, 0.547719402], orientation: [0.176258735, 0.773441193, 0.562532752, -0.232977429], branch: 5}
        - {position: [-0.005068543, 0.128017314, 0.547719402], orientation: [0.470450333, 0.493856733, 0.355227706, -0.639214587], branch: 7}
        - {position: [-0.005068543, 0.128017314, 0.547719402], orientation: [0.475767761, 0.484135048, 0.348073665, -0.646608859], branch: 7}
        - {position: [-0.005068543, 0.128017314, 0.547719402], orientation: [0.5889767, -0.025096798, -0.024833165, -0.807378419], branch: 5}
      region: {position: [-0.005068543, 0.128017314, 0.547719402], orientation: [0.589484629, 0.003105687, -0.004255679, -0.807762413], free_axis: [0.952300619, -0.304979522, 0.010536665]}
    allowed_contacts:
      - [cutter_disc, v7_cane4_0]
      - [cutter_disc, v7_cane4_1]
      - [cutter_disc, v7_cane4_2]
      - [cutter_disc, v7_cane3_0]
      - [cutter_disc, v7_cane3_1]
      - [cutter_disc, v7_cane3_2]
  - id: "vine7_cane4_9"
    scene: 7
    start: [4.082791392, -0.59074634, -1.211690941, -2.343282377, -4.527464297, 1.308336685]
    goal:
      poses:
        - {position: [0.065035558, 0.110637018, 0.55187377], orientation: [0.405684219, 0.628139931, 0.472586577, -0.466393042], branch: 2}
        - {position: [0.065035558, 0.110637018, 0.55187377], orientation: [0.368443492, 0.661894436, 0.502162475, -0.417106697], branch: 2}
        - {position: [0.065035558, 0.110637018, 0.55187377], orientation: [0.54198647, 0.432588895, 0.306868743, -0.651881193], branch: 0}
        - {position: [0.065035558, 0.110637018, 0.55187377], orientation: [0.602785633, 0.249871653, 0.156739398, -0.741381412], branch: 4}
        - {position: [0.065035558, 0.110637018, 0.55187377], orientation: [0.470093937, 0.553641835, 0.408570004, -0.552777496], branch: 2}
      region: {position: [0.065035558, 0.110637018, 0.55187377], orientation: [0.622247235, 0.021440291, -0.026946939, -0.782063012], free_axis: [0.972117593, -0.224164483, 0.068830732]}
    allowed_contacts:
      - [cutter_disc, v7_cane4_0]
      - [cutter_disc, v7_cane4_1]
      - [cutter_disc, v7_cane4_2]
      - [cutter_disc, v7_cane4_3]
  - id: "vine8_cane0_0"
    scene: 8
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.023957954, -0.258015203, 0.507572176], orientation: [0.564350496, 0.098323765, 0.16629345, -0.802612885], branch: 4}
        - {position: [-0.023957954, -0.258015203, 0.507572176], orientation: [0.578710511, 0.013362543, 0.106014803, -0.808502596], branch: 2}
        - {position: [-0.023957954, -0.258015203, 0.507572176], orientation: [0.170866171, -0.801788841, -0.5629829, -0.104831584], branch: 2}
        - {position: [-0.023957954, -0.258015203, 0.507572176], orientation: [0.23402932, -0.78457582, -0.539791878, -0.1956931], branch: 2}
        - {position: [-0.023957954, -0.258015203, 0.507572176], orientation: [0.572968976, 0.052069315, 0.13360968, -0.806934813], branch: 4}
      region: {position: [-0.023957954, -0.258015203, 0.507572176], orientation: [0.58492121, -0.045893062, 0.063341712, -0.807309626], free_axis: [0.938611156, -0.307710012, -0.155960399]}
    allowed_contacts:
      - [cutter_disc, v8_cane0_0]
      - [cutter_disc, v8_cane0_1]
      - [cutter_disc, v8_cane0_2]
  - id: "vine8_cane0_1"
    scene: 8
    start: [-1.432324243, -2.809056254, 1.016297531, -0.385240073, -1.704944927, -1.108871794]
    goal:
      poses:
        - {position: [0.038327849, -0.285498075, 0.501780386], orientation: [0.156017355, 0.773280191, 0.513438847, -0.337752694], branch: 2}
        - {position: [0.038327849, -0.285498075, 0.501780386], orientation: [0.481977815, 0.280126984, 0.235920009, -0.795969854], branch: 1}
        - {position: [0.038327849, -0.285498075, 0.501780386], orientation: [0.535040153, -0.03379007, 0.041144862, -0.843147298], branch: 4}
        - {position: [0.038327849, -0.285498075, 0.501780386], orientation: [0.258537272, -0.781772376, -0.470233286, -0.31760209], branch: 2}
        - {position: [0.038327849, -0.285498075, 0.501780386], orientation: [0.184611033, -0.820749412, -0.503864695, -0.195983514], branch: 2}
      region: {position: [0.038327849, -0.285498075, 0.501780386], orientation: [0.534760857, -0.028298473, 0.044628364, -0.843349472], free_axis: [0.899454743, -0.424078271, -0.105540447]}
    allowed_contacts:
      - [cutter_disc, v8_cane0_0]
      - [cutter_disc, v8_cane0_1]
      - [cutter_disc, v8_cane0_2]
      - [cutter_disc, v8_cane0_3]
  - id: "vine8_cane1_2"
    scene: 8
    start: [-1.409626025, -2.941169114, 1.091626865, -0.497981304, -1.942234908, -1.07530941]
    goal:
      poses:
        - {position: [-0.023925239, -0.118827776, 0.526866771], orientation: [0.221505573, -0.760789791, -0.550242696, -0.263376441], branch: 5}
        - {position: [-0.023925239, -0.118827776, 0.526866771], orientation: [0.179186678, -0.778555264, -0.565441313, -0.204987702], branch: 2}
        - {position: [-0.023925239, -0.118827776, 0.526866771], orientation: [0.562816447, -0.291618416, -0.187268232, -0.750417854], branch: 3}
        - {position: [-0.023925239, -0.118827776, 0.526866771], orientation: [0.164372929, -0.783638497, -0.569923928, -0.184604881], branch: 2}
        - {position: [-0.023925239, -0.118827776, 0.526866771], orientation: [0.571912125, -0.251623684, -0.157315811, -0.764757333], branch: 3}
      region: {position: [-0.023925239, -0.118827776, 0.526866771], orientation: [0.592849476, -0.013997989, 0.019006382, -0.804967274], free_axis: [0.953916751, -0.296336513, -0.047196431]}
    allowed_contacts:
      - [cutter_disc, v8_cane1_0]
      - [cutter_disc, v8_cane1_1]
      - [cutter_disc, v8_cane1_2]
      - [cutter_disc, v8_cane0_0]
      - [cutter_disc, v8_cane0_1]
      - [cutter_disc, v8_cane0_2]
      - [cutter_disc, v8_cane0_3]
  - id: "vine8_cane1_3"
    scene: 8
    start: [-1.374770547, -2.699114666, 1.268902132, -0.604516378, -1.763155772, -1.10714676]
    goal:
      poses:
        - {position: [0.01615414, -0.132366486, 0.522561546], orientation: [0.049265041, 0.796799148, 0.580835298, -0.159105092], branch: 1}
        - {position: [0.01615414, -0.132366486, 0.522561546], orientation: [0.011944504, 0.805356874, 0.582798436, -0.107720089], branch: 0}
        - {position: [0.01615414, -0.132366486, 0.522561546], orientation: [0.515327968, -0.457999122, -0.272458756, -0.671148356], branch: 7}
        - {position: [0.01615414, -0.132366486, 0.522561546], orientation: [0.574305754, -0.228145051, -0.099847829, -0.779841745], branch: 5}
        - {position: [0.01615414, -0.132366486, 0.522561546], orientation: [0.582704383, -0.113161424, -0.015883647, -0.804610343], branch: 5}
      region: {position: [0.01615414, -0.132366486, 0.522561546], orientation: [0.581311541, -0.030990062, 0.043284882, -0.811937761], free_axis: [0.941294779, -0.320406624, -0.106319022]}
    allowed_contacts:
      - [cutter_disc, v8_cane1_0]
      - [cutter_disc, v8_cane1_1]
      - [cutter_disc, v8_cane1_2]
  - id: "vine8_cane2_4"
    scene: 8
    start: [-0.471039965, -2.164083016, 1.229957739, 2.426747368, 1.367958588, -3.286725277]
    goal:
      poses:
        - {position: [-0.025385924, -0.026512955, 0.52738691], orientation: [0.686833197, 0.226950599, 0.381630749, -0.575422937], branch: 5}
        - {position: [-0.025385924, -0.026512955, 0.52738691], orientation: [0.448660065, 0.457114587, 0.645047297, -0.41673059], branch: 7}
        - {position: [-0.025385924, -0.026512955, 0.52738691], orientation: [0.690667797, -0.363675767, -0.374646319, -0.500357939], branch: 4}
        - {position: [-0.025385924, -0.026512955, 0.52738691], orientation: [0.700835112, -0.349597843, -0.355263304, -0.510293522], branch: 7}
        - {position: [-0.025385924, -0.026512955, 0.52738691], orientation: [0.762069981, 0.070715463, 0.191392825, -0.614505861], branch: 4}
      region: {position: [-0.025385924, -0.026512955, 0.52738691], orientation: [0.784745711, -0.050210185, 0.03944665, -0.616520128], free_axis: [0.963661805, 0.234763739, -0.127443762]}
    allowed_contacts:
      - [cutter_disc, v8_cane2_0]
      - [cutter_disc, v8_cane2_1]
      - [cutter_disc, v8_cane2_2]
      - [cutter_disc, v8_cane1_0]
      - [cutter_disc, v8_cane1_1]
      - [cutter_disc, v8_cane1_2]
  - id: "vine8_cane2_5"
    scene: 8
    start: [1.002085926, -2.212972821, 2.527516505, 3.432876505, 2.216617407, -1.032199679]
    goal:
      poses:
        - {position: [0.052663155, -0.017655842, 0.517112657], orientation: [0.674067584, -0.301420754, -0.239840747, -0.630281554], branch: 5}
        - {position: [0.052663155, -0.017655842, 0.517112657], orientation: [0.646768272, 0.231383935, 0.305910926, -0.659219829], branch: 3}
        - {position: [0.052663155, -0.017655842, 0.517112657], orientation: [0.46900901, 0.477079983, 0.540297363, -0.510395923], branch: 2}
        - {position: [0.052663155, -0.017655842, 0.517112657], orientation: [0.436984177, 0.505793101, 0.566511712, -0.481957101], branch: 2}
        - {position: [0.052663155, -0.017655842, 0.517112657], orientation: [0.673041538, 0.167329322, 0.242705129, -0.678314239], branch: 3}
      region: {position: [0.052663155, -0.017655842, 0.517112657], orientation: [0.71453963, -0.037264829, 0.036384189, -0.697653668], free_axis: [0.994290686, 0.023781383, -0.104021521]}
    allowed_contacts:
      - [cutter_disc, v8_cane2_0]
      - [cutter_disc, v8_cane2_1]
      - [cutter_disc, v8_cane2_2]
      - [cutter_disc, v8_cane2_3]
  - id: "vine8_cane3_6"
    scene: 8
    start: [1.860796081, -2.970629399, 2.040196568, 4.11255731, 4.44242622, 1.477321603]
    goal:
      poses:
        - {position: [-0.031477369, 0.10239556, 0.532295099], orientation: [0.450525351, 0.493747528, 0.601560046, -0.437453766], branch: 7}
        - {position: [-0.031477369, 0.10239556, 0.532295099], orientation: [0.574047024, -0.465711224, -0.485095449, -0.467188907], branch: 2}
        - {position: [-0.031477369, 0.10239556, 0.532295099], orientation: [0.481746299, 0.469891419, 0.576860542, -0.462984312], branch: 7}
        - {position: [-0.031477369, 0.10239556, 0.532295099], orientation: [0.587895271, -0.451944382, -0.468216544, -0.480519193], branch: 7}
        - {position: [-0.031477369, 0.10239556, 0.532295099], orientation: [0.59291187, -0.446734568, -0.461847481, -0.485366506], branch: 7}
      region: {position: [-0.031477369, 0.10239556, 0.532295099], orientation: [0.75108295, -0.030626622, 0.026869731, -0.658949489], free_axis: [0.988205595, 0.129695162, -0.081417859]}
    allowed_contacts:
      - [cutter_disc, v8_cane3_0]
      - [cutter_disc, v8_cane3_1]
      - [cutter_disc, v8_cane3_2]
      - [cutter_disc, v8_cane2_0]
      - [cutter_disc, v8_cane2_1]
      - [cutter_disc, v8_cane2_2]
      - [cutter_disc, v8_cane2_3]
  - id: "vine8_cane3_7"
    scene: 8
    start: [-0.398701765, -2.746310715, 2.434041219, 3.263388157, 3.670865278, -1.653830743]
    goal:
      poses:
        - {position: [0.052959805, 0.118564593, 0.524048903], orientation: [0.671130465, 0.265063546, 0.342277288, -0.601806841], branch: 7}
        - {position: [0.052959805, 0.118564593, 0.524048903], orientation: [0.722093835, 0.15147222, 0.214826296, -0.639911184], branch: 4}
        - {position: [0.052959805, 0.118564593, 0.524048903], orientation: [0.514874991, 0.453799348, 0.549975987, -0.475916284], branch: 2}
        - {position: [0.052959805, 0.118564593, 0.524048903], orientation: [0.612729806, -0.412315079, -0.438328676, -0.512275738], branch: 0}
        - {position: [0.052959805, 0.118564593, 0.524048903], orientation: [0.753009661, -0.016902536, 0.023372921, -0.657376955], branch: 5}
      region: {position: [0.052959805, 0.118564593, 0.524048903], orientation: [0.753145661, -0.021174538, 0.018478542, -0.65725322], free_axis: [0.989232273, 0.135139686, -0.056185185]}
    allowed_contacts:
      - [cutter_disc, v8_cane3_0]
      - [cutter_disc, v8_cane3_1]
      - [cutter_disc, v8_cane3_2]
      - [cutter_disc, v8_cane3_3]
  - id: "vine8_cane4_8"
    scene: 8
    start: [0.522082242, -2.998287292, 2.484033832, 4.287959296, 2.656078261, -0.937540155]
    goal:
      poses:
        - {position: [-0.02849269, 0.409662618, 0.519455849], orientation: [0.617582483, -0.281938622, -0.333140809, -0.654308559], branch: 5}
        - {position: [-0.02849269, 0.409662618, 0.519455849], orientation: [0.326331771, 0.657368296, 0.621207291, -0.274728958], branch: 5}
        - {position: [-0.02849269, 0.409662618, 0.519455849], orientation: [0.263541787, 0.681236883, 0.650335797, -0.208627386], branch: 6}
        - {position: [-0.02849269, 0.409662618, 0.519455849], orientation: [0.696531464, -0.023990339, -0.085057874, -0.712062877], branch: 1}
        - {position: [-0.02849269, 0.409662618, 0.519455849], orientation: [0.1268945, -0.686716824, -0.690136732, -0.18981328], branch: 7}
      region: {position: [-0.02849269, 0.409662618, 0.519455849], orientation: [0.701008308, 0.030803152, -0.031277383, -0.711800705], free_axis: [0.996029531, -0.015218155, 0.087713057]}
    allowed_contacts:
      - [cutter_disc, v8_cane4_0]
      - [cutter_disc, v8_cane4_1]
      - [cutter_disc, v8_cane4_2]
      - [cutter_disc, v8_cane3_0]
      - [cutter_disc, v8_cane3_1]
      - [cutter_disc, v8_cane3_2]
      - [cutter_disc, v8_cane3_3]
  - id: "vine8_cane4_9"
    scene: 8
    start: [-1.693246104, -0.573653775, -0.312864149, 3.330734826, 1.709245853, 1.569600628]
    goal:
      poses:
        - {position: [0.029052011, 0.413251461, 0.527904503], orientation: [0.022745099, -0.666564044, -0.734026609, -0.127984267], branch: 7}
        - {position: [0.029052011, 0.413251461, 0.527904503], orientation: [0.589949056, -0.312951516, -0.437347133, -0.602286432], branch: 5}
        - {position: [0.029052011, 0.413251461, 0.527904503], orientation: [0.466444697, -0.44952008, -0.567222837, -0.508546256], branch: 6}
        - {position: [0.029052011, 0.413251461, 0.527904503], orientation: [0.732075336, 0.159984378, 0.058121474, -0.659615491], branch: 6}
        - {position: [0.029052011, 0.413251461, 0.527904503], orientation: [0.646751463, -0.223010251, -0.347886402, -0.641056959], branch: 4}
      region: {position: [0.029052011, 0.413251461, 0.527904503], orientation: [0.732419398, 0.058064703, -0.053611827, -0.676251497], free_axis: [0.98437352, 0.078624805, 0.157565586]}
    allowed_contacts:
      - [cutter_disc, v8_cane4_0]
      - [cutter_disc, v8_cane4_1]
      - [cutter_disc, v8_cane4_2]
      - [cutter_disc, v8_cane4_3]
  - id: "vine8_cane5_10"
    scene: 8
    start: [-2.313070779, -0.200212203, -2.087806902, 1.648124306, 0.783874982, 1.881285158]
    goal:
      poses:
        - {position: [-0.031903358, 0.436164988, 0.55492949], orientation: [0.545459202, 0.426598631, 0.355442012, -0.627812745], branch: 3}
        - {position: [-0.031903358, 0.436164988, 0.55492949], orientation: [0.638068628, 0.16514741, 0.129356832, -0.740851921], branch: 1}
        - {position: [-0.031903358, 0.436164988, 0.55492949], orientation: [0.450569209, 0.557937681, 0.469949096, -0.514626835], branch: 4}
        - {position: [-0.031903358, 0.436164988, 0.55492949], orientation: [0.560590164, 0.398523141, 0.331064092, -0.645998871], branch: 4}
        - {position: [-0.031903358, 0.436164988, 0.55492949], orientation: [0.163003465, -0.731054349, -0.630313125, -0.204192981], branch: 5}
      region: {position: [-0.031903358, 0.436164988, 0.55492949], orientation: [0.651008687, 0.00621192, -0.007242471, -0.759010308], free_axis: [0.988154629, -0.152270471, 0.019082248]}
    allowed_contacts:
      - [cutter_disc, v8_cane5_0]
      - [cutter_disc, v8_cane5_1]
      - [cutter_disc, v8_cane5_2]
      - [cutter_disc, v8_cane4_0]
      - [cutter_disc, v8_cane4_1]
      - [cutter_disc, v8_cane4_2]
      - [cutter_disc, v8_cane4_3]
  - id: "vine8_cane5_11"
    scene: 8
    start: [-1.752758169, -0.766017492, -0.684893458, 2.493023316, 1.572616983, 1.536072456]
    goal:
      poses:
        - {position: [0.03994136, 0.432664615, 0.553528714], orientation: [0.035270246, -0.715460829, -0.697583947, -0.015762257], branch: 7}
        - {position: [0.03994136, 0.432664615, 0.553528714], orientation: [0.693592337, 0.064191876, 0.082444061, -0.71274964], branch: 1}
        - {position: [0.03994136, 0.432664615, 0.553528714], orientation: [0.62659696, -0.334357024, -0.308615623, -0.63272271], branch: 2}
        - {position: [0.03994136, 0.432664615, 0.553528714], orientation: [0.539175212, 0.439011396, 0.444024148, -0.565156298], branch: 5}
        - {position: [0.03994136, 0.432664615, 0.553528714], orientation: [0.692162935, 0.075751186, 0.093690049, -0.711613944], branch: 6}
      region: {position: [0.03994136, 0.432664615, 0.553528714], orientation: [0.698400671, -0.009946532, 0.010190988, -0.71556531], free_axis: [0.999299855, -0.024265294, -0.028477964]}
    allowed_contacts:
      - [cutter_disc, v8_cane5_0]
      - [cutter_disc, v8_cane5_1]
      - [cutter_disc, v8_cane5_2]
      - [cutter_disc, v8_cane5_3]
  - id: "vine9_cane0_0"
    scene: 9
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.0275731, -0.096118451, 0.602921557], orientation: [0.512220043, -0.526704158, -0.236451849, -0.635848945], branch: 3}
        - {position: [0.0275731, -0.096118451, 0.602921557], orientation: [0.543112268, -0.419778967, -0.152669292, -0.710989993], branch: 0}
        - {position: [0.0275731, -0.096118451, 0.602921557], orientation: [0.155687464, 0.708644385, 0.542254795, -0.423726664], branch: 2}
        - {position: [0.0275731, -0.096118451, 0.602921557], orientation: [0.501293186, -0.554235047, -0.258812654, -0.612000542], branch: 3}
        - {position: [0.0275731, -0.096118451, 0.602921557], orientation: [0.132572698, 0.725961042, 0.54836423, -0.393321391], branch: 2}
      region: {position: [0.0275731, -0.096118451, 0.602921557], orientation: [0.555276571, -0.067296825, 0.099733538, -0.822916939], free_axis: [0.900469491, -0.363442302, -0.238881536]}
    allowed_contacts:
      - [cutter_disc, v9_cane0_0]
      - [cutter_disc, v9_cane0_1]
      - [cutter_disc, v9_cane0_2]
  - id: "vine9_cane0_1"
    scene: 9
    start: [1.285379347, -2.444092544, 1.430945282, -1.475286252, -1.795401292, 1.438555076]
    goal:
      poses:
        - {position: [0.070253172, -0.109969272, 0.593256525], orientation: [0.196484053, 0.684398238, 0.566159535, -0.415278762], branch: 2}
        - {position: [0.070253172, -0.109969272, 0.593256525], orientation: [0.525297868, -0.523947594, -0.288452338, -0.605257232], branch: 4}
        - {position: [0.070253172, -0.109969272, 0.593256525], orientation: [0.598694508, -0.202509447, -0.026598648, -0.77449811], branch: 3}
        - {position: [0.070253172, -0.109969272, 0.593256525], orientation: [0.338159676, -0.740968352, -0.494763211, -0.303023595], branch: 2}
        - {position: [0.070253172, -0.109969272, 0.593256525], orientation: [0.150313112, 0.715580705, 0.580128064, -0.358889471], branch: 2}
      region: {position: [0.070253172, -0.109969272, 0.593256525], orientation: [0.593762931, -0.060374541, 0.081167625, -0.798255794], free_axis: [0.938148484, -0.281714796, -0.201281382]}
    allowed_contacts:
      - [cutter_disc, v9_cane0_0]
      - [cutter_disc, v9_cane0_1]
      - [cutter_disc, v9_cane0_2]
  - id: "vine9_cane1_2"
    scene: 9
    start: [1.004917045, -2.519410666, 1.448304402, -1.450475816, -1.466313698, 1.247274522]
    goal:
      poses:
        - {position: [0.035447203, -0.032806135, 0.604290393], orientation: [0.433464016, 0.496352705, 0.713525819, -0.237957653], branch: 5}
        - {position: [0.035447203, -0.032806135, 0.604290393], orientation: [0.58794823, -0.350623355, -0.592728459, -0.424326662], branch: 2}
        - {position: [0.035447203, -0.032806135, 0.604290393], orientation: [0.485695315, 0.477133105, 0.679050962, -0.274470131], branch: 5}
        - {position: [0.035447203, -0.032806135, 0.604290393], orientation: [0.594928947, 0.423008931, 0.585721517, -0.352212006], branch: 7}
        - {position: [0.035447203, -0.032806135, 0.604290393], orientation: [0.413894115, 0.50264201, 0.72505297, -0.224367694], branch: 6}
      region: {position: [0.035447203, -0.032806135, 0.604290393], orientation: [0.834498096, 0.037932809, -0.024961461, -0.549136554], free_axis: [0.914613101, 0.394020295, 0.090724215]}
    allowed_contacts:
      - [cutter_disc, v9_cane1_0]
      - [cutter_disc, v9_cane1_1]
      - [cutter_disc, v9_cane1_2]
      - [cutter_disc, v9_cane0_0]
      - [cutter_disc, v9_cane0_1]
      - [cutter_disc, v9_cane0_2]
  - id: "vine9_cane1_3"
    scene: 9
    start: [-0.649167767, -3.095496855, 2.021733532, -2.126821937, -2.080210304, -1.690560514]
    goal:
      poses:
        - {position: [0.102047492, -0.004344433, 0.615034684], orientation: [0.496413654, 0.532291372, 0.633605669, -0.262265582], branch: 5}
        - {position: [0.102047492, -0.004344433, 0.615034684], orientation: [0.024491465, -0.576777345, -0.804538892, -0.139446171], branch: 1}
        - {position: [0.102047492, -0.004344433, 0.615034684], orientation: [0.263653058, -0.508807673, -0.76050623, -0.305339306], branch: 5}
        - {position: [0.102047492, -0.004344433, 0.615034684], orientation: [0.668847373, 0.424330814, 0.447801129, -0.414802002], branch: 7}
        - {position: [0.102047492, -0.004344433, 0.615034684], orientation: [0.53029833, 0.517163096, 0.605529802, -0.290963352], branch: 5}
      region: {position: [0.102047492, -0.004344433, 0.615034684], orientation: [0.802802443, 0.079497801, -0.058231412, -0.58804544], free_axis: [0.934910094, 0.29576532, 0.196127491]}
    allowed_contacts:
      - [cutter_disc, v9_cane1_0]
      - [cutter_disc, v9_cane1_1]
      - [cutter_disc, v9_cane1_2]
      - [cutter_disc, v9_cane1_3]
  - id: "vine9_cane2_4"
    scene: 9
    start: [0.079453555, -1.077307486, -0.996661508, -2.492453467, -4.467760905, -3.370998197]
    goal:
      poses:
        - {position: [0.041010372, -0.002339185, 0.584220633], orientation: [0.63719586, -0.329020497, -0.349399629, -0.603031382], branch: 3}
        - {position: [0.041010372, -0.002339185, 0.584220633], orientation: [0.523136531, -0.475774936, -0.504407409, -0.495519471], branch: 5}
        - {position: [0.041010372, -0.002339185, 0.584220633], orientation: [0.489736509, -0.506552091, -0.536895535, -0.464011115], branch: 5}
        - {position: [0.041010372, -0.002339185, 0.584220633], orientation: [0.544695655, 0.455811563, 0.481046056, -0.513942755], branch: 5}
        - {position: [0.041010372, -0.002339185, 0.584220633], orientation: [0.566330483, 0.431589944, 0.455377259, -0.534444998], branch: 2}
      region: {position: [0.041010372, -0.002339185, 0.584220633], orientation: [0.726703616, 0.000761908, -0.000720229, -0.68695033], free_axis: [0.998417479, 0.056197328, 0.002096886]}
    allowed_contacts:
      - [cutter_disc, v9_cane2_0]
      - [cutter_disc, v9_cane2_1]
      - [cutter_disc, v9_cane2_2]
      - [cutter_disc, v9_cane1_0]
      - [cutter_disc, v9_cane1_1]
      - [cutter_disc, v9_cane1_2]
      - [cutter_disc, v9_cane1_3]
  - id: "vine9_cane2_5"
    scene: 9
    start: [1.319001904, -0.099249174, -2.023619979, -1.112953041, -4.405837857, -1.601414306]
    goal:
      poses:
        - {position: [0.095030582, 0.000715582, 0.584224962], orientation: [0.492391265, -0.505214657, -0.534589783, -0.465320058], branch: 5}
        - {position: [0.095030582, 0.000715582, 0.584224962], orientation: [0.089002627, -0.681683066, -0.721327891, -0.084099963], branch: 1}
        - {position: [0.095030582, 0.000715582, 0.584224962], orientation: [0.280236191, -0.633745284, -0.670599039, -0.264823567], branch: 7}
        - {position: [0.095030582, 0.000715582, 0.584224962], orientation: [0.501441228, -0.497201402, -0.526110339, -0.473872738], branch: 7}
        - {position: [0.095030582, 0.000715582, 0.584224962], orientation: [0.116510272, -0.677970152, -0.717398599, -0.110095772], branch: 6}
      region: {position: [0.095030582, 0.000715582, 0.584224962], orientation: [0.726798042, -5.767e-06, 5.45e-06, -0.686851226], free_axis: [0.998404252, 0.056470788, -1.5869e-05]}
    allowed_contacts:
      - [cutter_disc, v9_cane2_0]
      - [cutter_disc, v9_cane2_1]
      - [cutter_disc, v9_cane2_2]
      - [cutter_disc, v9_cane2_3]
  - id: "vine9_cane3_6"
    scene: 9
    start: [1.564957374, -0.074544854, -2.004860361, -1.144495143, -4.65025838, -1.575902467]
    goal:
      poses:
        - {position: [0.089025971, 0.067448843, 0.570834436], orientation: [0.561284853, 0.349999087, 0.549373417, -0.510537758], branch: 3}
        - {position: [0.089025971, 0.067448843, 0.570834436], orientation: [0.731564351, -0.321485718, -0.285771652, -0.52895661], branch: 5}
        - {position: [0.089025971, 0.067448843, 0.570834436], orientation: [0.28290042, 0.530213339, 0.732679459, -0.319408794], branch: 5}
        - {position: [0.089025971, 0.067448843, 0.570834436], orientation: [0.352474089, 0.49681574, 0.701864555, -0.369218477], branch: 5}
        - {position: [0.089025971, 0.067448843, 0.570834436], orientation: [0.745828817, 0.089482801, 0.246152823, -0.612487544], branch: 4}
      region: {position: [0.089025971, 0.067448843, 0.570834436], orientation: [0.783670364, -0.066320835, 0.052082607, -0.615426445], free_axis: [0.957674609, 0.233703674, -0.168053373]}
    allowed_contacts:
      - [cutter_disc, v9_cane3_0]
      - [cutter_disc, v9_cane3_1]
      - [cutter_disc, v9_cane3_2]
      - [cutter_disc, v9_cane3_3]
      - [cutter_disc, v9_cane2_0]
      - [cutter_disc, v9_cane2_1]
      - [cutter_disc, v9_cane2_2]
      - [cutter_disc, v9_cane2_3]
  - id: "vine9_cane4_7"
    scene: 9
    start: [1.347683607, -0.445653373, -2.564378472, 0.57617571, -4.4627495, -1.144368085]
    goal:
      poses:
        - {position: [0.02794827, 0.392396415, 0.585480101], orientation: [0.54185487, -0.52697992, -0.614415786, -0.226227109], branch: 1}
        - {position: [0.02794827, 0.392396415, 0.585480101], orientation: [0.084405433, -0.560403155, -0.814855313, 0.121798381], branch: 7}
        - {position: [0.02794827, 0.392396415, 0.585480101], orientation: [0.426922008, -0.558259468, -0.699178845, -0.131274172], branch: 0}
        - {position: [0.02794827, 0.392396415, 0.585480101], orientation: [0.549853682, -0.523972484, -0.60726797, -0.23310808], branch: 0}
        - {position: [0.02794827, 0.392396415, 0.585480101], orientation: [0.740756339, 0.070931888, 0.34984783, -0.569082778], branch: 1}
      region: {position: [0.02794827, 0.392396415, 0.585480101], orientation: [0.814901277, -0.122104342, 0.083960512, -0.560336569], free_axis: [0.892734086, 0.342226917, -0.293098258]}
    allowed_contacts:
      - [cutter_disc, v9_cane4_0]
      - [cutter_disc, v9_cane4_1]
      - [cutter_disc, v9_cane4_2]
      - [cutter_disc, v9_cane3_0]
      - [cutter_disc, v9_cane3_1]
      - [cutter_disc, v9_cane3_2]
      - [cutter_disc, v9_cane3_3]
  - id: "vine9_cane4_8"
    scene: 9
    start: [1.527764189, -1.003343724, -1.937905112, -0.558280652, -4.230396905, -1.429040238]
    goal:
      poses:
        - {position: [0.089518645, 0.421835582, 0.565920017], orientation: [0.372137222, -0.504263449, -0.775887787, -0.072321531], branch: 0}
        - {position: [0.089518645, 0.421835582, 0.565920017], orientation: [0.702976766, -0.405145609, -0.496297931, -0.308818824], branch: 4}
        - {position: [0.089518645, 0.421835582, 0.565920017], orientation: [0.312709533, -0.508275353, -0.801686171, -0.034178888], branch: 7}
        - {position: [0.089518645, 0.421835582, 0.565920017], orientation: [0.248707686, -0.509389172, -0.823791513, 0.005890816], branch: 7}
        - {position: [0.089518645, 0.421835582, 0.565920017], orientation: [0.678583392, -0.419371253, -0.52916212, -0.289205434], branch: 5}
      region: {position: [0.089518645, 0.421835582, 0.565920017], orientation: [0.857946224, -0.114879219, 0.066454846, -0.496301114], free_axis: [0.836330771, 0.480975939, -0.263083613]}
    allowed_contacts:
      - [cutter_disc, v9_cane4_0]
      - [cutter_disc, v9_cane4_1]
      - [cutter_disc, v9_cane4_2]
      - [cutter_disc, v9_cane4_3]
  - id: "vine10_cane2_0"
    scene: 10
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.064322557, -0.025342704, 0.569543624], orientation: [0.3740713, 0.663582672, 0.5891998, -0.269392458], branch: 2}
        - {position: [0.064322557, -0.025342704, 0.569543624], orientation: [0.697625487, 0.148490595, 0.020110223, -0.700617443], branch: 2}
        - {position: [0.064322557, -0.025342704, 0.569543624], orientation: [0.347343552, 0.674967807, 0.60534139, -0.239442516], branch: 2}
        - {position: [0.064322557, -0.025342704, 0.569543624], orientation: [0.39161588, 0.655183718, 0.57768741, -0.289220598], branch: 2}
        - {position: [0.064322557, -0.025342704, 0.569543624], orientation: [0.697275119, 0.097951146, -0.029885604, -0.709450373], branch: 4}
      region: {position: [0.064322557, -0.025342704, 0.569543624], orientation: [0.694940208, 0.062704399, -0.064372735, -0.713430037], free_axis: [0.983509528, -0.025828517, 0.179002501]}
    allowed_contacts:
      - [cutter_disc, v10_cane2_0]
      - [cutter_disc, v10_cane2_1]
      - [cutter_disc, v10_cane2_2]
  - id: "vine10_cane4_1"
    scene: 10
    start: [2.133860343, -2.581486027, 1.572135493, -1.52421811, -1.971587573, 2.047991771]
    goal:
      poses:
        - {position: [0.04235035, 0.061373371, 0.539676756], orientation: [0.263429875, 0.676342378, 0.662666952, -0.184494441], branch: 2}
        - {position: [0.04235035, 0.061373371, 0.539676756], orientation: [0.507752881, -0.433332086, -0.500709297, -0.551090296], branch: 2}
        - {position: [0.04235035, 0.061373371, 0.539676756], orientation: [0.70666812, 0.171108718, 0.095618807, -0.679852203], branch: 2}
        - {position: [0.04235035, 0.061373371, 0.539676756], orientation: [0.696393671, 0.226513464, 0.153488252, -0.66345223], branch: 4}
        - {position: [0.04235035, 0.061373371, 0.539676756], orientation: [0.671823714, 0.307462797, 0.23911438, -0.630034792], branch: 4}
      region: {position: [0.04235035, 0.061373371, 0.539676756], orientation: [0.71202653, 0.03993493, -0.039255696, -0.699916004], free_axis: [0.99358218, 0.017045578, 0.111820839]}
    allowed_contacts:
      - [cutter_disc, v10_cane4_0]
      - [cutter_disc, v10_cane4_1]
      - [cutter_disc, v10_cane2_0]
      - [cutter_disc, v10_cane2_1]
      - [cutter_disc, v10_cane2_2]
  - id: "vine10_cane4_2"
    scene: 10
    start: [2.206651278, -2.539372963, 1.37193333, -1.003309853, -1.85117178, 2.139836416]
    goal:
      poses:
        - {position: [0.131727187, 0.054764296, 0.549574176], orientation: [0.347611911, 0.659909003, 0.584923023, -0.318670872], branch: 2}
        - {position: [0.131727187, 0.054764296, 0.549574176], orientation: [0.608244607, -0.27075131, -0.30497128, -0.680973381], branch: 7}
        - {position: [0.131727187, 0.054764296, 0.549574176], orientation: [0.484649255, 0.557456781, 0.477581494, -0.475681568], branch: 2}
        - {position: [0.131727187, 0.054764296, 0.549574176], orientation: [0.501740284, -0.446552382, -0.45959294, -0.581052482], branch: 2}
        - {position: [0.131727187, 0.054764296, 0.549574176], orientation: [0.550993902, -0.37719512, -0.399217614, -0.6282952], branch: 3}
      region: {position: [0.131727187, 0.054764296, 0.549574176], orientation: [0.679686824, 0.029276878, -0.031540512, -0.732238951], free_axis: [0.993539519, -0.074062034, 0.085988599]}
    allowed_contacts:
      - [cutter_disc, v10_cane4_0]
      - [cutter_disc, v10_cane4_1]
      - [cutter_disc, v10_cane4_2]
      - [cutter_disc, v10_cane4_3]
  - id: "vine10_cane5_3"
    scene: 10
    start: [1.477803933, -2.737727035, 1.453649308, -1.267531848, -1.507409576, 1.63198515]
    goal:
      poses:
        - {position: [0.051721689, 0.212494306, 0.514038577], orientation: [0.632636987, -0.220603535, -0.05333282, -0.740445902], branch: 2}
        - {position: [0.051721689, 0.212494306, 0.514038577], orientation: [0.623432078, -0.29777334, -0.120026626, -0.712921518], branch: 3}
        - {position: [0.051721689, 0.212494306, 0.514038577], orientation: [0.203481975, 0.665941369, 0.601389252, -0.39172458], branch: 2}
        - {position: [0.051721689, 0.212494306, 0.514038577], orientation: [0.303028928, 0.589410769, 0.557895524, -0.499520769], branch: 2}
        - {position: [0.051721689, 0.212494306, 0.514038577], orientation: [0.427781364, 0.452680674, 0.469123705, -0.626104033], branch: 7}
      region: {position: [0.051721689, 0.212494306, 0.514038577], orientation: [0.63009107, -0.063698827, 0.077840802, -0.769979554], free_axis: [0.960397746, -0.193852107, -0.200143775]}
    allowed_contacts:
      - [cutter_disc, v10_cane5_0]
      - [cutter_disc, v10_cane5_1]
      - [cutter_disc, v10_cane5_2]
      - [cutter_disc, v10_cane4_0]
      - [cutter_disc, v10_cane4_1]
      - [cutter_disc, v10_cane4_2]
      - [cutter_disc, v10_cane4_3]
  - id: "vine10_cane5_4"
    scene: 10
    start: [1.560457515, -3.009224774, 1.407779261, -1.207058708, -1.814460317, 1.441425115]
    goal:
      poses:
        - {position: [0.114339896, 0.19481081, 0.505310909], orientation: [0.588146926, -0.228405216, -0.099578378, -0.769414321], branch: 6}
        - {position: [0.114339896, 0.19481081, 0.505310909], orientation: [0.369084345, 0.566057263, 0.468625017, -0.568987272], branch: 0}
        - {position: [0.114339896, 0.19481081, 0.505310909], orientation: [0.166713528, 0.737955511, 0.572747117, -0.315577254], branch: 2}
        - {position: [0.114339896, 0.19481081, 0.505310909], orientation: [0.259020251, 0.675699206, 0.537346415, -0.433125759], branch: 2}
        - {position: [0.114339896, 0.19481081, 0.505310909], orientation: [0.593247053, -0.17954078, -0.062374625, -0.782261113], branch: 4}
      region: {position: [0.114339896, 0.19481081, 0.505310909], orientation: [0.59470682, -0.034440885, 0.046437679, -0.801861064], free_axis: [0.950545777, -0.28833468, -0.115437591]}
    allowed_contacts:
      - [cutter_disc, v10_cane5_0]
      - [cutter_disc, v10_cane5_1]
      - [cutter_disc, v10_cane5_2]
      - [cutter_disc, v10_cane5_3]
  - id: "vine11_cane0_0"
    scene: 11
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.022998282, -0.235060007, 0.559129763], orientation: [0.581023038, -0.035614647, -0.075603946, -0.809584999], branch: 3}
        - {position: [0.022998282, -0.235060007, 0.559129763], orientation: [0.15428317, -0.760710648, -0.565243691, -0.279312697], branch: 5}
        - {position: [0.022998282, -0.235060007, 0.559129763], orientation: [0.20120549, -0.734567851, -0.550290903, -0.342208045], branch: 5}
        - {position: [0.022998282, -0.235060007, 0.559129763], orientation: [0.585405609, 0.035219643, -0.024576404, -0.809602279], branch: 3}
        - {position: [0.022998282, -0.235060007, 0.559129763], orientation: [0.091219785, 0.808332643, 0.578776881, -0.057398699], branch: 0}
      region: {position: [0.022998282, -0.235060007, 0.559129763], orientation: [0.58499843, 0.023740179, -0.032871924, -0.810020171], free_axis: [0.946160286, -0.313392546, 0.081029779]}
    allowed_contacts:
      - [cutter_disc, v11_cane0_0]
      - [cutter_disc, v11_cane0_1]
      - [cutter_disc, v11_cane0_2]
  - id: "vine11_cane0_1"
    scene: 11
    start: [-1.049329548, -2.274168803, 1.141965142, -3.386233804, 1.475185381, 2.410966371]
    goal:
      poses:
        - {position: [0.064545193, -0.250030665, 0.563572194], orientation: [0.48193507, -0.36604418, -0.311406789, -0.732650024], branch: 7}
        - {position: [0.064545193, -0.250030665, 0.563572194], orientation: [0.123972659, -0.77531192, -0.560237789, -0.263923904], branch: 2}
        - {position: [0.064545193, -0.250030665, 0.563572194], orientation: [0.296245312, 0.743695421, 0.491400361, -0.343047403], branch: 0}
        - {position: [0.064545193, -0.250030665, 0.563572194], orientation: [0.469857574, -0.393393642, -0.329347022, -0.718335466], branch: 0}
        - {position: [0.064545193, -0.250030665, 0.563572194], orientation: [0.130713402, -0.772075894, -0.558703505, -0.273245701], branch: 2}
      region: {position: [0.064545193, -0.250030665, 0.563572194], orientation: [0.572217137, 0.029687736, -0.042463493, -0.818463828], free_axis: [0.934156767, -0.3415288, 0.103485329]}
    allowed_contacts:
      - [cutter_disc, v11_cane0_0]
      - [cutter_disc, v11_cane0_1]
      - [cutter_disc, v11_cane0_2]
  - id: "vine11_cane1_2"
    scene: 11
    start: [0.098528224, -2.131463232, 1.156245181, -4.200798153, 0.719014167, 3.856484888]
    goal:
      poses:
        - {position: [0.027732761, -0.118579199, 0.534973342], orientation: [0.194910109, -0.776815629, -0.550457089, -0.235721279], branch: 2}
        - {position: [0.027732761, -0.118579199, 0.534973342], orientation: [0.580389411, -0.126224401, -0.064351289, -0.801919225], branch: 5}
        - {position: [0.027732761, -0.118579199, 0.534973342], orientation: [0.350403503, 0.62646626, 0.467129898, -0.516281966], branch: 5}
        - {position: [0.027732761, -0.118579199, 0.534973342], orientation: [0.338865307, 0.638914836, 0.475566252, -0.500794245], branch: 5}
        - {position: [0.027732761, -0.118579199, 0.534973342], orientation: [0.369623677, 0.604337665, 0.452074435, -0.542017555], branch: 5}
      region: {position: [0.027732761, -0.118579199, 0.534973342], orientation: [0.583681175, -0.012645414, 0.017585297, -0.811693992], free_axis: [0.947096259, -0.318014087, -0.04330954]}
    allowed_contacts:
      - [cutter_disc, v11_cane1_0]
      - [cutter_disc, v11_cane1_1]
      - [cutter_disc, v11_cane1_2]
      - [cutter_disc, v11_cane0_0]
      - [cutter_disc, v11_cane0_1]
      - [cutter_disc, v11_cane0_2]
  - id: "vine11_cane1_3"
    scene: 11
    start: [0.710334309, -0.472574185, -2.668107933, -4.977529653, 1.677024027, 5.240902456]
    goal:
      poses:
        - {position: [0.065534378, -0.131240149, 0.533045214], orientation: [0.060535043, 0.801807778, 0.581157431, -0.125283024], branch: 0}
        - {position: [0.065534378, -0.131240149, 0.533045214], orientation: [0.553071131, -0.300741598, -0.18846956, -0.753754628], branch: 3}
        - {position: [0.065534378, -0.131240149, 0.533045214], orientation: [0.581399148, -0.122016527, -0.058167707, -0.802311358], branch: 3}
        - {position: [0.065534378, -0.131240149, 0.533045214], orientation: [0.561427098, -0.264466377, -0.161889052, -0.767234699], branch: 3}
        - {position: [0.065534378, -0.131240149, 0.533045214], orientation: [0.487363706, -0.48172043, -0.322312068, -0.653097983], branch: 0}
      region: {position: [0.065534378, -0.131240149, 0.533045214], orientation: [0.583969285, -0.014182283, 0.019705973, -0.811412602], free_axis: [0.947121124, -0.317183097, -0.048543385]}
    allowed_contacts:
      - [cutter_disc, v11_cane1_0]
      - [cutter_disc, v11_cane1_1]
      - [cutter_disc, v11_cane1_2]
  - id: "vine11_cane2_4"
    scene: 11
    start: [-0.103198982, -2.128308918, 1.170445398, -3.863168568, 1.313103467, 3.368914015]
    goal:
      poses:
        - {position: [0.025619156, 0.037373876, 0.536882357], orientation: [0.658518541, -0.383193095, -0.464875031, -0.451007304], branch: 5}
        - {position: [0.025619156, 0.037373876, 0.536882357], orientation: [0.681911557, -0.359101462, -0.42982798, -0.470415429], branch: 3}
        - {position: [0.025619156, 0.037373876, 0.536882357], orientation: [0.357774522, 0.504700143, 0.722324619, -0.309066824], branch: 2}
        - {position: [0.025619156, 0.037373876, 0.536882357], orientation: [0.664897951, -0.376905832, -0.455704047, -0.456274622], branch: 4}
        - {position: [0.025619156, 0.037373876, 0.536882357], orientation: [0.497955703, 0.430812774, 0.633873474, -0.405764575], branch: 0}
      region: {position: [0.025619156, 0.037373876, 0.536882357], orientation: [0.805678203, -0.034447368, 0.025260572, -0.590811235], free_axis: [0.950267148, 0.299510927, -0.085355447]}
    allowed_contacts:
      - [cutter_disc, v11_cane2_0]
      - [cutter_disc, v11_cane2_1]
      - [cutter_disc, v11_cane2_2]
      - [cutter_disc, v11_cane1_0]
      - [cutter_disc, v11_cane1_1]
      - [cutter_disc, v11_cane1_2]
  - id: "vine11_cane2_5"
    scene: 11
    start: [1.348888757, -2.299135553, 2.47476364, -2.972439663, 2.045932105, 4.964832666]
    goal:
      poses:
        - {position: [0.080916767, 0.055124459, 0.52869354], orientation: [0.768609948, 0.093278705, 0.246300749, -0.58298694], branch: 2}
        - {position: [0.080916767, 0.055124459, 0.52869354], orientation: [0.803764225, -0.035626533, 0.073405599, -0.589326259], branch: 3}
        - {position: [0.080916767, 0.055124459, 0.52869354], orientation: [0.393260013, -0.553078243, -0.704820454, -0.206589319], branch: 7}
        - {position: [0.080916767, 0.055124459, 0.52869354], orientation: [0.763723004, -0.273069158, -0.261060307, -0.523457663], branch: 3}
        - {position: [0.080916767, 0.055124459, 0.52869354], orientation: [0.641972857, -0.424591253, -0.489179068, -0.410240121], branch: 3}
      region: {position: [0.080916767, 0.055124459, 0.52869354], orientation: [0.805991569, -0.058249568, 0.042460595, -0.58752164], free_axis: [0.942128353, 0.302850621, -0.143790359]}
    allowed_contacts:
      - [cutter_disc, v11_cane2_0]
      - [cutter_disc, v11_cane2_1]
      - [cutter_disc, v11_cane2_2]
      - [cutter_disc, v11_cane2_3]
  - id: "vine11_cane3_6"
    scene: 11
    start: [2.121486459, -3.044236532, 2.569472555, -3.704610823, 4.717045279, 1.291799563]
    goal:
      poses:
        - {position: [0.021702243, 0.144738439, 0.5560126], orientation: [0.219150357, 0.593183341, 0.742558985, -0.22070976], branch: 5}
        - {position: [0.021702243, 0.144738439, 0.5560126], orientation: [0.299709247, 0.565222917, 0.713859295, -0.284784706], branch: 5}
        - {position: [0.021702243, 0.144738439, 0.5560126], orientation: [0.252404122, 0.582630028, 0.731924098, -0.247227678], branch: 5}
        - {position: [0.021702243, 0.144738439, 0.5560126], orientation: [0.192099757, 0.600791229, 0.750012272, -0.199070774], branch: 5}
        - {position: [0.021702243, 0.144738439, 0.5560126], orientation: [0.409086244, 0.512928868, 0.657319687, -0.37078734], branch: 5}
      region: {position: [0.021702243, 0.144738439, 0.5560126], orientation: [0.773925243, -0.026261373, 0.021457963, -0.632368259], free_axis: [0.977684485, 0.198841451, -0.067787349]}
    allowed_contacts:
      - [cutter_disc, v11_cane3_0]
      - [cutter_disc, v11_cane3_1]
      - [cutter_disc, v11_cane3_2]
      - [cutter_disc, v11_cane2_0]
      - [cutter_disc, v11_cane2_1]
      - [cutter_disc, v11_cane2_2]
      - [cutter_disc, v11_cane2_3]
  - id: "vine11_cane3_7"
    scene: 11
    start: [4.122802156, -0.631389395, -1.090283704, -2.537166625, 1.912470031, 0.840738069]
    goal:
      poses:
        - {position: [0.067101648, 0.156349038, 0.555145866], orientation: [0.434514219, 0.507028354, 0.66437605, -0.335744108], branch: 5}
        - {position: [0.067101648, 0.156349038, 0.555145866], orientation: [0.628862854, -0.373870806, -0.484489065, -0.479606587], branch: 5}
        - {position: [0.067101648, 0.156349038, 0.555145866], orientation: [0.235606016, -0.581732085, -0.758081755, -0.177171212], branch: 5}
        - {position: [0.067101648, 0.156349038, 0.555145866], orientation: [0.256597338, 0.574341032, 0.75123628, -0.199835523], branch: 1}
        - {position: [0.067101648, 0.156349038, 0.555145866], orientation: [0.449116871, 0.499470763, 0.65459314, -0.346887322], branch: 5}
      region: {position: [0.067101648, 0.156349038, 0.555145866], orientation: [0.793848441, -0.002182556, 0.001671897, -0.608109442], free_axis: [0.965486168, 0.260396285, -0.00549863]}
    allowed_contacts:
      - [cutter_disc, v11_cane3_0]
      - [cutter_disc, v11_cane3_1]
      - [cutter_disc, v11_cane3_2]
  - id: "vine11_cane4_8"
    scene: 11
    start: [4.327630004, -0.293299147, -1.384092451, -1.960525959, 2.156042364, 1.274129412]
    goal:
      poses:
        - {position: [0.100190902, 0.205460609, 0.502940197], orientation: [0.731988405, -0.194168339, -0.087743769, -0.647141918], branch: 3}
        - {position: [0.100190902, 0.205460609, 0.502940197], orientation: [0.524711178, -0.549980892, -0.517865015, -0.39244748], branch: 4}
        - {position: [0.100190902, 0.205460609, 0.502940197], orientation: [0.556007996, -0.524416341, -0.484108565, -0.426006463], branch: 4}
        - {position: [0.100190902, 0.205460609, 0.502940197], orientation: [0.73329602, -0.183811315, -0.076045651, -0.650159524], branch: 2}
        - {position: [0.100190902, 0.205460609, 0.502940197], orientation: [0.307029848, -0.65339105, -0.670252689, -0.17197134], branch: 7}
      region: {position: [0.100190902, 0.205460609, 0.502940197], orientation: [0.73495651, -0.063189494, 0.057835308, -0.672682015], free_axis: [0.981474885, 0.087011988, -0.170692604]}
    allowed_contacts:
      - [cutter_disc, v11_cane4_0]
      - [cutter_disc, v11_cane4_1]
      - [cutter_disc, v11_cane4_2]
      - [cutter_disc, v11_cane4_3]
      - [cutter_disc, v11_cane3_0]
      - [cutter_disc, v11_cane3_1]
      - [cutter_disc, v11_cane3_2]
  - id: "vine11_cane5_9"
    scene: 11
    start: [1.866744317, -0.607200382, -2.574494641, -1.893074366, 4.948102695, 1.441113784]
    goal:
      poses:
        - {position: [0.082523615, 0.216584388, 0.579950747], orientation: [0.178957363, 0.853821219, 0.48477965, -0.062867157], branch: 1}
        - {position: [0.082523615, 0.216584388, 0.579950747], orientation: [0.221430419, 0.844826525, 0.466910716, -0.138676226], branch: 5}
        - {position: [0.082523615, 0.216584388, 0.579950747], orientation: [0.508175727, 0.382089531, 0.093778875, -0.766140029], branch: 0}
        - {position: [0.082523615, 0.216584388, 0.579950747], orientation: [0.403717206, 0.698507801, 0.322566992, -0.495025054], branch: 7}
        - {position: [0.082523615, 0.216584388, 0.579950747], orientation: [0.510443778, 0.362025377, 0.080524507, -0.775822518], branch: 0}
      region: {position: [0.082523615, 0.216584388, 0.579950747], orientation: [0.505756907, 0.062819052, -0.106051862, -0.85382476], free_axis: [0.850331385, -0.465925906, 0.244641751]}
    allowed_contacts:
      - [cutter_disc, v11_cane5_0]
      - [cutter_disc, v11_cane5_1]
      - [cutter_disc, v11_cane5_2]
      - [cutter_disc, v11_cane5_3]
      - [cutter_disc, v11_cane4_0]
      - [cutter_disc, v11_cane4_1]
      - [cutter_disc, v11_cane4_2]
      - [cutter_disc, v11_cane4_3]
  - id: "vine11_cane6_10"
    scene: 11
    start: [4.128758858, -0.691797812, -0.775487812, -2.778025762, 1.828182959, 1.609727902]
    goal:
      poses:
        - {position: [0.020216634, 0.404169558, 0.537887987], orientation: [0.003690721, 0.548331551, 0.81462311, 0.188965809], branch: 2}
        - {position: [0.020216634, 0.404169558, 0.537887987], orientation: [0.172016039, -0.494699593, -0.796263095, -0.302734008], branch: 5}
        - {position: [0.020216634, 0.404169558, 0.537887987], orientation: [0.345998242, 0.576949172, 0.737502305, -0.059204894], branch: 2}
        - {position: [0.020216634, 0.404169558, 0.537887987], orientation: [0.390388175, 0.57225711, 0.714997557, -0.094325854], branch: 2}
        - {position: [0.020216634, 0.404169558, 0.537887987], orientation: [0.08257771, 0.564056524, 0.810435287, 0.134965937], branch: 2}
      region: {position: [0.020216634, 0.404169558, 0.537887987], orientation: [0.809597212, 0.12949484, -0.090425593, -0.565337645], free_axis: [0.891972267, 0.327248866, 0.311919307]}
    allowed_contacts:
      - [cutter_disc, v11_cane6_0]
      - [cutter_disc, v11_cane6_1]
      - [cutter_disc, v11_cane6_2]
      - [cutter_disc, v11_cane5_0]
      - [cutter_disc, v11_cane5_1]
      - [cutter_disc, v11_cane5_2]
      - [cutter_disc, v11_cane5_3]
  - id: "vine11_cane6_11"
    scene: 11
    start: [4.066220433, -0.655535277, -1.061417794, -3.611401085, 1.189260345, 0.588374219]
    goal:
      poses:
        - {position: [0.094348495, 0.424657432, 0.566207669], orientation: [0.79465831, 0.237192861, 0.069557771, -0.554454176], branch: 7}
        - {position: [0.094348495, 0.424657432, 0.566207669], orientation: [0.652033643, -0.176483714, -0.45953481, -0.576657078], branch: 5}
        - {position: [0.094348495, 0.424657432, 0.566207669], orientation: [0.770638159, 0.32954842, 0.206002282, -0.505052201], branch: 1}
        - {position: [0.094348495, 0.424657432, 0.566207669], orientation: [0.118308306, 0.594561837, 0.788874678, 0.100876705], branch: 7}
        - {position: [0.094348495, 0.424657432, 0.566207669], orientation: [0.662840322, 0.474976042, 0.443804935, -0.371588006], branch: 2}
      region: {position: [0.094348495, 0.424657432, 0.566207669], orientation: [0.792530595, 0.121614526, -0.090638675, -0.590668938], free_axis: [0.91420045, 0.272640226, 0.299841364]}
    allowed_contacts:
      - [cutter_disc, v11_cane6_0]
      - [cutter_disc, v11_cane6_1]
      - [cutter_disc, v11_cane6_2]
      - [cutter_disc, v11_cane6_3]
  - id: "vine12_cane0_0"
    scene: 12
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.057680477, -0.290714144, 0.601805577], orientation: [0.187136045, -0.486693897, -0.815868371, -0.249935895], branch: 2}
        - {position: [0.057680477, -0.290714144, 0.601805577], orientation: [0.275239011, 0.545091887, 0.790509067, -0.047050354], branch: 5}
        - {position: [0.057680477, -0.290714144, 0.601805577], orientation: [0.825027755, 0.222430191, 0.141387064, -0.499863693], branch: 6}
        - {position: [0.057680477, -0.290714144, 0.601805577], orientation: [0.712442339, -0.163624665, -0.439416673, -0.522078414], branch: 7}
        - {position: [0.057680477, -0.290714144, 0.601805577], orientation: [0.285795127, -0.452362483, -0.786754246, -0.307745163], branch: 5}
      region: {position: [0.057680477, -0.290714144, 0.601805577], orientation: [0.834786564, 0.09542551, -0.061583212, -0.538732655], free_axis: [0.887700344, 0.401322198, 0.225673641]}
    allowed_contacts:
      - [cutter_disc, v12_cane0_0]
      - [cutter_disc, v12_cane0_1]
      - [cutter_disc, v12_cane0_2]
  - id: "vine12_cane0_1"
    scene: 12
    start: [-1.133053345, -2.409828475, 0.268158873, -0.037473876, -1.765905093, -1.689537618]
    goal:
      poses:
        - {position: [0.091649976, -0.27695683, 0.608025589], orientation: [0.610934739, -0.30168292, -0.556708097, -0.475207591], branch: 3}
        - {position: [0.091649976, -0.27695683, 0.608025589], orientation: [0.805066727, 0.220116331, 0.187170313, -0.518057564], branch: 3}
        - {position: [0.091649976, -0.27695683, 0.608025589], orientation: [0.098707616, 0.562071424, 0.820622914, 0.03017538], branch: 0}
        - {position: [0.091649976, -0.27695683, 0.608025589], orientation: [0.674223236, -0.241524534, -0.478108972, -0.508429679], branch: 7}
        - {position: [0.091649976, -0.27695683, 0.608025589], orientation: [0.145463738, 0.562877253, 0.813637181, -0.002009361], branch: 0}
      region: {position: [0.091649976, -0.27695683, 0.608025589], orientation: [0.825304395, 0.066657184, -0.045142179, -0.558920083], free_axis: [0.9165403, 0.366330322, 0.160486676]}
    allowed_contacts:
      - [cutter_disc, v12_cane0_0]
      - [cutter_disc, v12_cane0_1]
      - [cutter_disc, v12_cane0_2]
  - id: "vine12_cane1_2"
    scene: 12
    start: [-0.977901606, -1.774342764, -1.567246561, -0.002629331, -1.746980029, -1.771262923]
    goal:
      poses:
        - {position: [0.057308731, -0.130349635, 0.604773939], orientation: [0.162259529, -0.66789011, -0.675012773, -0.26823945], branch: 5}
        - {position: [0.057308731, -0.130349635, 0.604773939], orientation: [0.154437999, 0.71753567, 0.67684511, -0.056321974], branch: 5}
        - {position: [0.057308731, -0.130349635, 0.604773939], orientation: [0.569206724, -0.321824695, -0.397459561, -0.643784489], branch: 3}
        - {position: [0.057308731, -0.130349635, 0.604773939], orientation: [0.638440858, -0.18341303, -0.272697027, -0.695980792], branch: 3}
        - {position: [0.057308731, -0.130349635, 0.604773939], orientation: [0.09499278, -0.691060543, -0.687711255, -0.201158962], branch: 5}
      region: {position: [0.057308731, -0.130349635, 0.604773939], orientation: [0.692255228, 0.050591239, -0.052469971, -0.717962484], free_axis: [0.988717524, -0.036059204, 0.14538704]}
    allowed_contacts:
      - [cutter_disc, v12_cane1_0]
      - [cutter_disc, v12_cane1_1]
      - [cutter_disc, v12_cane1_2]
      - [cutter_disc, v12_cane0_0]
      - [cutter_disc, v12_cane0_1]
      - [cutter_disc, v12_cane0_2]
  - id: "vine12_cane1_3"
    scene: 12
    start: [-0.982984044, -1.255707768, -2.181115867, -0.270028388, -2.043450473, -2.018088239]
    goal:
      poses:
        - {position: [0.129299103, -0.134133752, 0.610480233], orientation: [0.67897622, 0.14298224, 0.089818244, -0.714478869], branch: 1}
        - {position: [0.129299103, -0.134133752, 0.610480233], orientation: [0.080676046, 0.727657464, 0.680123077, -0.037928757], branch: 2}
        - {position: [0.129299103, -0.134133752, 0.610480233], orientation: [0.053652272, 0.728589044, 0.68278654, -0.009054299], branch: 0}
        - {position: [0.129299103, -0.134133752, 0.610480233], orientation: [0.218154641, -0.673885411, -0.649218436, -0.277132509], branch: 2}
        - {position: [0.129299103, -0.134133752, 0.610480233], orientation: [0.478544862, 0.553709827, 0.489970244, -0.47363425], branch: 0}
      region: {position: [0.129299103, -0.134133752, 0.610480233], orientation: [0.684470862, 0.022549221, -0.023993008, -0.728296305], free_axis: [0.995913151, -0.06184795, 0.065816608]}
    allowed_contacts:
      - [cutter_disc, v12_cane1_0]
      - [cutter_disc, v12_cane1_1]
      - [cutter_disc, v12_cane1_2]
      - [cutter_disc, v12_cane1_3]
  - id: "vine12_cane2_4"
    scene: 12
    start: [-0.242317776, -2.102306053, 0.472636923, 0.153598613, -1.419240072, -0.182009729]
    goal:
      poses:
        - {position: [0.06131118, -0.037145465, 0.574612316], orientation: [0.743112326, -0.255646564, -0.185308431, -0.589991263], branch: 2}
        - {position: [0.06131118, -0.037145465, 0.574612316], orientation: [0.542399051, -0.522398923, -0.540701779, -0.37489228], branch: 2}
        - {position: [0.06131118, -0.037145465, 0.574612316], orientation: [0.67801919, -0.388196082, -0.356153228, -0.512590146], branch: 4}
        - {position: [0.06131118, -0.037145465, 0.574612316], orientation: [0.632375879, -0.444769945, -0.43203691, -0.464353908], branch: 3}
        - {position: [0.06131118, -0.037145465, 0.574612316], orientation: [0.00669873, -0.635213192, -0.765839586, 0.099744956], branch: 2}
      region: {position: [0.06131118, -0.037145465, 0.574612316], orientation: [0.764104796, -0.062026323, 0.051951944, -0.639998118], free_axis: [0.971606487, 0.173110288, -0.161287515]}
    allowed_contacts:
      - [cutter_disc, v12_cane2_0]
      - [cutter_disc, v12_cane2_1]
      - [cutter_disc, v12_cane2_2]
      - [cutter_disc, v12_cane1_0]
      - [cutter_disc, v12_cane1_1]
      - [cutter_disc, v12_cane1_2]
      - [cutter_disc, v12_cane1_3]
  - id: "vine12_cane2_5"
    scene: 12
    start: [0.90149295, -2.254626006, 1.080306023, -0.595957696, -1.588714561, 0.713768366]
    goal:
      poses:
        - {position: [0.103476154, -0.027751248, 0.568984092], orientation: [0.736278371, 0.131829432, 0.261607223, -0.609981001], branch: 4}
        - {position: [0.103476154, -0.027751248, 0.568984092], orientation: [0.616078639, -0.443767656, -0.480615532, -0.438777948], branch: 3}
        - {position: [0.103476154, -0.027751248, 0.568984092], orientation: [0.693802287, 0.213654384, 0.359419762, -0.586351111], branch: 3}
        - {position: [0.103476154, -0.027751248, 0.568984092], orientation: [0.653636643, -0.406047515, -0.428139367, -0.473900028], branch: 3}
        - {position: [0.103476154, -0.027751248, 0.568984092], orientation: [0.717086108, -0.319263279, -0.310373474, -0.536215236], branch: 7}
      region: {position: [0.103476154, -0.027751248, 0.568984092], orientation: [0.780397146, -0.048976546, 0.039044513, -0.622139147], free_axis: [0.967206699, 0.221088359, -0.125024553]}
    allowed_contacts:
      - [cutter_disc, v12_cane2_0]
      - [cutter_disc, v12_cane2_1]
      - [cutter_disc, v12_cane2_2]
  - id: "vine12_cane3_6"
    scene: 12
    start: [2.000748943, -0.702017685, -2.383987526, -0.765952632, -1.644537242, 1.342173963]
    goal:
      poses:
        - {position: [0.039173633, 0.124590872, 0.560055305], orientation: [0.566253786, 0.113535042, 0.061091213, -0.814084951], branch: 4}
        - {position: [0.039173633, 0.124590872, 0.560055305], orientation: [0.551794691, 0.228242855, 0.141060647, -0.789638976], branch: 3}
        - {position: [0.039173633, 0.124590872, 0.560055305], orientation: [0.567543897, 0.094187046, 0.047638344, -0.816549639], branch: 5}
        - {position: [0.039173633, 0.124590872, 0.560055305], orientation: [0.526404369, 0.337260755, 0.217425683, -0.74958635], branch: 4}
        - {position: [0.039173633, 0.124590872, 0.560055305], orientation: [0.544780322, 0.264050534, 0.166102041, -0.778396961], branch: 4}
      region: {position: [0.039173633, 0.124590872, 0.560055305], orientation: [0.569413986, 0.008290267, -0.011966606, -0.821922006], free_axis: [0.935829359, -0.351249026, 0.029112421]}
    allowed_contacts:
      - [cutter_disc, v12_cane3_0]
      - [cutter_disc, v12_cane3_1]
      - [cutter_disc, v12_cane2_0]
      - [cutter_disc, v12_cane2_1]
      - [cutter_disc, v12_cane2_2]
  - id: "vine12_cane3_7"
    scene: 12
    start: [1.613202313, -1.098091709, -2.357278335, -0.758901756, -1.797456296, 1.235306216]
    goal:
      poses:
        - {position: [0.127644185, 0.09182241, 0.568361128], orientation: [0.21843245, 0.806721653, 0.509128595, -0.205610098], branch: 0}
        - {position: [0.127644185, 0.09182241, 0.568361128], orientation: [0.42093271, -0.436614764, -0.36019483, -0.708832058], branch: 1}
        - {position: [0.127644185, 0.09182241, 0.568361128], orientation: [0.542705392, -0.038796177, -0.111335164, -0.831606996], branch: 2}
        - {position: [0.127644185, 0.09182241, 0.568361128], orientation: [0.516897745, 0.416412174, 0.199352409, -0.720885732], branch: 7}
        - {position: [0.127644185, 0.09182241, 0.568361128], orientation: [0.536085433, -0.082558752, -0.139775071, -0.828407744], branch: 3}
      region: {position: [0.127644185, 0.09182241, 0.568361128], orientation: [0.550771858, 0.03960161, -0.059791494, -0.831569029], free_axis: [0.911273959, -0.386150676, 0.143064414]}
    allowed_contacts:
      - [cutter_disc, v12_cane3_0]
      - [cutter_disc, v12_cane3_1]
      - [cutter_disc, v12_cane3_2]
      - [cutter_disc, v12_cane3_3]
  - id: "vine12_cane4_8"
    scene: 12
    start: [1.1259972, -0.555083503, -2.439545535, -2.008380411, -1.720895833, 1.571499341]
    goal:
      poses:
        - {position: [0.053703274, 0.252588816, 0.591654918], orientation: [0.379325999, 0.593057077, 0.412807989, -0.577914055], branch: 5}
        - {position: [0.053703274, 0.252588816, 0.591654918], orientation: [0.403716619, 0.556832718, 0.38898784, -0.61289369], branch: 5}
        - {position: [0.053703274, 0.252588816, 0.591654918], orientation: [0.417570354, 0.53421845, 0.374077062, -0.632702141], branch: 2}
        - {position: [0.053703274, 0.252588816, 0.591654918], orientation: [0.538076488, 0.209084405, 0.157392317, -0.801239704], branch: 3}
        - {position: [0.053703274, 0.252588816, 0.591654918], orientation: [0.350577553, 0.630736692, 0.437486032, -0.536537581], branch: 5}
      region: {position: [0.053703274, 0.252588816, 0.591654918], orientation: [0.560510197, -0.007627473, 0.011267985, -0.828035732], free_axis: [0.92807305, -0.371402702, -0.027211141]}
    allowed_contacts:
      - [cutter_disc, v12_cane4_0]
      - [cutter_disc, v12_cane4_1]
      - [cutter_disc, v12_cane4_2]
      - [cutter_disc, v12_cane3_0]
      - [cutter_disc, v12_cane3_1]
      - [cutter_disc, v12_cane3_2]
      - [cutter_disc, v12_cane3_3]
  - id: "vine12_cane4_9"
    scene: 12
    start: [1.579308587, -1.436451839, -2.055996405, -0.716088643, -1.741353489, 1.218246192]
    goal:
      poses:
        - {position: [0.118795051, 0.21867576, 0.591231129], orientation: [0.299477326, 0.688032024, 0.447544857, -0.486445132], branch: 2}
        - {position: [0.118795051, 0.21867576, 0.591231129], orientation: [0.220125184, 0.759907762, 0.491454953, -0.364083954], branch: 2}
        - {position: [0.118795051, 0.21867576, 0.591231129], orientation: [0.232186851, 0.750691013, 0.485872754, -0.382726973], branch: 2}
        - {position: [0.118795051, 0.21867576, 0.591231129], orientation: [0.343232644, 0.635269802, 0.414939055, -0.55357855], branch: 2}
        - {position: [0.118795051, 0.21867576, 0.591231129], orientation: [0.498856046, -0.337272412, -0.202794755, -0.772181489], branch: 6}
      region: {position: [0.118795051, 0.21867576, 0.591231129], orientation: [0.538411164, -0.006276588, 0.009822722, -0.842601648], free_axis: [0.907208962, -0.420033865, -0.023312052]}
    allowed_contacts:
      - [cutter_disc, v12_cane4_0]
      - [cutter_disc, v12_cane4_1]
      - [cutter_disc, v12_cane4_2]
      - [cutter_disc, v12_cane4_3]
  - id: "vine12_cane5_10"
    scene: 12
    start: [1.367884797, -2.589635222, 0.822311147, -0.666841809, -1.762495972, 1.702013179]
    goal:
      poses:
        - {position: [0.056503342, 0.274553036, 0.570957663], orientation: [0.101281652, -0.660866297, -0.694813306, -0.265013648], branch: 2}
        - {position: [0.056503342, 0.274553036, 0.570957663], orientation: [0.532533682, -0.32454192, -0.457636734, -0.633757871], branch: 1}
        - {position: [0.056503342, 0.274553036, 0.570957663], orientation: [0.648930583, -0.110092197, -0.268165251, -0.703460166], branch: 1}
        - {position: [0.056503342, 0.274553036, 0.570957663], orientation: [0.686869291, 0.019633202, -0.145719186, -0.711752087], branch: 1}
        - {position: [0.056503342, 0.274553036, 0.570957663], orientation: [0.516569432, -0.346028608, -0.475583353, -0.622286669], branch: 5}
      region: {position: [0.056503342, 0.274553036, 0.570957663], orientation: [0.697107185, 0.082856127, -0.084054008, -0.707185519], free_axis: [0.972039434, -0.013952993, 0.234402758]}
    allowed_contacts:
      - [cutter_disc, v12_cane5_0]
      - [cutter_disc, v12_cane5_1]
      - [cutter_disc, v12_cane5_2]
      - [cutter_disc, v12_cane4_0]
      - [cutter_disc, v12_cane4_1]
      - [cutter_disc, v12_cane4_2]
      - [cutter_disc, v12_cane4_3]
  - id: "vine12_cane5_11"
    scene: 12
    start: [2.529540904, -2.364065659, 1.185896764, -0.254066753, -1.010577247, 2.439551449]
    goal:
      poses:
        - {position: [0.128478522, 0.269938115, 0.585482849], orientation: [0.48162845, -0.358724335, -0.457620359, -0.655693904], branch: 0}
        - {position: [0.128478522, 0.269938115, 0.585482849], orientation: [0.538265125, 0.578689821, 0.389426517, -0.473007119], branch: 5}
        - {position: [0.128478522, 0.269938115, 0.585482849], orientation: [0.51891237, 0.600769835, 0.414864206, -0.44462709], branch: 2}
        - {position: [0.128478522, 0.269938115, 0.585482849], orientation: [0.403109574, 0.690502511, 0.528095661, -0.286048817], branch: 5}
        - {position: [0.128478522, 0.269938115, 0.585482849], orientation: [0.533557178, 0.584319615, 0.395852364, -0.466034581], branch: 5}
      region: {position: [0.128478522, 0.269938115, 0.585482849], orientation: [0.657378999, 0.085077333, -0.09609999, -0.742549319], free_axis: [0.959920794, -0.117235287, 0.254574068]}
    allowed_contacts:
      - [cutter_disc, v12_cane5_0]
      - [cutter_disc, v12_cane5_1]
      - [cutter_disc, v12_cane5_2]
      - [cutter_disc, v12_cane5_3]
  - id: "vine12_cane6_12"
    scene: 12
    start: [1.50847082, -2.958223599, 1.16501449, -1.282204411, -1.612475196, 1.831541621]
    goal:
      poses:
        - {position: [0.056946679, 0.350942773, 0.581409191], orientation: [0.702899355, -0.142293981, -0.261848955, -0.645848314], branch: 3}
        - {position: [0.056946679, 0.350942773, 0.581409191], orientation: [0.657373119, -0.234660182, -0.361238094, -0.618305928], branch: 1}
        - {position: [0.056946679, 0.350942773, 0.581409191], orientation: [0.423716822, 0.592430351, 0.618947844, -0.293928395], branch: 5}
        - {position: [0.056946679, 0.350942773, 0.581409191], orientation: [0.661857886, -0.226876683, -0.352953988, -0.621204147], branch: 5}
        - {position: [0.056946679, 0.350942773, 0.581409191], orientation: [0.467390579, 0.569610154, 0.586667218, -0.336023651], branch: 5}
      region: {position: [0.056946679, 0.350942773, 0.581409191], orientation: [0.748690254, 0.051981141, -0.045774252, -0.659291728], free_axis: [0.982451787, 0.125264756, 0.138192718]}
    allowed_contacts:
      - [cutter_disc, v12_cane6_0]
      - [cutter_disc, v12_cane6_1]
      - [cutter_disc, v12_cane6_2]
      - [cutter_disc, v12_cane5_0]
      - [cutter_disc, v12_cane5_1]
      - [cutter_disc, v12_cane5_2]
      - [cutter_disc, v12_cane5_3]
  - id: "vine12_cane6_13"
    scene: 12
    start: [1.616885976, -1.064186316, -2.169020786, -2.065444947, -1.730788857, 1.560871016]
    goal:
      poses:
        - {position: [0.097786505, 0.352225768, 0.588251713], orientation: [0.610209208, -0.246402763, -0.357859817, -0.66247019], branch: 3}
        - {position: [0.097786505, 0.352225768, 0.588251713], orientation: [0.542978643, -0.352089698, -0.453423775, -0.612873493], branch: 1}
        - {position: [0.097786505, 0.352225768, 0.588251713], orientation: [0.684765448, 0.293347064, 0.177525231, -0.643061874], branch: 1}
        - {position: [0.097786505, 0.352225768, 0.588251713], orientation: [0.69224554, 0.263281093, 0.145653833, -0.655945226], branch: 6}
        - {position: [0.097786505, 0.352225768, 0.588251713], orientation: [0.087005902, -0.675737999, -0.702031979, -0.207266086], branch: 7}
      region: {position: [0.097786505, 0.352225768, 0.588251713], orientation: [0.704722475, 0.061576011, -0.061523648, -0.704123192], free_axis: [0.984846115, 0.000837852, 0.173428452]}
    allowed_contacts:
      - [cutter_disc, v12_cane6_0]
      - [cutter_disc, v12_cane6_1]
      - [cutter_disc, v12_cane6_2]
  - id: "vine13_cane2_0"
    scene: 13
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.006059295, -0.298815394, 0.517747778], orientation: [0.735829747, -0.168742947, -0.404006465, -0.516584144], branch: 4}
        - {position: [0.006059295, -0.298815394, 0.517747778], orientation: [0.764366113, -0.129055334, -0.347003005, -0.527899688], branch: 4}
        - {position: [0.006059295, -0.298815394, 0.517747778], orientation: [0.838777745, 0.079349698, -0.033444514, -0.5376216], branch: 4}
        - {position: [0.006059295, -0.298815394, 0.517747778], orientation: [0.782954191, -0.098664113, -0.302736479, -0.534414401], branch: 4}
        - {position: [0.006059295, -0.298815394, 0.517747778], orientation: [0.776650358, -0.109487283, -0.318560609, -0.532302446], branch: 4}
      region: {position: [0.006059295, -0.298815394, 0.517747778], orientation: [0.838189861, 0.071372031, -0.045873706, -0.538738705], free_axis: [0.896582442, 0.409333281, 0.169074508]}
    allowed_contacts:
      - [cutter_disc, v13_cane2_0]
      - [cutter_disc, v13_cane2_1]
      - [cutter_disc, v13_cane2_2]
  - id: "vine13_cane3_1"
    scene: 13
    start: [1.171689713, -2.224795552, 2.520077362, -1.720466909, -4.619698902, -0.7341138]
    goal:
      poses:
        - {position: [0.032996077, -0.329274747, 0.524283275], orientation: [0.29742142, 0.659467915, 0.638619314, -0.262312676], branch: 4}
        - {position: [0.032996077, -0.329274747, 0.524283275], orientation: [0.35875575, 0.63048946, 0.606290723, -0.325866402], branch: 0}
        - {position: [0.032996077, -0.329274747, 0.524283275], orientation: [0.132802978, 0.703513683, 0.691850777, -0.093671601], branch: 4}
        - {position: [0.032996077, -0.329274747, 0.524283275], orientation: [0.326662451, 0.6466194, 0.624168064, -0.292556358], branch: 0}
        - {position: [0.032996077, -0.329274747, 0.524283275], orientation: [0.603736258, -0.330320851, -0.363038096, -0.628167181], branch: 4}
      region: {position: [0.032996077, -0.329274747, 0.524283275], orientation: [0.704188285, 0.020171775, -0.020322089, -0.709435671], free_axis: [0.998332712, -0.007411743, 0.057243885]}
    allowed_contacts:
      - [cutter_disc, v13_cane3_0]
      - [cutter_disc, v13_cane3_1]
      - [cutter_disc, v13_cane3_2]
      - [cutter_disc, v13_cane3_3]
      - [cutter_disc, v13_cane2_0]
      - [cutter_disc, v13_cane2_1]
      - [cutter_disc, v13_cane2_2]
  - id: "vine13_cane4_2"
    scene: 13
    start: [1.431708735, -1.316791221, 1.885535038, -3.159426735, -4.570241324, -1.550960274]
    goal:
      poses:
        - {position: [-0.045402437, -0.283714464, 0.545237566], orientation: [0.090794965, 0.746345384, 0.658148807, -0.039559954], branch: 6}
        - {position: [-0.045402437, -0.283714464, 0.545237566], orientation: [0.340970579, 0.671422501, 0.570212805, -0.328311204], branch: 4}
        - {position: [-0.045402437, -0.283714464, 0.545237566], orientation: [0.021046124, 0.746365225, 0.664048672, 0.039183832], branch: 6}
        - {position: [-0.045402437, -0.283714464, 0.545237566], orientation: [0.030323059, 0.746839885, 0.663689755, 0.028750778], branch: 6}
        - {position: [-0.045402437, -0.283714464, 0.545237566], orientation: [0.328953428, 0.678151278, 0.577228915, -0.314177125], branch: 4}
      region: {position: [-0.045402437, -0.283714464, 0.545237566], orientation: [0.663648156, 0.027741143, -0.031220235, -0.746878069], free_axis: [0.989596338, -0.117192843, 0.083456133]}
    allowed_contacts:
      - [cutter_disc, v13_cane4_0]
      - [cutter_disc, v13_cane4_1]
      - [cutter_disc, v13_cane3_0]
      - [cutter_disc, v13_cane3_1]
      - [cutter_disc, v13_cane3_2]
      - [cutter_disc, v13_cane3_3]
  - id: "vine13_cane4_3"
    scene: 13
    start: [0.319919326, -1.878198431, 1.148854734, -4.453902511, -5.565370554, -2.444100955]
    goal:
      poses:
        - {position: [0.034209563, -0.296099501, 0.553144469], orientation: [0.176978246, 0.753275929, 0.61972599, -0.131125029], branch: 4}
        - {position: [0.034209563, -0.296099501, 0.553144469], orientation: [0.390849978, 0.653536394, 0.512462581, -0.396873506], branch: 0}
        - {position: [0.034209563, -0.296099501, 0.553144469], orientation: [0.062596709, -0.748887391, -0.641454015, -0.154227346], branch: 6}
        - {position: [0.034209563, -0.296099501, 0.553144469], orientation: [0.044543271, 0.764089775, 0.642959951, 0.028021662], branch: 4}
        - {position: [0.034209563, -0.296099501, 0.553144469], orientation: [0.034650941, -0.754884244, -0.643568888, -0.121524385], branch: 6}
      region: {position: [0.034209563, -0.296099501, 0.553144469], orientation: [0.643266716, 0.033574446, -0.039868961, -0.763865927], free_axis: [0.980061896, -0.169236796, 0.104103728]}
    allowed_contacts:
      - [cutter_disc, v13_cane4_0]
      - [cutter_disc, v13_cane4_1]
      - [cutter_disc, v13_cane4_2]
      - [cutter_disc, v13_cane4_3]
  - id: "vine13_cane5_4"
    scene: 13
    start: [0.043744081, -2.171121719, 1.390611405, -4.326803225, -5.859525355, -2.599969511]
    goal:
      poses:
        - {position: [-0.031107354, -0.247241577, 0.539343463], orientation: [0.573545231, 0.512640457, 0.550588226, -0.32418858], branch: 3}
        - {position: [-0.031107354, -0.247241577, 0.539343463], orientation: [0.792002092, 0.19625181, 0.069528502, -0.573919595], branch: 5}
        - {position: [-0.031107354, -0.247241577, 0.539343463], orientation: [0.6895388, -0.16712031, -0.395774898, -0.583068843], branch: 4}
        - {position: [-0.031107354, -0.247241577, 0.539343463], orientation: [0.481993904, 0.556419143, 0.632284273, -0.241446083], branch: 6}
        - {position: [-0.031107354, -0.247241577, 0.539343463], orientation: [0.788944488, 0.21702341, 0.098326601, -0.566391484], branch: 4}
      region: {position: [-0.031107354, -0.247241577, 0.539343463], orientation: [0.791942956, 0.092746485, -0.070198865, -0.599413516], free_axis: [0.936381228, 0.264203052, 0.231056148]}
    allowed_contacts:
      - [cutter_disc, v13_cane5_0]
      - [cutter_disc, v13_cane5_1]
      - [cutter_disc, v13_cane5_2]
      - [cutter_disc, v13_cane4_0]
      - [cutter_disc, v13_cane4_1]
      - [cutter_disc, v13_cane4_2]
      - [cutter_disc, v13_cane4_3]
  - id: "vine13_cane5_5"
    scene: 13
    start: [1.401379527, -1.658781285, 2.236437663, -2.92751742, -4.231495637, -1.435072166]
    goal:
      poses:
        - {position: [0.011235116, -0.230344359, 0.551062277], orientation: [0.814469946, 0.045384308, -0.160546948, -0.555701043], branch: 3}
        - {position: [0.011235116, -0.230344359, 0.551062277], orientation: [0.340450972, 0.551581744, 0.757119377, -0.081369308], branch: 4}
        - {position: [0.011235116, -0.230344359, 0.551062277], orientation: [0.435042193, 0.536526338, 0.707018321, -0.15166698], branch: 0}
        - {position: [0.011235116, -0.230344359, 0.551062277], orientation: [0.305124044, 0.554750911, 0.772033635, -0.055810496], branch: 4}
        - {position: [0.011235116, -0.230344359, 0.551062277], orientation: [0.512709397, 0.515769937, 0.652890258, -0.211765807], branch: 6}
      region: {position: [0.011235116, -0.230344359, 0.551062277], orientation: [0.827168777, 0.106089253, -0.070202777, -0.547365011], free_axis: [0.890630973, 0.378273231, 0.252360522]}
    allowed_contacts:
      - [cutter_disc, v13_cane5_0]
      - [cutter_disc, v13_cane5_1]
      - [cutter_disc, v13_cane5_2]
  - id: "vine13_cane6_6"
    scene: 13
    start: [0.552742998, -1.738009548, 1.101844982, -3.92230633, -5.326596659, -2.962400589]
    goal:
      poses:
        - {position: [-0.042128826, 0.268281571, 0.522134307], orientation: [0.452598623, 0.193418661, 0.189462243, -0.849616247], branch: 3}
        - {position: [-0.042128826, 0.268281571, 0.522134307], orientation: [0.486712018, -0.257048234, -0.062071465, -0.832577174], branch: 3}
        - {position: [-0.042128826, 0.268281571, 0.522134307], orientation: [0.416132545, 0.327864527, 0.259952227, -0.807318646], branch: 3}
        - {position: [-0.042128826, 0.268281571, 0.522134307], orientation: [0.353719783, 0.487007103, 0.340034954, -0.722552854], branch: 3}
        - {position: [-0.042128826, 0.268281571, 0.522134307], orientation: [0.461453897, -0.43246084, -0.166738587, -0.756462931], branch: 2}
      region: {position: [-0.042128826, 0.268281571, 0.522134307], orientation: [0.486425668, -0.035912528, 0.064276937, -0.870614056], free_axis: [0.842361354, -0.51851709, -0.14685836]}
    allowed_contacts:
      - [cutter_disc, v13_cane6_0]
      - [cutter_disc, v13_cane6_1]
      - [cutter_disc, v13_cane6_2]
      - [cutter_disc, v13_cane5_0]
      - [cutter_disc, v13_cane5_1]
      - [cutter_disc, v13_cane5_2]
  - id: "vine13_cane6_7"
    scene: 13
    start: [2.904100855, -3.116745388, 2.549771936, -3.616820948, -0.721482876, -0.481331312]
    goal:
      poses:
        - {position: [0.003322018, 0.238878755, 0.514436952], orientation: [0.424410916, 0.266072593, 0.217377052, -0.837751733], branch: 3}
        - {position: [0.003322018, 0.238878755, 0.514436952], orientation: [0.104868746, 0.813799183, 0.465166588, -0.332194945], branch: 1}
        - {position: [0.003322018, 0.238878755, 0.514436952], orientation: [0.466125734, -0.324579879, -0.100519692, -0.816866264], branch: 4}
        - {position: [0.003322018, 0.238878755, 0.514436952], orientation: [0.132898354, -0.873018547, -0.45794698, -0.102280048], branch: 5}
        - {position: [0.003322018, 0.238878755, 0.514436952], orientation: [0.441839515, 0.191576975, 0.179318855, -0.857858295], branch: 3}
      region: {position: [0.003322018, 0.238878755, 0.514436952], orientation: [0.472915122, -0.032876227, 0.061063049, -0.87837449], free_axis: [0.826778113, -0.545245183, -0.138367778]}
    allowed_contacts:
      - [cutter_disc, v13_cane6_0]
      - [cutter_disc, v13_cane6_1]
      - [cutter_disc, v13_cane6_2]
  - id: "vine14_cane0_0"
    scene: 14
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.04259122, -0.213463207, 0.590421194], orientation: [0.022694619, 0.777939229, 0.581470196, 0.237039916], branch: 5}
        - {position: [0.04259122, -0.213463207, 0.590421194], orientation: [0.405267536, -0.365113703, -0.417589342, -0.726683803], branch: 4}
        - {position: [0.04259122, -0.213463207, 0.590421194], orientation: [0.431978521, -0.316291685, -0.389893821, -0.749224223], branch: 7}
        - {position: [0.04259122, -0.213463207, 0.590421194], orientation: [0.461571133, -0.255807159, -0.354365239, -0.771971543], branch: 4}
        - {position: [0.04259122, -0.213463207, 0.590421194], orientation: [0.068723205, -0.731171617, -0.577840597, -0.356041335], branch: 7}
      region: {position: [0.04259122, -0.213463207, 0.590421194], orientation: [0.567466236, 0.090476414, -0.128859243, -0.808202564], free_axis: [0.89393789, -0.322754732, 0.310973361]}
    allowed_contacts:
      - [cutter_disc, v14_cane0_0]
      - [cutter_disc, v14_cane0_1]
  - id: "vine14_cane0_1"
    scene: 14
    start: [1.398640226, -1.720943602, 2.152469764, -2.905162631, -4.644978579, -1.924361361]
    goal:
      poses:
        - {position: [0.120973467, -0.243983071, 0.615152374], orientation: [0.433651007, -0.325715588, -0.362708268, -0.757825093], branch: 4}
        - {position: [0.120973467, -0.243983071, 0.615152374], orientation: [0.490614083, -0.187552533, -0.280906223, -0.803251868], branch: 3}
        - {position: [0.120973467, -0.243983071, 0.615152374], orientation: [0.512724223, -0.118567656, -0.238168754, -0.816291141], branch: 3}
        - {position: [0.120973467, -0.243983071, 0.615152374], orientation: [0.456177575, -0.276076469, -0.33393488, -0.777284568], branch: 0}
        - {position: [0.120973467, -0.243983071, 0.615152374], orientation: [0.285733453, 0.801362179, 0.487818488, -0.195469115], branch: 1}
      region: {position: [0.120973467, -0.243983071, 0.615152374], orientation: [0.554178043, 0.075422282, -0.111790791, -0.821401848], free_axis: [0.893542704, -0.360779032, 0.267245069]}
    allowed_contacts:
      - [cutter_disc, v14_cane0_0]
      - [cutter_disc, v14_cane0_1]
      - [cutter_disc, v14_cane0_2]
      - [cutter_disc, v14_cane0_3]
  - id: "vine14_cane1_2"
    scene: 14
    start: [1.547067571, -1.595635198, 1.941156616, -2.926754411, -4.872367369, -1.989747444]
    goal:
      poses:
        - {position: [0.068616346, -0.179479091, 0.578650751], orientation: [0.354107982, -0.512724028, -0.607454495, -0.49266687], branch: 2}
        - {position: [0.068616346, -0.179479091, 0.578650751], orientation: [0.254837471, -0.583409702, -0.655325331, -0.406496856], branch: 2}
        - {position: [0.068616346, -0.179479091, 0.578650751], orientation: [0.46927283, -0.402905777, -0.523618599, -0.585895476], branch: 0}
        - {position: [0.068616346, -0.179479091, 0.578650751], orientation: [0.607797091, -0.202742215, -0.353519622, -0.681543959], branch: 4}
        - {position: [0.068616346, -0.179479091, 0.578650751], orientation: [0.567579941, -0.272769027, -0.415025826, -0.656660971], branch: 7}
      region: {position: [0.068616346, -0.179479091, 0.578650751], orientation: [0.69805832, 0.083341838, -0.084309001, -0.706159126], free_axis: [0.971827573, -0.011213147, 0.235426068]}
    allowed_contacts:
      - [cutter_disc, v14_cane1_0]
      - [cutter_disc, v14_cane1_1]
      - [cutter_disc, v14_cane1_2]
      - [cutter_disc, v14_cane0_0]
      - [cutter_disc, v14_cane0_1]
      - [cutter_disc, v14_cane0_2]
      - [cutter_disc, v14_cane0_3]
  - id: "vine14_cane1_3"
    scene: 14
    start: [1.576713611, -1.816229161, 2.27529299, -2.859169697, -4.562762767, -1.756944945]
    goal:
      poses:
        - {position: [0.108919027, -0.182952363, 0.589110786], orientation: [0.585759926, -0.189642161, -0.332008038, -0.714627051], branch: 4}
        - {position: [0.108919027, -0.182952363, 0.589110786], orientation: [0.616577776, -0.115739184, -0.270510397, -0.730246816], branch: 6}
        - {position: [0.108919027, -0.182952363, 0.589110786], orientation: [0.503795622, -0.334277723, -0.446692287, -0.659480383], branch: 0}
        - {position: [0.108919027, -0.182952363, 0.589110786], orientation: [0.519030674, -0.311132665, -0.428895311, -0.670710397], branch: 7}
        - {position: [0.108919027, -0.182952363, 0.589110786], orientation: [0.419619991, -0.442542685, -0.526557776, -0.592293798], branch: 4}
      region: {position: [0.108919027, -0.182952363, 0.589110786], orientation: [0.6666877, 0.085504432, -0.09418885, -0.734401092], free_axis: [0.963125221, -0.093311944, 0.252354295]}
    allowed_contacts:
      - [cutter_disc, v14_cane1_0]
      - [cutter_disc, v14_cane1_1]
      - [cutter_disc, v14_cane1_2]
  - id: "vine14_cane2_4"
    scene: 14
    start: [1.688475965, -1.807098916, 2.250100575, -2.797855443, -4.677087481, -1.900624968]
    goal:
      poses:
        - {position: [0.06636372, -0.155949991, 0.57829039], orientation: [0.526178364, -0.394085421, -0.503913313, -0.560271705], branch: 0}
        - {position: [0.06636372, -0.155949991, 0.57829039], orientation: [0.487532398, -0.43438065, -0.541391225, -0.529642476], branch: 0}
        - {position: [0.06636372, -0.155949991, 0.57829039], orientation: [0.676003446, -0.157058884, -0.271682975, -0.666738486], branch: 4}
        - {position: [0.06636372, -0.155949991, 0.57829039], orientation: [0.468184604, -0.452744463, -0.558207376, -0.514033222], branch: 0}
        - {position: [0.06636372, -0.155949991, 0.57829039], orientation: [0.654647284, -0.204739261, -0.319733062, -0.653673877], branch: 3}
      region: {position: [0.06636372, -0.155949991, 0.57829039], orientation: [0.726733909, 0.054792327, -0.051479345, -0.68279243], free_axis: [0.986775478, 0.061584596, 0.149938298]}
    allowed_contacts:
      - [cutter_disc, v14_cane2_0]
      - [cutter_disc, v14_cane2_1]
      - [cutter_disc, v14_cane2_2]
      - [cutter_disc, v14_cane1_0]
      - [cutter_disc, v14_cane1_1]
      - [cutter_disc, v14_cane1_2]
  - id: "vine14_cane2_5"
    scene: 14
    start: [1.547273664, -2.046356295, 2.43659824, -2.578937097, -4.540184439, -1.588558555]
    goal:
      poses:
        - {position: [0.145171988, -0.156397446, 0.590675142], orientation: [0.262465797, 0.710209912, 0.635169569, -0.152555581], branch: 2}
        - {position: [0.145171988, -0.156397446, 0.590675142], orientation: [0.331619513, -0.563098306, -0.601961107, -0.458902629], branch: 5}
        - {position: [0.145171988, -0.156397446, 0.590675142], orientation: [0.562534104, -0.303948409, -0.394821551, -0.659762601], branch: 4}
        - {position: [0.145171988, -0.156397446, 0.590675142], orientation: [0.354434285, -0.545106756, -0.588816621, -0.480135345], branch: 2}
        - {position: [0.145171988, -0.156397446, 0.590675142], orientation: [0.460242954, -0.443512278, -0.510397001, -0.575298343], branch: 7}
      region: {position: [0.145171988, -0.156397446, 0.590675142], orientation: [0.684151394, 0.06173506, -0.065311148, -0.723781809], free_axis: [0.982288691, -0.055342649, 0.179014296]}
    allowed_contacts:
      - [cutter_disc, v14_cane2_0]
      - [cutter_disc, v14_cane2_1]
      - [cutter_disc, v14_cane2_2]
      - [cutter_disc, v14_cane2_3]
  - id: "vine14_cane3_6"
    scene: 14
    start: [1.729975473, -1.714996033, 2.111373946, -3.007764536, -4.806723204, -1.834656583]
    goal:
      poses:
        - {position: [0.05205654, -0.097802993, 0.576099993], orientation: [0.458361201, -0.372972008, -0.317863306, -0.741457894], branch: 0}
        - {position: [0.05205654, -0.097802993, 0.576099993], orientation: [0.466767363, -0.352838921, -0.305385496, -0.751247378], branch: 0}
        - {position: [0.05205654, -0.097802993, 0.576099993], orientation: [0.49340298, -0.280670974, -0.260164509, -0.781083691], branch: 4}
        - {position: [0.05205654, -0.097802993, 0.576099993], orientation: [0.485955259, -0.302345645, -0.273823954, -0.772952158], branch: 3}
        - {position: [0.05205654, -0.097802993, 0.576099993], orientation: [0.42861195, -0.436771483, -0.3569648, -0.705761007], branch: 0}
      region: {position: [0.05205654, -0.097802993, 0.576099993], orientation: [0.555182063, 0.036086738, -0.053897584, -0.8291958], free_axis: [0.916819293, -0.377735856, 0.12945272]}
    allowed_contacts:
      - [cutter_disc, v14_cane3_0]
      - [cutter_disc, v14_cane3_1]
      - [cutter_disc, v14_cane3_2]
      - [cutter_disc, v14_cane2_0]
      - [cutter_disc, v14_cane2_1]
      - [cutter_disc, v14_cane2_2]
      - [cutter_disc, v14_cane2_3]
  - id: "vine14_cane3_7"
    scene: 14
    start: [1.184998541, -2.188041443, 2.487800634, -2.652023546, -4.623480198, -1.665645917]
    goal:
      poses:
        - {position: [0.127896489, -0.123656781, 0.587394724], orientation: [0.356662179, 0.718683563, 0.44798754, -0.394453026], branch: 2}
        - {position: [0.127896489, -0.123656781, 0.587394724], orientation: [0.304058666, 0.75845912, 0.485230949, -0.311189679], branch: 2}
        - {position: [0.127896489, -0.123656781, 0.587394724], orientation: [0.484303615, -0.313495825, -0.305533557, -0.757508826], branch: 6}
        - {position: [0.127896489, -0.123656781, 0.587394724], orientation: [0.489511092, -0.300358831, -0.297118894, -0.7628131], branch: 7}
        - {position: [0.127896489, -0.123656781, 0.587394724], orientation: [0.389415016, 0.686906784, 0.41982936, -0.447502317], branch: 0}
      region: {position: [0.127896489, -0.123656781, 0.587394724], orientation: [0.568857481, 0.045581635, -0.065588971, -0.818548452], free_axis: [0.925295515, -0.344198507, 0.15923441]}
    allowed_contacts:
      - [cutter_disc, v14_cane3_0]
      - [cutter_disc, v14_cane3_1]
      - [cutter_disc, v14_cane3_2]
      - [cutter_disc, v14_cane3_3]
  - id: "vine14_cane4_8"
    scene: 14
    start: [0.96498972, -2.254695006, 1.040990111, -4.755627827, -4.998270111, -1.494577214]
    goal:
      poses:
        - {position: [0.109313673, -0.061085821, 0.565473367], orientation: [0.624547256, -0.437831704, -0.420360763, -0.49146816], branch: 4}
        - {position: [0.109313673, -0.061085821, 0.565473367], orientation: [0.313340727, 0.556054624, 0.684529061, -0.352194278], branch: 6}
        - {position: [0.109313673, -0.061085821, 0.565473367], orientation: [0.486448094, -0.555135289, -0.574570011, -0.353641577], branch: 2}
        - {position: [0.109313673, -0.061085821, 0.565473367], orientation: [0.742462359, -0.195474273, -0.124547548, -0.628512023], branch: 5}
        - {position: [0.109313673, -0.061085821, 0.565473367], orientation: [0.639648204, 0.268479369, 0.397004561, -0.60096288], branch: 2}
      region: {position: [0.109313673, -0.061085821, 0.565473367], orientation: [0.751545189, -0.050469373, 0.044071253, -0.656270064], free_axis: [0.981984721, 0.133524892, -0.133705316]}
    allowed_contacts:
      - [cutter_disc, v14_cane4_0]
      - [cutter_disc, v14_cane4_1]
      - [cutter_disc, v14_cane4_2]
      - [cutter_disc, v14_cane3_0]
      - [cutter_disc, v14_cane3_1]
      - [cutter_disc, v14_cane3_2]
      - [cutter_disc, v14_cane3_3]
  - id: "vine14_cane5_9"
    scene: 14
    start: [1.623043845, -1.873200241, 2.191096689, -3.192881144, -4.667932973, -1.419620097]
    goal:
      poses:
        - {position: [0.052399178, 0.06568924, 0.607162964], orientation: [0.566631861, 0.088992179, -0.046974676, -0.81780322], branch: 5}
        - {position: [0.052399178, 0.06568924, 0.607162964], orientation: [0.567253157, 0.10083535, -0.03875748, -0.816427551], branch: 3}
        - {position: [0.052399178, 0.06568924, 0.607162964], orientation: [0.220062537, 0.805184704, 0.524262116, -0.168520938], branch: 2}
        - {position: [0.052399178, 0.06568924, 0.607162964], orientation: [0.565599985, 0.237957782, 0.058094258, -0.787462893], branch: 0}
        - {position: [0.052399178, 0.06568924, 0.607162964], orientation: [0.564373157, 0.253114435, 0.069001638, -0.782722682], branch: 4}
      region: {position: [0.052399178, 0.06568924, 0.607162964], orientation: [0.563800883, 0.050490825, -0.073531291, -0.821080015], free_axis: [0.918425963, -0.353443428, 0.17768369]}
    allowed_contacts:
      - [cutter_disc, v14_cane5_0]
      - [cutter_disc, v14_cane5_1]
      - [cutter_disc, v14_cane5_2]
      - [cutter_disc, v14_cane4_0]
      - [cutter_disc, v14_cane4_1]
      - [cutter_disc, v14_cane4_2]
  - id: "vine14_cane5_10"
    scene: 14
    start: [1.448813423, -3.111725476, 1.901709749, -6.221493589, -4.446397113, -1.716501685]
    goal:
      poses:
        - {position: [0.108469265, 0.042615704, 0.618967649], orientation: [0.533774864, 0.395632764, 0.153840828, -0.731363187], branch: 4}
        - {position: [0.108469265, 0.042615704, 0.618967649], orientation: [0.476450684, -0.265326361, -0.285617492, -0.788047788], branch: 3}
        - {position: [0.108469265, 0.042615704, 0.618967649], orientation: [0.194052978, 0.823193733, 0.520505569, -0.117343391], branch: 6}
        - {position: [0.108469265, 0.042615704, 0.618967649], orientation: [0.429889104, -0.377024698, -0.351820927, -0.741127365], branch: 4}
        - {position: [0.108469265, 0.042615704, 0.618967649], orientation: [0.517652161, -0.129205905, -0.201541177, -0.821415381], branch: 4}
      region: {position: [0.108469265, 0.042615704, 0.618967649], orientation: [0.5493152, 0.054736494, -0.082676582, -0.829711583], free_axis: [0.902495515, -0.382834788, 0.197330613]}
    allowed_contacts:
      - [cutter_disc, v14_cane5_0]
      - [cutter_disc, v14_cane5_1]
      - [cutter_disc, v14_cane5_2]
      - [cutter_disc, v14_cane5_3]
  - id: "vine14_cane6_11"
    scene: 14
    start: [1.200630265, -2.487185427, 2.374776904, -2.540798261, -4.645404193, -1.760459965]
    goal:
      poses:
        - {position: [0.047093205, 0.217386714, 0.57794577], orientation: [0.663348001, -0.398672006, -0.548646428, -0.316254895], branch: 1}
        - {position: [0.047093205, 0.217386714, 0.57794577], orientation: [0.385653815, 0.397711411, 0.769619781, -0.317462062], branch: 2}
        - {position: [0.047093205, 0.217386714, 0.57794577], orientation: [0.622236957, -0.420353126, -0.59486523, -0.286809652], branch: 5}
        - {position: [0.047093205, 0.217386714, 0.57794577], orientation: [0.035115185, -0.50168534, -0.860122315, 0.085254603], branch: 5}
        - {position: [0.047093205, 0.217386714, 0.57794577], orientation: [0.652749531, -0.404638821, -0.561214328, -0.308583784], branch: 0}
      region: {position: [0.047093205, 0.217386714, 0.57794577], orientation: [0.859603212, -0.078835157, 0.046106295, -0.50273407], free_axis: [0.857034049, 0.482086946, -0.18189232]}
    allowed_contacts:
      - [cutter_disc, v14_cane6_0]
      - [cutter_disc, v14_cane6_1]
      - [cutter_disc, v14_cane5_0]
      - [cutter_disc, v14_cane5_1]
      - [cutter_disc, v14_cane5_2]
      - [cutter_disc, v14_cane5_3]
  - id: "vine14_cane6_12"
    scene: 14
    start: [0.957458363, -2.918642541, 2.237907932, -2.363705373, -3.596409018, -1.300388379]
    goal:
      poses:
        - {position: [0.11672158, 0.255620109, 0.567693535], orientation: [0.857944134, -0.039211245, 0.038126823, -0.510823538], branch: 3}
        - {position: [0.11672158, 0.255620109, 0.567693535], orientation: [0.700708057, -0.344505447, -0.496517885, -0.379202064], branch: 1}
        - {position: [0.11672158, 0.255620109, 0.567693535], orientation: [0.849431748, 0.013702198, 0.126441672, -0.512143006], branch: 1}
        - {position: [0.11672158, 0.255620109, 0.567693535], orientation: [0.80377368, 0.121217101, 0.30243952, -0.497779693], branch: 1}
        - {position: [0.11672158, 0.255620109, 0.567693535], orientation: [0.525017027, -0.440283785, -0.67961674, -0.261970222], branch: 1}
      region: {position: [0.11672158, 0.255620109, 0.567693535], orientation: [0.858360618, -0.045723028, 0.027181621, -0.510281896], free_axis: [0.873526115, 0.475043583, -0.106234272]}
    allowed_contacts:
      - [cutter_disc, v14_cane6_0]
      - [cutter_disc, v14_cane6_1]
      - [cutter_disc, v14_cane6_2]
      - [cutter_disc, v14_cane6_3]
  - id: "vine14_cane7_13"
    scene: 14
    start: [1.796107058, -1.738220893, -1.490984828, -4.002464011, -4.960390355, -1.414421667]
    goal:
      poses:
        - {position: [0.061664815, 0.239635221, 0.591128879], orientation: [0.327539066, 0.609584852, 0.712554848, -0.115715413], branch: 5}
        - {position: [0.061664815, 0.239635221, 0.591128879], orientation: [0.546144052, 0.536250742, 0.562799188, -0.312119992], branch: 0}
        - {position: [0.061664815, 0.239635221, 0.591128879], orientation: [0.746342679, 0.32715165, 0.240808757, -0.527214896], branch: 7}
        - {position: [0.061664815, 0.239635221, 0.591128879], orientation: [0.760304454, -0.002715073, -0.19223264, -0.620464646], branch: 2}
        - {position: [0.061664815, 0.239635221, 0.591128879], orientation: [0.752677062, -0.025654019, -0.220212381, -0.619940013], branch: 6}
      region: {position: [0.061664815, 0.239635221, 0.591128879], orientation: [0.780831955, 0.092813841, -0.072922623, -0.613489478], free_axis: [0.94452792, 0.230032503, 0.234418549]}
    allowed_contacts:
      - [cutter_disc, v14_cane7_0]
      - [cutter_disc, v14_cane7_1]
      - [cutter_disc, v14_cane7_2]
      - [cutter_disc, v14_cane6_0]
      - [cutter_disc, v14_cane6_1]
      - [cutter_disc, v14_cane6_2]
      - [cutter_disc, v14_cane6_3]
  - id: "vine14_cane7_14"
    scene: 14
    start: [1.842809852, -2.332022599, 0.474675274, -4.215644504, -4.730323105, -1.332573326]
    goal:
      poses:
        - {position: [0.10872301, 0.251527059, 0.604220987], orientation: [0.69522699, 0.428110768, 0.368547665, -0.444469596], branch: 3}
        - {position: [0.10872301, 0.251527059, 0.604220987], orientation: [0.517454423, 0.558747714, 0.592797494, -0.261979089], branch: 5}
        - {position: [0.10872301, 0.251527059, 0.604220987], orientation: [0.737621676, 0.366003592, 0.274011334, -0.496863585], branch: 3}
        - {position: [0.10872301, 0.251527059, 0.604220987], orientation: [0.7456844, 0.350580882, 0.251242361, -0.507863265], branch: 3}
        - {position: [0.10872301, 0.251527059, 0.604220987], orientation: [0.345409109, 0.607664745, 0.70700813, -0.107590006], branch: 5}
      region: {position: [0.10872301, 0.251527059, 0.604220987], orientation: [0.782497966, 0.106664304, -0.082854582, -0.607827918], free_axis: [0.933572966, 0.238335897, 0.267651858]}
    allowed_contacts:
      - [cutter_disc, v14_cane7_0]
      - [cutter_disc, v14_cane7_1]
      - [cutter_disc, v14_cane7_2]
  - id: "vine15_cane0_0"
    scene: 15
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.029141421, -0.36450651, 0.59370254], orientation: [0.443000898, -0.454124514, -0.67199114, -0.382032772], branch: 5}
        - {position: [0.029141421, -0.36450651, 0.59370254], orientation: [0.660616846, -0.280068494, -0.459790464, -0.523201445], branch: 1}
        - {position: [0.029141421, -0.36450651, 0.59370254], orientation: [0.66780099, -0.271764697, -0.449292471, -0.527562377], branch: 7}
        - {position: [0.029141421, -0.36450651, 0.59370254], orientation: [0.713198175, -0.212042793, -0.373055291, -0.554270662], branch: 1}
        - {position: [0.029141421, -0.36450651, 0.59370254], orientation: [0.515304138, 0.496965347, 0.618290815, -0.324350977], branch: 5}
      region: {position: [0.029141421, -0.36450651, 0.59370254], orientation: [0.804198237, 0.04480792, -0.032970943, -0.591751944], free_axis: [0.948817021, 0.295643775, 0.11109014]}
    allowed_contacts:
      - [cutter_disc, v15_cane0_0]
      - [cutter_disc, v15_cane0_1]
      - [cutter_disc, v15_cane0_2]
  - id: "vine15_cane0_1"
    scene: 15
    start: [0.66916046, -0.784102121, -1.046966614, -3.771965339, 0.423609877, -2.090938443]
    goal:
      poses:
        - {position: [0.060073943, -0.356094371, 0.599111158], orientation: [0.721096503, -0.15362422, -0.330117615, -0.589441934], branch: 4}
        - {position: [0.060073943, -0.356094371, 0.599111158], orientation: [0.523523357, 0.520374305, 0.595718978, -0.316627189], branch: 5}
        - {position: [0.060073943, -0.356094371, 0.599111158], orientation: [0.556414003, 0.501611556, 0.565120574, -0.345583624], branch: 4}
        - {position: [0.060073943, -0.356094371, 0.599111158], orientation: [0.392586981, 0.573548912, 0.689081467, -0.205143462], branch: 6}
        - {position: [0.060073943, -0.356094371, 0.599111158], orientation: [0.739916655, -0.1173281, -0.285449031, -0.59772595], branch: 3}
      region: {position: [0.060073943, -0.356094371, 0.599111158], orientation: [0.791420404, 0.066799308, -0.051103322, -0.605458543], free_axis: [0.951517156, 0.257915611, 0.167614555]}
    allowed_contacts:
      - [cutter_disc, v15_cane0_0]
      - [cutter_disc, v15_cane0_1]
      - [cutter_disc, v15_cane0_2]
  - id: "vine15_cane1_2"
    scene: 15
    start: [0.77689748, -0.83937845, -1.030527652, -3.890987222, 0.528018699, -1.858162528]
    goal:
      poses:
        - {position: [0.016566345, -0.275091861, 0.609563915], orientation: [0.302576399, 0.673775171, 0.56580581, -0.366521932], branch: 6}
        - {position: [0.016566345, -0.275091861, 0.609563915], orientation: [0.179008903, 0.735013522, 0.616152988, -0.219240578], branch: 3}
        - {position: [0.016566345, -0.275091861, 0.609563915], orientation: [0.208229356, 0.723704969, 0.606901332, -0.254091373], branch: 6}
        - {position: [0.016566345, -0.275091861, 0.609563915], orientation: [0.508058833, -0.472773934, -0.391873594, -0.603983539], branch: 4}
        - {position: [0.016566345, -0.275091861, 0.609563915], orientation: [0.242147516, 0.708212162, 0.594182861, -0.294528167], branch: 6}
      region: {position: [0.016566345, -0.275091861, 0.609563915], orientation: [0.641624062, -0.002253266, 0.002693603, -0.767011233], free_axis: [0.984253586, -0.176622616, -0.007023547]}
    allowed_contacts:
      - [cutter_disc, v15_cane1_0]
      - [cutter_disc, v15_cane1_1]
      - [cutter_disc, v15_cane1_2]
      - [cutter_disc, v15_cane0_0]
      - [cutter_disc, v15_cane0_1]
      - [cutter_disc, v15_cane0_2]
  - id: "vine15_cane1_3"
    scene: 15
    start: [1.297586723, -1.428167231, 1.661343864, -3.125329855, 1.661777145, -1.540409538]
    goal:
      poses:
        - {position: [0.08664221, -0.281327736, 0.60875466], orientation: [0.078393062, 0.723253288, 0.679815739, -0.092788846], branch: 6}
        - {position: [0.08664221, -0.281327736, 0.60875466], orientation: [0.478658161, 0.514556736, 0.489061627, -0.516658935], branch: 6}
        - {position: [0.08664221, -0.281327736, 0.60875466], orientation: [0.683156853, 0.033197889, 0.039895176, -0.728425006], branch: 6}
        - {position: [0.08664221, -0.281327736, 0.60875466], orientation: [0.184845314, 0.699499806, 0.658883238, -0.205925013], branch: 3}
        - {position: [0.08664221, -0.281327736, 0.60875466], orientation: [0.092670575, 0.721142255, 0.678017017, -0.107976561], branch: 6}
      region: {position: [0.08664221, -0.281327736, 0.60875466], orientation: [0.684304945, -0.004366918, 0.004653214, -0.729168032], free_axis: [0.997905941, -0.063410179, -0.012762557]}
    allowed_contacts:
      - [cutter_disc, v15_cane1_0]
      - [cutter_disc, v15_cane1_1]
      - [cutter_disc, v15_cane1_2]
      - [cutter_disc, v15_cane1_3]
  - id: "vine15_cane2_4"
    scene: 15
    start: [1.417076686, -2.380704748, 1.907837832, -2.660793619, 4.802547042, 1.557318834]
    goal:
      poses:
        - {position: [0.081401822, -0.269058382, 0.59231078], orientation: [0.400474844, 0.487894836, 0.481892612, -0.607748335], branch: 7}
        - {position: [0.081401822, -0.269058382, 0.59231078], orientation: [0.47228184, -0.619122528, -0.411765046, -0.473377973], branch: 2}
        - {position: [0.081401822, -0.269058382, 0.59231078], orientation: [0.62202463, -0.246347872, -0.075405236, -0.739399849], branch: 6}
        - {position: [0.081401822, -0.269058382, 0.59231078], orientation: [0.410756981, 0.474697159, 0.473158844, -0.618111655], branch: 2}
        - {position: [0.081401822, -0.269058382, 0.59231078], orientation: [0.625278712, -0.204415477, -0.040337605, -0.752072951], branch: 3}
      region: {position: [0.081401822, -0.269058382, 0.59231078], orientation: [0.621894538, -0.061209436, 0.076470733, -0.776950974], free_axis: [0.957001673, -0.214798821, -0.194959648]}
    allowed_contacts:
      - [cutter_disc, v15_cane2_0]
      - [cutter_disc, v15_cane2_1]
      - [cutter_disc, v15_cane2_2]
      - [cutter_disc, v15_cane2_3]
      - [cutter_disc, v15_cane1_0]
      - [cutter_disc, v15_cane1_1]
      - [cutter_disc, v15_cane1_2]
      - [cutter_disc, v15_cane1_3]
  - id: "vine15_cane3_5"
    scene: 15
    start: [0.520750294, -2.695193152, 2.013038903, -2.612837368, 5.556077686, 1.488548828]
    goal:
      poses:
        - {position: [0.011713064, -0.166364857, 0.576031774], orientation: [0.725477399, -0.313546645, -0.294499153, -0.537253472], branch: 4}
        - {position: [0.011713064, -0.166364857, 0.576031774], orientation: [0.100748229, -0.62199748, -0.776464424, 0.008480966], branch: 6}
        - {position: [0.011713064, -0.166364857, 0.576031774], orientation: [0.752531418, -0.255029948, -0.21620285, -0.56737335], branch: 3}
        - {position: [0.011713064, -0.166364857, 0.576031774], orientation: [0.680286932, -0.381680501, -0.387629847, -0.491195263], branch: 3}
        - {position: [0.011713064, -0.166364857, 0.576031774], orientation: [0.780644268, -0.135639334, -0.060346786, -0.607087113], branch: 2}
      region: {position: [0.011713064, -0.166364857, 0.576031774], orientation: [0.781785041, -0.054401008, 0.043120265, -0.619671947], free_axis: [0.964208946, 0.226094416, -0.138500625]}
    allowed_contacts:
      - [cutter_disc, v15_cane3_0]
      - [cutter_disc, v15_cane3_1]
      - [cutter_disc, v15_cane3_2]
      - [cutter_disc, v15_cane2_0]
      - [cutter_disc, v15_cane2_1]
      - [cutter_disc, v15_cane2_2]
      - [cutter_disc, v15_cane2_3]
  - id: "vine15_cane3_6"
    scene: 15
    start: [1.346570016, -1.879382287, 1.002402285, -0.620223953, 4.523504454, 1.133526208]
    goal:
      poses:
        - {position: [0.073009653, -0.154235112, 0.56501393], orientation: [0.759649499, -0.206888687, -0.102773043, -0.607920563], branch: 4}
        - {position: [0.073009653, -0.154235112, 0.56501393], orientation: [0.719737761, -0.332858275, -0.263831794, -0.549159092], branch: 4}
        - {position: [0.073009653, -0.154235112, 0.56501393], orientation: [0.743913887, -0.271941879, -0.184991321, -0.581737015], branch: 3}
        - {position: [0.073009653, -0.154235112, 0.56501393], orientation: [0.765743125, -0.094121762, 0.035596728, -0.635225498], branch: 5}
        - {position: [0.073009653, -0.154235112, 0.56501393], orientation: [0.756483751, -0.223782067, -0.123943513, -0.601906908], branch: 3}
      region: {position: [0.073009653, -0.154235112, 0.56501393], orientation: [0.764142337, -0.073013409, 0.060960227, -0.637996381], free_axis: [0.966138263, 0.17525932, -0.189370083]}
    allowed_contacts:
      - [cutter_disc, v15_cane3_0]
      - [cutter_disc, v15_cane3_1]
      - [cutter_disc, v15_cane3_2]
      - [cutter_disc, v15_cane3_3]
  - id: "vine15_cane4_7"
    scene: 15
    start: [1.232823634, -2.271484545, 2.554560507, -2.317007984, 1.626476057, -1.02496413]
    goal:
      poses:
        - {position: [0.009859041, -0.164889467, 0.598186441], orientation: [0.402298146, 0.460731712, 0.346920309, -0.711005478], branch: 3}
        - {position: [0.009859041, -0.164889467, 0.598186441], orientation: [0.371911841, 0.518515618, 0.379313962, -0.670032876], branch: 0}
        - {position: [0.009859041, -0.164889467, 0.598186441], orientation: [0.265424454, 0.669388604, 0.460160144, -0.519347088], branch: 7}
        - {position: [0.009859041, -0.164889467, 0.598186441], orientation: [0.102587354, 0.801246354, 0.521222922, -0.275330311], branch: 6}
        - {position: [0.009859041, -0.164889467, 0.598186441], orientation: [0.132937582, 0.783745817, 0.514320035, -0.321784081], branch: 4}
      region: {position: [0.009859041, -0.164889467, 0.598186441], orientation: [0.528661335, -0.032535374, 0.052102706, -0.846607318], free_axis: [0.891746748, -0.435605002, -0.122621452]}
    allowed_contacts:
      - [cutter_disc, v15_cane4_0]
      - [cutter_disc, v15_cane4_1]
      - [cutter_disc, v15_cane4_2]
      - [cutter_disc, v15_cane3_0]
      - [cutter_disc, v15_cane3_1]
      - [cutter_disc, v15_cane3_2]
      - [cutter_disc, v15_cane3_3]
  - id: "vine15_cane4_8"
    scene: 15
    start: [0.989313988, -1.763349112, 0.649220487, -4.309411907, 1.581761329, -1.747043577]
    goal:
      poses:
        - {position: [0.078148612, -0.193319042, 0.592426652], orientation: [0.21891235, 0.737986337, 0.519090853, -0.371481138], branch: 0}
        - {position: [0.078148612, -0.193319042, 0.592426652], orientation: [0.476828233, 0.39201438, 0.300021279, -0.727287285], branch: 2}
        - {position: [0.078148612, -0.193319042, 0.592426652], orientation: [0.086172043, 0.806148942, 0.556733608, -0.180958428], branch: 0}
        - {position: [0.078148612, -0.193319042, 0.592426652], orientation: [0.356185328, 0.603569263, 0.436474448, -0.564204054], branch: 0}
        - {position: [0.078148612, -0.193319042, 0.592426652], orientation: [0.481347683, 0.380878725, 0.292715457, -0.733180377], branch: 6}
      region: {position: [0.078148612, -0.193319042, 0.592426652], orientation: [0.562769137, -0.017619625, 0.025861742, -0.82602156], free_axis: [0.928807532, -0.365244138, -0.062556274]}
    allowed_contacts:
      - [cutter_disc, v15_cane4_0]
      - [cutter_disc, v15_cane4_1]
      - [cutter_disc, v15_cane4_2]
      - [cutter_disc, v15_cane4_3]
  - id: "vine15_cane5_9"
    scene: 15
    start: [0.372314964, -2.035684257, 0.862551964, -4.264564063, 0.996274265, -2.20121091]
    goal:
      poses:
        - {position: [0.010597715, -0.135920487, 0.588833201], orientation: [0.54187121, -0.467451605, -0.324965703, -0.618273306], branch: 4}
        - {position: [0.010597715, -0.135920487, 0.588833201], orientation: [0.576252278, -0.39169237, -0.25915329, -0.668842262], branch: 0}
        - {position: [0.010597715, -0.135920487, 0.588833201], orientation: [0.565059473, -0.418977003, -0.282727622, -0.652097504], branch: 4}
        - {position: [0.010597715, -0.135920487, 0.588833201], orientation: [0.546379371, -0.458726838, -0.317327431, -0.624774017], branch: 3}
        - {position: [0.010597715, -0.135920487, 0.588833201], orientation: [0.612493011, -0.269627464, -0.155175472, -0.726686944], branch: 3}
      region: {position: [0.010597715, -0.135920487, 0.588833201], orientation: [0.630533627, -0.033119071, 0.040675062, -0.774387507], free_axis: [0.973860487, -0.201545768, -0.104761895]}
    allowed_contacts:
      - [cutter_disc, v15_cane5_0]
      - [cutter_disc, v15_cane5_1]
      - [cutter_disc, v15_cane4_0]
      - [cutter_disc, v15_cane4_1]
      - [cutter_disc, v15_cane4_2]
      - [cutter_disc, v15_cane4_3]
  - id: "vine15_cane5_10"
    scene: 15
    start: [1.102195282, -1.808985854, 2.125868649, -3.090529516, 1.781126251, -1.378333536]
    goal:
      poses:
        - {position: [0.102771552, -0.156704314, 0.577932986], orientation: [0.591030181, 0.271294529, 0.298531074, -0.698542627], branch: 6}
        - {position: [0.102771552, -0.156704314, 0.577932986], orientation: [0.661675117, -0.100858091, -0.024970305, -0.742556509], branch: 5}
        - {position: [0.102771552, -0.156704314, 0.577932986], orientation: [0.585751816, 0.283395622, 0.308759269, -0.693721446], branch: 6}
        - {position: [0.102771552, -0.156704314, 0.577932986], orientation: [0.656988872, -0.16512207, -0.082480895, -0.730956377], branch: 3}
        - {position: [0.102771552, -0.156704314, 0.577932986], orientation: [0.614120513, 0.211360443, 0.247575184, -0.718950128], branch: 4}
      region: {position: [0.102771552, -0.156704314, 0.577932986], orientation: [0.661157677, -0.031937806, 0.036166319, -0.748693863], free_axis: [0.987699244, -0.123125047, -0.096386853]}
    allowed_contacts:
      - [cutter_disc, v15_cane5_0]
      - [cutter_disc, v15_cane5_1]
      - [cutter_disc, v15_cane5_2]
      - [cutter_disc, v15_cane5_3]
  - id: "vine15_cane6_11"
    scene: 15
    start: [1.896434149, -2.700976248, 2.121431926, -0.354080925, 1.768866227, -1.987868112]
    goal:
      poses:
        - {position: [0.011605407, 0.244257276, 0.609635927], orientation: [0.082352868, 0.768950349, 0.587240413, -0.23891853], branch: 6}
        - {position: [0.011605407, 0.244257276, 0.609635927], orientation: [0.251319724, 0.664760629, 0.537095609, -0.454378706], branch: 5}
        - {position: [0.011605407, 0.244257276, 0.609635927], orientation: [0.316181319, 0.603073099, 0.501659915, -0.533544319], branch: 5}
        - {position: [0.011605407, 0.244257276, 0.609635927], orientation: [0.278361663, 0.640743545, 0.523591521, -0.487662192], branch: 5}
        - {position: [0.011605407, 0.244257276, 0.609635927], orientation: [0.460655084, 0.399565566, 0.373403523, -0.699080869], branch: 7}
      region: {position: [0.011605407, 0.244257276, 0.609635927], orientation: [0.589709828, -0.04566652, 0.062254441, -0.803916209], free_axis: [0.942468692, -0.296733406, -0.1539547]}
    allowed_contacts:
      - [cutter_disc, v15_cane6_0]
      - [cutter_disc, v15_cane6_1]
      - [cutter_disc, v15_cane6_2]
      - [cutter_disc, v15_cane5_0]
      - [cutter_disc, v15_cane5_1]
      - [cutter_disc, v15_cane5_2]
      - [cutter_disc, v15_cane5_3]
  - id: "vine15_cane6_12"
    scene: 15
    start: [4.13364185, -1.46419138, 0.299958778, 0.104390249, 4.716255478, -1.884168765]
    goal:
      poses:
        - {position: [0.086233162, 0.22454749, 0.600639676], orientation: [0.482320711, 0.42211048, 0.384161129, -0.664537209], branch: 0}
        - {position: [0.086233162, 0.22454749, 0.600639676], orientation: [0.616451932, -0.065861708, 0.014144142, -0.784505701], branch: 1}
        - {position: [0.086233162, 0.22454749, 0.600639676], orientation: [0.001739378, -0.783021905, -0.616611722, 0.081631218], branch: 1}
        - {position: [0.086233162, 0.22454749, 0.600639676], orientation: [0.473787199, 0.436570422, 0.394637468, -0.655128404], branch: 4}
        - {position: [0.086233162, 0.22454749, 0.600639676], orientation: [0.121862456, 0.75077971, 0.6044523, -0.23688982], branch: 2}
      region: {position: [0.086233162, 0.22454749, 0.600639676], orientation: [0.615264535, -0.031892633, 0.040774914, -0.786619234], free_axis: [0.965356995, -0.239573918, -0.103393474]}
    allowed_contacts:
      - [cutter_disc, v15_cane6_0]
      - [cutter_disc, v15_cane6_1]
      - [cutter_disc, v15_cane6_2]
      - [cutter_disc, v15_cane6_3]
  - id: "vine15_cane7_13"
    scene: 15
    start: [1.514297528, -2.37507804, 0.613368454, -0.319453052, 4.529829279, -4.601524733]
    goal:
      poses:
        - {position: [0.010561598, 0.279003006, 0.587956837], orientation: [0.765993395, 0.077342282, 0.278994986, -0.57396349], branch: 4}
        - {position: [0.010561598, 0.279003006, 0.587956837], orientation: [0.780563636, 0.044714625, 0.235169074, -0.577422305], branch: 4}
        - {position: [0.010561598, 0.279003006, 0.587956837], orientation: [0.74722458, -0.339644327, -0.325944031, -0.469103025], branch: 1}
        - {position: [0.010561598, 0.279003006, 0.587956837], orientation: [0.751190619, 0.105754896, 0.316696602, -0.569413574], branch: 4}
        - {position: [0.010561598, 0.279003006, 0.587956837], orientation: [0.731546145, -0.360730122, -0.35975592, -0.453089059], branch: 3}
      region: {position: [0.010561598, 0.279003006, 0.587956837], orientation: [0.813123653, -0.082887896, 0.058429516, -0.573188898], free_axis: [0.922460703, 0.329168167, -0.201778517]}
    allowed_contacts:
      - [cutter_disc, v15_cane7_0]
      - [cutter_disc, v15_cane7_1]
      - [cutter_disc, v15_cane7_2]
      - [cutter_disc, v15_cane6_0]
      - [cutter_disc, v15_cane6_1]
      - [cutter_disc, v15_cane6_2]
      - [cutter_disc, v15_cane6_3]
  - id: "vine15_cane7_14"
    scene: 15
    start: [2.501029743, -0.562005459, -2.035027876, -3.063739482, 5.313206345, -4.865535856]
    goal:
      poses:
        - {position: [0.086098906, 0.299882283, 0.575866195], orientation: [0.761886512, 0.010871218, 0.105921506, -0.638898579], branch: 3}
        - {position: [0.086098906, 0.299882283, 0.575866195], orientation: [0.7664699, -0.023401343, 0.064917758, -0.638562412], branch: 4}
        - {position: [0.086098906, 0.299882283, 0.575866195], orientation: [0.270888366, 0.56648454, 0.719937439, -0.295643101], branch: 5}
        - {position: [0.086098906, 0.299882283, 0.575866195], orientation: [0.519474984, -0.51995377, -0.567306058, -0.371426513], branch: 1}
        - {position: [0.086098906, 0.299882283, 0.575866195], orientation: [0.448131333, -0.560529043, -0.625194954, -0.306784565], branch: 5}
      region: {position: [0.086098906, 0.299882283, 0.575866195], orientation: [0.768275615, -0.045790333, 0.037986875, -0.637348274], free_axis: [0.975839411, 0.183380846, -0.118780931]}
    allowed_contacts:
      - [cutter_disc, v15_cane7_0]
      - [cutter_disc, v15_cane7_1]
      - [cutter_disc, v15_cane7_2]
      - [cutter_disc, v15_cane7_3]
  - id: "vine16_cane0_0"
    scene: 16
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.039763472, -0.292175494, 0.531001722], orientation: [0.150248263, -0.779325335, -0.558466215, -0.24123219], branch: 2}
        - {position: [0.039763472, -0.292175494, 0.531001722], orientation: [0.573854919, -0.070912476, -0.071760614, -0.812719119], branch: 4}
        - {position: [0.039763472, -0.292175494, 0.531001722], orientation: [0.176901248, -0.766837882, -0.550604216, -0.278389311], branch: 5}
        - {position: [0.039763472, -0.292175494, 0.531001722], orientation: [0.538392504, 0.326052098, 0.211169517, -0.747817475], branch: 6}
        - {position: [0.039763472, -0.292175494, 0.531001722], orientation: [0.578187937, 0.048179359, 0.012560397, -0.814383015], branch: 4}
      region: {position: [0.039763472, -0.292175494, 0.531001722], orientation: [0.578145439, 0.010194572, -0.014384189, -0.81574323], free_axis: [0.942943174, -0.331081893, 0.0352555]}
    allowed_contacts:
      - [cutter_disc, v16_cane0_0]
      - [cutter_disc, v16_cane0_1]
  - id: "vine16_cane0_1"
    scene: 16
    start: [-1.36278848, -2.676688443, 0.765423425, -0.151895925, -1.883567102, -1.1147539]
    goal:
      poses:
        - {position: [0.100875805, -0.3090193, 0.535063578], orientation: [0.621538678, 0.090378212, 0.020591349, -0.777880098], branch: 3}
        - {position: [0.100875805, -0.3090193, 0.535063578], orientation: [0.170649928, 0.768206157, 0.59800747, -0.152068956], branch: 2}
        - {position: [0.100875805, -0.3090193, 0.535063578], orientation: [0.212677625, -0.711304514, -0.584382204, -0.327584425], branch: 2}
        - {position: [0.100875805, -0.3090193, 0.535063578], orientation: [0.244457031, -0.69223613, -0.571817359, -0.36616227], branch: 2}
        - {position: [0.100875805, -0.3090193, 0.535063578], orientation: [0.289118011, -0.660954099, -0.55058615, -0.420006366], branch: 2}
      region: {position: [0.100875805, -0.3090193, 0.535063578], orientation: [0.62108232, 0.024980499, -0.031481484, -0.782714279], free_axis: [0.970687154, -0.226531335, 0.080311907]}
    allowed_contacts:
      - [cutter_disc, v16_cane0_0]
      - [cutter_disc, v16_cane0_1]
      - [cutter_disc, v16_cane0_2]
      - [cutter_disc, v16_cane0_3]
  - id: "vine16_cane1_2"
    scene: 16
    start: [-1.252700094, -2.781923835, 0.795462948, -0.282406075, -2.005253962, -1.2177134]
    goal:
      poses:
        - {position: [0.048269598, -0.168070441, 0.55001584], orientation: [0.196803556, -0.664410676, -0.666577187, -0.274775667], branch: 2}
        - {position: [0.048269598, -0.168070441, 0.55001584], orientation: [0.574585952, -0.339957453, -0.391034232, -0.633539379], branch: 0}
        - {position: [0.048269598, -0.168070441, 0.55001584], orientation: [0.566157102, -0.353327288, -0.403141318, -0.626181316], branch: 0}
        - {position: [0.048269598, -0.168070441, 0.55001584], orientation: [0.643675944, -0.199899876, -0.262179452, -0.690639742], branch: 3}
        - {position: [0.048269598, -0.168070441, 0.55001584], orientation: [0.581477168, -0.328589907, -0.380711294, -0.639509098], branch: 7}
      region: {position: [0.048269598, -0.168070441, 0.55001584], orientation: [0.693997956, 0.036466461, -0.037730932, -0.718062261], free_axis: [0.993915656, -0.033886428, 0.104801615]}
    allowed_contacts:
      - [cutter_disc, v16_cane1_0]
      - [cutter_disc, v16_cane1_1]
      - [cutter_disc, v16_cane1_2]
      - [cutter_disc, v16_cane0_0]
      - [cutter_disc, v16_cane0_1]
      - [cutter_disc, v16_cane0_2]
      - [cutter_disc, v16_cane0_3]
  - id: "vine16_cane1_3"
    scene: 16
    start: [-1.16994749, -2.758043978, 1.160695307, -0.582341992, -1.917281446, -1.283065829]
    goal:
      poses:
        - {position: [0.101684034, -0.171648941, 0.555264655], orientation: [0.035720223, -0.727218211, -0.676907066, -0.108048898], branch: 2}
        - {position: [0.101684034, -0.171648941, 0.555264655], orientation: [0.229869511, 0.712127073, 0.637682615, -0.182745512], branch: 6}
        - {position: [0.101684034, -0.171648941, 0.555264655], orientation: [0.329532377, -0.605768652, -0.592357597, -0.416611606], branch: 2}
        - {position: [0.101684034, -0.171648941, 0.555264655], orientation: [0.182129011, 0.723682228, 0.652922762, -0.129633806], branch: 6}
        - {position: [0.101684034, -0.171648941, 0.555264655], orientation: [0.086419348, 0.73479952, 0.672317489, -0.02430136], branch: 1}
      region: {position: [0.101684034, -0.171648941, 0.555264655], orientation: [0.676959178, 0.031998534, -0.034718592, -0.734504584], free_axis: [0.992237351, -0.08104178, 0.094325332]}
    allowed_contacts:
      - [cutter_disc, v16_cane1_0]
      - [cutter_disc, v16_cane1_1]
      - [cutter_disc, v16_cane1_2]
  - id: "vine16_cane2_4"
    scene: 16
    start: [-1.096378514, -3.024659229, 1.428958339, -1.014936818, -2.105473635, -1.385046261]
    goal:
      poses:
        - {position: [0.039329853, -0.110380167, 0.520671548], orientation: [0.722678536, -0.350715037, -0.405698087, -0.436054766], branch: 0}
        - {position: [0.039329853, -0.110380167, 0.520671548], orientation: [0.770782428, -0.288715242, -0.304548275, -0.479362395], branch: 3}
        - {position: [0.039329853, -0.110380167, 0.520671548], orientation: [0.791262941, -0.252334901, -0.246491707, -0.499471615], branch: 3}
        - {position: [0.039329853, -0.110380167, 0.520671548], orientation: [0.454567922, -0.512151608, -0.692981391, -0.225489528], branch: 0}
        - {position: [0.039329853, -0.110380167, 0.520671548], orientation: [0.762997228, -0.300507825, -0.323559011, -0.472059153], branch: 3}
      region: {position: [0.039329853, -0.110380167, 0.520671548], orientation: [0.827660907, -0.063731143, 0.042809181, -0.55595246], free_axis: [0.914823679, 0.373710407, -0.15309529]}
    allowed_contacts:
      - [cutter_disc, v16_cane2_0]
      - [cutter_disc, v16_cane2_1]
      - [cutter_disc, v16_cane1_0]
      - [cutter_disc, v16_cane1_1]
      - [cutter_disc, v16_cane1_2]
  - id: "vine16_cane2_5"
    scene: 16
    start: [-0.899251837, -3.136385955, 1.82912849, 0.843011301, -4.390950504, 1.583824839]
    goal:
      poses:
        - {position: [0.092924218, -0.094059635, 0.510704698], orientation: [0.772141607, -0.223051093, -0.134277705, -0.579668048], branch: 4}
        - {position: [0.092924218, -0.094059635, 0.510704698], orientation: [0.781944344, -0.16127408, -0.052879179, -0.599797889], branch: 3}
        - {position: [0.092924218, -0.094059635, 0.510704698], orientation: [0.62624283, 0.270118651, 0.471225086, -0.559287717], branch: 4}
        - {position: [0.092924218, -0.094059635, 0.510704698], orientation: [0.762361874, -0.258465205, -0.181762308, -0.564767717], branch: 3}
        - {position: [0.092924218, -0.094059635, 0.510704698], orientation: [0.770245461, -0.230908211, -0.144758746, -0.576583241], branch: 2}
      region: {position: [0.092924218, -0.094059635, 0.510704698], orientation: [0.781526564, -0.074437937, 0.05873154, -0.616624545], free_axis: [0.955073214, 0.228466328, -0.188781069]}
    allowed_contacts:
      - [cutter_disc, v16_cane2_0]
      - [cutter_disc, v16_cane2_1]
      - [cutter_disc, v16_cane2_2]
  - id: "vine16_cane3_6"
    scene: 16
    start: [-2.908441088, -2.660677305, 2.150507849, -0.867182873, -3.572568581, 3.145470219]
    goal:
      poses:
        - {position: [0.113486015, -0.139241171, 0.545035782], orientation: [0.517772573, -0.415422732, -0.350495173, -0.660672877], branch: 0}
        - {position: [0.113486015, -0.139241171, 0.545035782], orientation: [0.399967533, 0.616365474, 0.480584307, -0.478704813], branch: 0}
        - {position: [0.113486015, -0.139241171, 0.545035782], orientation: [0.572089319, 0.338821911, 0.252287762, -0.703039408], branch: 2}
        - {position: [0.113486015, -0.139241171, 0.545035782], orientation: [0.57859011, 0.3200241, 0.236999553, -0.711792998], branch: 2}
        - {position: [0.113486015, -0.139241171, 0.545035782], orientation: [0.583295365, 0.305466048, 0.225170648, -0.718160978], branch: 2}
      region: {position: [0.113486015, -0.139241171, 0.545035782], orientation: [0.625116041, 0.010297303, -0.012854546, -0.780358034], free_axis: [0.975363915, -0.218129392, 0.032936315]}
    allowed_contacts:
      - [cutter_disc, v16_cane3_0]
      - [cutter_disc, v16_cane3_1]
      - [cutter_disc, v16_cane3_2]
      - [cutter_disc, v16_cane3_3]
      - [cutter_disc, v16_cane2_0]
      - [cutter_disc, v16_cane2_1]
      - [cutter_disc, v16_cane2_2]
  - id: "vine16_cane5_7"
    scene: 16
    start: [-0.998653352, -3.103695727, 1.692161193, 0.849978537, -4.017865931, 1.151905204]
    goal:
      poses:
        - {position: [0.125606038, -0.002987786, 0.572238694], orientation: [0.203755499, 0.80714712, 0.539096287, -0.127954745], branch: 6}
        - {position: [0.125606038, -0.002987786, 0.572238694], orientation: [0.48944506, 0.563211513, 0.304277248, -0.592158493], branch: 0}
        - {position: [0.125606038, -0.002987786, 0.572238694], orientation: [0.456725799, 0.619358883, 0.35148635, -0.533154259], branch: 2}
        - {position: [0.125606038, -0.002987786, 0.572238694], orientation: [0.234886867, 0.798298337, 0.5262787, -0.174867536], branch: 6}
        - {position: [0.125606038, -0.002987786, 0.572238694], orientation: [0.299485888, 0.769813755, 0.492391423, -0.274309448], branch: 2}
      region: {position: [0.125606038, -0.002987786, 0.572238694], orientation: [0.570935223, 0.055019563, -0.078575323, -0.815372147], free_axis: [0.922402997, -0.33571778, 0.190961472]}
    allowed_contacts:
      - [cutter_disc, v16_cane5_0]
      - [cutter_disc, v16_cane5_1]
      - [cutter_disc, v16_cane5_2]
      - [cutter_disc, v16_cane5_3]
      - [cutter_disc, v16_cane3_0]
      - [cutter_disc, v16_cane3_1]
      - [cutter_disc, v16_cane3_2]
      - [cutter_disc, v16_cane3_3]
  - id: "vine16_cane6_8"
    scene: 16
    start: [1.187303058, -2.660141659, 1.313741124, 1.164990719, -4.711154448, -1.375634571]
    goal:
      poses:
        - {position: [0.045445971, 0.057869761, 0.532814937], orientation: [0.611261451, 0.013989655, -0.07788891, -0.787462409], branch: 3}
        - {position: [0.045445971, 0.057869761, 0.532814937], orientation: [0.465089551, -0.425666972, -0.404226365, -0.662646501], branch: 4}
        - {position: [0.045445971, 0.057869761, 0.532814937], orientation: [0.613260824, 0.036789877, -0.060153191, -0.786726929], branch: 1}
        - {position: [0.045445971, 0.057869761, 0.532814937], orientation: [0.40659782, -0.510792188, -0.463017771, -0.599486527], branch: 2}
        - {position: [0.045445971, 0.057869761, 0.532814937], orientation: [0.614781573, 0.060228219, -0.041843303, -0.785280407], branch: 3}
      region: {position: [0.045445971, 0.057869761, 0.532814937], orientation: [0.613723808, 0.043102208, -0.055229811, -0.786406355], free_axis: [0.960511552, -0.240585512, 0.139771851]}
    allowed_contacts:
      - [cutter_disc, v16_cane6_0]
      - [cutter_disc, v16_cane6_1]
      - [cutter_disc, v16_cane6_2]
      - [cutter_disc, v16_cane5_0]
      - [cutter_disc, v16_cane5_1]
      - [cutter_disc, v16_cane5_2]
      - [cutter_disc, v16_cane5_3]
  - id: "vine16_cane7_9"
    scene: 16
    start: [0.757849224, -2.503199188, 2.527041729, 3.498261429, -4.133171062, -1.502837651]
    goal:
      poses:
        - {position: [0.036342747, 0.075047987, 0.542385061], orientation: [0.482588866, 0.539284308, 0.255511282, -0.641088455], branch: 7}
        - {position: [0.036342747, 0.075047987, 0.542385061], orientation: [0.543331322, 0.09402595, -0.054489472, -0.832454859], branch: 3}
        - {position: [0.036342747, 0.075047987, 0.542385061], orientation: [0.36877332, -0.484676118, -0.402721078, -0.683308885], branch: 3}
        - {position: [0.036342747, 0.075047987, 0.542385061], orientation: [0.441452241, 0.624791239, 0.32139998, -0.558084115], branch: 2}
        - {position: [0.036342747, 0.075047987, 0.542385061], orientation: [0.395928611, -0.435904069, -0.376056596, -0.715408705], branch: 5}
      region: {position: [0.036342747, 0.075047987, 0.542385061], orientation: [0.539955062, 0.052570845, -0.081403679, -0.836097051], free_axis: [0.89435075, -0.403643944, 0.192894539]}
    allowed_contacts:
      - [cutter_disc, v16_cane7_0]
      - [cutter_disc, v16_cane7_1]
      - [cutter_disc, v16_cane6_0]
      - [cutter_disc, v16_cane6_1]
      - [cutter_disc, v16_cane6_2]
  - id: "vine17_cane0_0"
    scene: 17
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.01813964, -0.276397353, 0.558052566], orientation: [0.192476095, -0.568604831, -0.793538615, -0.099689348], branch: 2}
        - {position: [0.01813964, -0.276397353, 0.558052566], orientation: [0.210750591, -0.566150979, -0.788881974, -0.112794012], branch: 2}
        - {position: [0.01813964, -0.276397353, 0.558052566], orientation: [0.124868129, -0.574986402, -0.806943945, -0.051381495], branch: 2}
        - {position: [0.01813964, -0.276397353, 0.558052566], orientation: [0.201522908, 0.549092101, 0.791289516, -0.178177676], branch: 5}
        - {position: [0.01813964, -0.276397353, 0.558052566], orientation: [0.136923952, -0.574153545, -0.80498597, -0.059976054], branch: 2}
      region: {position: [0.01813964, -0.276397353, 0.558052566], orientation: [0.81636016, -0.024787517, 0.017511978, -0.576745177], free_axis: [0.940795413, 0.33350116, -0.060670981]}
    allowed_contacts:
      - [cutter_disc, v17_cane0_0]
      - [cutter_disc, v17_cane0_1]
  - id: "vine17_cane0_1"
    scene: 17
    start: [-1.119873398, -2.565438663, 0.663421458, -0.151518061, -1.568019903, -1.445022514]
    goal:
      poses:
        - {position: [0.084957338, -0.248647342, 0.552100708], orientation: [0.81898691, 0.059700804, 0.173036009, -0.543833425], branch: 3}
        - {position: [0.084957338, -0.248647342, 0.552100708], orientation: [0.836932564, -0.044245777, 0.014996754, -0.545308437], branch: 3}
        - {position: [0.084957338, -0.248647342, 0.552100708], orientation: [0.799804158, 0.109025346, 0.246970299, -0.536127274], branch: 0}
        - {position: [0.084957338, -0.248647342, 0.552100708], orientation: [0.807814616, 0.090547443, 0.219354888, -0.539555503], branch: 3}
        - {position: [0.084957338, -0.248647342, 0.552100708], orientation: [0.147482532, 0.526395599, 0.82397204, -0.149086059], branch: 0}
      region: {position: [0.084957338, -0.248647342, 0.552100708], orientation: [0.83670168, -0.037903729, 0.024724849, -0.545785936], free_axis: [0.911445691, 0.40136204, -0.090417177]}
    allowed_contacts:
      - [cutter_disc, v17_cane0_0]
      - [cutter_disc, v17_cane0_1]
      - [cutter_disc, v17_cane0_2]
      - [cutter_disc, v17_cane0_3]
  - id: "vine17_cane1_2"
    scene: 17
    start: [-0.842550634, -0.849149042, -2.496355869, -1.372665022, -1.664088354, -1.883452137]
    goal:
      poses:
        - {position: [0.014502042, -0.243002515, 0.549812962], orientation: [0.582264641, -0.325323546, -0.134855534, -0.732766309], branch: 4}
        - {position: [0.014502042, -0.243002515, 0.549812962], orientation: [0.591781396, -0.039794496, 0.083743095, -0.800748569], branch: 5}
        - {position: [0.014502042, -0.243002515, 0.549812962], orientation: [0.596634005, -0.197829673, -0.035298591, -0.776946133], branch: 4}
        - {position: [0.014502042, -0.243002515, 0.549812962], orientation: [0.596234989, -0.096572197, 0.041496561, -0.795899293], branch: 3}
        - {position: [0.014502042, -0.243002515, 0.549812962], orientation: [0.569796746, 0.093120994, 0.180415619, -0.796310463], branch: 1}
      region: {position: [0.014502042, -0.243002515, 0.549812962], orientation: [0.593192383, -0.054195907, 0.073081627, -0.799902917], free_axis: [0.941071184, -0.285563746, -0.181213612]}
    allowed_contacts:
      - [cutter_disc, v17_cane1_0]
      - [cutter_disc, v17_cane1_1]
      - [cutter_disc, v17_cane0_0]
      - [cutter_disc, v17_cane0_1]
      - [cutter_disc, v17_cane0_2]
      - [cutter_disc, v17_cane0_3]
  - id: "vine17_cane1_3"
    scene: 17
    start: [-1.118215065, -0.78405329, -2.507716562, -1.466295911, -1.776464667, -2.312995584]
    goal:
      poses:
        - {position: [0.073652204, -0.258390716, 0.536975513], orientation: [0.623954404, -0.199240709, -0.018216788, -0.755415244], branch: 3}
        - {position: [0.073652204, -0.258390716, 0.536975513], orientation: [0.61725653, -0.061794076, 0.092980246, -0.778800708], branch: 5}
        - {position: [0.073652204, -0.258390716, 0.536975513], orientation: [0.614298733, -0.039170488, 0.110851323, -0.780265803], branch: 3}
        - {position: [0.073652204, -0.258390716, 0.536975513], orientation: [0.623553687, -0.141765971, 0.028840052, -0.768278244], branch: 3}
        - {position: [0.073652204, -0.258390716, 0.536975513], orientation: [0.624196343, -0.183766292, -0.005465846, -0.759327992], branch: 3}
      region: {position: [0.073652204, -0.258390716, 0.536975513], orientation: [0.618112252, -0.069192249, 0.087110242, -0.77817831], free_axis: [0.949948388, -0.220698101, -0.221111756]}
    allowed_contacts:
      - [cutter_disc, v17_cane1_0]
      - [cutter_disc, v17_cane1_1]
      - [cutter_disc, v17_cane1_2]
  - id: "vine17_cane2_4"
    scene: 17
    start: [-1.008671585, -0.945719951, -2.49916592, -1.291684258, -1.860174454, -2.343662617]
    goal:
      poses:
        - {position: [0.028513101, -0.065230572, 0.574934689], orientation: [0.02654898, -0.597416795, -0.798282319, 0.071649583], branch: 1}
        - {position: [0.028513101, -0.065230572, 0.574934689], orientation: [0.681460419, -0.388240547, -0.41661878, -0.459684422], branch: 4}
        - {position: [0.028513101, -0.065230572, 0.574934689], orientation: [0.394630839, -0.562239532, -0.69442495, -0.21430632], branch: 2}
        - {position: [0.028513101, -0.065230572, 0.574934689], orientation: [0.418308994, 0.458719329, 0.680424203, -0.389380364], branch: 6}
        - {position: [0.028513101, -0.065230572, 0.574934689], orientation: [0.674676406, -0.39557855, -0.427517552, -0.453385157], branch: 3}
      region: {position: [0.028513101, -0.065230572, 0.574934689], orientation: [0.797511609, -0.058578469, 0.043985712, -0.598839756], free_axis: [0.950010083, 0.275919019, -0.146114805]}
    allowed_contacts:
      - [cutter_disc, v17_cane2_0]
      - [cutter_disc, v17_cane2_1]
      - [cutter_disc, v17_cane2_2]
      - [cutter_disc, v17_cane1_0]
      - [cutter_disc, v17_cane1_1]
      - [cutter_disc, v17_cane1_2]
  - id: "vine17_cane2_5"
    scene: 17
    start: [-0.896823974, -1.169947312, -2.251096763, -0.079776516, -1.987330676, -1.566651197]
    goal:
      poses:
        - {position: [0.082682691, -0.05668471, 0.565844359], orientation: [0.117357601, 0.626159115, 0.741123224, -0.211868645], branch: 2}
        - {position: [0.082682691, -0.05668471, 0.565844359], orientation: [0.631747061, -0.44532197, -0.40488528, -0.488520116], branch: 4}
        - {position: [0.082682691, -0.05668471, 0.565844359], orientation: [0.690752222, -0.356990606, -0.293083277, -0.556346356], branch: 7}
        - {position: [0.082682691, -0.05668471, 0.565844359], orientation: [0.286354516, -0.644761768, -0.693568692, -0.145759467], branch: 5}
        - {position: [0.082682691, -0.05668471, 0.565844359], orientation: [0.724279219, -0.277749157, -0.196102148, -0.599849119], branch: 4}
      region: {position: [0.082682691, -0.05668471, 0.565844359], orientation: [0.748312709, -0.06295365, 0.055358198, -0.658027658], free_axis: [0.977850916, 0.12607288, -0.167072483]}
    allowed_contacts:
      - [cutter_disc, v17_cane2_0]
      - [cutter_disc, v17_cane2_1]
      - [cutter_disc, v17_cane2_2]
      - [cutter_disc, v17_cane2_3]
  - id: "vine17_cane3_6"
    scene: 17
    start: [1.661550742, -0.453968972, -1.306612873, -2.314033338, -4.555140474, -1.500934813]
    goal:
      poses:
        - {position: [0.025594432, 0.035408785, 0.562723628], orientation: [0.554424707, -0.319440314, -0.585604461, -0.497632942], branch: 5}
        - {position: [0.025594432, 0.035408785, 0.562723628], orientation: [0.679291664, -0.18999497, -0.43460577, -0.559984438], branch: 3}
        - {position: [0.025594432, 0.035408785, 0.562723628], orientation: [0.700926803, -0.160683439, -0.398774319, -0.569088299], branch: 4}
        - {position: [0.025594432, 0.035408785, 0.562723628], orientation: [0.561864165, -0.313053859, -0.578470398, -0.501675134], branch: 5}
        - {position: [0.025594432, 0.035408785, 0.562723628], orientation: [0.670287575, -0.201375108, -0.448368049, -0.555993458], branch: 2}
      region: {position: [0.025594432, 0.035408785, 0.562723628], orientation: [0.803581321, 0.093090484, -0.067649109, -0.583964743], free_axis: [0.925931342, 0.300638681, 0.228620938]}
    allowed_contacts:
      - [cutter_disc, v17_cane3_0]
      - [cutter_disc, v17_cane3_1]
      - [cutter_disc, v17_cane3_2]
      - [cutter_disc, v17_cane2_0]
      - [cutter_disc, v17_cane2_1]
      - [cutter_disc, v17_cane2_2]
      - [cutter_disc, v17_cane2_3]
  - id: "vine17_cane3_7"
    scene: 17
    start: [1.563366923, -0.062678648, -2.26637866, -0.695317975, -4.36720312, -1.763067958]
    goal:
      poses:
        - {position: [0.092107783, 0.054344183, 0.574919665], orientation: [0.545526415, -0.365048939, -0.577880148, -0.4849688], branch: 5}
        - {position: [0.092107783, 0.054344183, 0.574919665], orientation: [0.773048224, -0.039432015, -0.184230774, -0.605723188], branch: 6}
        - {position: [0.092107783, 0.054344183, 0.574919665], orientation: [0.216299288, -0.547993482, -0.764695464, -0.261072037], branch: 7}
        - {position: [0.092107783, 0.054344183, 0.574919665], orientation: [0.788542293, 0.026942949, -0.098719739, -0.606407076], branch: 6}
        - {position: [0.092107783, 0.054344183, 0.574919665], orientation: [0.575355268, -0.338861979, -0.5481887, -0.503614956], branch: 4}
      region: {position: [0.092107783, 0.054344183, 0.574919665], orientation: [0.793168369, 0.064762793, -0.049279542, -0.603540591], free_axis: [0.951035652, 0.26308907, 0.162220006]}
    allowed_contacts:
      - [cutter_disc, v17_cane3_0]
      - [cutter_disc, v17_cane3_1]
      - [cutter_disc, v17_cane3_2]
      - [cutter_disc, v17_cane3_3]
  - id: "vine17_cane4_8"
    scene: 17
    start: [1.860360475, -0.044940037, -2.171745255, -0.859270057, -4.721243146, -1.734673116]
    goal:
      poses:
        - {position: [0.033259992, 0.031321559, 0.59182277], orientation: [0.338061034, 0.633328061, 0.672436924, -0.18010799], branch: 5}
        - {position: [0.033259992, 0.031321559, 0.59182277], orientation: [0.45966661, 0.587570572, 0.595955776, -0.297160132], branch: 5}
        - {position: [0.033259992, 0.031321559, 0.59182277], orientation: [0.628577005, 0.458893492, 0.413941575, -0.472186493], branch: 2}
        - {position: [0.033259992, 0.031321559, 0.59182277], orientation: [0.174512483, -0.600469037, -0.732121624, -0.270148582], branch: 5}
        - {position: [0.033259992, 0.031321559, 0.59182277], orientation: [0.137685507, -0.613226258, -0.739932011, -0.239785064], branch: 5}
      region: {position: [0.033259992, 0.031321559, 0.59182277], orientation: [0.750123248, 0.070369549, -0.06141492, -0.65466896], free_axis: [0.973521333, 0.132913359, 0.185984552]}
    allowed_contacts:
      - [cutter_disc, v17_cane4_0]
      - [cutter_disc, v17_cane4_1]
      - [cutter_disc, v17_cane4_2]
      - [cutter_disc, v17_cane3_0]
      - [cutter_disc, v17_cane3_1]
      - [cutter_disc, v17_cane3_2]
      - [cutter_disc, v17_cane3_3]
  - id: "vine17_cane4_9"
    scene: 17
    start: [0.891037253, -0.630284943, -1.396846256, -2.110291682, -4.379464714, -2.348230469]
    goal:
      poses:
        - {position: [0.114769086, 0.031850339, 0.611385413], orientation: [0.496778578, 0.62891488, 0.453518633, -0.389869168], branch: 0}
        - {position: [0.114769086, 0.031850339, 0.611385413], orientation: [0.559073141, 0.563463503, 0.374039207, -0.479625662], branch: 0}
        - {position: [0.114769086, 0.031850339, 0.611385413], orientation: [0.52890239, 0.598418286, 0.41560843, -0.435232639], branch: 2}
        - {position: [0.114769086, 0.031850339, 0.611385413], orientation: [0.555177797, 0.568390078, 0.379796944, -0.473776966], branch: 2}
        - {position: [0.114769086, 0.031850339, 0.611385413], orientation: [0.582813638, 0.530160673, 0.335851707, -0.516199142], branch: 2}
      region: {position: [0.114769086, 0.031850339, 0.611385413], orientation: [0.664959119, 0.091903373, -0.101476481, -0.734224533], free_axis: [0.957806534, -0.095063789, 0.271237016]}
    allowed_contacts:
      - [cutter_disc, v17_cane4_0]
      - [cutter_disc, v17_cane4_1]
      - [cutter_disc, v17_cane4_2]
      - [cutter_disc, v17_cane4_3]
  - id: "vine17_cane5_10"
    scene: 17
    start: [1.563736026, -2.30647126, 0.891843935, -4.664611404, -4.679500052, -1.283355156]
    goal:
      poses:
        - {position: [0.01313889, 0.094913096, 0.58656429], orientation: [0.580581824, 0.455531665, 0.291634498, -0.608576181], branch: 7}
        - {position: [0.01313889, 0.094913096, 0.58656429], orientation: [0.553137865, 0.506535079, 0.340829044, -0.566830027], branch: 2}
        - {position: [0.01313889, 0.094913096, 0.58656429], orientation: [0.633737221, 0.295516026, 0.143188929, -0.700388709], branch: 4}
        - {position: [0.01313889, 0.094913096, 0.58656429], orientation: [0.586246739, 0.443382921, 0.28007266, -0.61748332], branch: 7}
        - {position: [0.01313889, 0.094913096, 0.58656429], orientation: [0.610353169, 0.382271797, 0.222699222, -0.65707103], branch: 4}
      region: {position: [0.01313889, 0.094913096, 0.58656429], orientation: [0.64630492, 0.056655131, -0.066452126, -0.758066133], free_axis: [0.972354035, -0.155748131, 0.173983192]}
    allowed_contacts:
      - [cutter_disc, v17_cane5_0]
      - [cutter_disc, v17_cane5_1]
      - [cutter_disc, v17_cane4_0]
      - [cutter_disc, v17_cane4_1]
      - [cutter_disc, v17_cane4_2]
      - [cutter_disc, v17_cane4_3]
  - id: "vine17_cane5_11"
    scene: 17
    start: [4.128226597, -1.971619089, 2.148875921, -2.644000295, -4.483937157, -4.312067056]
    goal:
      poses:
        - {position: [0.102438156, 0.087448276, 0.603676191], orientation: [0.575394023, -0.273598581, -0.431578719, -0.638596386], branch: 4}
        - {position: [0.102438156, 0.087448276, 0.603676191], orientation: [0.431535414, 0.638616975, 0.575426501, -0.273550521], branch: 5}
        - {position: [0.102438156, 0.087448276, 0.603676191], orientation: [0.39722756, 0.653489173, 0.59962383, -0.235824997], branch: 5}
        - {position: [0.102438156, 0.087448276, 0.603676191], orientation: [0.607820243, -0.222072203, -0.384568621, -0.658289803], branch: 4}
        - {position: [0.102438156, 0.087448276, 0.603676191], orientation: [0.482313034, 0.610947613, 0.533584678, -0.330763574], branch: 5}
      region: {position: [0.102438156, 0.087448276, 0.603676191], orientation: [0.714498384, 0.085651108, -0.082647031, -0.689438479], free_axis: [0.971047737, 0.034676943, 0.236355243]}
    allowed_contacts:
      - [cutter_disc, v17_cane5_0]
      - [cutter_disc, v17_cane5_1]
      - [cutter_disc, v17_cane5_2]
      - [cutter_disc, v17_cane5_3]
  - id: "vine17_cane6_12"
    scene: 17
    start: [2.018697855, -2.473763941, 2.455923409, -2.460797976, -4.891686377, -2.010721289]
    goal:
      poses:
        - {position: [0.015806373, 0.112940475, 0.575778648], orientation: [0.75208356, 0.2575197, 0.194382875, -0.574690544], branch: 3}
        - {position: [0.015806373, 0.112940475, 0.575778648], orientation: [0.766150621, 0.206510762, 0.128170232, -0.594927661], branch: 3}
        - {position: [0.015806373, 0.112940475, 0.575778648], orientation: [0.761909196, 0.224465924, 0.151356401, -0.588388194], branch: 4}
        - {position: [0.015806373, 0.112940475, 0.575778648], orientation: [0.724295669, 0.322758298, 0.280731486, -0.540751975], branch: 4}
        - {position: [0.015806373, 0.112940475, 0.575778648], orientation: [0.758954982, 0.235396446, 0.165534645, -0.58410113], branch: 4}
      region: {position: [0.015806373, 0.112940475, 0.575778648], orientation: [0.775075079, 0.06396272, -0.051701111, -0.626493725], free_axis: [0.964545459, 0.206828765, 0.163932664]}
    allowed_contacts:
      - [cutter_disc, v17_cane6_0]
      - [cutter_disc, v17_cane6_1]
      - [cutter_disc, v17_cane5_0]
      - [cutter_disc, v17_cane5_1]
      - [cutter_disc, v17_cane5_2]
      - [cutter_disc, v17_cane5_3]
  - id: "vine17_cane6_13"
    scene: 17
    start: [4.24786786, -2.115600788, 2.352310107, -2.31990063, -4.507894747, -4.045999822]
    goal:
      poses:
        - {position: [0.10094471, 0.127903209, 0.587634539], orientation: [0.550399645, -0.352105904, -0.46334422, -0.598660002], branch: 5}
        - {position: [0.10094471, 0.127903209, 0.587634539], orientation: [0.70174846, 0.264333337, 0.158671777, -0.642261826], branch: 0}
        - {position: [0.10094471, 0.127903209, 0.587634539], orientation: [0.481562863, 0.586500377, 0.53453236, -0.372007625], branch: 5}
        - {position: [0.10094471, 0.127903209, 0.587634539], orientation: [0.707230454, 0.23993739, 0.132108744, -0.651768682], branch: 3}
        - {position: [0.10094471, 0.127903209, 0.587634539], orientation: [0.710253555, 0.223904332, 0.114749825, -0.657449021], branch: 3}
      region: {position: [0.10094471, 0.127903209, 0.587634539], orientation: [0.717102026, 0.060364925, -0.058243616, -0.691902046], free_axis: [0.985296975, 0.035255269, 0.167173374]}
    allowed_contacts:
      - [cutter_disc, v17_cane6_0]
      - [cutter_disc, v17_cane6_1]
      - [cutter_disc, v17_cane6_2]
      - [cutter_disc, v17_cane6_3]
  - id: "vine18_cane0_0"
    scene: 18
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.053100587, -0.188377776, 0.572276573], orientation: [0.572184101, 0.036254615, -0.031977262, -0.818699219], branch: 5}
        - {position: [0.053100587, -0.188377776, 0.572276573], orientation: [0.017236402, 0.817494542, 0.572817683, 0.057319126], branch: 5}
        - {position: [0.053100587, -0.188377776, 0.572276573], orientation: [0.555334319, 0.280672338, 0.141495532, -0.769938859], branch: 3}
        - {position: [0.053100587, -0.188377776, 0.572276573], orientation: [0.562615312, 0.235477794, 0.109000924, -0.78494141], branch: 0}
        - {position: [0.053100587, -0.188377776, 0.572276573], orientation: [0.568466627, 0.184443693, 0.072545746, -0.798475631], branch: 1}
      region: {position: [0.053100587, -0.188377776, 0.572276573], orientation: [0.571780994, 0.026889632, -0.038518646, -0.819060289], free_axis: [0.934574708, -0.343165618, 0.093848147]}
    allowed_contacts:
      - [cutter_disc, v18_cane0_0]
      - [cutter_disc, v18_cane0_1]
      - [cutter_disc, v18_cane0_2]
  - id: "vine18_cane0_1"
    scene: 18
    start: [0.563561998, -2.991226274, 2.155435859, -0.262972046, 1.331839502, -0.948313154]
    goal:
      poses:
        - {position: [0.119199501, -0.207092197, 0.575216008], orientation: [0.586206914, -0.021164351, -0.000674001, -0.809884603], branch: 1}
        - {position: [0.119199501, -0.207092197, 0.575216008], orientation: [0.563793245, -0.241276078, -0.160549612, -0.773399543], branch: 4}
        - {position: [0.119199501, -0.207092197, 0.575216008], orientation: [0.374348514, 0.61033918, 0.451112171, -0.532773014], branch: 0}
        - {position: [0.119199501, -0.207092197, 0.575216008], orientation: [0.529293865, 0.329849726, 0.251966278, -0.739973079], branch: 2}
        - {position: [0.119199501, -0.207092197, 0.575216008], orientation: [0.585622581, 0.015952252, 0.026176197, -0.810004028], branch: 2}
      region: {position: [0.119199501, -0.207092197, 0.575216008], orientation: [0.586128523, -0.006952947, 0.009610178, -0.810131258], free_axis: [0.949548437, -0.312721999, -0.023721652]}
    allowed_contacts:
      - [cutter_disc, v18_cane0_0]
      - [cutter_disc, v18_cane0_1]
      - [cutter_disc, v18_cane0_2]
      - [cutter_disc, v18_cane0_3]
  - id: "vine18_cane1_2"
    scene: 18
    start: [0.597514445, -2.353337209, 1.215262692, 1.32915388, 0.928148976, -1.710215501]
    goal:
      poses:
        - {position: [0.035882364, -0.100964308, 0.582303211], orientation: [0.760528561, -0.019933188, -0.119207812, -0.637956482], branch: 4}
        - {position: [0.035882364, -0.100964308, 0.582303211], orientation: [0.092897261, 0.638264396, 0.764188651, 0.002089305], branch: 5}
        - {position: [0.035882364, -0.100964308, 0.582303211], orientation: [0.731004083, -0.123452132, -0.24134462, -0.62621512], branch: 4}
        - {position: [0.035882364, -0.100964308, 0.582303211], orientation: [0.68470609, -0.219117227, -0.351840539, -0.599477644], branch: 0}
        - {position: [0.035882364, -0.100964308, 0.582303211], orientation: [0.762330112, -0.00977353, -0.107084057, -0.638192983], branch: 2}
      region: {position: [0.035882364, -0.100964308, 0.582303211], orientation: [0.768830759, 0.04698869, -0.038903211, -0.636535834], free_axis: [0.975120634, 0.18522839, 0.121779275]}
    allowed_contacts:
      - [cutter_disc, v18_cane1_0]
      - [cutter_disc, v18_cane1_1]
      - [cutter_disc, v18_cane0_0]
      - [cutter_disc, v18_cane0_1]
      - [cutter_disc, v18_cane0_2]
      - [cutter_disc, v18_cane0_3]
  - id: "vine18_cane1_3"
    scene: 18
    start: [0.946437707, -2.891874853, 2.482825066, -1.220265157, 1.806077229, -0.77850989]
    goal:
      poses:
        - {position: [0.105928624, -0.084150047, 0.590203847], orientation: [0.629627593, -0.316336029, -0.479491416, -0.52305697], branch: 7}
        - {position: [0.105928624, -0.084150047, 0.590203847], orientation: [0.107231126, 0.611018137, 0.78412015, -0.017717601], branch: 0}
        - {position: [0.105928624, -0.084150047, 0.590203847], orientation: [0.665365945, -0.274247316, -0.428521974, -0.546301644], branch: 4}
        - {position: [0.105928624, -0.084150047, 0.590203847], orientation: [0.686526678, -0.245784684, -0.393730928, -0.559684702], branch: 0}
        - {position: [0.105928624, -0.084150047, 0.590203847], orientation: [0.648223412, -0.295254826, -0.454036707, -0.535239819], branch: 7}
      region: {position: [0.105928624, -0.084150047, 0.590203847], orientation: [0.790788294, 0.040935773, -0.031572091, -0.609902729], free_axis: [0.962023022, 0.252685846, 0.103254869]}
    allowed_contacts:
      - [cutter_disc, v18_cane1_0]
      - [cutter_disc, v18_cane1_1]
      - [cutter_disc, v18_cane1_2]
      - [cutter_disc, v18_cane1_3]
  - id: "vine18_cane2_4"
    scene: 18
    start: [1.78190639, -1.901843319, 2.241751519, -2.975960187, 1.660931288, -1.639159419]
    goal:
      poses:
        - {position: [0.02850928, 0.115177787, 0.565766405], orientation: [0.524262608, 0.044938617, 0.113203335, -0.842801426], branch: 4}
        - {position: [0.02850928, 0.115177787, 0.565766405], orientation: [0.418857071, -0.625092062, -0.335000047, -0.567092264], branch: 2}
        - {position: [0.02850928, 0.115177787, 0.565766405], orientation: [0.530573112, -0.01059241, 0.078475793, -0.843932179], branch: 1}
        - {position: [0.02850928, 0.115177787, 0.565766405], orientation: [0.534923135, -0.072960842, 0.039032262, -0.840839127], branch: 4}
        - {position: [0.02850928, 0.115177787, 0.565766405], orientation: [0.528596873, 0.00910858, 0.090838447, -0.843949499], branch: 3}
      region: {position: [0.02850928, 0.115177787, 0.565766405], orientation: [0.532877424, -0.038486043, 0.060892765, -0.843120719], free_axis: [0.89387295, -0.424667445, -0.143696591]}
    allowed_contacts:
      - [cutter_disc, v18_cane2_0]
      - [cutter_disc, v18_cane2_1]
      - [cutter_disc, v18_cane1_0]
      - [cutter_disc, v18_cane1_1]
      - [cutter_disc, v18_cane1_2]
      - [cutter_disc, v18_cane1_3]
  - id: "vine18_cane2_5"
    scene: 18
    start: [-0.935879511, -2.702647967, 2.287675266, -2.714095223, 3.63484664, -1.415566135]
    goal:
      poses:
        - {position: [0.083078771, 0.093576335, 0.55850558], orientation: [0.576105163, 0.058313663, 0.106266012, -0.808337734], branch: 3}
        - {position: [0.083078771, 0.093576335, 0.55850558], orientation: [0.553446093, 0.179733416, 0.192060005, -0.790257094], branch: 4}
        - {position: [0.083078771, 0.093576335, 0.55850558], orientation: [0.51189923, 0.313673643, 0.284866288, -0.747274529], branch: 3}
        - {position: [0.083078771, 0.093576335, 0.55850558], orientation: [0.570590081, 0.095538596, 0.132727477, -0.804787396], branch: 2}
        - {position: [0.083078771, 0.093576335, 0.55850558], orientation: [0.585804188, -0.082674508, 0.004803897, -0.806210458], branch: 6}
      region: {position: [0.083078771, 0.093576335, 0.55850558], orientation: [0.584282008, -0.030644365, 0.042475396, -0.809858814], free_axis: [0.943768605, -0.313620753, -0.10460805]}
    allowed_contacts:
      - [cutter_disc, v18_cane2_0]
      - [cutter_disc, v18_cane2_1]
      - [cutter_disc, v18_cane2_2]
  - id: "vine18_cane3_6"
    scene: 18
    start: [-3.042828669, -2.039868013, 2.432770554, -4.95729219, 4.787441966, -0.418395729]
    goal:
      poses:
        - {position: [0.043004951, 0.282358055, 0.564880345], orientation: [0.212173894, -0.797392108, -0.558824271, -0.082846234], branch: 5}
        - {position: [0.043004951, 0.282358055, 0.564880345], orientation: [0.572562517, 0.025629681, 0.171681366, -0.80127448], branch: 3}
        - {position: [0.043004951, 0.282358055, 0.564880345], orientation: [0.597197019, -0.17214392, 0.025652457, -0.782984127], branch: 4}
        - {position: [0.043004951, 0.282358055, 0.564880345], orientation: [0.469639908, 0.317834717, 0.369784646, -0.735988291], branch: 7}
        - {position: [0.043004951, 0.282358055, 0.564880345], orientation: [0.0506947, 0.754647699, 0.595594136, -0.270563344], branch: 5}
      region: {position: [0.043004951, 0.282358055, 0.564880345], orientation: [0.589386134, -0.073557401, 0.099630884, -0.798302562], free_axis: [0.926359744, -0.285395345, -0.245778604]}
    allowed_contacts:
      - [cutter_disc, v18_cane3_0]
      - [cutter_disc, v18_cane3_1]
      - [cutter_disc, v18_cane3_2]
      - [cutter_disc, v18_cane2_0]
      - [cutter_disc, v18_cane2_1]
      - [cutter_disc, v18_cane2_2]
  - id: "vine18_cane3_7"
    scene: 18
    start: [-1.964601798, -0.245361526, -0.999936189, -4.47137391, 4.498648469, -1.729522596]
    goal:
      poses:
        - {position: [0.091572426, 0.27100028, 0.550360877], orientation: [0.526628982, 0.220840516, 0.352467798, -0.741389124], branch: 0}
        - {position: [0.091572426, 0.27100028, 0.550360877], orientation: [0.632508102, -0.183169672, 0.038796072, -0.751583154], branch: 3}
        - {position: [0.091572426, 0.27100028, 0.550360877], orientation: [0.199386902, 0.62942597, 0.601511843, -0.449723597], branch: 2}
        - {position: [0.091572426, 0.27100028, 0.550360877], orientation: [0.621569439, -0.368336539, -0.123381793, -0.680262126], branch: 2}
        - {position: [0.091572426, 0.27100028, 0.550360877], orientation: [0.599137816, -0.457057184, -0.206411025, -0.624121059], branch: 1}
      region: {position: [0.091572426, 0.27100028, 0.550360877], orientation: [0.623390497, -0.092386322, 0.113824085, -0.768045008], free_axis: [0.93655234, -0.196856732, -0.290029551]}
    allowed_contacts:
      - [cutter_disc, v18_cane3_0]
      - [cutter_disc, v18_cane3_1]
      - [cutter_disc, v18_cane3_2]
  - id: "vine18_cane4_8"
    scene: 18
    start: [-3.615477103, -0.926188724, -2.321598416, -4.765683577, 0.527500289, -2.616752565]
    goal:
      poses:
        - {position: [0.05287202, 0.395373259, 0.578990172], orientation: [0.601997039, -0.453561016, -0.461268144, -0.468095791], branch: 1}
        - {position: [0.05287202, 0.395373259, 0.578990172], orientation: [0.75737441, -0.108859831, -0.039404804, -0.642635824], branch: 3}
        - {position: [0.05287202, 0.395373259, 0.578990172], orientation: [0.677288313, 0.224045718, 0.341246651, -0.612074163], branch: 7}
        - {position: [0.05287202, 0.395373259, 0.578990172], orientation: [0.755182328, -0.015439364, 0.069773824, -0.651607927], branch: 4}
        - {position: [0.05287202, 0.395373259, 0.578990172], orientation: [0.131785775, -0.650663093, -0.746860927, -0.038324977], branch: 4}
      region: {position: [0.05287202, 0.395373259, 0.578990172], orientation: [0.75748233, -0.043413092, 0.03727271, -0.650343423], free_axis: [0.982011056, 0.15033747, -0.114249424]}
    allowed_contacts:
      - [cutter_disc, v18_cane4_0]
      - [cutter_disc, v18_cane4_1]
      - [cutter_disc, v18_cane4_2]
      - [cutter_disc, v18_cane3_0]
      - [cutter_disc, v18_cane3_1]
      - [cutter_disc, v18_cane3_2]
  - id: "vine18_cane4_9"
    scene: 18
    start: [-4.522716886, -1.060788409, -2.221608904, -5.978362021, 1.514792404, -1.464001154]
    goal:
      poses:
        - {position: [0.119165262, 0.412813375, 0.568827505], orientation: [0.160235198, -0.561266676, -0.811269752, -0.033849492], branch: 4}
        - {position: [0.119165262, 0.412813375, 0.568827505], orientation: [0.792168549, 0.087508381, 0.237282362, -0.555435283], branch: 1}
        - {position: [0.119165262, 0.412813375, 0.568827505], orientation: [0.52590139, 0.381949664, 0.638170555, -0.412650608], branch: 4}
        - {position: [0.119165262, 0.412813375, 0.568827505], orientation: [0.752312415, -0.30004779, -0.343307385, -0.475539056], branch: 1}
        - {position: [0.119165262, 0.412813375, 0.568827505], orientation: [0.690596686, 0.243399351, 0.45487377, -0.506875553], branch: 4}
      region: {position: [0.119165262, 0.412813375, 0.568827505], orientation: [0.826196577, -0.051818522, 0.035116173, -0.55989366], free_axis: [0.921525115, 0.36766786, -0.124947216]}
    allowed_contacts:
      - [cutter_disc, v18_cane4_0]
      - [cutter_disc, v18_cane4_1]
      - [cutter_disc, v18_cane4_2]
      - [cutter_disc, v18_cane4_3]
  - id: "vine19_cane0_0"
    scene: 19
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.016679163, -0.31953364, 0.554885799], orientation: [0.34098373, 0.596968021, 0.590641797, -0.422494432], branch: 0}
        - {position: [0.016679163, -0.31953364, 0.554885799], orientation: [0.354005994, -0.657446075, -0.582930007, -0.320370132], branch: 2}
        - {position: [0.016679163, -0.31953364, 0.554885799], orientation: [0.309051586, 0.618616751, 0.6079595, -0.390109829], branch: 0}
        - {position: [0.016679163, -0.31953364, 0.554885799], orientation: [0.365690567, 0.578540523, 0.575671821, -0.447396051], branch: 0}
        - {position: [0.016679163, -0.31953364, 0.554885799], orientation: [0.523566343, -0.518432965, -0.437042242, -0.515848451], branch: 0}
      region: {position: [0.016679163, -0.31953364, 0.554885799], orientation: [0.6811709, -0.031391183, 0.033672569, -0.730675685], free_axis: [0.993315984, -0.069744727, -0.091972976]}
    allowed_contacts:
      - [cutter_disc, v19_cane0_0]
      - [cutter_disc, v19_cane0_1]
      - [cutter_disc, v19_cane0_2]
  - id: "vine19_cane0_1"
    scene: 19
    start: [-1.345991291, -2.868257678, 0.867139055, -0.552384133, -1.767400282, -1.331435337]
    goal:
      poses:
        - {position: [0.051167232, -0.32586577, 0.554017866], orientation: [0.341920016, 0.642125973, 0.5371835, -0.426847542], branch: 0}
        - {position: [0.051167232, -0.32586577, 0.554017866], orientation: [0.22134415, 0.717513072, 0.597061284, -0.282311145], branch: 4}
        - {position: [0.051167232, -0.32586577, 0.554017866], orientation: [0.628712309, 0.107144728, 0.100976443, -0.76357357], branch: 5}
        - {position: [0.051167232, -0.32586577, 0.554017866], orientation: [0.489254486, -0.505163499, -0.407560373, -0.582524188], branch: 4}
        - {position: [0.051167232, -0.32586577, 0.554017866], orientation: [0.23539248, -0.721949416, -0.591663578, -0.270764901], branch: 2}
      region: {position: [0.051167232, -0.32586577, 0.554017866], orientation: [0.636725219, -0.006202122, 0.007510332, -0.771029263], free_axis: [0.981774392, -0.189049181, -0.019479467]}
    allowed_contacts:
      - [cutter_disc, v19_cane0_0]
      - [cutter_disc, v19_cane0_1]
      - [cutter_disc, v19_cane0_2]
  - id: "vine19_cane2_2"
    scene: 19
    start: [-1.315952949, -2.6544263, 0.571080427, -0.175658827, -1.849629828, -1.21872795]
    goal:
      poses:
        - {position: [-0.009149972, -0.215237674, 0.561681183], orientation: [0.569097061, -0.150312598, -0.12976758, -0.797931722], branch: 4}
        - {position: [-0.009149972, -0.215237674, 0.561681183], orientation: [0.495669435, -0.402303364, -0.308257848, -0.705294912], branch: 0}
        - {position: [-0.009149972, -0.215237674, 0.561681183], orientation: [0.553557397, -0.228136113, -0.185162896, -0.779257868], branch: 3}
        - {position: [-0.009149972, -0.215237674, 0.561681183], orientation: [0.54377042, -0.266223084, -0.212190527, -0.767081599], branch: 3}
        - {position: [-0.009149972, -0.215237674, 0.561681183], orientation: [0.581204863, -0.044300373, -0.053962927, -0.810756676], branch: 5}
      region: {position: [-0.009149972, -0.215237674, 0.561681183], orientation: [0.583521466, 0.010508667, -0.014621513, -0.811898071], free_axis: [0.9472126, -0.31857782, 0.036006421]}
    allowed_contacts:
      - [cutter_disc, v19_cane2_0]
      - [cutter_disc, v19_cane2_1]
      - [cutter_disc, v19_cane0_0]
      - [cutter_disc, v19_cane0_1]
      - [cutter_disc, v19_cane0_2]
  - id: "vine19_cane3_3"
    scene: 19
    start: [-1.340240482, -1.298062368, -2.35822871, -0.427729631, -1.889690002, -2.034408153]
    goal:
      poses:
        - {position: [-0.002809483, -0.134837752, 0.566968072], orientation: [0.481778223, -0.429810527, -0.285183845, -0.708394543], branch: 4}
        - {position: [-0.002809483, -0.134837752, 0.566968072], orientation: [0.521027803, -0.311579667, -0.204866078, -0.767774726], branch: 3}
        - {position: [-0.002809483, -0.134837752, 0.566968072], orientation: [0.526085754, -0.291886761, -0.191504207, -0.775475362], branch: 4}
        - {position: [-0.002809483, -0.134837752, 0.566968072], orientation: [0.541304593, -0.220248637, -0.14293152, -0.798780606], branch: 4}
        - {position: [-0.002809483, -0.134837752, 0.566968072], orientation: [0.557127003, -0.090702664, -0.055223039, -0.823609704], branch: 3}
      region: {position: [-0.002809483, -0.134837752, 0.566968072], orientation: [0.559841555, -0.002827648, 0.004185015, -0.828584288], free_axis: [0.927728166, -0.373119837, -0.010101345]}
    allowed_contacts:
      - [cutter_disc, v19_cane3_0]
      - [cutter_disc, v19_cane3_1]
      - [cutter_disc, v19_cane3_2]
      - [cutter_disc, v19_cane2_0]
      - [cutter_disc, v19_cane2_1]
  - id: "vine19_cane3_4"
    scene: 19
    start: [-1.324459021, -1.044505611, -2.462290299, -0.549853757, -1.996380045, -2.048742032]
    goal:
      poses:
        - {position: [0.05731478, -0.160721268, 0.563288864], orientation: [0.545726958, -0.039812942, 0.019158225, -0.836797454], branch: 3}
        - {position: [0.05731478, -0.160721268, 0.563288864], orientation: [0.486002946, -0.442196223, -0.248970052, -0.711531834], branch: 0}
        - {position: [0.05731478, -0.160721268, 0.563288864], orientation: [0.510606798, 0.231280863, 0.19356045, -0.805185825], branch: 6}
        - {position: [0.05731478, -0.160721268, 0.563288864], orientation: [0.237253408, 0.721923053, 0.491829006, -0.425020183], branch: 7}
        - {position: [0.05731478, -0.160721268, 0.563288864], orientation: [0.442649086, 0.432835576, 0.319760437, -0.717264536], branch: 2}
      region: {position: [0.05731478, -0.160721268, 0.563288864], orientation: [0.54514412, -0.020613282, 0.031667636, -0.837490383], free_axis: [0.911800368, -0.403630099, -0.075517099]}
    allowed_contacts:
      - [cutter_disc, v19_cane3_0]
      - [cutter_disc, v19_cane3_1]
      - [cutter_disc, v19_cane3_2]
      - [cutter_disc, v19_cane3_3]
  - id: "vine19_cane4_5"
    scene: 19
    start: [-0.192833317, -0.376440322, -2.50515294, -1.914662285, -1.598756134, -3.364942627]
    goal:
      poses:
        - {position: [0.090387255, 0.04793268, 0.565518283], orientation: [0.777613951, 0.021272558, 0.028478047, -0.627736427], branch: 4}
        - {position: [0.090387255, 0.04793268, 0.565518283], orientation: [0.621114595, -0.379721159, -0.468733524, -0.500317284], branch: 5}
        - {position: [0.090387255, 0.04793268, 0.565518283], orientation: [0.773963067, 0.063248452, 0.08047128, -0.624904134], branch: 6}
        - {position: [0.090387255, 0.04793268, 0.565518283], orientation: [0.127932114, 0.619265476, 0.767546631, -0.104956244], branch: 5}
        - {position: [0.090387255, 0.04793268, 0.565518283], orientation: [0.563576661, 0.431841833, 0.536540589, -0.456090095], branch: 2}
      region: {position: [0.090387255, 0.04793268, 0.565518283], orientation: [0.778134791, -0.001038711, 0.000838428, -0.628095904], free_axis: [0.977484809, 0.210988913, -0.00266974]}
    allowed_contacts:
      - [cutter_disc, v19_cane4_0]
      - [cutter_disc, v19_cane4_1]
      - [cutter_disc, v19_cane4_2]
      - [cutter_disc, v19_cane4_3]
      - [cutter_disc, v19_cane3_0]
      - [cutter_disc, v19_cane3_1]
      - [cutter_disc, v19_cane3_2]
      - [cutter_disc, v19_cane3_3]
  - id: "vine19_cane5_6"
    scene: 19
    start: [1.719675147, -0.019879374, -2.353238824, -0.492274527, -4.651815787, -1.55086486]
    goal:
      poses:
        - {position: [0.050315953, 0.131338279, 0.562066418], orientation: [0.160067247, 0.624483857, 0.74441171, -0.173924106], branch: 1}
        - {position: [0.050315953, 0.131338279, 0.562066418], orientation: [0.688854501, 0.240642979, 0.324422246, -0.601930759], branch: 7}
        - {position: [0.050315953, 0.131338279, 0.562066418], orientation: [0.758508207, -0.09520971, -0.066600431, -0.641221329], branch: 5}
        - {position: [0.050315953, 0.131338279, 0.562066418], orientation: [0.228044001, 0.60578051, 0.726475224, -0.230780535], branch: 1}
        - {position: [0.050315953, 0.131338279, 0.562066418], orientation: [0.755054516, -0.12197396, -0.098300535, -0.636672628], branch: 1}
      region: {position: [0.050315953, 0.131338279, 0.562066418], orientation: [0.761185999, -0.022483514, 0.019136186, -0.64786123], free_axis: [0.985425297, 0.159540636, -0.059023459]}
    allowed_contacts:
      - [cutter_disc, v19_cane5_0]
      - [cutter_disc, v19_cane5_1]
      - [cutter_disc, v19_cane5_2]
      - [cutter_disc, v19_cane4_0]
      - [cutter_disc, v19_cane4_1]
      - [cutter_disc, v19_cane4_2]
      - [cutter_disc, v19_cane4_3]
  - id: "vine19_cane6_7"
    scene: 19
    start: [2.535791168, -0.917123097, -2.50253586, 1.67143646, -4.973572398, -2.342714159]
    goal:
      poses:
        - {position: [0.003513306, 0.326753579, 0.5581537], orientation: [0.552220402, 0.32873983, 0.332199721, -0.690381124], branch: 3}
        - {position: [0.003513306, 0.326753579, 0.5581537], orientation: [0.639221755, -0.170244964, -0.081850935, -0.74546135], branch: 3}
        - {position: [0.003513306, 0.326753579, 0.5581537], orientation: [0.322456372, 0.621805686, 0.557965873, -0.445032203], branch: 5}
        - {position: [0.003513306, 0.326753579, 0.5581537], orientation: [0.299803629, -0.708188862, -0.570457546, -0.288382572], branch: 2}
        - {position: [0.003513306, 0.326753579, 0.5581537], orientation: [0.610193497, -0.315036128, -0.207287058, -0.696741136], branch: 1}
      region: {position: [0.003513306, 0.326753579, 0.5581537], orientation: [0.643400113, -0.030830026, 0.036610404, -0.764032383], free_axis: [0.980899644, -0.169391945, -0.095615152]}
    allowed_contacts:
      - [cutter_disc, v19_cane6_0]
      - [cutter_disc, v19_cane6_1]
      - [cutter_disc, v19_cane6_2]
      - [cutter_disc, v19_cane5_0]
      - [cutter_disc, v19_cane5_1]
      - [cutter_disc, v19_cane5_2]
  - id: "vine19_cane6_8"
    scene: 19
    start: [2.282139389, -1.376978327, -2.254312935, 1.563013609, -5.331717734, -2.252207457]
    goal:
      poses:
        - {position: [0.06715951, 0.310752384, 0.549685005], orientation: [0.601778074, -0.215085308, -0.079328237, -0.765054567], branch: 3}
        - {position: [0.06715951, 0.310752384, 0.549685005], orientation: [0.215949946, 0.694843638, 0.567270165, -0.385697419], branch: 2}
        - {position: [0.06715951, 0.310752384, 0.549685005], orientation: [0.558510352, 0.20381645, 0.237688885, -0.768133475], branch: 1}
        - {position: [0.06715951, 0.310752384, 0.549685005], orientation: [0.346705285, 0.580966023, 0.498222104, -0.542262539], branch: 2}
        - {position: [0.06715951, 0.310752384, 0.549685005], orientation: [0.522718521, 0.30230828, 0.308537141, -0.734969309], branch: 0}
      region: {position: [0.06715951, 0.310752384, 0.549685005], orientation: [0.604503951, -0.041753785, 0.054815992, -0.793616281], free_axis: [0.954910804, -0.263140362, -0.137486385]}
    allowed_contacts:
      - [cutter_disc, v19_cane6_0]
      - [cutter_disc, v19_cane6_1]
      - [cutter_disc, v19_cane6_2]
      - [cutter_disc, v19_cane6_3]
  - id: "vine20_cane0_0"
    scene: 20
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.051539335, -0.274302481, 0.53977863], orientation: [0.16099487, -0.722909031, -0.639114861, -0.207401491], branch: 2}
        - {position: [0.051539335, -0.274302481, 0.53977863], orientation: [0.336841529, 0.658625936, 0.566502373, -0.363076745], branch: 1}
        - {position: [0.051539335, -0.274302481, 0.53977863], orientation: [0.226304605, 0.714395753, 0.61901, -0.235056492], branch: 2}
        - {position: [0.051539335, -0.274302481, 0.53977863], orientation: [0.228201239, -0.696683601, -0.618313309, -0.283275141], branch: 2}
        - {position: [0.051539335, -0.274302481, 0.53977863], orientation: [0.647135105, -0.118374151, -0.124913209, -0.742698059], branch: 4}
      region: {position: [0.051539335, -0.274302481, 0.53977863], orientation: [0.658968314, 0.010657467, -0.012162014, -0.751996851], free_axis: [0.990824963, -0.131225692, 0.032337459]}
    allowed_contacts:
      - [cutter_disc, v20_cane0_0]
      - [cutter_disc, v20_cane0_1]
      - [cutter_disc, v20_cane0_2]
  - id: "vine20_cane0_1"
    scene: 20
    start: [-0.597618691, -2.352876966, 0.951296171, 0.194558031, -1.001315385, -0.56235149]
    goal:
      poses:
        - {position: [0.11177465, -0.287097192, 0.542949893], orientation: [0.316302561, -0.650005322, -0.532570587, -0.440243503], branch: 2}
        - {position: [0.11177465, -0.287097192, 0.542949893], orientation: [0.327257108, -0.640754636, -0.525910187, -0.45360198], branch: 2}
        - {position: [0.11177465, -0.287097192, 0.542949893], orientation: [0.513926396, -0.398804793, -0.345772178, -0.676221855], branch: 7}
        - {position: [0.11177465, -0.287097192, 0.542949893], orientation: [0.507044238, -0.411993963, -0.35578769, -0.668268086], branch: 7}
        - {position: [0.11177465, -0.287097192, 0.542949893], orientation: [0.336184067, 0.683499826, 0.520248991, -0.386198457], branch: 0}
      region: {position: [0.11177465, -0.287097192, 0.542949893], orientation: [0.619003013, 0.017880816, -0.022671772, -0.784857654], free_axis: [0.970847726, -0.23264252, 0.057724786]}
    allowed_contacts:
      - [cutter_disc, v20_cane0_0]
      - [cutter_disc, v20_cane0_1]
      - [cutter_disc, v20_cane0_2]
      - [cutter_disc, v20_cane0_3]
  - id: "vine20_cane1_2"
    scene: 20
    start: [-1.240316948, -3.029243786, 1.15557214, -0.768719134, -2.103971823, -1.363841462]
    goal:
      poses:
        - {position: [0.059824625, -0.239169112, 0.536072834], orientation: [0.587934713, -0.154529572, -0.089667889, -0.78893159], branch: 4}
        - {position: [0.059824625, -0.239169112, 0.536072834], orientation: [0.592264258, -0.106787209, -0.054135068, -0.796799181], branch: 4}
        - {position: [0.059824625, -0.239169112, 0.536072834], orientation: [0.499754955, -0.463852631, -0.322416722, -0.656607325], branch: 0}
        - {position: [0.059824625, -0.239169112, 0.536072834], orientation: [0.589837198, -0.136388501, -0.076155346, -0.792269285], branch: 4}
        - {position: [0.059824625, -0.239169112, 0.536072834], orientation: [0.275370456, 0.696269637, 0.527141982, -0.401871914], branch: 1}
      region: {position: [0.059824625, -0.239169112, 0.536072834], orientation: [0.594513244, -0.011961375, 0.01617283, -0.803834167], free_axis: [0.955393218, -0.292584885, -0.040222939]}
    allowed_contacts:
      - [cutter_disc, v20_cane1_0]
      - [cutter_disc, v20_cane1_1]
      - [cutter_disc, v20_cane1_2]
      - [cutter_disc, v20_cane0_0]
      - [cutter_disc, v20_cane0_1]
      - [cutter_disc, v20_cane0_2]
      - [cutter_disc, v20_cane0_3]
  - id: "vine20_cane2_3"
    scene: 20
    start: [-1.311824586, -3.098377942, 1.470709592, 1.195325532, -4.18362208, 1.385236525]
    goal:
      poses:
        - {position: [0.111803831, -0.210725374, 0.587781493], orientation: [0.611762398, 0.28163881, 0.034694855, -0.738391912], branch: 2}
        - {position: [0.111803831, -0.210725374, 0.587781493], orientation: [0.608292687, 0.147006068, -0.073735823, -0.776487122], branch: 3}
        - {position: [0.111803831, -0.210725374, 0.587781493], orientation: [0.605075357, 0.117587115, -0.096647694, -0.781483401], branch: 3}
        - {position: [0.111803831, -0.210725374, 0.587781493], orientation: [0.359655406, 0.75027168, 0.496089663, -0.248264862], branch: 6}
        - {position: [0.111803831, -0.210725374, 0.587781493], orientation: [0.432536907, 0.702444664, 0.434014734, -0.362097403], branch: 2}
      region: {position: [0.111803831, -0.210725374, 0.587781493], orientation: [0.601325224, 0.09018487, -0.117749482, -0.78511765], free_axis: [0.922983649, -0.24908607, 0.293355267]}
    allowed_contacts:
      - [cutter_disc, v20_cane2_0]
      - [cutter_disc, v20_cane2_1]
      - [cutter_disc, v20_cane2_2]
      - [cutter_disc, v20_cane2_3]
      - [cutter_disc, v20_cane1_0]
      - [cutter_disc, v20_cane1_1]
      - [cutter_disc, v20_cane1_2]
  - id: "vine20_cane3_4"
    scene: 20
    start: [0.138627774, -2.999159046, 2.377556671, 2.660905471, -1.22342863, 2.732245434]
    goal:
      poses:
        - {position: [0.102636735, -0.219328991, 0.543548733], orientation: [0.555304972, -0.065345132, 0.061925357, -0.82675973], branch: 2}
        - {position: [0.102636735, -0.219328991, 0.543548733], orientation: [0.527485518, 0.120786498, 0.184275313, -0.820495131], branch: 6}
        - {position: [0.102636735, -0.219328991, 0.543548733], orientation: [0.551990334, -0.280951461, -0.086631593, -0.780299887], branch: 4}
        - {position: [0.102636735, -0.219328991, 0.543548733], orientation: [0.549568231, -0.006984075, 0.100861894, -0.829308664], branch: 2}
        - {position: [0.102636735, -0.219328991, 0.543548733], orientation: [0.557612983, -0.208118571, -0.035582634, -0.802800285], branch: 4}
      region: {position: [0.102636735, -0.219328991, 0.543548733], orientation: [0.553959124, -0.04883918, 0.072990759, -0.827898769], free_axis: [0.910114537, -0.375603275, -0.174967737]}
    allowed_contacts:
      - [cutter_disc, v20_cane3_0]
      - [cutter_disc, v20_cane3_1]
      - [cutter_disc, v20_cane3_2]
      - [cutter_disc, v20_cane3_3]
      - [cutter_disc, v20_cane2_0]
      - [cutter_disc, v20_cane2_1]
      - [cutter_disc, v20_cane2_2]
      - [cutter_disc, v20_cane2_3]
  - id: "vine20_cane4_5"
    scene: 20
    start: [-0.296271781, -2.846958527, 2.504229264, 1.747928598, -1.453616246, 3.04728208]
    goal:
      poses:
        - {position: [0.059240428, -0.080741495, 0.547597044], orientation: [0.624871883, 0.308653937, 0.106365954, -0.709192612], branch: 5}
        - {position: [0.059240428, -0.080741495, 0.547597044], orientation: [0.576509596, -0.14362171, -0.263467782, -0.759996196], branch: 2}
        - {position: [0.059240428, -0.080741495, 0.547597044], orientation: [0.620588547, 0.0285311, -0.129028841, -0.772921335], branch: 4}
        - {position: [0.059240428, -0.080741495, 0.547597044], orientation: [0.633598576, 0.163625861, -0.018205245, -0.755941791], branch: 5}
        - {position: [0.059240428, -0.080741495, 0.547597044], orientation: [0.563399609, -0.179415746, -0.290447011, -0.752350586], branch: 2}
      region: {position: [0.059240428, -0.080741495, 0.547597044], orientation: [0.627193696, 0.074699424, -0.091687803, -0.769832066], free_axis: [0.951969586, -0.196442828, 0.234870436]}
    allowed_contacts:
      - [cutter_disc, v20_cane4_0]
      - [cutter_disc, v20_cane4_1]
      - [cutter_disc, v20_cane4_2]
      - [cutter_disc, v20_cane3_0]
      - [cutter_disc, v20_cane3_1]
      - [cutter_disc, v20_cane3_2]
      - [cutter_disc, v20_cane3_3]
  - id: "vine20_cane4_6"
    scene: 20
    start: [-0.483618789, -3.051748011, 2.583133378, 2.431349974, -2.050372381, 3.449336383]
    goal:
      poses:
        - {position: [0.138247621, -0.094904578, 0.569889149], orientation: [0.653967453, 0.374600595, 0.182485669, -0.631426912], branch: 2}
        - {position: [0.138247621, -0.094904578, 0.569889149], orientation: [0.426415192, 0.671650796, 0.528341304, -0.296497486], branch: 7}
        - {position: [0.138247621, -0.094904578, 0.569889149], orientation: [0.650496312, -0.019974369, -0.19449678, -0.733911831], branch: 4}
        - {position: [0.138247621, -0.094904578, 0.569889149], orientation: [0.433649914, 0.667504409, 0.522419564, -0.305717868], branch: 7}
        - {position: [0.138247621, -0.094904578, 0.569889149], orientation: [0.659161677, 0.355433902, 0.162727788, -0.642411311], branch: 0}
      region: {position: [0.138247621, -0.094904578, 0.569889149], orientation: [0.67209972, 0.08872482, -0.096210267, -0.728802756], free_axis: [0.962583779, -0.078051102, 0.25950047]}
    allowed_contacts:
      - [cutter_disc, v20_cane4_0]
      - [cutter_disc, v20_cane4_1]
      - [cutter_disc, v20_cane4_2]
      - [cutter_disc, v20_cane4_3]
  - id: "vine20_cane5_7"
    scene: 20
    start: [1.035703578, -3.020835161, 2.347754576, 3.091323153, -1.404302401, 2.065722468]
    goal:
      poses:
        - {position: [0.04748802, 0.214488457, 0.563891461], orientation: [0.035434058, 0.527434189, 0.848817787, 0.008122093], branch: 5}
        - {position: [0.04748802, 0.214488457, 0.563891461], orientation: [0.693975826, -0.279178107, -0.490045673, -0.447562707], branch: 1}
        - {position: [0.04748802, 0.214488457, 0.563891461], orientation: [0.464335761, 0.457474136, 0.711434824, -0.262621795], branch: 2}
        - {position: [0.04748802, 0.214488457, 0.563891461], orientation: [0.322250394, 0.498702086, 0.786067358, -0.171898288], branch: 2}
        - {position: [0.04748802, 0.214488457, 0.563891461], orientation: [0.164807367, 0.522473812, 0.833418106, -0.072621679], branch: 2}
      region: {position: [0.04748802, 0.214488457, 0.563891461], orientation: [0.849449917, 0.021745983, -0.013492477, -0.527048294], free_axis: [0.894815445, 0.443494416, 0.051166621]}
    allowed_contacts:
      - [cutter_disc, v20_cane5_0]
      - [cutter_disc, v20_cane5_1]
      - [cutter_disc, v20_cane5_2]
      - [cutter_disc, v20_cane4_0]
      - [cutter_disc, v20_cane4_1]
      - [cutter_disc, v20_cane4_2]
      - [cutter_disc, v20_cane4_3]
  - id: "vine20_cane5_8"
    scene: 20
    start: [1.970403701, -2.820590193, 1.253736922, 5.155281754, -1.494108753, 1.590832674]
    goal:
      poses:
        - {position: [0.10553022, 0.244401601, 0.565338201], orientation: [0.577871432, -0.376856155, -0.630245493, -0.356138547], branch: 1}
        - {position: [0.10553022, 0.244401601, 0.565338201], orientation: [0.71354976, -0.279158215, -0.471159753, -0.436950704], branch: 5}
        - {position: [0.10553022, 0.244401601, 0.565338201], orientation: [0.475947617, -0.426366268, -0.710365145, -0.295071232], branch: 7}
        - {position: [0.10553022, 0.244401601, 0.565338201], orientation: [0.103543071, -0.513692383, -0.848777713, -0.070536248], branch: 7}
        - {position: [0.10553022, 0.244401601, 0.565338201], orientation: [0.057418996, -0.516758779, -0.853139984, -0.042609747], branch: 7}
      region: {position: [0.10553022, 0.244401601, 0.565338201], orientation: [0.855063024, 0.00571234, -0.003463768, -0.518481047], free_axis: [0.886628371, 0.462289547, 0.013360617]}
    allowed_contacts:
      - [cutter_disc, v20_cane5_0]
      - [cutter_disc, v20_cane5_1]
      - [cutter_disc, v20_cane5_2]
      - [cutter_disc, v20_cane5_3]
  - id: "vine20_cane6_9"
    scene: 20
    start: [2.818176777, -0.663020332, -1.435785452, 1.587701839, -0.866675955, 1.904647822]
    goal:
      poses:
        - {position: [0.061485095, 0.346026095, 0.531076201], orientation: [0.519508358, -0.595352568, -0.30249561, -0.533069218], branch: 0}
        - {position: [0.061485095, 0.346026095, 0.531076201], orientation: [0.274199073, -0.788874644, -0.534983548, -0.127609829], branch: 5}
        - {position: [0.061485095, 0.346026095, 0.531076201], orientation: [0.031877642, 0.746112312, 0.600313538, -0.286223495], branch: 2}
        - {position: [0.061485095, 0.346026095, 0.531076201], orientation: [0.177126412, -0.799048921, -0.574472595, 0.011326683], branch: 7}
        - {position: [0.061485095, 0.346026095, 0.531076201], orientation: [0.595203304, -0.350567602, -0.084413001, -0.718129395], branch: 2}
      region: {position: [0.061485095, 0.346026095, 0.531076201], orientation: [0.589007795, -0.089196064, 0.120259495, -0.794135715], free_axis: [0.914050905, -0.277214943, -0.296079075]}
    allowed_contacts:
      - [cutter_disc, v20_cane6_0]
      - [cutter_disc, v20_cane6_1]
      - [cutter_disc, v20_cane6_2]
      - [cutter_disc, v20_cane5_0]
      - [cutter_disc, v20_cane5_1]
      - [cutter_disc, v20_cane5_2]
      - [cutter_disc, v20_cane5_3]
  - id: "vine20_cane6_10"
    scene: 20
    start: [3.780860306, -0.630292146, -1.17738984, 3.064084136, 1.033654349, 1.105420886]
    goal:
      poses:
        - {position: [0.094216239, 0.338444998, 0.520923636], orientation: [0.582069253, -0.490055709, -0.232221786, -0.605899191], branch: 6}
        - {position: [0.094216239, 0.338444998, 0.520923636], orientation: [0.46388072, 0.32975432, 0.421362374, -0.706066934], branch: 7}
        - {position: [0.094216239, 0.338444998, 0.520923636], orientation: [0.492605737, -0.641434216, -0.387390191, -0.442527484], branch: 7}
        - {position: [0.094216239, 0.338444998, 0.520923636], orientation: [0.134832233, -0.776550647, -0.612006407, 0.065096231], branch: 7}
        - {position: [0.094216239, 0.338444998, 0.520923636], orientation: [0.560878526, 0.125610527, 0.279547585, -0.769084145], branch: 1}
      region: {position: [0.094216239, 0.338444998, 0.520923636], orientation: [0.61616973, -0.091006096, 0.114308513, -0.773942064], free_axis: [0.932953802, -0.214536854, -0.289086736]}
    allowed_contacts:
      - [cutter_disc, v20_cane6_0]
      - [cutter_disc, v20_cane6_1]
      - [cutter_disc, v20_cane6_2]
  - id: "vine21_cane0_0"
    scene: 21
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.02768065, -0.088149234, 0.569303806], orientation: [0.447100468, 0.593206996, 0.277903144, -0.609078381], branch: 3}
        - {position: [-0.02768065, -0.088149234, 0.569303806], orientation: [0.398269926, -0.405157408, -0.344252889, -0.747474741], branch: 4}
        - {position: [-0.02768065, -0.088149234, 0.569303806], orientation: [0.135110632, -0.755847894, -0.50879672, -0.389313466], branch: 7}
        - {position: [-0.02768065, -0.088149234, 0.569303806], orientation: [0.141313777, -0.751037397, -0.507108866, -0.398514546], branch: 5}
        - {position: [-0.02768065, -0.088149234, 0.569303806], orientation: [0.423101885, -0.347622138, -0.313231193, -0.775905834], branch: 0}
      region: {position: [-0.02768065, -0.088149234, 0.569303806], orientation: [0.519972218, 0.050363765, -0.082206311, -0.848725224], free_axis: [0.874346636, -0.445742029, 0.191916657]}
    allowed_contacts:
      - [cutter_disc, v21_cane0_0]
      - [cutter_disc, v21_cane0_1]
  - id: "vine21_cane0_1"
    scene: 21
    start: [0.845113917, -1.954281675, 2.305789395, -3.018652668, -4.399559279, -1.628787941]
    goal:
      poses:
        - {position: [0.028050604, -0.113981812, 0.579441706], orientation: [0.376210609, 0.691984814, 0.400267964, -0.468410239], branch: 0}
        - {position: [0.028050604, -0.113981812, 0.579441706], orientation: [0.005415843, 0.826292694, 0.549290027, 0.124464929], branch: 5}
        - {position: [0.028050604, -0.113981812, 0.579441706], orientation: [0.481970654, -0.279465296, -0.263539664, -0.787496211], branch: 7}
        - {position: [0.028050604, -0.113981812, 0.579441706], orientation: [0.42372183, -0.422756995, -0.349583576, -0.72078267], branch: 4}
        - {position: [0.028050604, -0.113981812, 0.579441706], orientation: [0.081051139, 0.835561101, 0.543304315, 0.009422411], branch: 6}
      region: {position: [0.028050604, -0.113981812, 0.579441706], orientation: [0.545905356, 0.039978328, -0.061124524, -0.834657336], free_axis: [0.906400508, -0.396502269, 0.145684831]}
    allowed_contacts:
      - [cutter_disc, v21_cane0_0]
      - [cutter_disc, v21_cane0_1]
      - [cutter_disc, v21_cane0_2]
  - id: "vine21_cane1_2"
    scene: 21
    start: [1.091038503, -1.894244243, 2.230008166, -3.064704127, -4.591956118, -1.677737884]
    goal:
      poses:
        - {position: [0.067386938, -0.022825714, 0.584436229], orientation: [0.543896586, 0.594407118, 0.467604972, -0.363596305], branch: 5}
        - {position: [0.067386938, -0.022825714, 0.584436229], orientation: [0.63495558, -0.119317852, -0.333630511, -0.686502254], branch: 5}
        - {position: [0.067386938, -0.022825714, 0.584436229], orientation: [0.716563514, 0.242936062, 0.031853346, -0.653072863], branch: 2}
        - {position: [0.067386938, -0.022825714, 0.584436229], orientation: [0.703874749, 0.337283827, 0.13797914, -0.609722653], branch: 7}
        - {position: [0.067386938, -0.022825714, 0.584436229], orientation: [0.601597724, -0.181920107, -0.390586846, -0.672627065], branch: 4}
      region: {position: [0.067386938, -0.022825714, 0.584436229], orientation: [0.709089171, 0.111367731, -0.108029872, -0.687836698], free_axis: [0.951413025, 0.028955812, 0.306553124]}
    allowed_contacts:
      - [cutter_disc, v21_cane1_0]
      - [cutter_disc, v21_cane1_1]
      - [cutter_disc, v21_cane1_2]
      - [cutter_disc, v21_cane1_3]
      - [cutter_disc, v21_cane0_0]
      - [cutter_disc, v21_cane0_1]
      - [cutter_disc, v21_cane0_2]
  - id: "vine21_cane2_3"
    scene: 21
    start: [1.679780496, -2.266824597, 2.463967606, -2.650447881, -4.568969551, -1.858980889]
    goal:
      poses:
        - {position: [0.045660857, -0.073152371, 0.553936444], orientation: [0.437510542, -0.524450025, -0.402006046, -0.609858866], branch: 0}
        - {position: [0.045660857, -0.073152371, 0.553936444], orientation: [0.275153001, -0.700266071, -0.526607218, -0.395731089], branch: 2}
        - {position: [0.045660857, -0.073152371, 0.553936444], orientation: [0.529880978, -0.340099313, -0.268794502, -0.728908857], branch: 4}
        - {position: [0.045660857, -0.073152371, 0.553936444], orientation: [0.339327298, 0.675018172, 0.487730787, -0.437408427], branch: 2}
        - {position: [0.045660857, -0.073152371, 0.553936444], orientation: [0.584148141, -0.120944291, -0.1086061, -0.795203209], branch: 2}
      region: {position: [0.045660857, -0.073152371, 0.553936444], orientation: [0.594023998, 0.009337118, -0.012642227, -0.804293779], free_axis: [0.955303528, -0.293951329, 0.031429073]}
    allowed_contacts:
      - [cutter_disc, v21_cane2_0]
      - [cutter_disc, v21_cane2_1]
      - [cutter_disc, v21_cane2_2]
      - [cutter_disc, v21_cane2_3]
      - [cutter_disc, v21_cane1_0]
      - [cutter_disc, v21_cane1_1]
      - [cutter_disc, v21_cane1_2]
      - [cutter_disc, v21_cane1_3]
  - id: "vine21_cane3_4"
    scene: 21
    start: [1.074774162, -2.183272589, 2.523809051, -2.795848805, -4.539011627, -1.470660224]
    goal:
      poses:
        - {position: [-0.010747575, 0.407945134, 0.530109728], orientation: [0.52183473, -0.311134617, -0.144470545, -0.781032666], branch: 3}
        - {position: [-0.010747575, 0.407945134, 0.530109728], orientation: [0.148208829, -0.828852482, -0.520785337, -0.140784727], branch: 2}
        - {position: [-0.010747575, 0.407945134, 0.530109728], orientation: [0.249846077, 0.699240736, 0.480375022, -0.466775287], branch: 2}
        - {position: [-0.010747575, 0.407945134, 0.530109728], orientation: [0.533442998, -0.233426248, -0.092853604, -0.807668845], branch: 1}
        - {position: [-0.010747575, 0.407945134, 0.530109728], orientation: [0.539585025, -0.160709785, -0.045069108, -0.825220662], branch: 1}
      region: {position: [-0.010747575, 0.407945134, 0.530109728], orientation: [0.539854458, -0.026801994, 0.041717957, -0.840296632], free_axis: [0.905039517, -0.413633552, -0.099049269]}
    allowed_contacts:
      - [cutter_disc, v21_cane3_0]
      - [cutter_disc, v21_cane3_1]
      - [cutter_disc, v21_cane3_2]
      - [cutter_disc, v21_cane2_0]
      - [cutter_disc, v21_cane2_1]
      - [cutter_disc, v21_cane2_2]
      - [cutter_disc, v21_cane2_3]
  - id: "vine21_cane3_5"
    scene: 21
    start: [1.959986452, -1.896400595, -1.785407019, -4.326707638, -5.011256311, -2.349292924]
    goal:
      poses:
        - {position: [0.05306873, 0.38078213, 0.523985351], orientation: [0.318131368, -0.7028925, -0.499227816, -0.394342686], branch: 5}
        - {position: [0.05306873, 0.38078213, 0.523985351], orientation: [0.149974271, -0.78988192, -0.572663686, -0.160157964], branch: 5}
        - {position: [0.05306873, 0.38078213, 0.523985351], orientation: [0.591064144, -0.089764611, -0.032850523, -0.800940906], branch: 1}
        - {position: [0.05306873, 0.38078213, 0.523985351], orientation: [0.585746346, -0.161140501, -0.085657441, -0.789682062], branch: 1}
        - {position: [0.05306873, 0.38078213, 0.523985351], orientation: [0.2243765, -0.761770333, -0.547805773, -0.263191908], branch: 5}
      region: {position: [0.05306873, 0.38078213, 0.523985351], orientation: [0.591583343, -0.015833417, 0.021566808, -0.805799804], free_axis: [0.952712531, -0.299128042, -0.05349063]}
    allowed_contacts:
      - [cutter_disc, v21_cane3_0]
      - [cutter_disc, v21_cane3_1]
      - [cutter_disc, v21_cane3_2]
      - [cutter_disc, v21_cane3_3]
  - id: "vine21_cane4_6"
    scene: 21
    start: [1.801134611, -1.819935997, -1.94550023, -4.380285801, -4.938373669, -2.062191959]
    goal:
      poses:
        - {position: [-0.03246493, 0.495317167, 0.545546809], orientation: [0.497428563, -0.157206804, -0.255734842, -0.813910644], branch: 1}
        - {position: [-0.03246493, 0.495317167, 0.545546809], orientation: [0.554060303, 0.121307449, -0.076502715, -0.820029888], branch: 6}
        - {position: [-0.03246493, 0.495317167, 0.545546809], orientation: [0.515849966, -0.093282559, -0.216181169, -0.823688581], branch: 1}
        - {position: [-0.03246493, 0.495317167, 0.545546809], orientation: [0.544443324, 0.043865396, -0.128128655, -0.827792451], branch: 3}
        - {position: [-0.03246493, 0.495317167, 0.545546809], orientation: [0.426838383, -0.33692462, -0.361447756, -0.757394425], branch: 3}
      region: {position: [-0.03246493, 0.495317167, 0.545546809], orientation: [0.548556966, 0.072529004, -0.109182143, -0.825774823], free_axis: [0.890131319, -0.37432903, 0.25989231]}
    allowed_contacts:
      - [cutter_disc, v21_cane4_0]
      - [cutter_disc, v21_cane4_1]
      - [cutter_disc, v21_cane3_0]
      - [cutter_disc, v21_cane3_1]
      - [cutter_disc, v21_cane3_2]
      - [cutter_disc, v21_cane3_3]
  - id: "vine21_cane4_7"
    scene: 21
    start: [1.877784321, -1.883030655, -1.814257396, -4.743810283, -4.887762278, -2.298274805]
    goal:
      poses:
        - {position: [0.026455947, 0.465705184, 0.56214385], orientation: [0.360521323, -0.426487089, -0.360917542, -0.746908071], branch: 1}
        - {position: [0.026455947, 0.465705184, 0.56214385], orientation: [0.369485014, -0.407566044, -0.351735583, -0.757398721], branch: 1}
        - {position: [0.026455947, 0.465705184, 0.56214385], orientation: [0.509780922, 0.195993059, -0.01898705, -0.837466193], branch: 6}
        - {position: [0.026455947, 0.465705184, 0.56214385], orientation: [0.12405526, 0.859896344, 0.494820562, 0.01847108], branch: 7}
        - {position: [0.026455947, 0.465705184, 0.56214385], orientation: [0.475063914, 0.513701825, 0.185879998, -0.689835733], branch: 4}
      region: {position: [0.026455947, 0.465705184, 0.56214385], orientation: [0.500086715, 0.058715721, -0.100749063, -0.858088205], free_axis: [0.846405916, -0.479525807, 0.23162907]}
    allowed_contacts:
      - [cutter_disc, v21_cane4_0]
      - [cutter_disc, v21_cane4_1]
      - [cutter_disc, v21_cane4_2]
  - id: "vine22_cane0_0"
    scene: 22
    start: [0, -2.6, 2.6, -1.6, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.007128068, -0.371799119, 0.569693193], orientation: [0.456208964, -0.376351704, -0.405345395, -0.697085279], branch: 0}
        - {position: [-0.007128068, -0.371799119, 0.569693193], orientation: [0.606209639, 0.091638262, -0.070294963, -0.786874145], branch: 3}
        - {position: [-0.007128068, -0.371799119, 0.569693193], orientation: [0.473589093, -0.345340001, -0.384895934, -0.712957765], branch: 3}
        - {position: [-0.007128068, -0.371799119, 0.569693193], orientation: [0.466386361, -0.358472606, -0.393592773, -0.706445952], branch: 0}
        - {position: [-0.007128068, -0.371799119, 0.569693193], orientation: [0.603924351, 0.068854333, -0.087788878, -0.789194255], branch: 4}
      region: {position: [-0.007128068, -0.371799119, 0.569693193], orientation: [0.603804812, 0.067784642, -0.088607321, -0.789286851], free_axis: [0.941137967, -0.255136983, 0.221730574]}
    allowed_contacts:
      - [cutter_disc, v22_cane0_0]
      - [cutter_disc, v22_cane0_1]
  - id: "vine22_cane0_1"
    scene: 22
    start: [1.402062791, -1.888524093, 2.261972001, -1.963270356, -4.489581391, -1.668618286]
    goal:
      poses:
        - {position: [0.052768429, -0.382281143, 0.582507245], orientation: [0.188932258, 0.73951721, 0.642602765, -0.066937166], branch: 0}
        - {position: [0.052768429, -0.382281143, 0.582507245], orientation: [0.66219413, 0.252201262, 0.100661044, -0.698398748], branch: 6}
        - {position: [0.052768429, -0.382281143, 0.582507245], orientation: [0.633928336, -0.098524735, -0.216260436, -0.735974976], branch: 1}
        - {position: [0.052768429, -0.382281143, 0.582507245], orientation: [0.552526599, -0.292620287, -0.37861335, -0.682451212], branch: 0}
        - {position: [0.052768429, -0.382281143, 0.582507245], orientation: [0.481682846, -0.40228747, -0.465419539, -0.624124251], branch: 4}
      region: {position: [0.052768429, -0.382281143, 0.582507245], orientation: [0.665897119, 0.065009092, -0.072213142, -0.739689196], free_axis: [0.975724788, -0.102732577, 0.193409296]}
    allowed_contacts:
      - [cutter_disc, v22_cane0_0]
      - [cutter_disc, v22_cane0_1]
      - [cutter_disc, v22_cane0_2]
  - id: "vine22_cane1_2"
    scene: 22
    start: [1.470224529, -1.147840842, 1.361534673, -3.109487234, -4.668648177, -1.760563032]
    goal:
      poses:
        - {position: [-0.000312905, -0.211999352, 0.579625455], orientation: [0.665813133, -0.334480716, -0.360939195, -0.56083725], branch: 0}
        - {position: [-0.000312905, -0.211999352, 0.579625455], orientation: [0.052648739, -0.652738733, -0.755521237, -0.018652504], branch: 2}
        - {position: [-0.000312905, -0.211999352, 0.579625455], orientation: [0.70904431, -0.25435571, -0.266158592, -0.601430747], branch: 3}
        - {position: [-0.000312905, -0.211999352, 0.579625455], orientation: [0.005398956, -0.652630529, -0.757334194, 0.022117032], branch: 6}
        - {position: [-0.000312905, -0.211999352, 0.579625455], orientation: [0.041502478, 0.650008972, 0.756215428, -0.062482845], branch: 6}
      region: {position: [-0.000312905, -0.211999352, 0.579625455], orientation: [0.75723769, -0.015358179, 0.013240488, -0.652824553], free_axis: [0.988280013, 0.14716846, -0.040547016]}
    allowed_contacts:
      - [cutter_disc, v22_cane1_0]
      - [cutter_disc, v22_cane1_1]
      - [cutter_disc, v22_cane0_0]
      - [cutter_disc, v22_cane0_1]
      - [cutter_disc, v22_cane0_2]
  - id: "vine22_cane1_3"
    scene: 22
    start: [1.107122329, -1.919652691, 1.026991077, -0.819820124, -1.520891224, 0.959898697]
    goal:
      poses:
        - {position: [0.084647116, -0.208826106, 0.573771616], orientation: [0.340179255, -0.649031215, -0.630427954, -0.256119406], branch: 5}
        - {position: [0.084647116, -0.208826106, 0.573771616], orientation: [0.271018449, 0.609980449, 0.663106577, -0.338766173], branch: 4}
        - {position: [0.084647116, -0.208826106, 0.573771616], orientation: [0.679972626, -0.296582759, -0.225385356, -0.631567364], branch: 3}
        - {position: [0.084647116, -0.208826106, 0.573771616], orientation: [0.714501084, -0.132378951, -0.051473606, -0.685065312], branch: 4}
        - {position: [0.084647116, -0.208826106, 0.573771616], orientation: [0.671831621, -0.318096435, -0.248603308, -0.621009925], branch: 3}
      region: {position: [0.084647116, -0.208826106, 0.573771616], orientation: [0.715151976, -0.042574689, 0.04146061, -0.696438127], free_axis: [0.99258786, 0.026322663, -0.118644245]}
    allowed_contacts:
      - [cutter_disc, v22_cane1_0]
      - [cutter_disc, v22_cane1_1]
      - [cutter_disc, v22_cane1_2]
      - [cutter_disc, v22_cane1_3]
  - id: "vine22_cane2_4"
    scene: 22
    start: [1.332317406, -2.250418862, 2.504301002, -2.106470828, 1.527360107, -1.284097707]
    goal:
      poses:
        - {position: [0.000246479, -0.142518027, 0.579873861], orientation: [0.098584422, 0.602835805, 0.783768092, -0.112150262], branch: 1}
        - {position: [0.000246479, -0.142518027, 0.579873861], orientation: [0.066704635, 0.606889554, 0.787122482, -0.087599993], branch: 5}
        - {position: [0.000246479, -0.142518027, 0.579873861], orientation: [0.668567016, -0.356536052, -0.420748684, -0.498869455], branch: 3}
        - {position: [0.000246479, -0.142518027, 0.579873861], orientation: [0.686694441, -0.333895728, -0.390463897, -0.514297902], branch: 3}
        - {position: [0.000246479, -0.142518027, 0.579873861], orientation: [0.706479674, -0.3060848, -0.353408801, -0.531319852], branch: 7}
      region: {position: [0.000246479, -0.142518027, 0.579873861], orientation: [0.789750898, -0.022502128, 0.017459356, -0.612766141], free_axis: [0.967079476, 0.248022621, -0.056939155]}
    allowed_contacts:
      - [cutter_disc, v22_cane2_0]
      - [cutter_disc, v22_cane2_1]
      - [cutter_disc, v22_cane2_2]
      - [cutter_disc, v22_cane1_0]
      - [cutter_disc, v22_cane1_1]
      - [cutter_disc, v22_cane1_2]
      - [cutter_disc, v22_cane1_3]
  - id: "vine22_cane2_5"
    scene: 22
    start: [0.732353247, -0.954416364, -0.79600771, -3.111813852, 1.408210641, -2.65416316]
    goal:
      poses:
        - {position: [0.075468427, -0.128889492, 0.578116326], orientation: [0.685972711, -0.285537747, -0.325666156, -0.584680417], branch: 0}
        - {position: [0.075468427, -0.128889492, 0.578116326], orientation: [0.653772275, -0.337153903, -0.386262628, -0.556516163], branch: 0}
        - {position: [0.075468427, -0.128889492, 0.578116326], orientation: [0.72886186, -0.189424643, -0.213019705, -0.622496023], branch: 6}
        - {position: [0.075468427, -0.128889492, 0.578116326], orientation: [0.752600058, -0.093706038, -0.101045328, -0.643896089], branch: 5}
        - {position: [0.075468427, -0.128889492, 0.578116326], orientation: [0.732980547, -0.176923958, -0.198384788, -0.626163643], branch: 3}
      region: {position: [0.075468427, -0.128889492, 0.578116326], orientation: [0.759344705, -0.004146509, 0.003553052, -0.65066566], free_axis: [0.988129582, 0.153234011, -0.010920957]}
    allowed_contacts:
      - [cutter_disc, v22_cane2_0]
      - [cutter_disc, v22_cane2_1]
      - [cutter_disc, v22_cane2_2]
      - [cutter_disc, v22_cane2_3]
  - id: "vine22_cane4_6"
    scene: 22
    start: [1.325254842, -0.289563936, -2.552491701, -5.271424153, 1.667340225, -1.182493998]
    goal:
      poses:
        - {position: [0.008977896, -0.039716367, 0.583843041], orientation: [0.452319729, -0.421591966, -0.436813698, -0.653345904], branch: 3}
        - {position: [0.008977896, -0.039716367, 0.583843041], orientation: [0.605626049, 0.350265346, 0.169163921, -0.694200867], branch: 3}
        - {position: [0.008977896, -0.039716367, 0.583843041], orientation: [0.460386891, -0.409334885, -0.42830276, -0.66109425], branch: 3}
        - {position: [0.008977896, -0.039716367, 0.583843041], orientation: [0.483030127, -0.372722349, -0.402593144, -0.682406555], branch: 3}
        - {position: [0.008977896, -0.039716367, 0.583843041], orientation: [0.580509795, 0.43221919, 0.241676896, -0.646364625], branch: 2}
      region: {position: [0.008977896, -0.039716367, 0.583843041], orientation: [0.624428317, 0.059670888, -0.074085227, -0.775267722], free_axis: [0.959356776, -0.209201313, 0.189392154]}
    allowed_contacts:
      - [cutter_disc, v22_cane4_0]
      - [cutter_disc, v22_cane4_1]
      - [cutter_disc, v22_cane4_2]
      - [cutter_disc, v22_cane2_0]
      - [cutter_disc, v22_cane2_1]
      - [cutter_disc, v22_cane2_2]
      - [cutter_disc, v22_cane2_3]
  - id: "vine22_cane5_7"
    scene: 22
    start: [1.853511562, -0.617332977, -2.358319517, -1.065026843, 4.241015766, 1.319276135]
    goal:
      poses:
        - {position: [0.075046368, -0.0192221, 0.538791368], orientation: [0.618291492, -0.505899093, -0.276870511, -0.533970466], branch: 0}
        - {position: [0.075046368, -0.0192221, 0.538791368], orientation: [0.452381052, 0.354070466, 0.504274759, -0.644742163], branch: 3}
        - {position: [0.075046368, -0.0192221, 0.538791368], orientation: [0.472469415, 0.327618538, 0.485504171, -0.658577592], branch: 3}
        - {position: [0.075046368, -0.0192221, 0.538791368], orientation: [0.457927429, 0.346922161, 0.499243547, -0.648616501], branch: 3}
        - {position: [0.075046368, -0.0192221, 0.538791368], orientation: [0.641715803, -0.453102908, -0.217123183, -0.579444653], branch: 3}
      region: {position: [0.075046368, -0.0192221, 0.538791368], orientation: [0.666128884, -0.113044008, 0.123344878, -0.726828318], free_axis: [0.940435873, -0.082116702, -0.329904858]}
    allowed_contacts:
      - [cutter_disc, v22_cane5_0]
      - [cutter_disc, v22_cane5_1]
      - [cutter_disc, v22_cane5_2]
      - [cutter_disc, v22_cane5_3]
      - [cutter_disc, v22_cane4_0]
      - [cutter_disc, v22_cane4_1]
      - [cutter_disc, v22_cane4_2]
  - id: "vine22_cane6_8"
    scene: 22
    start: [1.694861654, -1.009960289, -2.208894432, -0.243399332, 4.621859148, 1.185910169]
    goal:
      poses:
        - {position: [0.010080966, 0.126413716, 0.587693119], orientation: [0.654026365, 0.094783274, 0.095657117, -0.744389253], branch: 3}
        - {position: [0.010080966, 0.126413716, 0.587693119], orientation: [0.142553992, 0.729606546, 0.645429415, -0.175423823], branch: 5}
        - {position: [0.010080966, 0.126413716, 0.587693119], orientation: [0.508075767, 0.469194696, 0.422799935, -0.585624083], branch: 7}
        - {position: [0.010080966, 0.126413716, 0.587693119], orientation: [0.063110087, 0.745511057, 0.657964959, -0.085513121], branch: 2}
        - {position: [0.010080966, 0.126413716, 0.587693119], orientation: [0.091001786, 0.741205801, 0.654690343, -0.117103333], branch: 5}
      region: {position: [0.010080966, 0.126413716, 0.587693119], orientation: [0.66094852, -0.006091402, 0.006915567, -0.750374656], free_axis: [0.991833785, -0.126198459, -0.018430739]}
    allowed_contacts:
      - [cutter_disc, v22_cane6_0]
      - [cutter_disc, v22_cane6_1]
      - [cutter_disc, v22_cane6_2]
      - [cutter_disc, v22_cane5_0]
      - [cutter_disc, v22_cane5_1]
      - [cutter_disc, v22_cane5_2]
      - [cutter_disc, v22_cane5_3]
  - id: "vine22_cane6_9"
    scene: 22
    start: [1.981322626, -0.855159387, -2.41062057, -1.204614849, 4.591117912, 1.045976662]
    goal:
      poses:
        - {position: [0.076221015, 0.118634033, 0.586850512], orientation: [0.314756522, 0.653639625, 0.58605795, -0.360859601], branch: 2}
        - {position: [0.076221015, 0.118634033, 0.586850512], orientation: [0.283402847, 0.671765425, 0.60184584, -0.325876701], branch: 0}
        - {position: [0.076221015, 0.118634033, 0.586850512], orientation: [0.465399365, 0.527414723, 0.475330433, -0.528486632], branch: 7}
        - {position: [0.076221015, 0.118634033, 0.586850512], orientation: [0.263457153, 0.682118905, 0.610840337, -0.303608646], branch: 2}
        - {position: [0.076221015, 0.118634033, 0.586850512], orientation: [0.625497271, 0.246041956, 0.226470203, -0.704931037], branch: 7}
      region: {position: [0.076221015, 0.118634033, 0.586850512], orientation: [0.665219644, -0.003823345, 0.004291225, -0.746625604], free_axis: [0.993307223, -0.114928822, -0.011494605]}
    allowed_contacts:
      - [cutter_disc, v22_cane6_0]
      - [cutter_disc, v22_cane6_1]
      - [cutter_disc, v22_cane6_2]
      - [cutter_disc, v22_cane6_3]
  - id: "vine23_cane0_0"
    scene: 23
    start: [0, -2.6, 2.6, -1.6, -1.5708, 0]
    goal:
      poses:
        - {position: [0.037317351, -0.342647568, 0.54362348], orientation: [0.15713397, -0.608432057, -0.714592962, -0.307369886], branch: 2}
        - {position: [0.037317351, -0.342647568, 0.54362348], orientation: [0.373611867, -0.481112171, -0.629085335, -0.482904642], branch: 2}
        - {position: [0.037317351, -0.342647568, 0.54362348], orientation: [0.339520043, -0.506188597, -0.648120611, -0.456551113], branch: 2}
        - {position: [0.037317351, -0.342647568, 0.54362348], orientation: [0.476923234, -0.390201574, -0.554867925, -0.55893519], branch: 0}
        - {position: [0.037317351, -0.342647568, 0.54362348], orientation: [0.270224579, -0.550954405, -0.679935925, -0.401391402], branch: 2}
      region: {position: [0.037317351, -0.342647568, 0.54362348], orientation: [0.726697525, 0.091570081, -0.085116936, -0.675485555], free_axis: [0.966159032, 0.070668371, 0.248078024]}
    allowed_contacts:
      - [cutter_disc, v23_cane0_0]
      - [cutter_disc, v23_cane0_1]
      - [cutter_disc, v23_cane0_2]
  - id: "vine23_cane0_1"
    scene: 23
    start: [-1.291179677, -3.092353257, 1.095130906, -0.877594806, -1.835585014, -1.758816629]
    goal:
      poses:
        - {position: [0.102982726, -0.337718087, 0.56015981], orientation: [0.224949907, -0.577742064, -0.697163534, -0.359964794], branch: 2}
        - {position: [0.102982726, -0.337718087, 0.56015981], orientation: [0.529442751, -0.337027676, -0.506290261, -0.591416005], branch: 7}
        - {position: [0.102982726, -0.337718087, 0.56015981], orientation: [0.515867637, -0.352551041, -0.520115406, -0.582295723], branch: 4}
        - {position: [0.102982726, -0.337718087, 0.56015981], orientation: [0.321583391, -0.520828709, -0.658197218, -0.43828986], branch: 5}
        - {position: [0.102982726, -0.337718087, 0.56015981], orientation: [0.620830737, -0.210561493, -0.388855565, -0.647320943], branch: 7}
      region: {position: [0.102982726, -0.337718087, 0.56015981], orientation: [0.727853508, 0.089392288, -0.082877773, -0.674810762], free_axis: [0.967509493, 0.073278909, 0.241982608]}
    allowed_contacts:
      - [cutter_disc, v23_cane0_0]
      - [cutter_disc, v23_cane0_1]
      - [cutter_disc, v23_cane0_2]
      - [cutter_disc, v23_cane0_3]
  - id: "vine23_cane1_2"
    scene: 23
    start: [-1.20216243, -2.689617386, 0.533995854, -0.226570141, -1.949729317, -1.553325389]
    goal:
      poses:
        - {position: [0.047429293, -0.286743223, 0.517544103], orientation: [0.709150383, -0.339166399, -0.446422984, -0.427525914], branch: 7}
        - {position: [0.047429293, -0.286743223, 0.517544103], orientation: [0.689533317, -0.357032704, -0.476163365, -0.412722548], branch: 7}
        - {position: [0.047429293, -0.286743223, 0.517544103], orientation: [0.784214007, 0.135704864, 0.295289922, -0.528579647], branch: 1}
        - {position: [0.047429293, -0.286743223, 0.517544103], orientation: [0.360297836, 0.46430564, 0.756553511, -0.286762142], branch: 5}
        - {position: [0.047429293, -0.286743223, 0.517544103], orientation: [0.621892433, -0.407584674, -0.561638272, -0.362887017], branch: 0}
      region: {position: [0.047429293, -0.286743223, 0.517544103], orientation: [0.837528444, -0.041696925, 0.027089708, -0.544126474], free_axis: [0.909183684, 0.404375493, -0.099325175]}
    allowed_contacts:
      - [cutter_disc, v23_cane1_0]
      - [cutter_disc, v23_cane1_1]
      - [cutter_disc, v23_cane1_2]
      - [cutter_disc, v23_cane0_0]
      - [cutter_disc, v23_cane0_1]
      - [cutter_disc, v23_cane0_2]
      - [cutter_disc, v23_cane0_3]
  - id: "vine23_cane1_3"
    scene: 23
    start: [-1.091031892, -2.935325119, 1.146077209, 1.75228731, -4.647479707, -4.615230318]
    goal:
      poses:
        - {position: [0.079475704, -0.269453669, 0.513691094], orientation: [0.390647368, 0.423120705, 0.766338997, -0.284759625], branch: 5}
        - {position: [0.079475704, -0.269453669, 0.513691094], orientation: [0.719132586, -0.329232483, -0.471941891, -0.389519123], branch: 0}
        - {position: [0.079475704, -0.269453669, 0.513691094], orientation: [0.702740297, -0.342232796, -0.496021068, -0.378147972], branch: 0}
        - {position: [0.079475704, -0.269453669, 0.513691094], orientation: [0.813782451, 0.105787999, 0.278637664, -0.498926923], branch: 3}
        - {position: [0.079475704, -0.269453669, 0.513691094], orientation: [0.852644662, 0.00579634, 0.113480859, -0.50998586], branch: 4}
      region: {position: [0.079475704, -0.269453669, 0.513691094], orientation: [0.85974054, -0.045635503, 0.026963488, -0.507973007], free_axis: [0.87098899, 0.47976165, -0.105862831]}
    allowed_contacts:
      - [cutter_disc, v23_cane1_0]
      - [cutter_disc, v23_cane1_1]
      - [cutter_disc, v23_cane1_2]
  - id: "vine23_cane2_4"
    scene: 23
    start: [-0.987836339, -3.081247859, 1.326436099, 1.476001596, -4.606814536, -4.632257694]
    goal:
      poses:
        - {position: [0.043864532, -0.057229755, 0.530568407], orientation: [0.551746911, -0.368739793, -0.315583349, -0.678242922], branch: 7}
        - {position: [0.043864532, -0.057229755, 0.530568407], orientation: [0.563994305, -0.341159948, -0.293134658, -0.692526091], branch: 3}
        - {position: [0.043864532, -0.057229755, 0.530568407], orientation: [0.607720727, -0.210239689, -0.186260629, -0.742820146], branch: 4}
        - {position: [0.043864532, -0.057229755, 0.530568407], orientation: [0.003754947, -0.771707283, -0.635612621, -0.021221812], branch: 5}
        - {position: [0.043864532, -0.057229755, 0.530568407], orientation: [0.111010396, -0.757046962, -0.625854772, -0.151203153], branch: 5}
      region: {position: [0.043864532, -0.057229755, 0.530568407], orientation: [0.635571114, 0.006732172, -0.00817695, -0.771969672], free_axis: [0.981173152, -0.191964993, 0.021182263]}
    allowed_contacts:
      - [cutter_disc, v23_cane2_0]
      - [cutter_disc, v23_cane2_1]
      - [cutter_disc, v23_cane2_2]
      - [cutter_disc, v23_cane1_0]
      - [cutter_disc, v23_cane1_1]
      - [cutter_disc, v23_cane1_2]
  - id: "vine23_cane2_5"
    scene: 23
    start: [0.505585728, -0.807177728, -1.217711191, 3.636053546, -4.697267075, -2.442891504]
    goal:
      poses:
        - {position: [0.085687277, -0.069104936, 0.532690525], orientation: [0.358911764, 0.669758254, 0.4695856, -0.449550432], branch: 2}
        - {position: [0.085687277, -0.069104936, 0.532690525], orientation: [0.029687227, 0.806591587, 0.59029396, 0.00903997], branch: 5}
        - {position: [0.085687277, -0.069104936, 0.532690525], orientation: [0.419928479, 0.601767369, 0.415918697, -0.537166402], branch: 0}
        - {position: [0.085687277, -0.069104936, 0.532690525], orientation: [0.323602708, 0.700846394, 0.494580204, -0.399357036], branch: 2}
        - {position: [0.085687277, -0.069104936, 0.532690525], orientation: [0.519485632, -0.340450417, -0.281891767, -0.731276434], branch: 4}
      region: {position: [0.085687277, -0.069104936, 0.532690525], orientation: [0.590567262, 0.01730767, -0.023634706, -0.806456542], free_axis: [0.95171554, -0.30134342, 0.058563413]}
    allowed_contacts:
      - [cutter_disc, v23_cane2_0]
      - [cutter_disc, v23_cane2_1]
      - [cutter_disc, v23_cane2_2]
  - id: "vine23_cane3_6"
    scene: 23
    start: [0.96445088, -0.802711856, -1.160986023, 3.53218944, -4.774422376, -1.869824755]
    goal:
      poses:
        - {position: [0.097269817, -0.013455276, 0.511428424], orientation: [0.52332881, -0.42055551, -0.270393175, -0.690034456], branch: 4}
        - {position: [0.097269817, -0.013455276, 0.511428424], orientation: [0.277788665, 0.684000051, 0.519441017, -0.430300382], branch: 0}
        - {position: [0.097269817, -0.013455276, 0.511428424], orientation: [0.584289867, 0.04589684, 0.074772078, -0.806788676], branch: 4}
        - {position: [0.097269817, -0.013455276, 0.511428424], orientation: [0.547241666, -0.351130193, -0.217972639, -0.727820085], branch: 7}
        - {position: [0.097269817, -0.013455276, 0.511428424], orientation: [0.587208136, 0.0070713, 0.046605983, -0.808062179], branch: 5}
      region: {position: [0.097269817, -0.013455276, 0.511428424], orientation: [0.588431045, -0.019739458, 0.027100134, -0.807851992], free_axis: [0.949660501, -0.306028975, -0.067016414]}
    allowed_contacts:
      - [cutter_disc, v23_cane3_0]
      - [cutter_disc, v23_cane3_1]
      - [cutter_disc, v23_cane3_2]
      - [cutter_disc, v23_cane3_3]
      - [cutter_disc, v23_cane2_0]
      - [cutter_disc, v23_cane2_1]
      - [cutter_disc, v23_cane2_2]
  - id: "vine23_cane4_7"
    scene: 23
    start: [2.248768295, -0.725764128, -2.597571827, 1.84498161, -4.693665885, -2.56187265]
    goal:
      poses:
        - {position: [0.048935646, 0.062673174, 0.532837898], orientation: [0.422884754, 0.576521738, 0.496926383, -0.491787901], branch: 5}
        - {position: [0.048935646, 0.062673174, 0.532837898], orientation: [0.344343982, 0.643202246, 0.554251357, -0.400653873], branch: 5}
        - {position: [0.048935646, 0.062673174, 0.532837898], orientation: [0.193542104, 0.72341548, 0.623144284, -0.225616262], branch: 1}
        - {position: [0.048935646, 0.062673174, 0.532837898], orientation: [0.464782022, 0.531234017, 0.457979276, -0.540391593], branch: 7}
        - {position: [0.048935646, 0.062673174, 0.532837898], orientation: [0.521601867, 0.454584165, 0.392044433, -0.606288621], branch: 7}
      region: {position: [0.048935646, 0.062673174, 0.532837898], orientation: [0.652508354, -0.00037854, 0.000439612, -0.757781308], free_axis: [0.988916936, -0.148465309, -0.00116026]}
    allowed_contacts:
      - [cutter_disc, v23_cane4_0]
      - [cutter_disc, v23_cane4_1]
      - [cutter_disc, v23_cane4_2]
      - [cutter_disc, v23_cane3_0]
      - [cutter_disc, v23_cane3_1]
      - [cutter_disc, v23_cane3_2]
      - [cutter_disc, v23_cane3_3]
  - id: "vine23_cane4_8"
    scene: 23
    start: [1.907742583, -1.120227975, -1.066690679, 3.210617041, -4.443183526, -1.161152349]
    goal:
      poses:
        - {position: [0.094316867, 0.050805944, 0.534880738], orientation: [0.492417539, 0.495437674, 0.35005802, -0.624120069], branch: 0}
        - {position: [0.094316867, 0.050805944, 0.534880738], orientation: [0.501414563, -0.408912365, -0.337044635, -0.683940807], branch: 5}
        - {position: [0.094316867, 0.050805944, 0.534880738], orientation: [0.227252656, 0.753169724, 0.559796285, -0.260230122], branch: 2}
        - {position: [0.094316867, 0.050805944, 0.534880738], orientation: [0.483172319, -0.443992577, -0.362712228, -0.661706084], branch: 2}
        - {position: [0.094316867, 0.050805944, 0.534880738], orientation: [0.281775603, 0.723569914, 0.534432559, -0.333812717], branch: 0}
      region: {position: [0.094316867, 0.050805944, 0.534880738], orientation: [0.603823557, 0.015397824, -0.020316539, -0.796710272], free_axis: [0.9615192, -0.2699687, 0.050967929]}
    allowed_contacts:
      - [cutter_disc, v23_cane4_0]
      - [cutter_disc, v23_cane4_1]
      - [cutter_disc, v23_cane4_2]
      - [cutter_disc, v23_cane4_3]
  - id: "vine23_cane5_9"
    scene: 23
    start: [1.48798284, -2.277450685, 1.043318927, 1.906314616, -4.594087345, -1.412246707]
    goal:
      poses:
        - {position: [0.037856994, 0.083847061, 0.514879646], orientation: [0.578638598, -0.464354985, -0.459217557, -0.488539717], branch: 4}
        - {position: [0.037856994, 0.083847061, 0.514879646], orientation: [0.5407187, -0.501349134, -0.503315686, -0.450494899], branch: 2}
        - {position: [0.037856994, 0.083847061, 0.514879646], orientation: [0.51647867, -0.521957559, -0.52816018, -0.426446848], branch: 2}
        - {position: [0.037856994, 0.083847061, 0.514879646], orientation: [0.534272626, -0.507039002, -0.510153069, -0.444081139], branch: 2}
        - {position: [0.037856994, 0.083847061, 0.514879646], orientation: [0.598186953, -0.442523121, -0.433446377, -0.508399346], branch: 4}
      region: {position: [0.037856994, 0.083847061, 0.514879646], orientation: [0.738111449, -0.032798179, 0.029914569, -0.67321682], free_axis: [0.991855798, 0.091406785, -0.088695405]}
    allowed_contacts:
      - [cutter_disc, v23_cane5_0]
      - [cutter_disc, v23_cane5_1]
      - [cutter_disc, v23_cane5_2]
      - [cutter_disc, v23_cane4_0]
      - [cutter_disc, v23_cane4_1]
      - [cutter_disc, v23_cane4_2]
      - [cutter_disc, v23_cane4_3]
  - id: "vine23_cane5_10"
    scene: 23
    start: [1.04790492, -2.425127938, 2.485746872, 3.259300879, -4.118269389, -1.380450995]
    goal:
      poses:
        - {position: [0.126114956, 0.085283297, 0.503014497], orientation: [0.565898052, 0.324718222, 0.409672321, -0.637562593], branch: 7}
        - {position: [0.126114956, 0.085283297, 0.503014497], orientation: [0.502201441, 0.411707135, 0.485660096, -0.585171103], branch: 7}
        - {position: [0.126114956, 0.085283297, 0.503014497], orientation: [0.318449371, 0.578626016, 0.621821529, -0.420856172], branch: 2}
        - {position: [0.126114956, 0.085283297, 0.503014497], orientation: [0.500005241, -0.572998156, -0.487920869, -0.428486987], branch: 5}
        - {position: [0.126114956, 0.085283297, 0.503014497], orientation: [0.527100465, -0.547545743, -0.458516211, -0.460566655], branch: 7}
      region: {position: [0.126114956, 0.085283297, 0.503014497], orientation: [0.696407171, -0.054253108, 0.055579381, -0.713431556], free_axis: [0.987646995, -0.023855969, -0.154868675]}
    allowed_contacts:
      - [cutter_disc, v23_cane5_0]
      - [cutter_disc, v23_cane5_1]
      - [cutter_disc, v23_cane5_2]
      - [cutter_disc, v23_cane5_3]
  - id: "vine23_cane6_11"
    scene: 23
    start: [1.414389314, -2.938035243, 1.596635296, 4.942463424, -1.521730533, 1.372924543]
    goal:
      poses:
        - {position: [0.040575263, 0.120331206, 0.516927655], orientation: [0.699619501, -0.048683555, 0.017285743, -0.712645542], branch: 5}
        - {position: [0.040575263, 0.120331206, 0.516927655], orientation: [0.270508655, 0.630330098, 0.645438851, -0.336032328], branch: 5}
        - {position: [0.040575263, 0.120331206, 0.516927655], orientation: [0.691569766, 0.043483526, 0.107226401, -0.712981725], branch: 5}
        - {position: [0.040575263, 0.120331206, 0.516927655], orientation: [0.325642442, 0.598701313, 0.619453988, -0.389602997], branch: 5}
        - {position: [0.040575263, 0.120331206, 0.516927655], orientation: [0.443466938, 0.508209261, 0.541390171, -0.501953289], branch: 7}
      region: {position: [0.040575263, 0.120331206, 0.516927655], orientation: [0.699046692, -0.032490825, 0.033165719, -0.713567168], free_axis: [0.995478374, -0.020467515, -0.092757145]}
    allowed_contacts:
      - [cutter_disc, v23_cane6_0]
      - [cutter_disc, v23_cane6_1]
      - [cutter_disc, v23_cane6_2]
      - [cutter_disc, v23_cane5_0]
      - [cutter_disc, v23_cane5_1]
      - [cutter_disc, v23_cane5_2]
      - [cutter_disc, v23_cane5_3]
  - id: "vine23_cane6_12"
    scene: 23
    start: [4.077402044, -0.362738792, -1.422342511, 4.172218653, -4.301240625, 1.091990414]
    goal:
      poses:
        - {position: [0.107972128, 0.115385399, 0.508087695], orientation: [0.569020531, -0.480873839, -0.363710672, -0.559187386], branch: 5}
        - {position: [0.107972128, 0.115385399, 0.508087695], orientation: [0.172077398, 0.679540529, 0.653038427, -0.286626676], branch: 2}
        - {position: [0.107972128, 0.115385399, 0.508087695], orientation: [0.3498419, 0.570654263, 0.577650814, -0.46720862], branch: 0}
        - {position: [0.107972128, 0.115385399, 0.508087695], orientation: [0.675324463, -0.106810626, -0.00258607, -0.729740826], branch: 5}
        - {position: [0.107972128, 0.115385399, 0.508087695], orientation: [0.435422362, 0.491049805, 0.516214281, -0.550272907], branch: 0}
      region: {position: [0.107972128, 0.115385399, 0.508087695], orientation: [0.673327809, -0.047533401, 0.051956518, -0.735982852], free_axis: [0.986176102, -0.087860364, -0.140489335]}
    allowed_contacts:
      - [cutter_disc, v23_cane6_0]
      - [cutter_disc, v23_cane6_1]
      - [cutter_disc, v23_cane6_2]
      - [cutter_disc, v23_cane6_3]
  - id: "vine23_cane7_13"
    scene: 23
    start: [3.338129766, -0.375396836, -2.627473377, 1.612622982, -4.828076029, 2.857153159]
    goal:
      poses:
        - {position: [0.045061654, 0.42165579, 0.548879694], orientation: [0.820965206, 0.162142205, 0.158911017, -0.523902018], branch: 1}
        - {position: [0.045061654, 0.42165579, 0.548879694], orientation: [0.484449308, 0.478901225, 0.68157571, -0.26723966], branch: 3}
        - {position: [0.045061654, 0.42165579, 0.548879694], orientation: [0.450639959, 0.491362009, 0.704386405, -0.243570926], branch: 3}
        - {position: [0.045061654, 0.42165579, 0.548879694], orientation: [0.176622455, -0.520274193, -0.817337806, -0.173430632], branch: 5}
        - {position: [0.045061654, 0.42165579, 0.548879694], orientation: [0.23866654, -0.505472752, -0.801420528, -0.21274566], branch: 5}
      region: {position: [0.045061654, 0.42165579, 0.548879694], orientation: [0.835756853, 0.041774366, -0.027332466, -0.546825678], free_axis: [0.911743022, 0.398473161, 0.099718613]}
    allowed_contacts:
      - [cutter_disc, v23_cane7_0]
      - [cutter_disc, v23_cane7_1]
      - [cutter_disc, v23_cane7_2]
      - [cutter_disc, v23_cane6_0]
      - [cutter_disc, v23_cane6_1]
      - [cutter_disc, v23_cane6_2]
      - [cutter_disc, v23_cane6_3]
  - id: "vine23_cane7_14"
    scene: 23
    start: [3.942742142, -0.635240015, -0.930661167, 2.774303001, -5.265650864, 0.459693429]
    goal:
      poses:
        - {position: [0.115655876, 0.453231016, 0.554736492], orientation: [0.761926117, 0.242862855, 0.275296095, -0.533571257], branch: 7}
        - {position: [0.115655876, 0.453231016, 0.554736492], orientation: [0.248079176, -0.54185512, -0.771217265, -0.223771495], branch: 0}
        - {position: [0.115655876, 0.453231016, 0.554736492], orientation: [0.060056749, 0.586231485, 0.807906265, 0.003646848], branch: 7}
        - {position: [0.115655876, 0.453231016, 0.554736492], orientation: [0.680564929, 0.356565069, 0.439489163, -0.46534074], branch: 3}
        - {position: [0.115655876, 0.453231016, 0.554736492], orientation: [0.577622203, -0.376148433, -0.568042197, -0.44965877], branch: 5}
      region: {position: [0.115655876, 0.453231016, 0.554736492], orientation: [0.809826519, 0.030942799, -0.022368629, -0.585425654], free_axis: [0.946802143, 0.312638694, 0.076306937]}
    allowed_contacts:
      - [cutter_disc, v23_cane7_0]
      - [cutter_disc, v23_cane7_1]
      - [cutter_disc, v23_cane7_2]
      - [cutter_disc, v23_cane7_3]
  - id: "vine24_cane0_0"
    scene: 24
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.004325673, -0.294324257, 0.515534733], orientation: [0.570856499, -0.473818733, -0.453463168, -0.493953258], branch: 0}
        - {position: [-0.004325673, -0.294324257, 0.515534733], orientation: [0.515367975, -0.52710158, -0.515656705, -0.436643949], branch: 0}
        - {position: [-0.004325673, -0.294324257, 0.515534733], orientation: [0.533283964, -0.511327957, -0.497105824, -0.455013993], branch: 0}
        - {position: [-0.004325673, -0.294324257, 0.515534733], orientation: [0.434531644, -0.585220511, -0.585395795, -0.354980235], branch: 5}
        - {position: [-0.004325673, -0.294324257, 0.515534733], orientation: [0.340113041, -0.632535595, -0.644848126, -0.261520046], branch: 0}
      region: {position: [-0.004325673, -0.294324257, 0.515534733], orientation: [0.728348401, -0.033936541, 0.031852679, -0.683624403], free_axis: [0.993671543, 0.063011973, -0.092985788]}
    allowed_contacts:
      - [cutter_disc, v24_cane0_0]
      - [cutter_disc, v24_cane0_1]
      - [cutter_disc, v24_cane0_2]
  - id: "vine24_cane0_1"
    scene: 24
    start: [-1.311402463, -2.601833968, 0.881792169, -3.875663094, -4.61957823, 1.767006962]
    goal:
      poses:
        - {position: [0.041789541, -0.286502572, 0.511763816], orientation: [0.009423682, 0.633967949, 0.771126972, -0.057957114], branch: 4}
        - {position: [0.041789541, -0.286502572, 0.511763816], orientation: [0.352993118, -0.587224096, -0.685654047, -0.245850052], branch: 0}
        - {position: [0.041789541, -0.286502572, 0.511763816], orientation: [0.342882204, -0.590772464, -0.690765812, -0.237196717], branch: 0}
        - {position: [0.041789541, -0.286502572, 0.511763816], orientation: [0.057529397, -0.63660582, -0.769035748, 0.002723453], branch: 4}
        - {position: [0.041789541, -0.286502572, 0.511763816], orientation: [0.32799862, -0.595720476, -0.697955957, -0.224480515], branch: 5}
      region: {position: [0.041789541, -0.286502572, 0.511763816], orientation: [0.770790236, -0.029888314, 0.024658158, -0.635909644], free_axis: [0.978831908, 0.189451226, -0.077435963]}
    allowed_contacts:
      - [cutter_disc, v24_cane0_0]
      - [cutter_disc, v24_cane0_1]
      - [cutter_disc, v24_cane0_2]
  - id: "vine24_cane1_2"
    scene: 24
    start: [-1.163657174, -2.606418411, 0.91331786, -3.873900902, -4.599594236, 1.770793001]
    goal:
      poses:
        - {position: [-0.022718379, -0.036978633, 0.541612448], orientation: [0.359255701, -0.504828547, -0.753559146, -0.219618061], branch: 0}
        - {position: [-0.022718379, -0.036978633, 0.541612448], orientation: [0.547139509, 0.403099705, 0.630519154, -0.374959441], branch: 7}
        - {position: [-0.022718379, -0.036978633, 0.541612448], orientation: [0.365091998, 0.486484484, 0.750748879, -0.257714574], branch: 2}
        - {position: [-0.022718379, -0.036978633, 0.541612448], orientation: [0.556976265, 0.397160067, 0.621846834, -0.381245112], branch: 7}
        - {position: [-0.022718379, -0.036978633, 0.541612448], orientation: [0.382656662, 0.480285541, 0.741950082, -0.269090606], branch: 2}
      region: {position: [-0.022718379, -0.036978633, 0.541612448], orientation: [0.834769275, -0.013248901, 0.008735124, -0.550371167], free_axis: [0.918634419, 0.393832091, -0.031734671]}
    allowed_contacts:
      - [cutter_disc, v24_cane1_0]
      - [cutter_disc, v24_cane1_1]
      - [cutter_disc, v24_cane0_0]
      - [cutter_disc, v24_cane0_1]
      - [cutter_disc, v24_cane0_2]
  - id: "vine24_cane1_3"
    scene: 24
    start: [-0.805839757, -2.408505015, 1.313318293, -4.45845265, -4.459951464, 1.832064505]
    goal:
      poses:
        - {position: [0.047719614, -0.014949123, 0.537890437], orientation: [0.759624975, -0.205421991, -0.219111912, -0.576854984], branch: 3}
        - {position: [0.047719614, -0.014949123, 0.537890437], orientation: [0.745438215, -0.238961375, -0.263366666, -0.563788372], branch: 2}
        - {position: [0.047719614, -0.014949123, 0.537890437], orientation: [0.709279469, -0.303626466, -0.349231682, -0.531762011], branch: 3}
        - {position: [0.047719614, -0.014949123, 0.537890437], orientation: [0.764795731, -0.191138746, -0.200318801, -0.581743799], branch: 7}
        - {position: [0.047719614, -0.014949123, 0.537890437], orientation: [0.713350748, -0.297330964, -0.340838442, -0.535307543], branch: 7}
      region: {position: [0.047719614, -0.014949123, 0.537890437], orientation: [0.790386265, -0.023453908, 0.018157223, -0.611890335], free_axis: [0.966407717, 0.250080265, -0.059295753]}
    allowed_contacts:
      - [cutter_disc, v24_cane1_0]
      - [cutter_disc, v24_cane1_1]
      - [cutter_disc, v24_cane1_2]
      - [cutter_disc, v24_cane1_3]
  - id: "vine24_cane2_4"
    scene: 24
    start: [-0.246894577, -2.75623537, 2.605598644, -4.204205793, -2.218441709, 3.785371278]
    goal:
      poses:
        - {position: [0.000373025, 0.046001356, 0.542784485], orientation: [0.346633834, 0.680954933, 0.457722964, -0.454571284], branch: 5}
        - {position: [0.000373025, 0.046001356, 0.542784485], orientation: [0.192165972, 0.786461501, 0.541052276, -0.22762465], branch: 2}
        - {position: [0.000373025, 0.046001356, 0.542784485], orientation: [0.361470235, 0.665668341, 0.446099312, -0.476676341], branch: 5}
        - {position: [0.000373025, 0.046001356, 0.542784485], orientation: [0.491481865, -0.380820737, -0.296834807, -0.724782891], branch: 3}
        - {position: [0.000373025, 0.046001356, 0.542784485], orientation: [0.449389426, -0.470563015, -0.357371613, -0.670003823], branch: 3}
      region: {position: [0.000373025, 0.046001356, 0.542784485], orientation: [0.573707354, 0.016061643, -0.022917213, -0.818582126], free_axis: [0.938516995, -0.340669347, 0.055948607]}
    allowed_contacts:
      - [cutter_disc, v24_cane2_0]
      - [cutter_disc, v24_cane2_1]
      - [cutter_disc, v24_cane2_2]
      - [cutter_disc, v24_cane1_0]
      - [cutter_disc, v24_cane1_1]
      - [cutter_disc, v24_cane1_2]
      - [cutter_disc, v24_cane1_3]
  - id: "vine24_cane2_5"
    scene: 24
    start: [2.355978392, -2.445680371, 1.283042206, -0.738314999, -2.08744868, 2.633596779]
    goal:
      poses:
        - {position: [0.037213752, 0.028158865, 0.545513675], orientation: [0.425506812, -0.455240203, -0.317665822, -0.714694855], branch: 4}
        - {position: [0.037213752, 0.028158865, 0.545513675], orientation: [0.286427202, 0.745417006, 0.44713206, -0.402971297], branch: 2}
        - {position: [0.037213752, 0.028158865, 0.545513675], orientation: [0.454561931, -0.383085656, -0.274483283, -0.755829186], branch: 7}
        - {position: [0.037213752, 0.028158865, 0.545513675], orientation: [0.383907914, -0.538435704, -0.366854651, -0.654308315], branch: 3}
        - {position: [0.037213752, 0.028158865, 0.545513675], orientation: [0.350692079, 0.675979979, 0.398726331, -0.510963253], branch: 0}
      region: {position: [0.037213752, 0.028158865, 0.545513675], orientation: [0.530253444, 0.017691067, -0.028264927, -0.847183218], free_axis: [0.897443565, -0.436064757, 0.066652642]}
    allowed_contacts:
      - [cutter_disc, v24_cane2_0]
      - [cutter_disc, v24_cane2_1]
      - [cutter_disc, v24_cane2_2]
      - [cutter_disc, v24_cane2_3]
  - id: "vine24_cane3_6"
    scene: 24
    start: [1.610212909, -2.728411708, 1.56783658, -1.396884333, -1.955604978, 1.891670929]
    goal:
      poses:
        - {position: [-0.010041801, 0.10464069, 0.530524576], orientation: [0.21290258, 0.740773704, 0.572992879, -0.278578485], branch: 1}
        - {position: [-0.010041801, 0.10464069, 0.530524576], orientation: [0.174577714, 0.757561581, 0.585807963, -0.22902424], branch: 5}
        - {position: [-0.010041801, 0.10464069, 0.530524576], orientation: [0.205125972, 0.744477175, 0.575822614, -0.268524464], branch: 5}
        - {position: [-0.010041801, 0.10464069, 0.530524576], orientation: [0.195706241, 0.748758126, 0.579091888, -0.256345316], branch: 1}
        - {position: [-0.010041801, 0.10464069, 0.530524576], orientation: [0.137526913, 0.770423889, 0.595596085, -0.181104068], branch: 2}
      region: {position: [-0.010041801, 0.10464069, 0.530524576], orientation: [0.611265949, -0.001168045, 0.0015123, -0.791422951], free_axis: [0.96753627, -0.252703305, -0.003821709]}
    allowed_contacts:
      - [cutter_disc, v24_cane3_0]
      - [cutter_disc, v24_cane3_1]
      - [cutter_disc, v24_cane3_2]
      - [cutter_disc, v24_cane2_0]
      - [cutter_disc, v24_cane2_1]
      - [cutter_disc, v24_cane2_2]
      - [cutter_disc, v24_cane2_3]
  - id: "vine24_cane3_7"
    scene: 24
    start: [2.278688365, -2.471192719, 1.219260798, -0.590757517, -1.945085308, 2.481477346]
    goal:
      poses:
        - {position: [0.037618254, 0.091177452, 0.532689609], orientation: [0.392988277, -0.570455826, -0.454401675, -0.560053107], branch: 3}
        - {position: [0.037618254, 0.091177452, 0.532689609], orientation: [0.169095541, 0.779774707, 0.576478418, -0.176155439], branch: 1}
        - {position: [0.037618254, 0.091177452, 0.532689609], orientation: [0.182319743, 0.775513488, 0.572433559, -0.19405711], branch: 1}
        - {position: [0.037618254, 0.091177452, 0.532689609], orientation: [0.136607879, 0.788402093, 0.585029021, -0.13229313], branch: 1}
        - {position: [0.037618254, 0.091177452, 0.532689609], orientation: [0.444025707, -0.500132081, -0.40467498, -0.623656343], branch: 3}
      region: {position: [0.037618254, 0.091177452, 0.532689609], orientation: [0.600277356, 0.018209116, -0.024243851, -0.799216967], free_axis: [0.958620777, -0.278158664, 0.060613235]}
    allowed_contacts:
      - [cutter_disc, v24_cane3_0]
      - [cutter_disc, v24_cane3_1]
      - [cutter_disc, v24_cane3_2]
  - id: "vine24_cane4_8"
    scene: 24
    start: [1.981500983, -1.129337143, -1.073949157, -2.969973598, -4.422141946, 5.3536138]
    goal:
      poses:
        - {position: [0.062590083, 0.138110359, 0.506775441], orientation: [0.736173629, -0.079858028, 0.064158132, -0.668995379], branch: 3}
        - {position: [0.062590083, 0.138110359, 0.506775441], orientation: [0.738949654, -0.133519342, 0.004613687, -0.660382244], branch: 5}
        - {position: [0.062590083, 0.138110359, 0.506775441], orientation: [0.738542217, -0.159843214, -0.024965416, -0.654509182], branch: 5}
        - {position: [0.062590083, 0.138110359, 0.506775441], orientation: [0.738339386, -0.110410582, 0.030378091, -0.664636461], branch: 5}
        - {position: [0.062590083, 0.138110359, 0.506775441], orientation: [0.73229875, -0.048015013, 0.099027365, -0.672031756], branch: 4}
      region: {position: [0.062590083, 0.138110359, 0.506775441], orientation: [0.735753068, -0.075624694, 0.068813522, -0.669487138], free_axis: [0.974746428, 0.092135755, -0.203421736]}
    allowed_contacts:
      - [cutter_disc, v24_cane4_0]
      - [cutter_disc, v24_cane4_1]
      - [cutter_disc, v24_cane4_2]
      - [cutter_disc, v24_cane4_3]
      - [cutter_disc, v24_cane3_0]
      - [cutter_disc, v24_cane3_1]
      - [cutter_disc, v24_cane3_2]
  - id: "vine24_cane5_9"
    scene: 24
    start: [3.466311759, -0.578677083, -2.59841152, -4.419841231, -4.913486595, 2.911297544]
    goal:
      poses:
        - {position: [-0.002207381, 0.121341338, 0.565874354], orientation: [0.641710877, 0.364214411, 0.238092285, -0.631559243], branch: 7}
        - {position: [-0.002207381, 0.121341338, 0.565874354], orientation: [0.512160047, 0.567975509, 0.454062629, -0.457080995], branch: 7}
        - {position: [-0.002207381, 0.121341338, 0.565874354], orientation: [0.614818934, 0.425281244, 0.300796383, -0.592161362], branch: 7}
        - {position: [-0.002207381, 0.121341338, 0.565874354], orientation: [0.591588971, 0.466775592, 0.344243046, -0.560035501], branch: 7}
        - {position: [-0.002207381, 0.121341338, 0.565874354], orientation: [0.565920903, 0.504996874, 0.384986125, -0.525830175], branch: 2}
      region: {position: [-0.002207381, 0.121341338, 0.565874354], orientation: [0.681732331, 0.057223402, -0.061006675, -0.726804442], free_axis: [0.983990154, -0.06303843, 0.166701931]}
    allowed_contacts:
      - [cutter_disc, v24_cane5_0]
      - [cutter_disc, v24_cane5_1]
      - [cutter_disc, v24_cane5_2]
      - [cutter_disc, v24_cane4_0]
      - [cutter_disc, v24_cane4_1]
      - [cutter_disc, v24_cane4_2]
      - [cutter_disc, v24_cane4_3]
  - id: "vine24_cane5_10"
    scene: 24
    start: [4.341873013, -0.345963425, -1.323287231, -4.270836719, -1.804839338, 4.972388258]
    goal:
      poses:
        - {position: [0.051520071, 0.120685341, 0.574190624], orientation: [0.499822922, 0.570456878, 0.497226141, -0.42133379], branch: 5}
        - {position: [0.051520071, 0.120685341, 0.574190624], orientation: [0.62922188, 0.411955299, 0.318019832, -0.577266008], branch: 3}
        - {position: [0.051520071, 0.120685341, 0.574190624], orientation: [0.593197958, 0.469112786, 0.38101571, -0.531861266], branch: 2}
        - {position: [0.051520071, 0.120685341, 0.574190624], orientation: [0.582190833, 0.483959346, 0.397631263, -0.518388429], branch: 0}
        - {position: [0.051520071, 0.120685341, 0.574190624], orientation: [0.577867248, 0.489523634, 0.403888885, -0.513137237], branch: 7}
      region: {position: [0.051520071, 0.120685341, 0.574190624], orientation: [0.702967439, 0.05347252, -0.0537919, -0.707166106], free_axis: [0.988476715, -0.005886424, 0.151258498]}
    allowed_contacts:
      - [cutter_disc, v24_cane5_0]
      - [cutter_disc, v24_cane5_1]
      - [cutter_disc, v24_cane5_2]
      - [cutter_disc, v24_cane5_3]
  - id: "vine24_cane6_11"
    scene: 24
    start: [4.247624819, -0.453572168, -1.184142249, -4.43085772, -1.990558173, 4.955809097]
    goal:
      poses:
        - {position: [-0.026587102, 0.135806273, 0.551197506], orientation: [0.519750956, 0.623861412, 0.406290112, -0.419027715], branch: 7}
        - {position: [-0.026587102, 0.135806273, 0.551197506], orientation: [0.618121697, 0.468340297, 0.230517417, -0.587745399], branch: 7}
        - {position: [-0.026587102, 0.135806273, 0.551197506], orientation: [0.506205189, 0.637213151, 0.423047301, -0.398430281], branch: 7}
        - {position: [-0.026587102, 0.135806273, 0.551197506], orientation: [0.569594792, 0.561952781, 0.332828011, -0.49899535], branch: 7}
        - {position: [-0.026587102, 0.135806273, 0.551197506], orientation: [0.60721537, 0.494110046, 0.257880217, -0.566253079], branch: 7}
      region: {position: [-0.026587102, 0.135806273, 0.551197506], orientation: [0.649155603, 0.102464471, -0.117514743, -0.74450542], free_axis: [0.942517558, -0.129574576, 0.308011496]}
    allowed_contacts:
      - [cutter_disc, v24_cane6_0]
      - [cutter_disc, v24_cane6_1]
      - [cutter_disc, v24_cane5_0]
      - [cutter_disc, v24_cane5_1]
      - [cutter_disc, v24_cane5_2]
      - [cutter_disc, v24_cane5_3]
  - id: "vine24_cane6_12"
    scene: 24
    start: [4.402242879, -0.421450434, -1.222010913, -4.491171329, -1.694865525, 5.047560379]
    goal:
      poses:
        - {position: [0.073486396, 0.130792575, 0.577745848], orientation: [0.650685639, 0.453499534, 0.360047322, -0.491235481], branch: 0}
        - {position: [0.073486396, 0.130792575, 0.577745848], orientation: [0.597362822, 0.514473574, 0.442926104, -0.42695558], branch: 7}
        - {position: [0.073486396, 0.130792575, 0.577745848], orientation: [0.603854358, 0.508096625, 0.434034318, -0.434524965], branch: 5}
        - {position: [0.073486396, 0.130792575, 0.577745848], orientation: [0.707879217, 0.35031937, 0.227887887, -0.569429947], branch: 0}
        - {position: [0.073486396, 0.130792575, 0.577745848], orientation: [0.680508781, 0.407342749, 0.299889436, -0.530137727], branch: 0}
      region: {position: [0.073486396, 0.130792575, 0.577745848], orientation: [0.739399309, 0.088666999, -0.079464062, -0.662655482], free_axis: [0.965842331, 0.10605175, 0.236435228]}
    allowed_contacts:
      - [cutter_disc, v24_cane6_0]
      - [cutter_disc, v24_cane6_1]
      - [cutter_disc, v24_cane6_2]
      - [cutter_disc, v24_cane6_3]
  - id: "vine24_cane7_13"
    scene: 24
    start: [4.283706296, -0.53585279, -1.075707681, -4.581459249, -2.087987281, 4.996506177]
    goal:
      poses:
        - {position: [0.001114846, 0.167927851, 0.532025781], orientation: [0.390451722, 0.674843367, 0.509188476, -0.364501], branch: 5}
        - {position: [0.001114846, 0.167927851, 0.532025781], orientation: [0.613828277, -0.104488028, -0.186923241, -0.759839984], branch: 4}
        - {position: [0.001114846, 0.167927851, 0.532025781], orientation: [0.414639272, 0.656410281, 0.489693501, -0.396736805], branch: 5}
        - {position: [0.001114846, 0.167927851, 0.532025781], orientation: [0.541019394, 0.509541672, 0.344997777, -0.573272914], branch: 7}
        - {position: [0.001114846, 0.167927851, 0.532025781], orientation: [0.369970392, 0.688755478, 0.524258868, -0.337476577], branch: 5}
      region: {position: [0.001114846, 0.167927851, 0.532025781], orientation: [0.63884859, 0.050068155, -0.059982749, -0.765354642], free_axis: [0.971885017, -0.176549098, 0.155788092]}
    allowed_contacts:
      - [cutter_disc, v24_cane7_0]
      - [cutter_disc, v24_cane7_1]
      - [cutter_disc, v24_cane7_2]
      - [cutter_disc, v24_cane6_0]
      - [cutter_disc, v24_cane6_1]
      - [cutter_disc, v24_cane6_2]
      - [cutter_disc, v24_cane6_3]
  - id: "vine24_cane7_14"
    scene: 24
    start: [4.321142009, -0.313672435, -1.262274418, -4.458576723, -1.73768787, 4.915831479]
    goal:
      poses:
        - {position: [0.079365396, 0.155771309, 0.537619274], orientation: [0.585183897, 0.382144819, 0.342748596, -0.62773286], branch: 0}
        - {position: [0.079365396, 0.155771309, 0.537619274], orientation: [0.655562276, 0.200224858, 0.173651649, -0.707101982], branch: 3}
        - {position: [0.079365396, 0.155771309, 0.537619274], orientation: [0.581359755, 0.389059798, 0.349195688, -0.623470673], branch: 0}
        - {position: [0.079365396, 0.155771309, 0.537619274], orientation: [0.6312864, 0.280094224, 0.24777868, -0.679433906], branch: 3}
        - {position: [0.079365396, 0.155771309, 0.537619274], orientation: [0.677460335, -0.021168831, -0.031052988, -0.734598589], branch: 3}
      region: {position: [0.079365396, 0.155771309, 0.537619274], orientation: [0.678143082, 0.005744581, -0.006225211, -0.734881083], free_axis: [0.996637523, -0.080166414, 0.016940876]}
    allowed_contacts:
      - [cutter_disc, v24_cane7_0]
      - [cutter_disc, v24_cane7_1]
      - [cutter_disc, v24_cane7_2]
      - [cutter_disc, v24_cane7_3]
  - id: "vine25_cane0_0"
    scene: 25
    start: [0, -2.6, 2.6, -1.6, -1.5708, 0]
    goal:
      poses:
        - {position: [0.03791008, -0.184317103, 0.527070186], orientation: [0.37174545, -0.748593188, -0.467751348, -0.28744084], branch: 2}
        - {position: [0.03791008, -0.184317103, 0.527070186], orientation: [0.250210651, 0.593777617, 0.542568551, -0.538926841], branch: 0}
        - {position: [0.03791008, -0.184317103, 0.527070186], orientation: [0.597162344, -0.26566443, -0.019573903, -0.756595274], branch: 3}
        - {position: [0.03791008, -0.184317103, 0.527070186], orientation: [0.593785393, -0.324211097, -0.06636949, -0.733417454], branch: 3}
        - {position: [0.03791008, -0.184317103, 0.527070186], orientation: [0.175761235, 0.660231544, 0.5710464, -0.455091536], branch: 2}
      region: {position: [0.03791008, -0.184317103, 0.527070186], orientation: [0.585885919, -0.08609061, 0.117148165, -0.797246765], free_axis: [0.914020593, -0.286027995, -0.287670542]}
    allowed_contacts:
      - [cutter_disc, v25_cane0_0]
      - [cutter_disc, v25_cane0_1]
      - [cutter_disc, v25_cane0_2]
  - id: "vine25_cane0_1"
    scene: 25
    start: [0.602052898, -2.648771082, 1.727377514, -1.613873754, -1.166899297, 0.960195271]
    goal:
      poses:
        - {position: [0.077099121, -0.198897672, 0.516018041], orientation: [0.474194317, 0.256745974, 0.309760709, -0.78311529], branch: 0}
        - {position: [0.077099121, -0.198897672, 0.516018041], orientation: [0.510476083, -0.537172754, -0.245410098, -0.625006788], branch: 7}
        - {position: [0.077099121, -0.198897672, 0.516018041], orientation: [0.172018872, 0.693649938, 0.539649381, -0.4450144], branch: 7}
        - {position: [0.077099121, -0.198897672, 0.516018041], orientation: [0.563976194, -0.138811643, 0.05237174, -0.812354221], branch: 5}
        - {position: [0.077099121, -0.198897672, 0.516018041], orientation: [0.36105031, -0.749331347, -0.436411069, -0.343060614], branch: 5}
      region: {position: [0.077099121, -0.198897672, 0.516018041], orientation: [0.557373714, -0.06836104, 0.10072979, -0.821288513], free_axis: [0.90175727, -0.358376106, -0.241661731]}
    allowed_contacts:
      - [cutter_disc, v25_cane0_0]
      - [cutter_disc, v25_cane0_1]
      - [cutter_disc, v25_cane0_2]
  - id: "vine25_cane1_2"
    scene: 25
    start: [1.052870862, -2.873460377, 2.143145529, -0.047402032, 1.300932307, -1.648292062]
    goal:
      poses:
        - {position: [0.04424409, 0.010003575, 0.54711079], orientation: [0.535042292, 0.318125091, 0.41677404, -0.662439108], branch: 2}
        - {position: [0.04424409, 0.010003575, 0.54711079], orientation: [0.363531957, 0.522541713, 0.572551631, -0.516700401], branch: 5}
        - {position: [0.04424409, 0.010003575, 0.54711079], orientation: [0.573659353, 0.251009708, 0.361781427, -0.690668714], branch: 4}
        - {position: [0.04424409, 0.010003575, 0.54711079], orientation: [0.446440233, 0.437810801, 0.510550656, -0.590212545], branch: 7}
        - {position: [0.04424409, 0.010003575, 0.54711079], orientation: [0.49567256, 0.376029284, 0.462903411, -0.631372413], branch: 5}
      region: {position: [0.04424409, 0.010003575, 0.54711079], orientation: [0.6736744, -0.072144668, 0.07831767, -0.731316821], free_axis: [0.974038436, -0.080058291, -0.211754092]}
    allowed_contacts:
      - [cutter_disc, v25_cane1_0]
      - [cutter_disc, v25_cane1_1]
      - [cutter_disc, v25_cane1_2]
      - [cutter_disc, v25_cane0_0]
      - [cutter_disc, v25_cane0_1]
      - [cutter_disc, v25_cane0_2]
  - id: "vine25_cane1_3"
    scene: 25
    start: [4.007099083, -2.268426944, 2.355440308, -2.394665274, 2.168435883, -4.428398737]
    goal:
      poses:
        - {position: [0.087587985, 0.008082651, 0.539166019], orientation: [0.160363474, 0.660686599, 0.676294127, -0.283554276], branch: 6}
        - {position: [0.087587985, 0.008082651, 0.539166019], orientation: [0.550617837, 0.33442423, 0.424158211, -0.636451289], branch: 5}
        - {position: [0.087587985, 0.008082651, 0.539166019], orientation: [0.496627769, 0.407301853, 0.486262326, -0.592465197], branch: 2}
        - {position: [0.087587985, 0.008082651, 0.539166019], orientation: [0.624697619, -0.421475613, -0.304701618, -0.582467267], branch: 5}
        - {position: [0.087587985, 0.008082651, 0.539166019], orientation: [0.382334329, -0.659411849, -0.58044005, -0.286506234], branch: 2}
      region: {position: [0.087587985, 0.008082651, 0.539166019], orientation: [0.692281095, -0.059852935, 0.061944139, -0.716468726], free_axis: [0.984580431, -0.033819619, -0.171632187]}
    allowed_contacts:
      - [cutter_disc, v25_cane1_0]
      - [cutter_disc, v25_cane1_1]
      - [cutter_disc, v25_cane1_2]
  - id: "vine25_cane2_4"
    scene: 25
    start: [3.110049534, -2.108636862, 1.220404046, -0.508012633, 4.068748008, -3.138153276]
    goal:
      poses:
        - {position: [0.031403966, 0.030767282, 0.547095512], orientation: [0.626345415, 0.093371902, 0.191530785, -0.749859365], branch: 5}
        - {position: [0.031403966, 0.030767282, 0.547095512], orientation: [0.473957973, 0.419706707, 0.452058028, -0.628373822], branch: 4}
        - {position: [0.031403966, 0.030767282, 0.547095512], orientation: [0.518591141, 0.351763631, 0.400069805, -0.668782272], branch: 4}
        - {position: [0.031403966, 0.030767282, 0.547095512], orientation: [0.387430896, 0.52330174, 0.528100294, -0.545126287], branch: 7}
        - {position: [0.031403966, 0.030767282, 0.547095512], orientation: [0.264432233, 0.62854382, 0.599223009, -0.419452078], branch: 5}
      region: {position: [0.031403966, 0.030767282, 0.547095512], orientation: [0.651778757, -0.055899365, 0.06463027, -0.753579883], free_axis: [0.975109138, -0.142014759, -0.170276181]}
    allowed_contacts:
      - [cutter_disc, v25_cane2_0]
      - [cutter_disc, v25_cane2_1]
      - [cutter_disc, v25_cane1_0]
      - [cutter_disc, v25_cane1_1]
      - [cutter_disc, v25_cane1_2]
  - id: "vine25_cane2_5"
    scene: 25
    start: [4.062380274, -2.070975678, 2.208895491, -2.756551607, 2.094880151, -4.621507991]
    goal:
      poses:
        - {position: [0.118905614, 0.023789196, 0.528893695], orientation: [0.545757964, -0.578292761, -0.347429368, -0.497009618], branch: 3}
        - {position: [0.118905614, 0.023789196, 0.528893695], orientation: [0.270865993, -0.755269783, -0.587529178, -0.104922035], branch: 5}
        - {position: [0.118905614, 0.023789196, 0.528893695], orientation: [0.606118531, 0.048219693, 0.226228311, -0.760996675], branch: 2}
        - {position: [0.118905614, 0.023789196, 0.528893695], orientation: [0.601883732, -0.473186575, -0.237265452, -0.597942759], branch: 5}
        - {position: [0.118905614, 0.023789196, 0.528893695], orientation: [0.538782874, 0.220031318, 0.358150717, -0.730087185], branch: 5}
      region: {position: [0.118905614, 0.023789196, 0.528893695], orientation: [0.637458382, -0.093054877, 0.11047956, -0.756823538], free_axis: [0.944325693, -0.162882157, -0.285864285]}
    allowed_contacts:
      - [cutter_disc, v25_cane2_0]
      - [cutter_disc, v25_cane2_1]
      - [cutter_disc, v25_cane2_2]
      - [cutter_disc, v25_cane2_3]
  - id: "vine25_cane3_6"
    scene: 25
    start: [1.730469089, -2.972100045, 2.599469211, -3.891376699, 4.847054213, -5.128427358]
    goal:
      poses:
        - {position: [0.041766339, 0.29541224, 0.571819382], orientation: [0.099675945, -0.760233064, -0.584485476, -0.26549411], branch: 7}
        - {position: [0.041766339, 0.29541224, 0.571819382], orientation: [0.555970032, -0.150373207, -0.206048268, -0.791093757], branch: 3}
        - {position: [0.041766339, 0.29541224, 0.571819382], orientation: [0.165786209, -0.724931326, -0.569274537, -0.350593791], branch: 5}
        - {position: [0.041766339, 0.29541224, 0.571819382], orientation: [0.491347199, -0.333466973, -0.33186819, -0.732967402], branch: 2}
        - {position: [0.041766339, 0.29541224, 0.571819382], orientation: [0.501607952, -0.310093775, -0.316145581, -0.743157645], branch: 6}
      region: {position: [0.041766339, 0.29541224, 0.571819382], orientation: [0.589433879, 0.047100182, -0.064236031, -0.803879971], free_axis: [0.941617121, -0.296882869, 0.158801004]}
    allowed_contacts:
      - [cutter_disc, v25_cane3_0]
      - [cutter_disc, v25_cane3_1]
      - [cutter_disc, v25_cane3_2]
      - [cutter_disc, v25_cane2_0]
      - [cutter_disc, v25_cane2_1]
      - [cutter_disc, v25_cane2_2]
      - [cutter_disc, v25_cane2_3]
  - id: "vine25_cane3_7"
    scene: 25
    start: [2.357035698, -2.606577552, 2.172906386, -4.968825725, 5.475490623, -5.601880101]
    goal:
      poses:
        - {position: [0.115409317, 0.278964693, 0.587490808], orientation: [0.16126177, -0.738310821, -0.561903437, -0.336387129], branch: 1}
        - {position: [0.115409317, 0.278964693, 0.587490808], orientation: [0.536231472, -0.209796826, -0.232801718, -0.783737495], branch: 1}
        - {position: [0.115409317, 0.278964693, 0.587490808], orientation: [0.509064683, -0.290293329, -0.287391684, -0.757620586], branch: 6}
        - {position: [0.115409317, 0.278964693, 0.587490808], orientation: [0.552067974, -0.150896048, -0.192254474, -0.797175985], branch: 1}
        - {position: [0.115409317, 0.278964693, 0.587490808], orientation: [0.152115843, -0.743676007, -0.56444805, -0.324353458], branch: 1}
      region: {position: [0.115409317, 0.278964693, 0.587490808], orientation: [0.581803904, 0.040901697, -0.056965325, -0.81030008], free_axis: [0.938211544, -0.316518337, 0.139911549]}
    allowed_contacts:
      - [cutter_disc, v25_cane3_0]
      - [cutter_disc, v25_cane3_1]
      - [cutter_disc, v25_cane3_2]
      - [cutter_disc, v25_cane3_3]
  - id: "vine25_cane4_8"
    scene: 25
    start: [3.430496954, -1.94510835, 2.264800851, -4.54906158, 5.431574841, -0.861105243]
    goal:
      poses:
        - {position: [0.040827096, 0.331262036, 0.571436448], orientation: [0.729512919, -0.221700084, -0.183513556, -0.62046978], branch: 3}
        - {position: [0.040827096, 0.331262036, 0.571436448], orientation: [0.709363692, -0.278254182, -0.250338724, -0.597250605], branch: 4}
        - {position: [0.040827096, 0.331262036, 0.571436448], orientation: [0.683216894, -0.332215091, -0.314771347, -0.569005104], branch: 4}
        - {position: [0.040827096, 0.331262036, 0.571436448], orientation: [0.522444987, -0.516032954, -0.541218589, -0.409687278], branch: 1}
        - {position: [0.040827096, 0.331262036, 0.571436448], orientation: [0.651805351, -0.382519905, -0.375521117, -0.536481311], branch: 6}
      region: {position: [0.040827096, 0.331262036, 0.571436448], orientation: [0.751578315, -0.036059713, 0.031565189, -0.657900731], free_axis: [0.986651383, 0.13173265, -0.095736919]}
    allowed_contacts:
      - [cutter_disc, v25_cane4_0]
      - [cutter_disc, v25_cane4_1]
      - [cutter_disc, v25_cane4_2]
      - [cutter_disc, v25_cane3_0]
      - [cutter_disc, v25_cane3_1]
      - [cutter_disc, v25_cane3_2]
      - [cutter_disc, v25_cane3_3]
  - id: "vine25_cane4_9"
    scene: 25
    start: [3.604736411, -2.04619483, 2.276452064, -4.279829078, 5.713255434, -0.641650179]
    goal:
      poses:
        - {position: [0.111587887, 0.340205481, 0.565422979], orientation: [0.516437643, -0.515546192, -0.543125128, -0.415354522], branch: 0}
        - {position: [0.111587887, 0.340205481, 0.565422979], orientation: [0.693530038, -0.300314699, -0.284092996, -0.59001554], branch: 1}
        - {position: [0.111587887, 0.340205481, 0.565422979], orientation: [0.653492577, -0.370348866, -0.366933503, -0.548770419], branch: 3}
        - {position: [0.111587887, 0.340205481, 0.565422979], orientation: [0.502492615, -0.525917593, -0.55605208, -0.402141693], branch: 0}
        - {position: [0.111587887, 0.340205481, 0.565422979], orientation: [0.556050983, -0.48264205, -0.502493829, -0.453170947], branch: 4}
      region: {position: [0.111587887, 0.340205481, 0.565422979], orientation: [0.748977522, -0.030502421, 0.026933539, -0.661344735], free_axis: [0.989021605, 0.123385488, -0.081315964]}
    allowed_contacts:
      - [cutter_disc, v25_cane4_0]
      - [cutter_disc, v25_cane4_1]
      - [cutter_disc, v25_cane4_2]
      - [cutter_disc, v25_cane4_3]
  - id: "vine25_cane5_10"
    scene: 25
    start: [1.336382893, -2.883805682, 2.127800269, -2.570440805, 1.937740992, -1.555147017]
    goal:
      poses:
        - {position: [0.036062463, 0.402023344, 0.559667328], orientation: [0.634766527, -0.306828196, -0.148673296, -0.693414858], branch: 5}
        - {position: [0.036062463, 0.402023344, 0.559667328], orientation: [0.536483347, -0.539077486, -0.37042936, -0.533257134], branch: 1}
        - {position: [0.036062463, 0.402023344, 0.559667328], orientation: [0.617085681, -0.373479683, -0.210327258, -0.659909565], branch: 5}
        - {position: [0.036062463, 0.402023344, 0.559667328], orientation: [0.605737741, -0.40616675, -0.241068624, -0.640309518], branch: 5}
        - {position: [0.036062463, 0.402023344, 0.559667328], orientation: [0.611983127, -0.388853851, -0.224741951, -0.650968809], branch: 5}
      region: {position: [0.036062463, 0.402023344, 0.559667328], orientation: [0.648188356, -0.059928651, 0.069886674, -0.755894347], free_axis: [0.971547401, -0.149935415, -0.183343991]}
    allowed_contacts:
      - [cutter_disc, v25_cane5_0]
      - [cutter_disc, v25_cane5_1]
      - [cutter_disc, v25_cane5_2]
      - [cutter_disc, v25_cane4_0]
      - [cutter_disc, v25_cane4_1]
      - [cutter_disc, v25_cane4_2]
      - [cutter_disc, v25_cane4_3]
  - id: "vine25_cane5_11"
    scene: 25
    start: [2.230393711, -1.060133727, -2.257775459, 0.391479414, 0.74247773, -1.544087968]
    goal:
      poses:
        - {position: [0.120433868, 0.385101221, 0.549995131], orientation: [0.33773298, 0.639497581, 0.476969363, -0.499479234], branch: 2}
        - {position: [0.120433868, 0.385101221, 0.549995131], orientation: [0.392545142, -0.626075258, -0.432979966, -0.516203867], branch: 1}
        - {position: [0.120433868, 0.385101221, 0.549995131], orientation: [0.554873303, -0.290676493, -0.183518274, -0.757590811], branch: 4}
        - {position: [0.120433868, 0.385101221, 0.549995131], orientation: [0.359471472, 0.615666381, 0.460807552, -0.528575036], branch: 2}
        - {position: [0.120433868, 0.385101221, 0.549995131], orientation: [0.414401012, -0.598555864, -0.412110593, -0.547875478], branch: 0}
      region: {position: [0.120433868, 0.385101221, 0.549995131], orientation: [0.584154886, -0.013007905, 0.018066771, -0.811336832], free_axis: [0.947422728, -0.316873322, -0.044513736]}
    allowed_contacts:
      - [cutter_disc, v25_cane5_0]
      - [cutter_disc, v25_cane5_1]
      - [cutter_disc, v25_cane5_2]
      - [cutter_disc, v25_cane5_3]
  - id: "vine25_cane6_12"
    scene: 25
    start: [1.966691801, -0.873128276, -2.18236076, -0.295466634, 0.870209148, -1.389565151]
    goal:
      poses:
        - {position: [0.049182632, 0.462632762, 0.573362266], orientation: [0.582895116, -0.413838975, -0.403854628, -0.570852018], branch: 5}
        - {position: [0.049182632, 0.462632762, 0.573362266], orientation: [0.488973312, 0.500146121, 0.513585802, -0.496979458], branch: 4}
        - {position: [0.049182632, 0.462632762, 0.573362266], orientation: [0.601672389, -0.385860238, -0.375307357, -0.590124225], branch: 5}
        - {position: [0.049182632, 0.462632762, 0.573362266], orientation: [0.605660751, 0.353777712, 0.368836456, -0.609898397], branch: 3}
        - {position: [0.049182632, 0.462632762, 0.573362266], orientation: [0.536110248, 0.450019572, 0.46416708, -0.542786431], branch: 3}
      region: {position: [0.049182632, 0.462632762, 0.573362266], orientation: [0.709089929, -0.007576419, 0.007533116, -0.705037107], free_axis: [0.999755277, 0.005730552, -0.021366977]}
    allowed_contacts:
      - [cutter_disc, v25_cane6_0]
      - [cutter_disc, v25_cane6_1]
      - [cutter_disc, v25_cane6_2]
      - [cutter_disc, v25_cane5_0]
      - [cutter_disc, v25_cane5_1]
      - [cutter_disc, v25_cane5_2]
      - [cutter_disc, v25_cane5_3]
  - id: "vine25_cane6_13"
    scene: 25
    start: [1.663263927, -2.16080342, -1.030297064, -0.449601312, -1.636778613, 1.510545489]
    goal:
      poses:
        - {position: [0.119259482, 0.458185636, 0.568853929], orientation: [0.520423961, -0.536683453, -0.419325654, -0.515068703], branch: 5}
        - {position: [0.119259482, 0.458185636, 0.568853929], orientation: [0.501171699, 0.417063641, 0.442156116, -0.615940595], branch: 3}
        - {position: [0.119259482, 0.458185636, 0.568853929], orientation: [0.592648678, -0.42506154, -0.308937934, -0.610448675], branch: 5}
        - {position: [0.119259482, 0.458185636, 0.568853929], orientation: [0.618162623, -0.368104697, -0.254067067, -0.646392937], branch: 4}
        - {position: [0.119259482, 0.458185636, 0.568853929], orientation: [0.531605169, 0.371794243, 0.405056844, -0.644277842], branch: 2}
      region: {position: [0.119259482, 0.458185636, 0.568853929], orientation: [0.666667669, -0.042384969, 0.047215699, -0.742649589], free_axis: [0.986198468, -0.106649794, -0.126642816]}
    allowed_contacts:
      - [cutter_disc, v25_cane6_0]
      - [cutter_disc, v25_cane6_1]
      - [cutter_disc, v25_cane6_2]
      - [cutter_disc, v25_cane6_3]
  - id: "vine25_cane7_14"
    scene: 25
    start: [1.523342691, -2.28103196, -0.730895837, -0.39392206, -1.59563237, 1.432503431]
    goal:
      poses:
        - {position: [0.026979673, 0.499086657, 0.543675676], orientation: [0.711139346, -0.343059966, -0.358741017, -0.497891126], branch: 5}
        - {position: [0.026979673, 0.499086657, 0.543675676], orientation: [0.576517893, -0.472724144, -0.549582938, -0.376984877], branch: 1}
        - {position: [0.026979673, 0.499086657, 0.543675676], orientation: [0.685898342, -0.375188642, -0.404916968, -0.474151027], branch: 5}
        - {position: [0.026979673, 0.499086657, 0.543675676], orientation: [0.71594535, -0.336267148, -0.349050917, -0.502503849], branch: 2}
        - {position: [0.026979673, 0.499086657, 0.543675676], orientation: [0.559625618, -0.483913875, -0.566774607, -0.362509413], branch: 6}
      region: {position: [0.026979673, 0.499086657, 0.543675676], orientation: [0.795519513, -0.052210709, 0.039534673, -0.602378415], free_axis: [0.954279301, 0.268828573, -0.130698943]}
    allowed_contacts:
      - [cutter_disc, v25_cane7_0]
      - [cutter_disc, v25_cane7_1]
      - [cutter_disc, v25_cane6_0]
      - [cutter_disc, v25_cane6_1]
      - [cutter_disc, v25_cane6_2]
      - [cutter_disc, v25_cane6_3]
  - id: "vine25_cane7_15"
    scene: 25
    start: [1.74513127, -3.099774624, 1.933148915, 1.725504188, -1.585830734, 1.734961618]
    goal:
      poses:
        - {position: [0.118790247, 0.516677006, 0.530070594], orientation: [0.785982304, -0.100202129, -0.031753684, -0.609247942], branch: 1}
        - {position: [0.118790247, 0.516677006, 0.530070594], orientation: [0.696834044, 0.217408852, 0.364964101, -0.577890052], branch: 4}
        - {position: [0.118790247, 0.516677006, 0.530070594], orientation: [0.713248015, -0.326916988, -0.331743497, -0.523783165], branch: 3}
        - {position: [0.118790247, 0.516677006, 0.530070594], orientation: [0.736546253, 0.144432234, 0.276181275, -0.600302299], branch: 4}
        - {position: [0.118790247, 0.516677006, 0.530070594], orientation: [0.675344807, 0.249370375, 0.403343366, -0.564834433], branch: 3}
      region: {position: [0.118790247, 0.516677006, 0.530070594], orientation: [0.785766565, -0.046849313, 0.036706731, -0.615653038], free_axis: [0.964079775, 0.237552958, -0.118822467]}
    allowed_contacts:
      - [cutter_disc, v25_cane7_0]
      - [cutter_disc, v25_cane7_1]
      - [cutter_disc, v25_cane7_2]
      - [cutter_disc, v25_cane7_3]
  - id: "vine26_cane0_0"
    scene: 26
    start: [0, -2.6, 2.6, -1.6, -1.5708, 0]
    goal:
      poses:
        - {position: [-0.006502903, -0.310477802, 0.535737671], orientation: [0.371882734, -0.647038896, -0.528492455, -0.404647531], branch: 2}
        - {position: [-0.006502903, -0.310477802, 0.535737671], orientation: [0.634144815, 0.105976213, 0.124343864, -0.755756575], branch: 5}
        - {position: [-0.006502903, -0.310477802, 0.535737671], orientation: [0.635477071, 0.097638158, 0.117345366, -0.756878952], branch: 5}
        - {position: [-0.006502903, -0.310477802, 0.535737671], orientation: [0.046738222, -0.763025936, -0.644528185, -0.013797766], branch: 3}
        - {position: [-0.006502903, -0.310477802, 0.535737671], orientation: [0.645024938, 0.004985462, 0.039292127, -0.763134394], branch: 4}
      region: {position: [-0.006502903, -0.310477802, 0.535737671], orientation: [0.64589729, -0.017302708, 0.020438511, -0.762954503], free_axis: [0.984873209, -0.164797915, -0.053538853]}
    allowed_contacts:
      - [cutter_disc, v26_cane0_0]
      - [cutter_disc, v26_cane0_1]
      - [cutter_disc, v26_cane0_2]
  - id: "vine26_cane0_1"
    scene: 26
    start: [-1.44119738, -3.04737715, 1.119908265, -0.793224667, -1.820323323, -1.40236143]
    goal:
      poses:
        - {position: [0.073610127, -0.31469527, 0.537456036], orientation: [0.30794358, -0.636331971, -0.593295986, -0.385035384], branch: 5}
        - {position: [0.073610127, -0.31469527, 0.537456036], orientation: [0.650493577, 0.218171634, 0.153907383, -0.711035697], branch: 2}
        - {position: [0.073610127, -0.31469527, 0.537456036], orientation: [0.656621352, 0.186756251, 0.125210927, -0.719925501], branch: 3}
        - {position: [0.073610127, -0.31469527, 0.537456036], orientation: [0.521300045, -0.426660879, -0.418420409, -0.609205318], branch: 7}
        - {position: [0.073610127, -0.31469527, 0.537456036], orientation: [0.194726582, -0.695819363, -0.639461441, -0.262690005], branch: 2}
      region: {position: [0.073610127, -0.31469527, 0.537456036], orientation: [0.668015622, 0.02172384, -0.024176543, -0.743437085], free_axis: [0.992204758, -0.106341248, 0.064971206]}
    allowed_contacts:
      - [cutter_disc, v26_cane0_0]
      - [cutter_disc, v26_cane0_1]
      - [cutter_disc, v26_cane0_2]
      - [cutter_disc, v26_cane0_3]
  - id: "vine26_cane1_2"
    scene: 26
    start: [-1.251824768, -2.673688541, 0.642008122, -0.140809221, -1.876521409, -1.262989875]
    goal:
      poses:
        - {position: [-0.010843137, -0.009738652, 0.529503479], orientation: [0.528328668, -0.347390639, -0.18042848, -0.753414976], branch: 5}
        - {position: [-0.010843137, -0.009738652, 0.529503479], orientation: [0.511836584, -0.407734233, -0.222954993, -0.722542163], branch: 5}
        - {position: [-0.010843137, -0.009738652, 0.529503479], orientation: [0.480468583, -0.493646904, -0.284315948, -0.666803657], branch: 3}
        - {position: [-0.010843137, -0.009738652, 0.529503479], orientation: [0.118153121, -0.824605434, -0.545642243, -0.091325024], branch: 5}
        - {position: [-0.010843137, -0.009738652, 0.529503479], orientation: [0.538764182, -0.29861218, -0.146351544, -0.774044668], branch: 4}
      region: {position: [-0.010843137, -0.009738652, 0.529503479], orientation: [0.556884758, -0.02656744, 0.039559884, -0.829221655], free_axis: [0.921459791, -0.376628764, -0.095197829]}
    allowed_contacts:
      - [cutter_disc, v26_cane1_0]
      - [cutter_disc, v26_cane1_1]
      - [cutter_disc, v26_cane1_2]
      - [cutter_disc, v26_cane0_0]
      - [cutter_disc, v26_cane0_1]
      - [cutter_disc, v26_cane0_2]
      - [cutter_disc, v26_cane0_3]
  - id: "vine26_cane1_3"
    scene: 26
    start: [-1.491008306, -0.989013423, -2.469432517, -0.087497504, -2.039718806, -1.659990575]
    goal:
      poses:
        - {position: [0.033871793, -0.034037257, 0.524704946], orientation: [0.093972512, -0.857551965, -0.501253931, -0.067218239], branch: 6}
        - {position: [0.033871793, -0.034037257, 0.524704946], orientation: [0.447789607, -0.490045894, -0.24407131, -0.706943198], branch: 4}
        - {position: [0.033871793, -0.034037257, 0.524704946], orientation: [0.082697426, -0.858844716, -0.503236994, -0.047952241], branch: 5}
        - {position: [0.033871793, -0.034037257, 0.524704946], orientation: [0.463838908, -0.439138967, -0.211990103, -0.739642232], branch: 0}
        - {position: [0.033871793, -0.034037257, 0.524704946], orientation: [0.487995996, -0.33642147, -0.148142649, -0.791665496], branch: 7}
      region: {position: [0.033871793, -0.034037257, 0.524704946], orientation: [0.508383097, -0.023892214, 0.040409943, -0.859850467], free_axis: [0.87233592, -0.479827327, -0.093785812]}
    allowed_contacts:
      - [cutter_disc, v26_cane1_0]
      - [cutter_disc, v26_cane1_1]
      - [cutter_disc, v26_cane1_2]
      - [cutter_disc, v26_cane1_3]
  - id: "vine26_cane2_4"
    scene: 26
    start: [0.444928741, -0.751648772, -1.288685036, -2.589604941, -4.539371711, -2.178756855]
    goal:
      poses:
        - {position: [-0.014039074, 0.032036413, 0.537345228], orientation: [0.617236445, 0.26256005, 0.371271386, -0.642058369], branch: 7}
        - {position: [-0.014039074, 0.032036413, 0.537345228], orientation: [0.652051215, -0.387170316, -0.306026934, -0.5755657], branch: 2}
        - {position: [-0.014039074, 0.032036413, 0.537345228], orientation: [0.675269149, 0.139241895, 0.250668801, -0.679550162], branch: 5}
        - {position: [-0.014039074, 0.032036413, 0.537345228], orientation: [0.634540384, 0.231065854, 0.340854474, -0.654052979], branch: 5}
        - {position: [-0.014039074, 0.032036413, 0.537345228], orientation: [0.659936777, 0.17762534, 0.288629039, -0.670541548], branch: 2}
      region: {position: [-0.014039074, 0.032036413, 0.537345228], orientation: [0.718335303, -0.055143729, 0.053081672, -0.691473714], free_axis: [0.987565718, 0.037646543, -0.152632537]}
    allowed_contacts:
      - [cutter_disc, v26_cane2_0]
      - [cutter_disc, v26_cane2_1]
      - [cutter_disc, v26_cane2_2]
      - [cutter_disc, v26_cane1_0]
      - [cutter_disc, v26_cane1_1]
      - [cutter_disc, v26_cane1_2]
      - [cutter_disc, v26_cane1_3]
  - id: "vine26_cane2_5"
    scene: 26
    start: [-1.888198289, -0.14681506, -1.805300422, -3.649624954, -1.944502387, -1.472500801]
    goal:
      poses:
        - {position: [0.042269415, 0.031233054, 0.526046541], orientation: [0.500466764, -0.593813477, -0.48734753, -0.399263019], branch: 5}
        - {position: [0.042269415, 0.031233054, 0.526046541], orientation: [0.672671273, 0.047420596, 0.188382469, -0.713986478], branch: 5}
        - {position: [0.042269415, 0.031233054, 0.526046541], orientation: [0.090399832, 0.675425455, 0.692677751, -0.236274963], branch: 1}
        - {position: [0.042269415, 0.031233054, 0.526046541], orientation: [0.545554775, 0.322679606, 0.436284981, -0.638673058], branch: 4}
        - {position: [0.042269415, 0.031233054, 0.526046541], orientation: [0.669225386, 0.060072583, 0.200279752, -0.713033441], branch: 4}
      region: {position: [0.042269415, 0.031233054, 0.526046541], orientation: [0.694639074, -0.072039349, 0.073831924, -0.711923968], free_axis: [0.978422804, -0.024050807, -0.205208126]}
    allowed_contacts:
      - [cutter_disc, v26_cane2_0]
      - [cutter_disc, v26_cane2_1]
      - [cutter_disc, v26_cane2_2]
      - [cutter_disc, v26_cane2_3]
  - id: "vine26_cane3_6"
    scene: 26
    start: [-4.456921585, -1.002100689, -1.129189374, -2.99768492, -4.406422387, -1.405703209]
    goal:
      poses:
        - {position: [0.062574011, 0.217730878, 0.581047723], orientation: [0.613263617, 0.299109612, 0.137833345, -0.717943692], branch: 0}
        - {position: [0.062574011, 0.217730878, 0.581047723], orientation: [0.592666057, -0.128452504, -0.209373446, -0.767078653], branch: 2}
        - {position: [0.062574011, 0.217730878, 0.581047723], orientation: [0.283216403, 0.744445789, 0.561140592, -0.225189193], branch: 5}
        - {position: [0.062574011, 0.217730878, 0.581047723], orientation: [0.448763738, 0.632342794, 0.440115215, -0.452827005], branch: 2}
        - {position: [0.062574011, 0.217730878, 0.581047723], orientation: [0.42196094, 0.658006324, 0.465874726, -0.414653328], branch: 2}
      region: {position: [0.062574011, 0.217730878, 0.581047723], orientation: [0.625084988, 0.053187275, -0.066023124, -0.775938669], free_axis: [0.963032048, -0.20981941, 0.168952924]}
    allowed_contacts:
      - [cutter_disc, v26_cane3_0]
      - [cutter_disc, v26_cane3_1]
      - [cutter_disc, v26_cane3_2]
      - [cutter_disc, v26_cane3_3]
      - [cutter_disc, v26_cane2_0]
      - [cutter_disc, v26_cane2_1]
      - [cutter_disc, v26_cane2_2]
      - [cutter_disc, v26_cane2_3]
  - id: "vine26_cane4_7"
    scene: 26
    start: [-2.056525481, -0.590621723, -0.869150754, -2.566406974, -4.40829335, 1.473414048]
    goal:
      poses:
        - {position: [0.054453881, 0.211126012, 0.546157658], orientation: [0.588459061, -0.033831665, 0.050490045, -0.806239485], branch: 4}
        - {position: [0.054453881, 0.211126012, 0.546157658], orientation: [0.053067679, -0.806379968, -0.58823221, 0.030299097], branch: 7}
        - {position: [0.054453881, 0.211126012, 0.546157658], orientation: [0.077392718, -0.806942909, -0.585528546, -0.003135436], branch: 7}
        - {position: [0.054453881, 0.211126012, 0.546157658], orientation: [0.586448028, -0.196883806, -0.070085813, -0.78256211], branch: 4}
        - {position: [0.054453881, 0.211126012, 0.546157658], orientation: [0.587238893, -0.187577664, -0.0631173, -0.784844767], branch: 3}
      region: {position: [0.054453881, 0.211126012, 0.546157658], orientation: [0.588581143, -0.035809269, 0.049046403, -0.80615407], free_axis: [0.945461536, -0.302333378, -0.121231235]}
    allowed_contacts:
      - [cutter_disc, v26_cane4_0]
      - [cutter_disc, v26_cane4_1]
      - [cutter_disc, v26_cane4_2]
      - [cutter_disc, v26_cane4_3]
      - [cutter_disc, v26_cane3_0]
      - [cutter_disc, v26_cane3_1]
      - [cutter_disc, v26_cane3_2]
      - [cutter_disc, v26_cane3_3]
  - id: "vine27_cane0_0"
    scene: 27
    start: [0, -2.2, 2.4, -1.8, -1.5708, 0]
    goal:
      poses:
        - {position: [0.056570448, -0.380469144, 0.585440861], orientation: [0.488396186, 0.576686963, 0.351898974, -0.552329996], branch: 2}
        - {position: [0.056570448, -0.380469144, 0.585440861], orientation: [0.414031223, -0.470278268, -0.436968956, -0.645348455], branch: 4}
        - {position: [0.056570448, -0.380469144, 0.585440861], orientation: [0.535730971, -0.229041268, -0.274510562, -0.764968218], branch: 6}
        - {position: [0.056570448, -0.380469144, 0.585440861], orientation: [0.410131204, 0.673582864, 0.440631498, -0.428861753], branch: 0}
        - {position: [0.056570448, -0.380469144, 0.585440861], orientation: [0.471221443, -0.375124571, -0.374585202, -0.704923991], branch: 3}
      region: {position: [0.056570448, -0.380469144, 0.585440861], orientation: [0.597872434, 0.052590495, -0.070087619, -0.796787624], free_axis: [0.945382828, -0.275272556, 0.174574708]}
    allowed_contacts:
      - [cutter_disc, v27_cane0_0]
      - [cutter_disc, v27_cane0_1]
      - [cutter_disc, v27_cane0_2]
  - id: "vine27_cane0_1"
    scene: 27
    start: [-0.537575076, -2.557969548, 1.670454438, -3.048173361, 0.427556777, 2.501547183]
    goal:
      poses:
        - {position: [0.133796807, -0.398026537, 0.6058572], orientation: [0.456826306, -0.31703281, -0.386596511, -0.735760192], branch: 6}
        - {position: [0.133796807, -0.398026537, 0.6058572], orientation: [0.283513753, -0.564454514, -0.527036136, -0.568545482], branch: 4}
        - {position: [0.133796807, -0.398026537, 0.6058572], orientation: [0.383085334, -0.439497773, -0.459774688, -0.669846677], branch: 4}
        - {position: [0.133796807, -0.398026537, 0.6058572], orientation: [0.498284636, -0.230246312, -0.331450687, -0.767358781], branch: 6}
        - {position: [0.133796807, -0.398026537, 0.6058572], orientation: [0.418772828, 0.710775324, 0.427523631, -0.36966377], branch: 0}
      region: {position: [0.133796807, -0.398026537, 0.6058572], orientation: [0.587592963, 0.083700434, -0.113497342, -0.796772929], free_axis: [0.917356779, -0.283705727, 0.279226791]}
    allowed_contacts:
      - [cutter_disc, v27_cane0_0]
      - [cutter_disc, v27_cane0_1]
      - [cutter_disc, v27_cane0_2]
      - [cutter_disc, v27_cane0_3]
