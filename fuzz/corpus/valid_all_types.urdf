<robot name="zoo">
  <link name="w"/><link name="f"/><link name="p"/><link name="r"/><link name="c"/><link name="s"/><link name="x"/><link name="m"/>
  <joint name="jf" type="floating"><parent link="w"/><child link="f"/><origin xyz="1 2 3" rpy="0.1 0.2 0.3"/></joint>
  <joint name="jp" type="planar"><parent link="f"/><child link="p"/><axis xyz="0 1 0"/></joint>
  <joint name="jr" type="revolute"><parent link="p"/><child link="r"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="jc" type="continuous"><parent link="r"/><child link="c"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="js" type="prismatic"><parent link="c"/><child link="s"/><axis xyz="0 0.6 0.8"/><limit lower="-0.1" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="jx" type="fixed"><parent link="s"/><child link="x"/><origin xyz="0 0 0.1" rpy="0 1.5708 0"/></joint>
  <joint name="jm" type="revolute"><parent link="x"/><child link="m"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/><mimic joint="jr" multiplier="0.5"/></joint>
</robot>
