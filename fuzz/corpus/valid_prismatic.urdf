<robot name="slider">
  <link name="rail"/>
  <link name="carriage"><inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tip"/>
  <joint name="slide" type="prismatic"><parent link="rail"/><child link="carriage"/>
    <axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="100" velocity="1"/></joint>
  <joint name="slide2" type="prismatic"><parent link="carriage"/><child link="tip"/>
    <origin xyz="0 0 0.05" rpy="0 0.4 0"/><axis xyz="0.3 0.4 0.5"/><limit lower="0" upper="0.2" effort="10" velocity="1"/></joint>
</robot>
