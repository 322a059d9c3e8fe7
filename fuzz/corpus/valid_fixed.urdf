<robot name="fixed_chain">
  <link name="world"/>
  <link name="base"><inertial><origin xyz="0.1 0 0" rpy="0 0 0.5"/><mass value="2"/><inertia ixx="0.2" ixy="0.01" ixz="0" iyy="0.3" iyz="0" izz="0.4"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="flange"><inertial><origin xyz="0 0 0.05"/><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="tool"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0 0 1" rpy="0 0 3.14"/></joint>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="3"/></joint>
  <joint name="flange_joint" type="fixed"><parent link="arm"/><child link="flange"/><origin xyz="0 0 0.6" rpy="1 2 3"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="flange"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
</robot>
