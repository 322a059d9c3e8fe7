<robot name="r"><link name="l1"><inertial><mass value="1kg"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1e999"/></inertial></link></robot>
