# PUMA 560, standard DH: Corke & Armstrong-Helouvry 1994 as in Corke's Robotics Toolbox mdl_puma560
# (../shared/reference/README.md). Inertia about the COM in the link frame (Ixx Iyy Izz Ixy Iyz Ixz).
# Motor-side data reflected to the joints with the gear ratio G: armature = Jm G^2, viscous = B G^2,
# coulomb = |G| (|Tc+| + |Tc-|) / 2 (the model's Coulomb friction is symmetric).
# Joint limits from the reference in degrees (here radians). No velocity or torque ratings are published there.
name: puma560
gravity: [0, 0, -9.81]
convention: standard
joints:
  - {type: revolute, d: 0, a: 0, alpha: 1.5707963267948966, mass: 0, com: [0, 0, 0],
     inertia: [0, 0.35, 0, 0, 0, 0], armature: 0.78403, friction: {viscous: 5.80182, coulomb: 25.98361},
     limits: {position: [-2.792526803190927, 2.792526803190927]}}
  - {type: revolute, d: 0, a: 0.4318, alpha: 0, mass: 17.4, com: [-0.3638, 0.006, 0.2275],
     inertia: [0.13, 0.524, 0.539, 0, 0, 0], armature: 2.32481, friction: {viscous: 9.49687, coulomb: 10.61978},
     limits: {position: [-0.7853981633974483, 3.9269908169872414]}}
  - {type: revolute, d: 0.15005, a: 0.0203, alpha: -1.5707963267948966, mass: 4.8, com: [-0.0203, -0.0141, 0.070],
     inertia: [0.066, 0.086, 0.0125, 0, 0, 0], armature: 0.57687, friction: {viscous: 3.98043, coulomb: 6.3642},
     limits: {position: [-3.9269908169872414, 0.7853981633974483]}}
  - {type: revolute, d: 0.4318, a: 0, alpha: 1.5707963267948966, mass: 0.82, com: [0, 0.019, 0],
     inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0], armature: 0.19079, friction: {viscous: 0.41165, coulomb: 1.06831},
     limits: {position: [-1.9198621771937625, 2.9670597283903604]}}
  - {type: revolute, d: 0, a: 0, alpha: -1.5707963267948966, mass: 0.34, com: [0, 0, 0],
     inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0], armature: 0.17071, friction: {viscous: 0.42728, coulomb: 0.85445},
     limits: {position: [-1.7453292519943295, 1.7453292519943295]}}
  - {type: revolute, d: 0, a: 0, alpha: 0, mass: 0.09, com: [0, 0, 0.032],
     inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0], armature: 0.19406, friction: {viscous: 0.21582, coulomb: 0.55444},
     limits: {position: [-4.642575810304916, 4.642575810304916]}}
