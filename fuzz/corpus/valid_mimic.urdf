<robot name="gripper">
  <link name="palm"/><link name="f1"/><link name="f2"/><link name="f3"/><link name="cam"/>
  <joint name="finger1" type="prismatic"><parent link="palm"/><child link="f1"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/></joint>
  <joint name="finger2" type="prismatic"><parent link="palm"/><child link="f2"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/><mimic joint="finger1"/></joint>
  <joint name="finger3" type="revolute"><parent link="palm"/><child link="f3"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="finger2" multiplier="-2.5" offset="0.1"/></joint>
  <joint name="cam_joint" type="fixed"><parent link="palm"/><child link="cam"/><mimic joint="finger1"/></joint>
</robot>
