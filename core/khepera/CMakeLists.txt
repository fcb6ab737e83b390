target_sources(arbib-core PRIVATE
  AsciiProtocol.cpp AsciiProtocol.h
  CalibrationFit.cpp CalibrationFit.h
  CalibrationProcedure.cpp CalibrationProcedure.h
  CalibrationRig.cpp CalibrationRig.h
  ControlLoop.cpp ControlLoop.h
  EPuckProtocol.cpp EPuckProtocol.h
  KheperaEmulator.cpp KheperaEmulator.h
  Protocol.cpp Protocol.h
  PseudoTerminal.cpp PseudoTerminal.h
  RobotLink.cpp RobotLink.h
  RobotLinkSpec.cpp RobotLinkSpec.h
  RobotMapping.cpp RobotMapping.h
  SerialDialect.cpp SerialDialect.h
  SerialLink.cpp SerialLink.h
  SimulatedLink.cpp SimulatedLink.h
  SerialFirmware.h
  VirtualEPuck.cpp VirtualEPuck.h
  VirtualKhepera.cpp VirtualKhepera.h
)
target_link_libraries(arbib-core PUBLIC Qt6::SerialPort)
