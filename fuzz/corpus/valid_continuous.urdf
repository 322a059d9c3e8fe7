<robot name="wheel">
  <link name="chassis"><inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="wheel_l"/><link name="wheel_r"/>
  <joint name="left" type="continuous"><parent link="chassis"/><child link="wheel_l"/>
    <origin xyz="0 0.3 0" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="right" type="continuous"><parent link="chassis"/><child link="wheel_r"/>
    <origin xyz="0 -0.3 0" rpy="1.5708 0 0"/><axis xyz="0 0 -1"/>
    <limit effort="3" velocity="20"/></joint>
</robot>
