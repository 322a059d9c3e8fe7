<robot name="floater">
  <link name="world"/>
  <link name="body"><inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/></inertial></link>
  <link name="head"/>
  <joint name="float" type="floating"><parent link="world"/><child link="body"/><origin xyz="0 0 0.5" rpy="0 0 0.2"/></joint>
  <joint name="neck" type="revolute"><parent link="body"/><child link="head"/><origin xyz="0 0 0.4"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
