<robot name="shapes">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <visual name="box_v"><origin xyz="0 0 0.1" rpy="0 0 0.3"/><geometry><box size="0.1 0.2 0.3"/></geometry><material name="red"/></visual>
    <visual><geometry><cylinder radius="0.05" length="0.4"/></geometry><material name="blue"><color rgba="0 0 1 0.5"/></material></visual>
    <collision name="ball"><origin xyz="0.2 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><geometry><mesh filename="package://shapes/meshes/base.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <link name="arm">
    <visual><geometry><mesh filename="file:///tmp/arm.dae"/></geometry><material name="tex"><texture filename="arm.png"/></material></visual>
    <collision><origin xyz="0 0 0.25" rpy="1.5708 0 0"/><geometry><cylinder radius="0.03" length="0.5"/></geometry></collision>
  </link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
</robot>
