<robot name="oblique">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="ja" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.7 1.9"/><axis xyz="1 2 -3"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="jb" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="0 0.5 0" rpy="3.14159 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0" effort="0" velocity="0"/></joint>
</robot>
