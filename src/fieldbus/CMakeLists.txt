# sinew_fieldbus: EtherCAT frames, master, CiA 402, simulated slaves and transports; no robot math.
add_library(sinew_fieldbus SHARED
  frame.cpp registers.cpp sii.cpp coe.cpp cia402.cpp object_dictionary.cpp sim_drive.cpp soft_slave.cpp
  sim_bus.cpp master.cpp master_dc.cpp master_cycle.cpp raw_socket.cpp veth.cpp bus_run.cpp)
add_library(sinew::sinew_fieldbus ALIAS sinew_fieldbus)
target_include_directories(sinew_fieldbus PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# the simulated drives' motor is the control layer's joint plant (sinew_control)
target_link_libraries(sinew_fieldbus PUBLIC sinew_rt sinew_control PRIVATE $<BUILD_INTERFACE:sinew_flags>)
set_target_properties(sinew_fieldbus PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_fieldbus EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
