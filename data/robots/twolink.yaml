# Two-link planar arm (Spong & Vidyasagar; Corke's mdl_twolink), ../shared/reference/README.md: a1 = a2 = 1 m,
# m1 = m2 = 1 kg with the centre of mass at mid-link (x = -0.5 in each DH link frame, whose origin is the link's far
# end), no inertia about the COM, no friction. The arm moves in the x-y plane; gravity acts in that plane along -y.
name: twolink
gravity: [0, -9.81, 0]
convention: standard
joints:
  - {type: revolute, d: 0, a: 1, alpha: 0, mass: 1, com: [-0.5, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}
  - {type: revolute, d: 0, a: 1, alpha: 0, mass: 1, com: [-0.5, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}
