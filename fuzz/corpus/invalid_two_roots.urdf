<robot name="r"><link name="base"/><link name="l1"/><link name="island"/>
  <joint name="j1" type="fixed"><parent link="base"/><child link="l1"/></joint></robot>
