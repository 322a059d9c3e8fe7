<robot name="r"><link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="j" type="fixed"><parent link="base"/><child link="l1"/></joint>
  <joint name="j" type="fixed"><parent link="l1"/><child link="l2"/></joint></robot>
