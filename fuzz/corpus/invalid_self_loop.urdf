<robot name="c"><link name="l1"/><link name="l2"/>
  <joint name="a" type="fixed"><parent link="l1"/><child link="l2"/></joint>
  <joint name="b" type="continuous"><parent link="l2"/><child link="l2"/></joint></robot>
