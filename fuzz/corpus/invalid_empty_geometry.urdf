<robot name="r"><link name="l"><visual><geometry></geometry></visual><collision><geometry><mesh/></geometry></collision></link></robot>
