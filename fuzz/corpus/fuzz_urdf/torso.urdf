<?xml version="1.0"?>
<!-- A branched two-arm torso: a waist joint, then two 4-DOF arms (shoulder pitch, shoulder roll,
     elbow, wrist) mirrored about the torso's x-z plane, a head camera on a fixed joint and
     continuous wrists. Link lengths follow a Baxter-sized upper body (0.37 m upper arm, 0.37 m
     forearm). -->
<robot name="torso">
  <link name="pelvis"/>
  <link name="chest"><visual><origin xyz="0 0 0.2"/><geometry><box size="0.2 0.4 0.4"/></geometry></visual></link>
  <link name="head_camera"/>
  <link name="left_shoulder"/><link name="left_upper_arm"/><link name="left_forearm"/><link name="left_hand"/>
  <link name="right_shoulder"/><link name="right_upper_arm"/><link name="right_forearm"/><link name="right_hand"/>
  <joint name="waist" type="revolute">
    <parent link="pelvis"/><child link="chest"/><origin xyz="0 0 0.9"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="chest"/><child link="head_camera"/><origin xyz="0.05 0 0.5" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="chest"/><child link="left_shoulder"/><origin xyz="0 0.25 0.35" rpy="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.0"/>
  </joint>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder"/><child link="left_upper_arm"/><origin xyz="0 0.05 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="2.8"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm"/><child link="left_forearm"/><origin xyz="0 0 -0.37"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0"/>
  </joint>
  <joint name="left_wrist" type="continuous">
    <parent link="left_forearm"/><child link="left_hand"/><origin xyz="0 0 -0.37"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="chest"/><child link="right_shoulder"/><origin xyz="0 -0.25 0.35" rpy="-0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.0"/>
  </joint>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder"/><child link="right_upper_arm"/><origin xyz="0 -0.05 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.5" upper="2.8"/>
  </joint>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm"/><child link="right_forearm"/><origin xyz="0 0 -0.37"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0"/>
  </joint>
  <joint name="right_wrist" type="continuous">
    <parent link="right_forearm"/><child link="right_hand"/><origin xyz="0 0 -0.37"/><axis xyz="0 0 1"/>
  </joint>
</robot>
