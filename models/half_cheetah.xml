<!-- usc-testbed half-cheetah, written for this project from the facts in
     shared/reference/mujoco_envs.md §1 (Gymnasium HalfCheetah v4/v5 dimensions).
     Units: metres, radians (stated explicitly: MuJoCo's default angle unit is degrees).
     Capsules are given as fromto endpoints in the parent body frame, all hinge axes are +y.
     settotalmass rescales the geom-derived masses to 14 kg as in the reference. -->
<mujoco model="usc_half_cheetah">
  <compiler angle="radian" inertiafromgeom="true" settotalmass="14"/>
  <option timestep="0.01" gravity="0 0 -9.81"/>
  <size nstack="300000"/>

  <default>
    <joint armature="0.1" damping="0.01" stiffness="8" limited="true"
           solreflimit="0.02 1" solimplimit="0 0.8 0.03"/>
    <geom contype="1" conaffinity="0" condim="3" friction="0.4 0.1 0.1"
          solref="0.02 1" solimp="0 0.8 0.01" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>

  <worldbody>
    <light directional="true" pos="0 0 1.3" dir="0 0 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 40" conaffinity="1" rgba="0.4 0.5 0.6 1"/>

    <body name="torso" pos="0 0 0.7">
      <camera name="track" mode="trackcom" pos="0 -3 0.3" xyaxes="1 0 0 0 0 1"/>
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <geom name="torso" type="capsule" size="0.046" fromto="-0.5 0 0  0.5 0 0"/>
      <geom name="head"  type="capsule" size="0.046" fromto="0.4854 0 0.0033  0.7146 0 0.1967"/>

      <body name="bthigh" pos="-0.5 0 0">
        <joint name="bthigh" type="hinge" axis="0 1 0" range="-0.52 1.05" stiffness="240" damping="6"/>
        <geom name="bthigh" type="capsule" size="0.046" fromto="0.0113 0 -0.0153  0.1887 0 -0.2447"/>
        <body name="bshin" pos="0.16 0 -0.25">
          <joint name="bshin" type="hinge" axis="0 1 0" range="-0.785 0.785" stiffness="180" damping="4.5"/>
          <geom name="bshin" type="capsule" size="0.046" fromto="-0.0055 0 -0.0035  -0.2745 0 -0.1365"/>
          <body name="bfoot" pos="-0.28 0 -0.14">
            <joint name="bfoot" type="hinge" axis="0 1 0" range="-0.4 0.785" stiffness="120" damping="3"/>
            <geom name="bfoot" type="capsule" size="0.046" fromto="0.0049 0 -0.0064  0.0551 0 -0.1876"/>
          </body>
        </body>
      </body>

      <body name="fthigh" pos="0.5 0 0">
        <joint name="fthigh" type="hinge" axis="0 1 0" range="-1.0 0.7" stiffness="180" damping="4.5"/>
        <geom name="fthigh" type="capsule" size="0.046" fromto="-0.0039 0 -0.0046  -0.1361 0 -0.2354"/>
        <body name="fshin" pos="-0.14 0 -0.24">
          <joint name="fshin" type="hinge" axis="0 1 0" range="-1.2 0.87" stiffness="120" damping="3"/>
          <geom name="fshin" type="capsule" size="0.046" fromto="0.0051 0 -0.0025  0.1249 0 -0.1775"/>
          <body name="ffoot" pos="0.13 0 -0.18">
            <joint name="ffoot" type="hinge" axis="0 1 0" range="-0.5 0.5" stiffness="60" damping="1.5"/>
            <geom name="ffoot" type="capsule" size="0.046" fromto="0.0055 0 -0.0122  0.0845 0 -0.1278"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="bthigh" joint="bthigh" gear="120"/>
    <motor name="bshin"  joint="bshin"  gear="90"/>
    <motor name="bfoot"  joint="bfoot"  gear="60"/>
    <motor name="fthigh" joint="fthigh" gear="120"/>
    <motor name="fshin"  joint="fshin"  gear="60"/>
    <motor name="ffoot"  joint="ffoot"  gear="30"/>
  </actuator>
</mujoco>
