<robot name="r"><link name="base"/><link name="l1"/>
  <joint name="j1" type="fixed"><parent link="base"/><child link="l1"/><origin xyz="0 0 0" quat_xyzw="0 0 0 0"/></joint></robot>
