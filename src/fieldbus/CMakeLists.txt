# SPDX-License-Identifier: BSD-3-Clause
# EtherCAT frames, master, CiA 402, simulated slaves and transports; no robot math (a simulated
# drive's motor is a DriveMotor plugged in from above).
sinew_add_layer(fieldbus
  SOURCES frame.cpp registers.cpp sii.cpp coe.cpp cia402.cpp object_dictionary.cpp sim_drive.cpp soft_slave.cpp
          sim_bus.cpp master.cpp master_dc.cpp master_cycle.cpp raw_socket.cpp veth.cpp
  DEPS rt)
