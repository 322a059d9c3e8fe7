<robot name="inertia">
  <link name="root"><inertial><origin xyz="0.01 0.02 0.03" rpy="0.5 -0.4 2.0"/><mass value="3.5"/>
    <inertia ixx="0.05" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.003" izz="0.03"/></inertial></link>
  <link name="child"><inertial><origin xyz="0 0 0.5" rpy="1.5708 0 0"/><mass value="1.2"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial></link>
  <link name="massless"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="hinge" type="revolute"><parent link="root"/><child link="child"/><origin xyz="0 0 0.2" rpy="0 0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="glue" type="fixed"><parent link="child"/><child link="massless"/><origin xyz="0 0 1"/></joint>
</robot>
