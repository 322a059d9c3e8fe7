<robot name="r"><link name="base"/><link name="l1"/>
  <joint name="j1" type="fixed"><parent link="base"/><child/></joint></robot>
