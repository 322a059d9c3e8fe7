<robot name="tree">
  <link name="torso"/><link name="z_leg"/><link name="a_leg"/><link name="z_foot"/><link name="a_foot"/><link name="head"/>
  <joint name="zz_hip" type="revolute"><parent link="torso"/><child link="z_leg"/><origin xyz="0 0.1 -0.1"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="aa_hip" type="revolute"><parent link="torso"/><child link="a_leg"/><origin xyz="0 -0.1 -0.1"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="neck" type="fixed"><parent link="torso"/><child link="head"/><origin xyz="0 0 0.5"/></joint>
  <joint name="zz_knee" type="prismatic"><parent link="z_leg"/><child link="z_foot"/><origin xyz="0 0 -0.4"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="1" velocity="1"/></joint>
  <joint name="aa_knee" type="continuous"><parent link="a_leg"/><child link="a_foot"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/></joint>
</robot>
