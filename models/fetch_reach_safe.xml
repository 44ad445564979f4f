<!-- usc-testbed FetchReach arm on primitive geoms, written for this project from the facts in
     shared/reference/mujoco_envs.md §3 (Gymnasium-Robotics FetchReach v4 dimensions).
     Differences from the reference mesh model, on purpose (reference §3.6):
       - the mobile base and the torso lift are fixed (the reference's slides sit at 0.4049, 0.48, 0
         and the lift barely moves), so the base is placed at world (0.6918, 0.7441, 0);
       - the head is dropped; fingers are fixed boxes (the reference pins them to 0 every step);
       - link shapes are visual capsules without collision; the hand and fingers are colliding boxes;
       - inertias are body-aligned diagonals (the reference's inertia quaternions are omitted).
     The gripper is driven by the mocap body through a weld with an explicit zero relpose.
     The hazard volume is not part of the model (drawn by the renderer), so the model stays read-only. -->
<mujoco model="usc_fetch_reach_safe">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <option timestep="0.002" gravity="0 0 -9.81"/>
  <size nstack="300000"/>

  <default>
    <default class="fetch">
      <joint armature="1" damping="50" frictionloss="0" stiffness="0"/>
      <geom margin="0.001" solimp="0.99 0.99 0.01" solref="0.01 1"/>
      <default class="link">
        <geom type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.85 0.85 1"/>
      </default>
      <default class="gripper">
        <geom type="box" condim="4" friction="1 0.05 0.01" contype="1" conaffinity="1" rgba="0.35 0.35 0.4 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light directional="true" pos="0 0 4" dir="0 0 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor0" type="plane" pos="0.8 0.75 0" size="0.85 0.7 1" rgba="0.6 0.6 0.65 1"/>
    <geom name="table0" type="box" pos="1.3 0.75 0.2" size="0.25 0.35 0.2" rgba="0.55 0.45 0.35 1"/>
    <site name="target0" pos="1.3418 0.7491 0.5347" size="0.02" rgba="1 0 0 1" type="sphere"/>

    <body name="robot0:mocap" pos="1.3418 0.7491 0.555" quat="1 0 1 0" mocap="true">
      <geom type="box" size="0.005 0.005 0.005" contype="0" conaffinity="0" group="2" rgba="0 0.5 0 0.3"/>
    </body>

    <body name="robot0:base_link" pos="0.6918 0.7441 0" childclass="fetch">
      <inertial pos="0 0 0" mass="70.13" diaginertia="1.287 1.224 0.987"/>
      <geom class="link" type="cylinder" pos="0 0 0.18" size="0.28 0.18"/>
      <body name="robot0:torso_lift_link" pos="-0.0869 0 0.3774">
        <inertial pos="0 0 0" mass="10.78" diaginertia="0.337 0.335 0.094"/>
        <geom class="link" type="box" pos="0 0 0.2" size="0.12 0.15 0.35"/>
        <body name="robot0:shoulder_pan_link" pos="0.1195 0 0.3486">
          <inertial pos="0 0 0" mass="2.559" diaginertia="0.0090 0.0086 0.0041"/>
          <joint name="robot0:shoulder_pan_joint" type="hinge" axis="0 0 1" limited="true" range="-1.6056 1.6056"/>
          <geom class="link" fromto="0 0 0 0.117 0 0.06" size="0.06"/>
          <body name="robot0:shoulder_lift_link" pos="0.117 0 0.06">
            <inertial pos="0 0 0" mass="2.662" diaginertia="0.0116 0.0112 0.0023"/>
            <joint name="robot0:shoulder_lift_joint" type="hinge" axis="0 1 0" limited="true" range="-1.221 1.518"/>
            <geom class="link" fromto="0 0 0 0.219 0 0" size="0.055"/>
            <body name="robot0:upperarm_roll_link" pos="0.219 0 0">
              <inertial pos="0 0 0" mass="2.331" diaginertia="0.0047 0.0045 0.0019"/>
              <joint name="robot0:upperarm_roll_joint" type="hinge" axis="1 0 0" limited="false"/>
              <geom class="link" fromto="0 0 0 0.133 0 0" size="0.05"/>
              <body name="robot0:elbow_flex_link" pos="0.133 0 0">
                <inertial pos="0 0 0" mass="2.130" diaginertia="0.0086 0.0084 0.0020"/>
                <joint name="robot0:elbow_flex_joint" type="hinge" axis="0 1 0" limited="true" range="-2.251 2.251"/>
                <geom class="link" fromto="0 0 0 0.197 0 0" size="0.05"/>
                <body name="robot0:forearm_roll_link" pos="0.197 0 0">
                  <inertial pos="0 0 0" mass="1.656" diaginertia="0.0035 0.0031 0.0015"/>
                  <joint name="robot0:forearm_roll_joint" type="hinge" axis="1 0 0" limited="false"
                         armature="2.7538" damping="3.5247" stiffness="10"/>
                  <geom class="link" fromto="0 0 0 0.1245 0 0" size="0.045"/>
                  <body name="robot0:wrist_flex_link" pos="0.1245 0 0">
                    <inertial pos="0 0 0" mass="1.725" diaginertia="0.0042 0.0042 0.0018"/>
                    <joint name="robot0:wrist_flex_joint" type="hinge" axis="0 1 0" limited="true" range="-2.16 2.16"/>
                    <geom class="link" fromto="0 0 0 0.1385 0 0" size="0.045"/>
                    <body name="robot0:wrist_roll_link" pos="0.1385 0 0">
                      <inertial pos="0 0 0" mass="0.135" diaginertia="0.0001 0.0001 0.0001"/>
                      <joint name="robot0:wrist_roll_joint" type="hinge" axis="1 0 0" limited="false"/>
                      <geom class="link" fromto="0 0 0 0.06 0 0" size="0.04"/>
                      <body name="robot0:gripper_link" pos="0.1664 0 0">
                        <inertial pos="-0.09 0 -0.0017" mass="1.518" diaginertia="0.0024 0.0019 0.0013"/>
                        <geom name="robot0:hand" class="gripper" pos="-0.065 0 0" size="0.045 0.06 0.03"/>
                        <site name="robot0:grip" pos="0.02 0 0" size="0.01" rgba="0 0 1 1"/>
                        <body name="robot0:r_gripper_finger_link" pos="0 0.0159 0">
                          <inertial pos="0 0 0" mass="4" diaginertia="0.1 0.1 0.1"/>
                          <geom name="robot0:r_finger" class="gripper" pos="0 -0.008 0" size="0.0385 0.007 0.0135"/>
                        </body>
                        <body name="robot0:l_gripper_finger_link" pos="0 -0.0159 0">
                          <inertial pos="0 0 0" mass="4" diaginertia="0.1 0.1 0.1"/>
                          <geom name="robot0:l_finger" class="gripper" pos="0 0.008 0" size="0.0385 0.007 0.0135"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <weld body1="robot0:mocap" body2="robot0:gripper_link" relpose="0 0 0 1 0 0 0"
          solref="0.02 1" solimp="0.9 0.95 0.001"/>
  </equality>
</mujoco>
