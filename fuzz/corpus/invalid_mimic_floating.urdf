<robot name="r"><link name="w"/><link name="b"/><link name="l1"/>
  <joint name="fl" type="floating"><parent link="w"/><child link="b"/></joint>
  <joint name="j1" type="revolute"><parent link="b"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="fl"/></joint></robot>
