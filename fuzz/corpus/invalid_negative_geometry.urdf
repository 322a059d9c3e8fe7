<robot name="r"><link name="l"><visual><geometry><box size="1 -1 1"/></geometry></visual><collision><geometry><sphere radius="-2"/></geometry></collision></link></robot>
