<robot name="puck">
  <link name="table"/>
  <link name="puck"><inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.002"/></inertial></link>
  <link name="wall"/><link name="tilted"/>
  <joint name="slide" type="planar"><parent link="table"/><child link="puck"/><origin xyz="0 0 0.8"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="wall_plane" type="planar"><parent link="table"/><child link="wall"/><axis xyz="0 0 -1"/></joint>
  <joint name="tilted_plane" type="planar"><parent link="puck"/><child link="tilted"/><origin rpy="0.1 0.2 0.3"/><axis xyz="1 1 0"/></joint>
</robot>
