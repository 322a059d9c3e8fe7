<!-- Raibert's planar one-legged hopper (issue 17; Raibert, Legged Robots That Balance, MIT Press 1986,
     ch. 2; Raibert, Brown and Chepponis 1984), in the x-z plane, for `sinew hop` (docs/hopper.md).

     world -> slide x, slide z, hinge pitch (about y): the body, 10 kg, I_B = 10 kg m^2 about y at its
     centre of mass, which is the hip (Raibert built the planar machine with the hip at the body's
     centre of mass so that the leg's torque pitches the body and nothing else)
       -> hinge hip (about y, at the body's centre of mass) and slide leg (axis down the leg): the leg,
          1 kg, I_F = 1 kg m^2 about y at its centre of mass, which sits r1 = 0.5 m above the foot
          (Raibert's r1): the leg's mass moves with the foot, below the spring (unsprung), so each
          touch-down and lift-off is an inelastic collision of the 1 kg leg, as on the machine.
     The slide joint's coordinate q is the leg length minus its rest length 1 m (positive longer);
     the leg spring is the joint's stiffness, 1000 N/m about springref 0 (the rest length). The leg
     length is measured from the hip to the foot sphere's centre. A mechanical stop at the rest
     length (the joint's upper limit, q <= 0) keeps the spring from extending in flight; the lower
     limit (q >= -0.5) is the bottom of the leg's travel.
     Actuators: the hip torque (N m, on the leg, its reaction on the body) and the leg thrust (N
     along the leg, positive lengthening, in series with nothing: it adds to the spring's force).
     The slide x and z coordinates are the world position of the body's centre of mass (the z
     slide's ref is the body's height, so qpos z is the height), pitch its angle about y (positive:
     nose down, x towards -z). qpos0 hangs the hopper at rest with the foot 0.15 m above the floor. -->
<mujoco model="hopper">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" friction="1 0.005 0.0001"/>
    <body name="body" pos="0 0 1.18">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="z" type="slide" axis="0 0 1" ref="1.18"/>
      <joint name="pitch" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="10" diaginertia="10 10 10"/>
      <geom name="body" type="box" size="0.25 0.1 0.08" mass="0"/>
      <body name="leg" pos="0 0 0">
        <joint name="hip" type="hinge" axis="0 1 0" range="-1.2 1.2" limited="true"/>
        <joint name="leg" type="slide" axis="0 0 -1" stiffness="1000" springref="0" range="-0.5 0" limited="true"/>
        <inertial pos="0 0 -0.5" mass="1" diaginertia="1 1 1"/>
        <geom name="leg" type="capsule" fromto="0 0 -0.15 0 0 -0.95" size="0.015" mass="0" contype="0" conaffinity="0"/>
        <geom name="foot" type="sphere" pos="0 0 -1" size="0.03" mass="0" friction="1 0.005 0.0001"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip" joint="hip" ctrlrange="-300 300" ctrllimited="true"/>
    <motor name="thrust" joint="leg" ctrlrange="-1000 1000" ctrllimited="true"/>
  </actuator>
  <keyframe>
    <!-- hanging at rest, the foot 0.15 m above the floor (x, z, pitch, hip, leg) -->
    <key name="drop" qpos="0 1.18 0 0 0"/>
  </keyframe>
</mujoco>
